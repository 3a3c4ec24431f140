import dataclasses
import json
import math

import numpy as np
import pytest
import torch
import trimesh

from sparis.cli import main
from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.engine.checkpoint import TrainingRecord, stored_config, trained_poses, training_info
from sparis.engine.config import ABLATIONS, PROFILES, from_dict, profile, to_dict
from sparis.engine.trainer import Cancelled, Trainer, TrainingDiverged
from sparis.models.batch import Group, Key, Outputs, RayBatch, RayGroup
from sparis.models.losses import LossConfig, surface_points, surface_weights, total_loss
from sparis.models.surface import active_levels
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import bundle_plane_priors, run_matches, run_priors
from sparis.pipeline.reconstruct import rendered_metrics, run_training
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig
from sparis.priors.codec import PriorSet, read_priors, write_priors
from sparis.priors.matching import MatcherConfig
from sparis.priors.mvs import StereoPriors
from sparis.priors.planes import PlaneConfig, PlanePriors, plane_normals


@pytest.fixture
def tiny_bundle(tiny_dataset, tmp_path):
    bundle = Bundle.create(tmp_path / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig())
    config = PriorConfig(matcher=MatcherConfig(backend="sift"))
    run_matches(bundle, config)
    run_priors(bundle, config)
    return bundle


def smoke(iterations, every=10):
    cfg = profile("smoke")
    return dataclasses.replace(
        cfg, train=dataclasses.replace(cfg.train, iterations=iterations, checkpoint_every=every, device="cpu")
    )


def test_profiles_and_ablations_are_configs():
    assert {"smoke", "fast", "paper"} <= set(PROFILES)
    assert PROFILES["paper"].train.iterations == 200_000 and PROFILES["paper"].field.hidden == 256
    no_priors = profile("fast", "no_priors")
    assert no_priors.loss.depth == 0 and no_priors.loss.reprojection == 0 and no_priors.loss.rgb == 1.0
    assert not profile("fast", "no_epipolar_weight").loss.use_epipolar_weight
    assert set(ABLATIONS) >= {"no_priors", "normals", "depth", "reprojection", "all"}
    with pytest.raises(ValueError, match="unknown profile"):
        profile("slow")
    # a config survives its plain-data form (the bundle stores the training's so)
    for name in PROFILES:
        assert from_dict(to_dict(profile(name, "no_priors"))) == profile(name, "no_priors")
    with pytest.raises(ValueError, match="unknown fields"):
        from_dict({**to_dict(profile("fast")), "renamed": 1})


def _group(origins, dirs):
    o = torch.tensor(origins, dtype=torch.float32)
    return RayGroup(o, torch.tensor(dirs, dtype=torch.float32), torch.zeros(len(o), dtype=torch.long))


def test_loss_terms_are_gated_by_keys_and_weights():
    batch = RayBatch({Group.RGB: _group([[0.0, 0, 0]] * 4, [[0.0, 0, 1]] * 4)}, {Key.RGB: torch.ones(4, 3)})
    per_ray = {"rgb": torch.zeros(4, 3), "depth": torch.ones(4), "normal": torch.zeros(4, 3)}
    out = Outputs(batch.split(per_ray), grad=torch.ones(8, 3))
    terms = total_loss(out, batch, LossConfig())
    assert set(terms) == {"rgb", "eikonal", "total"}  # no prior or normal keys: no such terms
    terms = total_loss(out, batch, LossConfig(eikonal=0.0))
    assert set(terms) == {"rgb", "total"} and terms["rgb"].item() == pytest.approx(1.0)


def test_a_batch_renders_in_one_pass_and_splits_back_by_group():
    batch = RayBatch(
        {
            Group.RGB: _group([[9.0, 9, 9]], [[1.0, 0, 0]]),
            Group.PRIOR_REF: _group([[0.0, 0, 0], [1, 1, 1]], [[0.0, 0, 1], [0, 1, 0]]),
            Group.PLANE: _group([[0.0, 0, 0]], [[1.0, 0, 0]]),
        }
    )
    rays = batch.rays()
    assert len(rays) == len(batch) == 4
    torch.testing.assert_close(rays.origins[1:3], batch.groups[Group.PRIOR_REF].origins)
    parts = batch.split({"depth": torch.arange(4.0), "rgb": torch.arange(12.0).reshape(4, 3)})
    assert list(parts) == [Group.RGB, Group.PRIOR_REF, Group.PLANE]
    torch.testing.assert_close(parts[Group.PRIOR_REF]["depth"], torch.tensor([1.0, 2.0]))
    torch.testing.assert_close(parts[Group.PLANE]["rgb"], torch.tensor([[9.0, 10.0, 11.0]]))


def test_surface_sdf_term_takes_each_prior_at_its_depth():
    # one colour ray, then a reference and a source prior ray, then a plane ray (the batch's order)
    batch = RayBatch(
        {
            Group.RGB: _group([[9.0, 9, 9]], [[1.0, 0, 0]]),
            Group.PRIOR_REF: _group([[0.0, 0, 0]], [[0.0, 0, 1]]),
            Group.PRIOR_SRC: _group([[1.0, 0, 0]], [[0.0, 1, 0]]),
            Group.PLANE: _group([[0.0, 0, 0]], [[1.0, 0, 0]]),
        },
        {
            Key.RGB: torch.zeros(1, 3),
            Key.PRIOR_DEPTH: torch.tensor([2.0]),
            Key.PRIOR_DEPTH_SRC: torch.tensor([3.0]),
            Key.PRIOR_CERTAINTY: torch.tensor([0.5]),
            Key.PRIOR_WEIGHT: torch.tensor([0.5]),
            Key.PLANE_DEPTH: torch.tensor([0.5]),
            Key.PLANE_CERTAINTY: torch.tensor([1.0]),
        },
    )
    points = surface_points(batch)
    torch.testing.assert_close(points, torch.tensor([[0.0, 0, 2], [1, 3, 0], [0.5, 0, 0]]))
    torch.testing.assert_close(surface_weights(batch, LossConfig()), torch.tensor([0.25, 0.25, 1.0]))
    no_epi = LossConfig(use_epipolar_weight=False)
    torch.testing.assert_close(surface_weights(batch, no_epi), torch.tensor([0.5, 0.5, 1.0]))
    per_ray = {"rgb": torch.zeros(4, 3), "depth": torch.tensor([1.0, 2.0, 3.0, 0.5])}
    out = Outputs(batch.split(per_ray), grad=torch.ones(4, 3))
    cfg = LossConfig(depth=0.0, reprojection=0.0, plane=0.0, eikonal=0.0, surface_sdf=2.0)
    assert "surface_sdf" not in total_loss(out, batch, cfg)  # the model adds the SDF when its loss is on
    out.surface_sdf = torch.tensor([0.1, -0.2, 0.0])
    terms = total_loss(out, batch, cfg)
    # (0.25 * 0.1 + 0.25 * 0.2 + 1 * 0) / 1.5 = 0.05, times the weight 2
    assert terms["surface_sdf"].item() == pytest.approx(0.1)
    assert "surface_sdf" not in total_loss(out, batch, dataclasses.replace(cfg, surface_sdf=0.0))


def test_surface_sdf_pulls_the_zero_crossing_onto_the_prior_points(tiny_bundle):
    cfg = smoke(40)
    cfg = dataclasses.replace(cfg, loss=dataclasses.replace(cfg.loss, surface_sdf=1.0))
    trainer = Trainer(tiny_bundle, cfg)
    assert trainer.priors, "the tiny scene has triangulated priors"
    first = trainer.step()["surface_sdf"]
    last = np.mean([trainer.step()["surface_sdf"] for _ in range(39)][-5:])
    assert last < 0.9 * first, (first, last)
    assert "surface_sdf" not in Trainer(tiny_bundle, smoke(1)).step()  # off by default


def test_training_lowers_the_colour_loss(tiny_bundle):
    trainer = Trainer(tiny_bundle, smoke(60))
    first = np.mean([trainer.step()["rgb"] for _ in range(10)])
    for _ in range(40):
        trainer.step()
    last = np.mean([trainer.step()["rgb"] for _ in range(10)])
    assert last < first, (first, last)


def test_killed_run_resumes_from_its_checkpoint_and_ends_the_same(tiny_bundle, tmp_path):
    straight = Trainer(tiny_bundle, smoke(20))
    straight.run()
    reference = {k: v.clone() for k, v in straight.model.state_dict().items()}

    calls = {"n": 0}

    def stop_at_ten() -> bool:
        calls["n"] += 1
        return calls["n"] > 10

    # Start training afresh (forget the finished stage), and stop it after 10 iterations.
    tiny_bundle.group.attrs["stages"] = {k: v for k, v in tiny_bundle.stages.items() if k != "training"}
    with pytest.raises(Cancelled):
        Trainer(tiny_bundle, smoke(20), should_stop=stop_at_ten).run()
    assert tiny_bundle.status("training") == "running"
    assert tiny_bundle.group["training"].attrs["iteration"] == 10
    resumed = Trainer(tiny_bundle, smoke(20))
    resumed.run()
    assert resumed.iteration == 20 and tiny_bundle.is_complete("training")
    # Same data order and random state: the resumed weights match the uninterrupted run up to float
    # summation order in the threaded backward pass.
    for k, v in resumed.model.state_dict().items():
        diff = (v - reference[k]).abs().max().item()
        assert diff < 1e-3 * max(1.0, reference[k].abs().max().item()), (k, diff)


def test_a_non_finite_step_is_skipped_and_a_run_of_them_stops_with_the_last_good_checkpoint(tiny_bundle):
    trainer = Trainer(tiny_bundle, smoke(30, every=5))
    losses = trainer.model.get_loss_dict
    poisoned = {"n": 0}

    def nan_depth(out, batch):  # iterations 8..: the depth term is NaN (its gradient too)
        terms = losses(out, batch)
        if trainer.iteration >= 8:
            poisoned["n"] += 1
            terms["depth"] = terms["depth"] * float("nan")
            terms["total"] = terms["total"] + terms["depth"]
        return terms

    trainer.model.get_loss_dict = nan_depth
    with pytest.raises(TrainingDiverged, match="not finite for 5 steps in a row at iteration 12") as err:
        trainer.run()
    assert err.value.code == "training_diverged" and "depth" in err.value.message
    assert poisoned["n"] == 5 and trainer.skipped == 5
    # nothing non-finite was applied or stored: the parameters and the bundle's checkpoint are finite
    assert all(torch.isfinite(p).all() for p in trainer.model.parameters())
    assert tiny_bundle.group["training"].attrs["iteration"] == 10
    resumed = Trainer(tiny_bundle, smoke(30, every=5))
    resumed.load(TrainingRecord(tiny_bundle.group["training"]).checkpoint())
    assert all(torch.isfinite(p).all() for p in resumed.model.parameters())


def test_reconstruct_cli_end_to_end_and_resume(tiny_dataset, tmp_path, capsys):
    out = tmp_path / "out"
    args = [
        "reconstruct",
        str(tiny_dataset.root),
        "--output",
        str(out),
        "--profile",
        "smoke",
        "--matcher",
        "sift",
        "--iterations",
        "40",
        "--device",
        "cpu",
    ]
    assert main(args) == 0
    captured = capsys.readouterr()
    metrics = json.loads(captured.out)
    # progress off a terminal: plain lines, each stage started and done, training counted to its end
    log = captured.err.splitlines()
    assert "\r" not in captured.err
    assert "training: started" in log and "training: 40/40" in [" ".join(x.split()[:2]) for x in log]
    assert sum(": done in " in line for line in log) == len(NAMES)  # every stage
    assert {"fscore", "accuracy", "completeness", "mesh", "seconds", "rendering"} <= set(metrics)
    # every input view trained (no sampling): the PSNR is a training-view one, and says so
    rendering = metrics["rendering"]
    assert "heldout_psnr" not in rendering and 5.0 < rendering["train_psnr"] < 60.0
    assert rendering["prior_depth"]["count"] > 0 and 0.0 <= rendering["prior_depth"]["within"] <= 1.0
    assert (out / "scene.zarr").exists() and (out / "metrics.json").exists()
    # every stage after the input recorded the config it ran with
    done = Bundle.open(out / "scene.zarr")
    for stage in NAMES[1:]:
        assert "config" in done.group[stage].attrs, stage
    assert done.group["mesh"].attrs["config"]["resolution"] == 64  # the smoke profile's
    # the run's figures, and the report that embeds them (no link leaves the page)
    for name in ("loss.png", "priors.png", "metrics.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["report", str(out)]) == 0
    assert json.loads(capsys.readouterr().out)["report"].endswith("report.html")
    page = (out / "report.html").read_text()
    assert page.count("data:image/png;base64,") == 3 and "fscore" in page
    assert "http://" not in page and "https://" not in page
    mesh = trimesh.load(out / "mesh.ply")
    assert len(mesh.faces) > 0
    # The mesh is in the input world frame: inside the toy room (a 2.4 m cube from the origin).
    assert mesh.bounds[0].min() > -0.3 and mesh.bounds[1].max() < 2.7
    # A second run finds every stage complete and only rewrites the outputs.
    assert main(args) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["seconds"] == {} and again["fscore"] == metrics["fscore"]
    # Re-extraction at another resolution and format.
    assert (
        # the smoke network, read from the bundle: no --profile to retype
        main(["mesh", str(out / "scene.zarr"), "--resolution", "32", "--format", "obj"]) == 0
    )
    assert (out / "mesh-32.obj").exists()
    # never over the pipeline's mesh.ply, nor over an earlier file unless asked
    before = (out / "mesh.ply").read_bytes()
    assert main(["mesh", str(out / "scene.zarr"), "--resolution", "32", "--format", "obj"]) == 2
    assert "mesh-32.obj exists" in capsys.readouterr().err
    assert main(["mesh", str(out / "scene.zarr"), "--resolution", "32", "--format", "ply"]) == 0
    assert (out / "mesh.ply").read_bytes() == before and (out / "mesh-32.ply").exists()
    # textured: a UV atlas baked from the views, as OBJ + MTL + PNG
    bundle_path = str(out / "scene.zarr")
    assert main(["mesh", bundle_path, "--resolution", "32", "--texture", "--output", str(out / "t.ply")]) == 2
    assert "--texture needs" in capsys.readouterr().err
    tex = ["mesh", bundle_path, "--resolution", "32", "--format", "obj", "--texture", "--texture-size", "128"]
    assert main([*tex, "--output", str(out / "tex.obj")]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["texture"]["size"] == 128 and 0 < report["texture"]["seen"] <= 1
    loaded = trimesh.load(out / "tex.obj", process=False)
    assert isinstance(loaded.visual, trimesh.visual.TextureVisuals) and (out / "material.mtl").exists()


def test_rendered_metrics_use_the_views_sampling_left_out(tiny_dataset, tmp_path):
    bundle = Bundle.create(tmp_path / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig(method="uniform", views=3))
    config = PriorConfig(matcher=MatcherConfig(backend="sift"))
    run_matches(bundle, config)
    run_priors(bundle, config)
    run_training(bundle, smoke(5))
    values = rendered_metrics(bundle, smoke(5))
    held_out = sorted(set(range(bundle.num_views)) - set(bundle.sampling().selected.tolist()))
    assert values["psnr_views"] == held_out and values["heldout_psnr"] > 0
    assert "train_psnr" not in values


def test_warm_start_runs_once_before_training_and_sets_beta(tiny_bundle):
    cfg = smoke(6)
    cfg = dataclasses.replace(cfg, warm_start=dataclasses.replace(cfg.warm_start, iterations=5, points=256))
    calls = iter(range(100))
    seen = []
    trainer = Trainer(tiny_bundle, cfg, progress=seen.append, should_stop=lambda: next(calls) >= 3)
    with pytest.raises(Cancelled):
        trainer.run()
    # the fit reports its own progress (every 10 steps and the last), before any rendering iteration
    assert [(p.phase, p.iteration, p.total) for p in seen[:1]] == [("warm_start", 5, 5)]
    assert {p.phase for p in seen[1:]} == {"render"}
    info = tiny_bundle.group["training"].attrs["warm_start"]
    assert info["iterations"] == 5 and info["band_voxels"] > 0
    # beta starts from the warm start's value, not beta_init (0.1), and moved only 3 steps
    assert trainer.iteration == 3 and abs(float(trainer.model.beta.detach()) - cfg.warm_start.beta) < 0.01
    # the interrupted run resumes from its checkpoint and does not fit again
    again = Trainer(tiny_bundle, cfg)
    again.run()
    assert again.iteration == 6
    assert tiny_bundle.group["training"].attrs["warm_start"] == info


def test_ablations_without_depth_priors_have_no_warm_start():
    assert profile("fast").warm_start.iterations > 0
    assert profile("fast", "no_priors").warm_start.iterations == 0
    assert profile("fast", "normals").warm_start.iterations == 0
    assert profile("fast", "depth").warm_start.iterations > 0


def test_coarse_to_fine_switches_grid_levels_on_evenly(tiny_bundle):
    cfg = smoke(100)  # smoke grid: 6 levels
    cfg = dataclasses.replace(cfg, train=dataclasses.replace(cfg.train, coarse_to_fine=0.5, start_levels=2))
    trainer = Trainer(tiny_bundle, cfg)
    # 5 level counts (2..6) over the first 50 iterations: one more every 10
    assert [active_levels(i, 100, 6, 0.5, 2) for i in (0, 9, 10, 25, 39, 40, 49, 50, 99)] == [
        2,
        2,
        3,
        4,
        5,
        6,
        6,
        6,
        6,
    ]
    trainer.step()
    grid = trainer.model.sdf.grid
    assert grid is not None and grid.active_levels == 2
    feats = grid(torch.rand(7, 3))
    assert (feats[:, 2 * grid.config.features :] == 0).all() and (feats[:, :4] != 0).any()
    assert active_levels(0, 100, 6, 0.0, 2) == 6  # coarse-to-fine off: every level from the start
    plain = Trainer(tiny_bundle, smoke(100))
    plain.step()
    assert plain.model.sdf.grid.active_levels == 6
    assert [c.name for c in trainer.callbacks] == ["coarse_to_fine"]


def _dense_priors(bundle):
    """SIFT finds two matches per 32 x 32 view: stand in denser priors at the GT depth of a pixel grid."""
    ys, xs = np.mgrid[3:32:6, 3:32:6]
    pixel = np.stack([xs.ravel(), ys.ravel()], -1).astype(np.float32)
    out = {}
    for v, pri in read_priors(bundle).triangulated.items():
        depth = bundle.extra("depth", v)[ys.ravel(), xs.ravel()].astype(np.float32)
        ones = np.ones(len(depth), np.float32)
        out[v] = dataclasses.replace(
            pri,
            pixel=pixel,
            pixel_src=pixel,
            depth=depth,
            depth_src=depth,
            certainty=ones,
            weight=ones,
            angle_deg=ones,
        )
    return out


def test_plane_priors_are_stored_by_the_priors_stage_and_trained_only_when_weighted(tiny_bundle):
    # the stand-in grid's splats bleed across the furniture's edges at 32 x 32: ~6 % of a wall's points
    # then look free, on the 5 % default's edge (its rule is tested in tests/priors/test_planes.py)
    config = PlaneConfig(stride=2, min_cells=8, min_priors=3, max_free_fraction=0.25)
    dense = _dense_priors(tiny_bundle)
    views = tiny_bundle.sampling().selected.tolist()
    planes = bundle_plane_priors(tiny_bundle, list(dense.values()), views, {}, config)
    assert planes, "the tiny scene's walls give planes"
    view = next(iter(planes))
    got = planes[view]
    gt = tiny_bundle.extra("depth", view)[got.pixel[:, 1].astype(int), got.pixel[:, 0].astype(int)]
    assert np.median(np.abs(got.depth - gt) / gt) < 0.02
    # through the codec and back: every kind, every array, bit for bit
    write_priors(tiny_bundle, PriorSet(dense, planes), {"config": {"planes": dataclasses.asdict(config)}})
    back = read_priors(tiny_bundle)
    assert set(back.plane) == set(planes) and set(back.triangulated) == set(dense)
    for v, pl in planes.items():
        for name in ("pixel", "depth", "certainty", "region", "off_plane", "off_region"):
            np.testing.assert_array_equal(getattr(back.plane[v], name), getattr(pl, name))
        assert back.plane[v].regions == pl.regions
    np.testing.assert_array_equal(back.triangulated[view].depth, dense[view].depth)
    # stored, but the loss is off (smoke: loss.plane = 0): the trainer leaves them out
    assert Trainer(tiny_bundle, smoke(5)).planes == {}
    cfg = smoke(5)
    cfg = dataclasses.replace(
        cfg,
        loss=dataclasses.replace(cfg.loss, plane=0.05),
        train=dataclasses.replace(cfg.train, plane_rays=16),
    )
    trainer = Trainer(tiny_bundle, cfg)
    assert set(trainer.planes) == set(planes)
    trainer.views = [view]
    batch = trainer.batch()
    assert batch[Key.PLANE_DEPTH].shape == (16,) and (batch[Key.PLANE_DEPTH] > 0).all()
    assert len(batch) == cfg.train.rays + 2 * cfg.train.prior_rays + 16
    assert list(batch.groups) == [Group.RGB, Group.PRIOR_REF, Group.PRIOR_SRC, Group.PLANE]
    assert "plane" in trainer.step()
    # each plane ray carries its plane's normal in the world frame: the region's plane, rotated by
    # c2w, which the tiny scene's exact normal maps confirm at the cells (camera frame there)
    normals = trainer.sampler.plane_normals[view].numpy()
    R = tiny_bundle.c2w[view][:3, :3]
    np.testing.assert_allclose(normals, plane_normals(got, tiny_bundle.K[view]) @ R.T, atol=1e-5)
    exact = tiny_bundle.extra("normals", view)[got.pixel[:, 1].astype(int), got.pixel[:, 0].astype(int)]
    assert np.median((normals @ R * exact).sum(-1)) > np.cos(np.radians(3))
    assert batch[Key.PLANE_NORMAL].shape == (16, 3)
    cfg = dataclasses.replace(cfg, loss=dataclasses.replace(cfg.loss, plane_normal=0.05))
    trainer = Trainer(tiny_bundle, cfg)
    trainer.views = [view]
    assert "plane_normal" in trainer.step()


def test_stereo_priors_round_trip_and_train_as_their_own_rays_only_when_weighted(tiny_bundle):
    dense = _dense_priors(tiny_bundle)
    # stand-in stereo depths: every other pixel of each view at its GT depth, certainty 0.8
    ys, xs = np.mgrid[0:32:2, 0:32:2]
    pixel = np.stack([xs.ravel(), ys.ravel()], -1).astype(np.float32)
    stereo = {
        v: StereoPriors(
            pixel,
            tiny_bundle.extra("depth", v)[ys.ravel(), xs.ravel()].astype(np.float32),
            np.full(len(pixel), 0.8, np.float32),
        )
        for v in dense
    }
    write_priors(tiny_bundle, PriorSet(dense, stereo=stereo), {"config": {}})
    back = read_priors(tiny_bundle)
    assert set(back.stereo) == set(stereo)
    for v, st in stereo.items():
        for name in ("pixel", "depth", "certainty"):
            np.testing.assert_array_equal(getattr(back.stereo[v], name), getattr(st, name))
    # the warm start's fusion sees them appended to the triangulated ones
    fused = {p.view: p for p in back.depth_points()}
    assert all(len(fused[v].depth) == len(dense[v].depth) + len(pixel) for v in dense)
    # a bundle from before stereo priors has no such group: it reads as none
    group = tiny_bundle.require("priors")
    del group["stereo"]
    assert read_priors(tiny_bundle).stereo == {} and set(read_priors(tiny_bundle).triangulated) == set(dense)
    write_priors(tiny_bundle, PriorSet(dense, stereo=stereo), {"config": {}})
    assert Trainer(tiny_bundle, smoke(5)).prior_set.stereo == {}  # smoke: loss.stereo = 0
    cfg = smoke(5)
    cfg = dataclasses.replace(
        cfg,
        loss=dataclasses.replace(cfg.loss, stereo=0.05),
        train=dataclasses.replace(cfg.train, stereo_rays=16),
    )
    trainer = Trainer(tiny_bundle, cfg)
    batch = trainer.batch()
    assert list(batch.groups) == [Group.RGB, Group.PRIOR_REF, Group.PRIOR_SRC, Group.STEREO]
    # each stereo ray's prior depth is its z-depth along the unit ray, in normalised units: the ray at
    # that distance from its origin lands on the GT surface point of its pixel
    rays = batch.groups[Group.STEREO]
    view = int(rays.image_ids[0])
    world = (
        rays.at(batch[Key.STEREO_DEPTH]).double()
        @ torch.as_tensor(tiny_bundle.world_from_normalised[:3, :3]).T
    )
    world = world + torch.as_tensor(tiny_bundle.world_from_normalised[:3, 3])
    cam = (world - torch.as_tensor(tiny_bundle.c2w[view][:3, 3])) @ torch.as_tensor(
        tiny_bundle.c2w[view][:3, :3]
    )
    uv = cam[:, :2] / cam[:, 2:] @ torch.as_tensor(tiny_bundle.K[view][:2, :2]).T + torch.as_tensor(
        tiny_bundle.K[view][:2, 2]
    )
    z = torch.as_tensor(tiny_bundle.extra("depth", view))[uv[:, 1].round().long(), uv[:, 0].round().long()]
    torch.testing.assert_close(cam[:, 2], z.double(), atol=1e-4, rtol=1e-4)
    assert (batch[Key.STEREO_CERTAINTY] == 0.8).all()
    # a stereo ray's surface point joins the |SDF| term with its certainty
    assert (
        len(surface_points(batch)) == len(surface_weights(batch, cfg.loss)) == 2 * cfg.train.prior_rays + 16
    )
    assert "stereo" in trainer.step()


def test_priors_marked_off_their_plane_leave_the_training_set_only_with_planes(tiny_bundle):
    dense = _dense_priors(tiny_bundle)
    view = next(iter(dense))
    n = len(dense[view].depth)
    plane = PlanePriors(
        dense[view].pixel[:3],
        dense[view].depth[:3],
        np.ones(3, np.float32),
        np.zeros(3, np.int64),
        1,
        off_plane=np.array([0, 2]),
        off_region=np.zeros(2, np.int64),
    )
    full = PriorSet(dense, {view: plane})
    kept = full.for_training(use_planes=True)
    np.testing.assert_array_equal(kept.triangulated[view].depth, np.delete(dense[view].depth, [0, 2]))
    np.testing.assert_array_equal(
        kept.triangulated[view].pixel_src, np.delete(dense[view].pixel_src, [0, 2], 0)
    )
    assert all(kept.triangulated[v] is dense[v] for v in dense if v != view)
    unused = full.for_training(use_planes=False)
    assert unused.plane == {} and len(unused.triangulated[view].depth) == n
    rule_off = dataclasses.replace(full, drop_off_plane=False).for_training(use_planes=True)
    assert len(rule_off.triangulated[view].depth) == n
    # the warm start's fusion sees the plane pixels appended to the triangulated ones
    fused = {p.view: p for p in full.depth_points()}
    assert len(fused[view].depth) == n + 3


def test_a_resumed_run_trains_under_the_config_it_started_with(tiny_bundle):
    calls = {"n": 0}

    def stop_at_five() -> bool:
        calls["n"] += 1
        return calls["n"] > 5

    with pytest.raises(Cancelled):
        run_training(tiny_bundle, smoke(12), should_stop=stop_at_five)
    # asked again with another schedule: the checkpoint continues under the one it was trained with
    run_training(tiny_bundle, smoke(30))
    assert training_info(tiny_bundle)["iteration"] == 12
    assert stored_config(tiny_bundle).train.iterations == 12
    # and what reads the trained model builds it from that config
    assert stored_config(tiny_bundle, device="cpu") == smoke(12)


def test_pose_corrections_train_from_their_start_resume_and_are_recorded(tiny_bundle):
    from sparis.models.camera_opt import CameraOptConfig

    base = smoke(20, every=10)
    config = dataclasses.replace(base, camera_opt=CameraOptConfig(lr=0.05, start=0.25))
    assert Trainer(tiny_bundle, base).cameras is None  # off by default: the poses stay as given
    trainer = Trainer(tiny_bundle, config)
    for _ in range(5):  # iterations 0..4: before its start (0.25 of 20), the corrections stay zero
        trainer.step()
    assert not trainer.cameras.params.any()
    trainer.step()
    moved = trainer.cameras.params.detach()[trainer.views]
    assert moved.abs().max() > 0 and torch.allclose(moved.mean(0), torch.zeros(6), atol=1e-6)
    # killed at 10 and resumed: the corrections and their optimiser come back from the checkpoint
    tiny_bundle.group.attrs["stages"] = {k: v for k, v in tiny_bundle.stages.items() if k != "training"}
    straight = Trainer(tiny_bundle, config)
    straight.run()
    tiny_bundle.group.attrs["stages"] = {k: v for k, v in tiny_bundle.stages.items() if k != "training"}
    calls = {"n": 0}
    with pytest.raises(Cancelled):
        Trainer(
            tiny_bundle, config, should_stop=lambda: calls.update(n=calls["n"] + 1) or calls["n"] > 10
        ).run()
    resumed = Trainer(tiny_bundle, config)
    resumed.run()
    assert torch.allclose(resumed.cameras.params, straight.cameras.params, atol=1e-4)
    info = training_info(tiny_bundle)
    recorded = info["camera_corrections"]
    assert recorded["views"] == trainer.views and len(recorded["corrections"]) == len(trainer.views)
    assert max(recorded["rotation_deg"]) <= 3 * 0.5 * math.sqrt(3) + 1e-6  # bounded by max_sigmas per axis
    # the trained poses: the bundle's, corrected as recorded
    poses = trained_poses(tiny_bundle)
    v = recorded["views"][0]
    shift = np.linalg.norm(poses[v, :3, 3] - tiny_bundle.c2w[v, :3, 3]) * 100
    assert shift == pytest.approx(recorded["translation_cm"][0], abs=1e-3)
    np.testing.assert_allclose(np.linalg.det(poses[:, :3, :3]), 1.0, atol=1e-6)
    tiny_bundle.group.attrs["stages"] = {k: v for k, v in tiny_bundle.stages.items() if k != "training"}
    Trainer(tiny_bundle, base).run()
    assert trained_poses(tiny_bundle) is None  # camera_opt off: no corrections recorded
