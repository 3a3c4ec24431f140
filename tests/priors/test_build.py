import json

import numpy as np
import pytest
import torch
import trimesh

from sparis.cli import main
from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.geometry.camera import backproject
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_poses, run_priors
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig, build_view_priors, select_pairs
from sparis.priors.codec import prior_info, read_matches, read_priors


@pytest.fixture(scope="module")
def priors_summary(room_bundle):
    config = PriorConfig()
    run_matches(room_bundle, config)
    run_poses(room_bundle, config)  # exact poses: the refinement must not spoil them
    return run_priors(room_bundle, config)


def test_every_view_gets_a_source_and_accurate_priors(room_bundle, priors_summary):
    assert priors_summary["views"] == 20
    # At 320 x 240 a pixel spans twice the angle it does at 624 x 468, where the benchmark holds the
    # issue's targets (>= 500 pixels, median <= 1 %, p90 <= 3 %); here the bounds are scaled to match.
    assert priors_summary["min_prior_pixels"] >= 100
    assert priors_summary["gt_rel_error_median"] < 0.02
    assert priors_summary["gt_rel_error_p90"] < 0.06
    stats = prior_info(room_bundle)["view_stats"]
    pairs = {(m.a, m.b) for m in read_matches(room_bundle)}
    for row in stats:
        assert row["source"] != row["view"]
        assert (min(row["view"], row["source"]), max(row["view"], row["source"])) in pairs


def test_stereo_depths_are_dense_and_accurate_on_the_exact_room(room_bundle, priors_summary):
    # the sweep at 320 x 240 (no downscale) against the room's exact depth (sparis.priors.mvs)
    stereo = priors_summary["stereo"]
    assert stereo["min_view_pixels"] >= 500
    assert stereo["pixels"] >= 0.15 * 20 * 320 * 240
    assert stereo["gt"]["median_rel"] < 0.01 and stereo["gt"]["within_5pct"] > 0.95
    stored = read_priors(room_bundle).stereo
    assert set(stored) == set(range(20))
    assert all(
        ((s.certainty >= 0.5) & (s.certainty <= 1)).all() and (s.depth > 0).all() for s in stored.values()
    )


def test_stored_priors_are_consistent(room_bundle, priors_summary):
    K, c2w = torch.from_numpy(room_bundle.K), torch.from_numpy(room_bundle.c2w)
    for p in read_priors(room_bundle).triangulated.values():
        assert len(p.pixel) == len(p.depth) == len(p.weight) == len(p.pixel_src)
        assert (p.depth > 0).all() and (p.depth_src > 0).all()
        assert ((p.weight > 0) & (p.weight <= 1)).all() and (p.angle_deg >= 1.0).all()
        # The reference and source pixels, lifted by their own depths, meet at the same point.
        x_ref = backproject(
            K[p.view], c2w[p.view], torch.from_numpy(p.pixel).double(), torch.from_numpy(p.depth).double()
        )
        x_src = backproject(
            K[p.source],
            c2w[p.source],
            torch.from_numpy(p.pixel_src).double(),
            torch.from_numpy(p.depth_src).double(),
        )
        assert np.median((x_ref - x_src).norm(dim=-1).numpy()) < 0.01


def test_select_pairs():
    overlap = np.eye(10) + 0.5 * (np.abs(np.subtract.outer(np.arange(10), np.arange(10))) == 1)
    assert len(select_pairs(range(6), overlap, PriorConfig())) == 15
    pairs = select_pairs(range(10), overlap, PriorConfig(all_pairs_up_to=4, neighbours=2))
    assert (0, 1) in pairs and (4, 5) in pairs and all(a < b for a, b in pairs)
    assert len(pairs) < 45


def test_points_outside_the_scene_cube_are_rejected(room_bundle, priors_summary):

    views = room_bundle.sampling().selected.tolist()
    tiny = build_view_priors(
        views,
        read_matches(room_bundle),
        room_bundle.K,
        room_bundle.c2w,
        room_bundle.world_from_normalised,
        PriorConfig(scene_bound=0.05),
    )
    assert sum(len(p.depth) for p in tiny) == 0


@pytest.fixture(scope="module")
def duplicate_bundle(tmp_path_factory):
    """Six views of a room plus a copy of view 0 shifted by 1 mm (view 6)."""
    scene = make_room(seed=7, views=20, width=320, height=240)
    shifted = scene.c2w[0].copy()
    shifted[:3, 3] += shifted[:3, 0] * 0.001
    scene.c2w = np.concatenate([scene.c2w[:6], shifted[None]])
    root = tmp_path_factory.mktemp("dup")
    write_toy_dataset(scene, root / "data")
    bundle = Bundle.create(root / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(root / "data"))
    run_sampling(bundle, SamplingConfig())
    run_matches(bundle, PriorConfig())
    return bundle


def test_angular_filter_never_picks_a_near_duplicate(duplicate_bundle):
    run_priors(duplicate_bundle, PriorConfig())
    stats = {row["view"]: row for row in prior_info(duplicate_bundle)["view_stats"]}
    assert stats[0]["source"] != 6 and stats[6]["source"] != 0
    assert stats[0]["angular_filter_passed"]
    dup = stats[0]["candidates"]["6"]
    assert (
        dup["score"] <= 0.001 and dup["matches"] > stats[0]["candidates"][str(stats[0]["source"])]["matches"]
    )
    # Without the filter the duplicate, having the most matches, would be chosen (the ablation).
    run_priors(duplicate_bundle, PriorConfig(use_angular_filter=False))
    stats = {row["view"]: row for row in prior_info(duplicate_bundle)["view_stats"]}
    assert stats[0]["source"] == 6


def test_cli_priors_exports_points(room_bundle, tmp_path, capsys):
    ply = tmp_path / "priors.ply"
    assert main(["priors", room_bundle.url, "--matcher", "sift", "--export-points", str(ply), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["summary"]["views"] == 20 and len(out["views"]) == 20
    cloud = trimesh.load(ply)
    props = cloud.metadata["_ply_raw"]["vertex"]["data"].dtype.names
    assert {"certainty", "weight", "view", "kind"} <= set(props)
    kind = cloud.metadata["_ply_raw"]["vertex"]["data"]["kind"]
    # the triangulated priors, then the plane priors the room's normal maps give (counted by the stage)
    assert (kind == 0).sum() == sum(v["prior_pixels"] for v in out["views"])
    assert (
        (kind == 1).sum()
        == sum(v["plane_pixels"] for v in out["views"])
        == out["summary"]["plane_prior_pixels"]
    )
    assert out["summary"]["plane_prior_pixels"] > 0
    # The points lie on the GT surfaces (world frame, metres).
    vertices, faces = room_bundle.gt_mesh()
    gt = trimesh.Trimesh(vertices, faces, process=False)
    # (5000 points drawn from all views: with refined poses one view's points alone can sit 2.5 cm off
    # while the whole cloud's median improves, 1.1 -> 0.9 cm, as measured; trimesh's exact distance
    # costs ~1000 candidate faces a point on this room, so every 10th of ~500k stereo points ran out of
    # its memory limit)
    sample = np.random.default_rng(0).choice(len(cloud.vertices), 5000, replace=False)
    _, dist, _ = trimesh.proximity.closest_point(gt, cloud.vertices[sample])
    assert np.median(dist) < 0.02
    # the poses stage ran: exact poses, so the refinement barely moves them (the room's views)
    refined = Bundle.open(room_bundle.url)
    assert refined.pose_info()["refined"] and refined.pose_info()["cameras"] == 20
    assert refined.pose_info()["config"]["iterations"] == 15  # the stage records what it ran with
    assert np.abs(refined.c2w[:, :3, 3] - refined.input_c2w[:, :3, 3]).max() < 0.01
    assert main(["priors", room_bundle.url, "--matcher", "sift", "--no-refine-poses", "--json"]) == 0
    capsys.readouterr()
    kept = Bundle.open(room_bundle.url)
    assert kept.pose_info() == {"refined": False, "config": None} and np.array_equal(kept.c2w, kept.input_c2w)
    assert main(["priors", room_bundle.url, "--matcher", "onnx"]) == 2
    assert "--onnx-model" in capsys.readouterr().err
