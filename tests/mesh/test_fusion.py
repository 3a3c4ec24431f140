"""TSDF fusion against a hand-worked plane."""

from __future__ import annotations

import numpy as np

from sparis.mesh.fusion import splat_depths, tsdf_fuse, tsdf_mesh


def test_splat_fills_a_square_and_the_nearest_sample_wins():
    out = splat_depths(np.array([[2.0, 2.0], [4.0, 2.0]]), np.array([1.0, 3.0]), 7, 5, radius=1)
    assert np.isnan(out[0, 0]) and out[2, 2] == 1.0 and out[2, 4] == 3.0
    assert out[1, 1] == 1.0 and out[3, 5] == 3.0
    assert out[2, 3] in (1.0, 3.0)  # equidistant from both


def test_a_fronto_parallel_plane_is_fused_at_its_depth():
    # one camera at the origin looking down +z at a wall 2 m away; depth known everywhere
    W = H = 40
    K = np.array([[[40.0, 0, 19.5], [0, 40.0, 19.5], [0, 0, 1]]])
    c2w = np.eye(4)[None]
    depth = np.full((1, H, W), 2.0, np.float32)
    lo, hi = np.array([-0.4, -0.4, 1.5]), np.array([0.4, 0.4, 2.5])
    tsdf, weight = tsdf_fuse(depth, K, c2w, lo, hi, voxel=0.05, truncation=0.1)
    k = round((2.0 - 1.5) / 0.05)  # the slice at z = 2.0
    assert np.allclose(tsdf[8, 8, k], 0.0, atol=1e-5)
    assert np.allclose(tsdf[8, 8, k - 1], 0.5, atol=1e-4)  # 5 cm in front, truncation 10 cm
    assert weight[8, 8, k + 3] == 0  # 15 cm behind the wall: beyond the truncation, unseen
    mesh = tsdf_mesh(tsdf, weight, lo, 0.05)
    assert len(mesh.faces) > 0
    assert np.allclose(mesh.vertices[:, 2], 2.0, atol=1e-4)
