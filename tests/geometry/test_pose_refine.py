"""Pose refinement: the rotation formula and the gauge fit against hand-worked values, and the bundle
adjustment on a synthetic room (exact observations of noisy poses, with outliers)."""

import math

import torch

from sparis.geometry.camera import project
from sparis.geometry.pose_refine import (
    PoseRefineConfig,
    Tracks,
    align_to,
    corrected_poses,
    refine_poses,
    rodrigues,
    rotation_prior_scale,
)


def test_rodrigues_hand_worked_and_smooth_at_zero():
    quarter = rodrigues(torch.tensor([0.0, 0.0, math.pi / 2], dtype=torch.float64))
    assert torch.allclose(
        quarter, torch.tensor([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]], dtype=torch.float64), atol=1e-12
    )
    w = torch.zeros(3, dtype=torch.float64, requires_grad=True)
    rodrigues(w)[1, 0].backward()  # d R_10 / d w_z = 1 at the identity; no NaN from |w| = 0
    assert torch.allclose(w.grad, torch.tensor([0.0, 0.0, 1.0], dtype=torch.float64))


def test_corrections_turn_about_the_camera_centre():
    c2w = torch.eye(4, dtype=torch.float64)
    c2w[:3, 3] = torch.tensor([1.0, 2.0, 3.0])
    out = corrected_poses(c2w[None], torch.tensor([[0, 0, math.pi / 2, 0.1, 0, 0]], dtype=torch.float64))[0]
    assert torch.allclose(out[:3, 3], torch.tensor([1.1, 2.0, 3.0], dtype=torch.float64))
    assert torch.allclose(out[:3, 0], torch.tensor([0.0, 1.0, 0.0], dtype=torch.float64), atol=1e-12)
    assert out[3].tolist() == [0, 0, 0, 1]


def _room(V=24, n=3000, seed=0):
    """Cameras inside a cylinder of points, looking outwards in turn; true and noisy poses."""
    g = torch.Generator().manual_seed(seed)
    K = torch.tensor([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]], dtype=torch.float64).expand(V, 3, 3)
    poses = []
    for v in range(V):
        a = 2 * math.pi * v / V
        z = torch.tensor([math.cos(a), math.sin(a), 0.0], dtype=torch.float64)
        x = torch.tensor([math.sin(a), -math.cos(a), 0.0], dtype=torch.float64)
        T = torch.eye(4, dtype=torch.float64)
        T[:3, 0], T[:3, 1], T[:3, 2] = x, torch.linalg.cross(z, x), z
        T[:3, 3] = 0.3 * z
        poses.append(T)
    true = torch.stack(poses)
    u = torch.rand(n, generator=g, dtype=torch.float64) * 2 * math.pi
    r = 2.0 + 1.5 * torch.rand(n, generator=g, dtype=torch.float64)
    h = torch.rand(n, generator=g, dtype=torch.float64) * 2 - 1
    points = torch.stack([r * torch.cos(u), r * torch.sin(u), h], 1)
    noise = torch.cat(
        [torch.randn(V, 3, generator=g) * math.radians(0.5), torch.randn(V, 3, generator=g) * 0.005], 1
    ).double()
    return K, true, corrected_poses(true, noise), points


def _tracks(K, true, noisy, points, outliers=0.0, seed=0):
    """Star tracks from exact projections under the true poses (centre: the lowest view that sees a
    point), depths initialised 10 % off; ``outliers`` of the observations moved anywhere."""
    g = torch.Generator().manual_seed(seed)
    uv, z = zip(*(project(K[v], true[v], points) for v in range(len(true))), strict=True)
    uv, z = torch.stack(uv), torch.stack(z)
    seen = (z > 0) & (uv[..., 0] > 0) & (uv[..., 0] < 640) & (uv[..., 1] > 0) & (uv[..., 1] < 480)
    centre, pixel, depth, point, view, obs = [], [], [], [], [], []
    for i in range(len(points)):
        vs = torch.nonzero(seen[:, i])[:, 0].tolist()
        if len(vs) < 3:
            continue
        c = vs[0]
        centre.append(c)
        pixel.append(uv[c, i])
        depth.append(z[c, i] * 1.1)
        for v in vs[1:]:
            point.append(len(centre) - 1)
            view.append(v)
            obs.append(uv[v, i])
    observed = torch.stack(obs)
    k = int(outliers * len(observed))
    observed[:k] = torch.rand(k, 2, generator=g, dtype=torch.float64) * torch.tensor([640.0, 480.0])
    return Tracks(
        torch.tensor(centre),
        torch.stack(pixel),
        torch.stack(depth),
        torch.tensor(point),
        torch.tensor(view),
        observed,
    )


def _relative_rotation_error_deg(a, b):
    errs = []
    for v in range(len(a) - 1):
        D = (a[v, :3, :3].T @ a[v + 1, :3, :3]) @ (b[v, :3, :3].T @ b[v + 1, :3, :3]).T
        errs.append(math.degrees(math.acos(min(1.0, max(-1.0, (float(D.trace()) - 1) / 2)))))
    return sum(errs) / len(errs)


def test_bundle_adjustment_recovers_the_relative_poses_despite_outliers():
    K, true, noisy, points = _room()
    tracks = _tracks(K, true, noisy, points, outliers=0.2)
    refined, info = refine_poses(K, noisy, tracks, PoseRefineConfig(iterations=20))
    before, after = _relative_rotation_error_deg(noisy, true), _relative_rotation_error_deg(refined, true)
    assert before > 0.4 and after < 0.05, (before, after, info)  # measured: 1.39 -> 0.012 deg
    assert info["cameras"] == 24 and info["median_error_px_after"] < 0.1 * info["median_error_px_before"]
    # the gauge stays the given poses': mean centre and scale as they were
    assert torch.allclose(refined[:, :3, 3].mean(0), noisy[:, :3, 3].mean(0), atol=1e-9)


def test_align_to_undoes_a_similarity():
    _, true, _, _ = _room(V=5)
    R = corrected_poses(
        torch.eye(4, dtype=torch.float64)[None], torch.tensor([[0.1, -0.2, 0.3, 0, 0, 0]]).double()
    )[0]
    moved = true.clone()
    moved[:, :3, :3] = R[:3, :3] @ true[:, :3, :3]
    moved[:, :3, 3] = 1.7 * true[:, :3, 3] @ R[:3, :3].T + torch.tensor([0.5, -1.0, 2.0], dtype=torch.float64)
    back = align_to(moved, true, list(range(5)))
    assert torch.allclose(back, true, atol=1e-9)


def test_nothing_to_refine_returns_the_poses():
    K, _, noisy, _ = _room(V=3)
    empty = torch.zeros(0, dtype=torch.long)
    out, info = refine_poses(
        K, noisy, Tracks(empty, torch.zeros(0, 2), torch.zeros(0), empty, empty, torch.zeros(0, 2))
    )
    assert torch.equal(out, noisy.double()) and info["tracks"] == 0


def test_rotation_prior_tightens_for_cameras_in_few_observations():
    # observations (centre, observer): 500 of cameras 1-3, 1000 of 2-3, 1500 of 3-4; camera 0 in none
    centre = torch.tensor([1] * 500 + [2] * 1000 + [3] * 1500)
    other = torch.tensor([3] * 500 + [3] * 1000 + [4] * 1500)
    assert torch.bincount(torch.cat([centre, other])).tolist() == [0, 500, 1000, 3000, 1500]
    # precision x full / n, so the std-dev x sqrt(n / full); a camera in none: capped at 100
    assert rotation_prior_scale(centre, other, 5, 1000).tolist() == [100.0, 2.0, 1.0, 1.0, 1.0]
    assert rotation_prior_scale(centre, other, 5, 0).tolist() == [1.0] * 5
