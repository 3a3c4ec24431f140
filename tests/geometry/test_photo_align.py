"""Photometric alignment: patch offsets and the occluding-edge mask against hand-worked values, NaN-free
projection behind a camera, and the alignment itself on a synthetic corner of a room (a textured wall
and floor rendered exactly into each camera) whose poses are moved off the truth."""

import math

import numpy as np
import torch

from sparis.geometry.camera import camera_rays
from sparis.geometry.photo_align import (
    Patches,
    PhotoAlignConfig,
    _Problem,
    _project_safe,
    patch_offsets,
    photometric_align,
    smooth_depth,
    textured_patches,
)
from sparis.geometry.pose_refine import corrected_poses

W, H = 160, 120
K = torch.tensor([[120.0, 0, 79.5], [0, 120.0, 59.5], [0, 0, 1]], dtype=torch.float64)


def test_patch_offsets_hand_worked():
    off = patch_offsets(3, 2.0)
    assert off.shape == (9, 2)
    assert (
        off[0].tolist() == [-2.0, -2.0] and off[1].tolist() == [0.0, -2.0] and off[4].tolist() == [0.0, 0.0]
    )
    assert off[-1].tolist() == [2.0, 2.0]


def test_smooth_depth_masks_an_occluding_edge_and_sparse_pixels():
    depth = np.full((9, 9), 2.0, np.float32)
    depth[:, 5:] = 1.0  # an edge between columns 4 and 5: 1 m in front of 2 m
    depth[0, 0] = 0.0
    ok = smooth_depth(depth, 1, 0.03)
    assert ok[4, 2] and ok[4, 7]  # well inside either side
    assert not ok[4, 4] and not ok[4, 5]  # their squares reach across the edge
    assert ok[1, 1]  # one missing depth of nine: still filled enough
    assert not ok[0, 0]  # no depth itself
    sparse = np.zeros((9, 9), np.float32)
    sparse[4, 4] = 2.0
    assert not smooth_depth(sparse, 1, 0.03)[4, 4]  # 1 of 9 filled


def test_projection_behind_the_camera_is_finite_in_value_and_gradient():
    X = torch.tensor([[[0.0, 0.0, -1.0], [0.1, 0.0, 2.0]]], dtype=torch.float64, requires_grad=True)
    uv, z = _project_safe(K[None], torch.eye(4, dtype=torch.float64)[None], X)
    assert z[0, 0] < 0 and torch.isfinite(uv).all()
    uv.sum().backward()
    assert torch.isfinite(X.grad).all()
    assert torch.allclose(uv[0, 1], torch.tensor([79.5 + 120 * 0.05, 59.5], dtype=torch.float64))


def _texture(p: torch.Tensor) -> torch.Tensor:
    """Grey level in [0, 1] of a smooth pattern on the wall (z = 3) and the floor (y = 1), at world
    points ``p`` ``(..., 3)``: a few sinusoids of 10-30 cm wavelength."""
    a, b = p[..., 0], torch.where(p[..., 1] > 0.999, p[..., 2], p[..., 1])
    return (
        0.5
        + 0.15 * torch.sin(21 * a + 3) * torch.cos(17 * b)
        + 0.1 * torch.sin(31 * a - 23 * b)
        + 0.08 * torch.cos(43 * b + 1)
    )


def _render(c2w: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The grey image ``(H, W)`` and z-depth ``(H, W)`` of the corner seen by camera ``c2w``."""
    v, u = torch.meshgrid(
        torch.arange(H, dtype=torch.float64), torch.arange(W, dtype=torch.float64), indexing="ij"
    )
    o, d = camera_rays(K, c2w, torch.stack([u, v], -1).reshape(-1, 2))
    t_wall = (3.0 - o[:, 2]) / d[:, 2]
    t_floor = torch.where(
        d[:, 1] > 1e-6, (1.0 - o[:, 1]) / d[:, 1].clamp(min=1e-6), torch.full_like(t_wall, 1e9)
    )
    t = torch.minimum(t_wall, t_floor)
    p = o + t[:, None] * d
    z = ((p - c2w[:3, 3]) @ c2w[:3, :3])[:, 2]
    return _texture(p).reshape(H, W), z.reshape(H, W)


def _cameras() -> torch.Tensor:
    out = []
    for i in range(4):
        c2w = torch.eye(4, dtype=torch.float64)
        yaw = math.radians(-6 + 4 * i)
        c2w[:3, :3] = torch.tensor(
            [[math.cos(yaw), 0, math.sin(yaw)], [0, 1, 0], [-math.sin(yaw), 0, math.cos(yaw)]],
            dtype=torch.float64,
        )
        c2w[:3, 3] = torch.tensor([-0.3 + 0.2 * i, 0.05 * (i % 2), 0.1 * i], dtype=torch.float64)
        out.append(c2w)
    return torch.stack(out)


def _relative_rotation_error_deg(a: torch.Tensor, b: torch.Tensor) -> float:
    """The largest angle between the cameras' rotations relative to camera 0, in ``a`` and in ``b``."""
    worst = 0.0
    for i in range(1, len(a)):
        ra = a[0, :3, :3].T @ a[i, :3, :3]
        rb = b[0, :3, :3].T @ b[i, :3, :3]
        cos = ((torch.trace(ra.T @ rb) - 1) / 2).clamp(-1, 1)
        worst = max(worst, math.degrees(math.acos(float(cos))))
    return worst


def test_alignment_recovers_poses_moved_off_the_truth():
    true = _cameras()
    rendered = [_render(c) for c in true]
    images = torch.stack([g for g, _ in rendered])
    moved = corrected_poses(
        true,
        torch.tensor(
            [
                [0, 0, 0, 0, 0, 0],
                [0.004, -0.003, 0.002, 0.01, 0, 0],
                [-0.003, 0.004, 0, 0, -0.01, 0.01],
                [0.002, 0.002, -0.004, -0.005, 0.005, 0],
            ],
            dtype=torch.float64,
        ),
    )
    # depths as stereo would give them, 2 % off: the alignment fits them too
    rng = np.random.default_rng(0)
    pixels, depths = [], []
    for _, z in rendered:
        ys, xs = np.mgrid[8 : H - 8 : 3, 8 : W - 8 : 3]
        pix = np.stack([xs.ravel(), ys.ravel()], 1).astype(np.float64)
        pixels.append(pix)
        depths.append(z.numpy()[ys.ravel(), xs.ravel()] * (1 + 0.02 * rng.standard_normal(len(pix))))
    sources = [[j for j in range(4) if j != i] for i in range(4)]
    config = PhotoAlignConfig(points=300, min_gradient=0.3, iterations=10)
    patches = textured_patches([g.numpy() for g in images], pixels, depths, sources, config)
    assert len(patches.host) == 4 * 300 and len(patches.point) == 3 * len(patches.host)
    before = _relative_rotation_error_deg(moved, true)
    aligned, info = photometric_align(images, K.expand(4, 3, 3), moved, patches, config)
    after = _relative_rotation_error_deg(aligned, true)
    assert before > 0.3
    # the patches agree almost exactly afterwards; what is left (0.06-0.1 degree) is the trade of a
    # rotation against a shift that a wall and a floor seen over a 0.6 m baseline hardly tell apart
    assert info["median_ncc_before"] < 0.97 and info["median_ncc_after"] > 0.995
    assert after < 0.4 * before, (before, after, info)
    assert torch.isfinite(aligned).all()


def test_residuals_are_zero_at_the_truth_and_drop_samples_leaving_the_image():
    true = _cameras()[:2]
    rendered = [_render(c) for c in true]
    images = torch.stack([g for g, _ in rendered])
    z = rendered[0][1]
    pix = torch.tensor([[80.0, 60.0], [5.0, 60.0]], dtype=torch.float64)  # the second lands outside view 1
    depth = torch.stack([z[60, 80], z[60, 5]])
    patches = Patches(
        torch.zeros(2, dtype=torch.long), pix, depth, torch.tensor([0, 1]), torch.tensor([1, 1])
    )
    problem = _Problem(images, K.expand(2, 3, 3), true, patches, PhotoAlignConfig(blur=(1.0,)), 1.0)
    _, e, ok = problem.residuals(torch.zeros(2, 6, dtype=torch.float64), torch.zeros(2, dtype=torch.float64))
    assert ok.tolist() == [True, False]
    assert e[0] < 1e-3  # exact rendering: the patch agrees up to bilinear sampling
