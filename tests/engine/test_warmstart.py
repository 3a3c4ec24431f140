"""Warm start: targets from a hand-worked wall, and a fit that brings the SDF to it."""

from __future__ import annotations

import numpy as np
import torch

from sparis.engine.warmstart import WarmStartConfig, fit_targets, warm_start
from sparis.fields.encoding import GridConfig
from sparis.fields.sdf import FieldConfig, SDFField
from sparis.priors.build import ViewPriors


def _wall_priors(z: float = 1.0) -> tuple[list[ViewPriors], np.ndarray, np.ndarray]:
    """One camera at the origin looking down +z at a wall ``z`` m away, priors on a pixel lattice."""
    K = np.array([[[40.0, 0, 19.5], [0, 40.0, 19.5], [0, 0, 1]]])
    c2w = np.eye(4)[None]
    ys, xs = np.mgrid[0:40:2, 0:40:2]
    pixel = np.stack([xs.ravel(), ys.ravel()], -1).astype(np.float32)
    n = len(pixel)
    depth = np.full(n, z, np.float32)
    ones = np.ones(n, np.float32)
    pri = ViewPriors(0, 0, True, 0.0, pixel, pixel, depth, depth, ones, ones, ones)
    return [pri], K, c2w


def test_targets_of_a_wall_are_its_signed_distance_in_normalised_units():
    priors, K, c2w = _wall_priors()
    norm_from_world = np.diag([2.0, 2.0, 2.0, 1.0])  # normalised = 2 x metres
    cfg = WarmStartConfig(voxel=0.02, truncation=0.06)
    t = fit_targets(priors, K, c2w, 40, 40, norm_from_world, cfg)
    assert t is not None and len(t.band) and len(t.free)
    # a fronto-parallel wall: projective distance = true distance, (1 - z) metres -> x2
    expected = (1.0 - t.band[:, 2].numpy() / 2.0) * 2.0
    assert np.allclose(t.band_sdf.numpy(), expected, atol=1e-4)
    assert np.isclose(t.free_min, 0.12) and np.isclose(t.half_voxel, 0.02)
    assert (t.free[:, 2] < 2.0).all()  # free space is in front of the wall
    assert fit_targets([], K, c2w, 40, 40, norm_from_world, cfg) is None


def test_the_fit_moves_the_zero_level_onto_the_wall():
    priors, K, c2w = _wall_priors()
    cfg = WarmStartConfig(iterations=150, points=1024, voxel=0.02, truncation=0.06)
    targets = fit_targets(priors, K, c2w, 40, 40, np.eye(4), cfg)
    assert targets is not None
    torch.manual_seed(0)
    sdf = SDFField(
        FieldConfig(grid=GridConfig(levels=4, log2_table=12, max_resolution=32), hidden=32), bound=2.0
    )
    probe = torch.tensor([[0.0, 0.0, 0.97], [0.05, -0.05, 1.0], [0.0, 0.1, 1.03]])
    before = sdf.sdf(probe).detach()
    losses = warm_start(sdf, targets, cfg)
    after = sdf.sdf(probe).detach()
    truth = torch.tensor([0.03, 0.0, -0.03])
    assert (after - truth).abs().max() < 0.015 < (before - truth).abs().max()
    assert losses["fit"] < 0.01
