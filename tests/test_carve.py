"""Free-space carving against hand-placed triangles in front of, on and behind one view's priors."""

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.engine.config import profile
from sparis.mesh.fusion import splat_depths
from sparis.pipeline import carve
from sparis.pipeline.carve import free_space_faces, margins, prior_noise
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_priors
from sparis.pipeline.reconstruct import extract_world_mesh, run_training
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig
from sparis.priors.codec import PriorSet, read_priors
from sparis.priors.matching import MatcherConfig
from sparis.priors.mvs import StereoPriors

W, H, F = 64, 48, 50.0
TWO_PERCENT = margins({}, floor=0.02, sigmas=3.0)  # every kind


def test_splat_smallest_keeps_the_smaller_depth_where_squares_overlap():
    out = splat_depths(
        np.array([[10.0, 10.0], [12.0, 10.0]]), np.array([3.0, 2.0]), 20, 16, radius=1, smallest=True
    )
    assert out[10, 9] == 3.0  # only the first square
    assert out[10, 11] == 2.0  # both squares: the nearer depth wins
    assert out[10, 13] == 2.0
    assert out[9, 12] == 2.0 and out[11, 12] == 2.0
    assert np.isnan(out[10, 14]) and np.isnan(out[0, 0])
    assert np.isfinite(out).sum() == 9 + 9 - 3


def _camera(width: int = W, height: int = H) -> tuple[np.ndarray, np.ndarray]:
    """One camera at the origin looking down +z (OpenCV axes)."""
    K = np.array([[F * width / W, 0, (width - 1) / 2], [0, F * width / W, (height - 1) / 2], [0, 0, 1]])
    return K[None], np.eye(4)[None]


def _wall_priors(width: int = W, height: int = H, depth: float = 2.0, step: int = 8) -> PriorSet:
    """Stereo depths ``depth`` on a ``step`` grid over the middle of the image."""
    ys, xs = np.mgrid[step : height - step : step, step : width - step : step]
    pixel = np.stack([xs.ravel(), ys.ravel()], -1).astype(np.float32)
    n = len(pixel)
    return PriorSet(stereo={0: StereoPriors(pixel, np.full(n, depth, np.float32), np.ones(n, np.float32))})


def _triangles_at(centres: list[tuple[float, float, float]], size: float = 0.02) -> trimesh.Trimesh:
    """A small triangle facing the camera around each world centre."""
    offsets = np.array([[-size, -size, 0], [size, -size, 0], [0, size, 0]])
    verts = np.concatenate([np.asarray(c) + offsets - offsets.mean(0) for c in centres])
    return trimesh.Trimesh(verts, np.arange(len(verts)).reshape(-1, 3), process=False)


def test_triangles_in_front_of_the_priors_go_the_rest_stay():
    K, c2w = _camera()
    mesh = _triangles_at(
        [
            (0.0, 0.0, 1.0),  # a floater half way to the wall
            (0.0, 0.0, 1.97),  # 1.5 % nearer than the wall: within the 2 % margin
            (0.0, 0.0, 1.95),  # 2.5 % nearer: free space
            (0.0, 0.0, 2.0),  # on the wall
            (0.0, 0.0, 3.0),  # behind it: the view cannot say
            (10.0, 0.0, 2.0),  # outside the image: unchecked
            (0.0, 0.0, -1.0),  # behind the camera
        ]
    )
    free = free_space_faces(mesh, _wall_priors(), K, c2w, W, H, margins=TWO_PERCENT, radius=4)
    assert free.tolist() == [True, False, True, False, False, False, False]


def test_an_object_edge_is_not_carved_by_the_wall_beside_it():
    """Where an object's prior square overlaps the wall's, the object's (nearer) depth wins, even where
    the wall's prior pixel is the closer one."""
    K, c2w = _camera()
    wall = _wall_priors().stereo[0]  # has a prior at (32, 24)
    pixel = np.concatenate([wall.pixel, [[30.0, 24.0]]]).astype(np.float32)  # the object's, 1 m away
    depth = np.concatenate([wall.depth, [1.0]]).astype(np.float32)
    priors = PriorSet(stereo={0: StereoPriors(pixel, depth, np.ones(len(depth), np.float32))})
    # the object's surface at pixel (33, 24): 1 pixel from the wall's prior, 3 from its own
    centre = ((33.0 - K[0, 0, 2]) / F, (24.0 - K[0, 1, 2]) / F, 1.0)
    mesh = _triangles_at([centre], size=0.002)
    assert not free_space_faces(mesh, priors, K, c2w, W, H, margins=TWO_PERCENT, radius=4).any()


def test_a_surface_another_view_has_a_prior_on_is_kept():
    """View 0's priors lie 1 m behind the true wall (a wrong stereo depth); view 1's are on it."""
    K, c2w = _camera()
    K2, c2w2 = np.concatenate([K, K]), np.stack([c2w[0], c2w[0]])
    c2w2[1, 0, 3] = 1.0  # view 1: one metre to the right, looking the same way
    wrong, right = _wall_priors(depth=3.0).stereo[0], _wall_priors(depth=2.0).stereo[0]
    priors = PriorSet(stereo={0: wrong, 1: right})
    mesh = _triangles_at([(0.5, 0.0, 2.0), (0.25, 0.0, 1.0)])  # the wall; a floater in front of it
    alone = PriorSet(stereo={0: wrong})
    assert free_space_faces(mesh, alone, K, c2w, W, H, TWO_PERCENT, 4).tolist() == [True, True]
    assert free_space_faces(mesh, priors, K2, c2w2, W, H, TWO_PERCENT, 4).tolist() == [False, True]


def test_large_images_are_checked_at_a_downscale_with_the_same_answer(monkeypatch):
    w, h = 4 * W, 4 * H
    K, c2w = _camera(w, h)
    centres = [(0.0, 0.0, 1.0), (0.0, 0.0, 2.0), (0.0, 0.0, 1.9), (0.0, 0.0, 2.5)]
    mesh = _triangles_at(centres)
    priors = _wall_priors(w, h, step=16)
    full = free_space_faces(mesh, priors, K, c2w, w, h, margins=TWO_PERCENT, radius=8)
    monkeypatch.setattr(carve, "MAX_WIDTH", w // 4)
    small = free_space_faces(mesh, priors, K, c2w, w, h, margins=TWO_PERCENT, radius=8)
    assert full.tolist() == small.tolist() == [True, False, True, False]


def _wall_mesh(depth: float = 2.0) -> trimesh.Trimesh:
    """A wall at z = ``depth`` filling the view, two triangles."""
    s = 3.0
    verts = np.array([[-s, -s, depth], [s, -s, depth], [s, s, depth], [-s, s, depth]])
    return trimesh.Trimesh(verts, [[0, 1, 2], [0, 2, 3]], process=False)


def test_prior_noise_is_the_robust_spread_against_the_mesh_and_ignores_floaters():
    K, c2w = _camera()
    stereo = _wall_priors(step=4).stereo[0]
    n = len(stereo.depth)
    rel = 0.01 * np.resize([-2.0, -1.0, 0.0, 1.0, 2.0], n)  # median 0, median absolute deviation 1 %
    rel[:3] = -0.5  # priors on a floater half way (the mesh has none there): outliers
    plane = _wall_priors(step=8).stereo[0]
    priors = PriorSet(
        stereo={0: StereoPriors(stereo.pixel, (2.0 * (1 + rel)).astype(np.float32), stereo.certainty)},
        triangulated={},
    )
    noise = prior_noise(_wall_mesh(), priors, K, c2w, W, H)
    assert set(noise) == {"stereo"}  # the other kinds have no samples
    assert noise["stereo"] == pytest.approx(1.4826 * 0.01, rel=1e-3)
    used = margins(noise, floor=0.02, sigmas=3.0)
    assert used == {"triangulated": 0.02, "plane": 0.02, "stereo": pytest.approx(3 * 1.4826 * 0.01)}
    assert margins(noise, floor=0.05, sigmas=3.0)["stereo"] == 0.05
    assert len(plane.depth) < 50  # too few for a measurement: see MIN_NOISE_SAMPLES
    sparse = PriorSet(stereo={0: plane})
    assert prior_noise(_wall_mesh(), sparse, K, c2w, W, H) == {}


def test_a_noisier_kind_carves_only_beyond_its_margin():
    K, c2w = _camera()
    mesh = _triangles_at([(0.0, 0.0, 1.9), (0.0, 0.0, 1.7)])  # 5 % and 15 % in front of the wall
    wide = {**TWO_PERCENT, "stereo": 0.1}
    assert free_space_faces(mesh, _wall_priors(), K, c2w, W, H, wide, 4).tolist() == [False, True]
    assert free_space_faces(mesh, _wall_priors(), K, c2w, W, H, TWO_PERCENT, 4).tolist() == [True, True]


def test_triangles_checked_in_chunks_give_the_same_answer(monkeypatch):
    K, c2w = _camera()
    mesh = _triangles_at([(0.0, 0.0, z) for z in (1.0, 1.97, 1.95, 2.0, 3.0)])
    whole = free_space_faces(mesh, _wall_priors(), K, c2w, W, H, TWO_PERCENT, 4)
    monkeypatch.setattr(carve, "CHUNK", 2)
    chunked = free_space_faces(mesh, _wall_priors(), K, c2w, W, H, TWO_PERCENT, 4)
    assert whole.tolist() == chunked.tolist() == [True, False, True, False, False]


def test_no_priors_or_no_faces_carve_nothing():
    K, c2w = _camera()
    mesh = _triangles_at([(0.0, 0.0, 1.0)])
    assert not free_space_faces(mesh, PriorSet(), K, c2w, W, H, TWO_PERCENT, 4).any()
    assert free_space_faces(trimesh.Trimesh(), _wall_priors(), K, c2w, W, H, TWO_PERCENT, 4).shape == (0,)


@pytest.fixture(scope="module")
def barely_trained(tiny_dataset, tmp_path_factory):
    """The tiny scene after 20 smoke iterations: its SDF still has blobs in the views' free space."""
    bundle = Bundle.create(tmp_path_factory.mktemp("carve") / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig())
    config = PriorConfig(matcher=MatcherConfig(backend="sift"))
    run_matches(bundle, config)
    run_priors(bundle, config)
    cfg = profile("smoke")
    cfg = replace(cfg, train=replace(cfg.train, iterations=20, device="cpu"))
    run_training(bundle, cfg)
    return bundle, cfg


def test_the_mesh_stage_carves_what_the_views_saw_through(barely_trained):
    bundle, cfg = barely_trained
    uncarved = extract_world_mesh(bundle, replace(cfg, mesh=replace(cfg.mesh, carve_margin=0.0)))
    carved = extract_world_mesh(bundle, cfg)
    assert "carving" not in uncarved.metadata
    record = carved.metadata["carving"]
    used = margins(record["prior_noise"], cfg.mesh.carve_margin, cfg.mesh.carve_sigmas)
    assert record["margins"] == pytest.approx(used, abs=1e-4)
    w, h = bundle.image_size
    priors = read_priors(bundle)
    before = free_space_faces(uncarved, priors, bundle.K, bundle.c2w, w, h, used, cfg.mesh.carve_radius)
    assert before.sum() > 0 and record["free_faces"] > 0  # there was something to carve
    assert 0 < len(carved.faces) < len(uncarved.faces)
    after = free_space_faces(carved, priors, bundle.K, bundle.c2w, w, h, used, cfg.mesh.carve_radius)
    assert not after.any()
