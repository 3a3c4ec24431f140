import math

import cv2
import numpy as np
import pytest
import torch

from sparis.geometry.camera import camera_rays, project
from sparis.geometry.transforms import look_at
from sparis.geometry.triangulation import (
    projection_matrix,
    relative_depth_error,
    triangulate_dlt,
    triangulate_midpoint,
    triangulate_rays,
    triangulation_angle,
)

D = torch.float64
K = torch.tensor([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]], dtype=D)
UP = torch.tensor([0.0, 0.0, 1.0], dtype=D)


def t(*v):
    return torch.tensor(v, dtype=D)


def test_midpoint_hand_worked_skew_rays():
    # Ray A: x axis from the origin. Ray B: from (1, 1, 1) along -y, 1 m above ray A.
    res = triangulate_midpoint(t(0, 0, 0)[None], t(1, 0, 0)[None], t(1, 1, 1)[None], t(0, -1, 0)[None])
    assert torch.allclose(res.points, t(1, 0, 0.5)[None])
    assert res.depth_ref.item() == pytest.approx(1.0)
    assert res.depth_src.item() == pytest.approx(1.0)
    assert res.gap.item() == pytest.approx(1.0)
    assert res.valid.item()


def test_midpoint_recovers_point_and_ray_depths():
    c2w_r = look_at(t(0, 0, 1.5), t(0, 3, 1), UP)
    c2w_s = look_at(t(0.5, 0.1, 1.4), t(0, 3, 1), UP)
    X = t(0.2, 2.8, 0.9)[None]
    x_r, _ = project(K, c2w_r, X)
    x_s, _ = project(K, c2w_s, X)
    o_r, d_r = camera_rays(K, c2w_r, x_r)
    o_s, d_s = camera_rays(K, c2w_s, x_s)
    res = triangulate_midpoint(o_r, d_r, o_s, d_s)
    assert torch.allclose(res.points, X, atol=1e-9)
    assert res.depth_ref.item() == pytest.approx((X - c2w_r[:3, 3]).norm().item())
    assert res.depth_src.item() == pytest.approx((X - c2w_s[:3, 3]).norm().item())
    assert res.gap.item() == pytest.approx(0.0, abs=1e-9)


def test_near_parallel_rays_are_invalid_nan():
    res = triangulate_midpoint(t(0, 0, 0)[None], t(0, 0, 1)[None], t(0.1, 0, 0)[None], t(0, 0, 1)[None])
    assert not res.valid.item()
    assert torch.isnan(res.points).all() and torch.isnan(res.depth_ref).all() and torch.isnan(res.gap).all()
    tiny = math.radians(0.01)
    d = t(math.sin(tiny), 0, math.cos(tiny))[None]
    assert not triangulate_midpoint(t(0, 0, 0)[None], t(0, 0, 1)[None], t(0.1, 0, 0)[None], d).valid.item()


def test_point_behind_a_camera_is_invalid_but_returned():
    # Rays diverge: closest points lie behind both origins.
    res = triangulate_midpoint(
        t(0, 0, 0)[None], t(-1, 0, 1)[None] / math.sqrt(2), t(1, 0, 0)[None], t(1, 0, 1)[None] / math.sqrt(2)
    )
    assert res.depth_ref.item() < 0 and res.depth_src.item() < 0
    assert not res.valid.item()
    assert torch.isfinite(res.points).all()


def test_nan_inputs_give_invalid_nan():
    res = triangulate_midpoint(
        t(0, 0, float("nan"))[None], t(0, 0, 1)[None], t(1, 0, 0)[None], t(-1, 0, 1)[None]
    )
    assert not res.valid.item() and torch.isnan(res.points).all()
    P = projection_matrix(K, torch.eye(4, dtype=D))
    out = triangulate_dlt(P, P, t(float("nan"), 1)[None], t(2, 1)[None])
    assert torch.isnan(out).all()


def test_dlt_matches_opencv_and_midpoint():
    rng = np.random.default_rng(3)
    c2w_r = look_at(t(0, 0, 1.5), t(0, 3, 1), UP)
    c2w_s = look_at(t(0.7, 0.2, 1.3), t(0.2, 3, 1), UP)
    X = torch.from_numpy(rng.normal([0, 3, 1], 0.4, size=(30, 3)))
    x_r, _ = project(K, c2w_r, X)
    x_s, _ = project(K, c2w_s, X)
    noise = torch.from_numpy(rng.normal(0, 0.5, size=(2, 30, 2)))
    x_r, x_s = x_r + noise[0], x_s + noise[1]
    P_r, P_s = projection_matrix(K, c2w_r), projection_matrix(K, c2w_s)
    ours = triangulate_dlt(P_r, P_s, x_r, x_s)
    hom = cv2.triangulatePoints(P_r.numpy(), P_s.numpy(), x_r.numpy().T, x_s.numpy().T)
    ref = (hom[:3] / hom[3]).T
    assert np.allclose(ours.numpy(), ref, atol=1e-6)
    # With noisy pixels the midpoint and DLT agree closely too.
    mid = triangulate_midpoint(*camera_rays(K, c2w_r, x_r), *camera_rays(K, c2w_s, x_s))
    assert (mid.points - ours).norm(dim=-1).max() < 0.02


def test_triangulation_angle_hand_worked():
    ang = triangulation_angle(t(0, 1, 0)[None], t(0, 0, 0), t(1, 1, 0))
    assert ang.item() == pytest.approx(math.pi / 2)


def test_batched_equals_looped():
    torch.manual_seed(4)
    o1, o2 = torch.randn(3, 6, 3, dtype=D), torch.randn(3, 6, 3, dtype=D)
    d1 = torch.nn.functional.normalize(torch.randn(3, 6, 3, dtype=D), dim=-1)
    d2 = torch.nn.functional.normalize(torch.randn(3, 6, 3, dtype=D), dim=-1)
    batched = triangulate_midpoint(o1, d1, o2, d2)
    for i in range(3):
        one = triangulate_midpoint(o1[i], d1[i], o2[i], d2[i])
        assert torch.allclose(batched.points[i], one.points)
        assert torch.equal(batched.valid[i], one.valid)


def test_rays_least_squares_hand_worked():
    # point 0: three rays through (0, 0, 2) from the x axis and the y axis; point 1: the skew pair
    # x = 0 (along z at y = 0) and z = 2 (along x at y = 1), nearest to both at (0, 0.5, 2)
    s = 1 / torch.sqrt(torch.tensor(2.0))
    origins = torch.tensor([[0.0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 0], [-3, 1, 2]])
    dirs = torch.stack(
        [
            torch.tensor([0.0, 0, 1]),
            torch.tensor([-s, 0, s]),
            torch.tensor([0, -s, s]),
            torch.tensor([0.0, 0, 1]),
            torch.tensor([1.0, 0, 0]),
        ]
    )
    point = torch.tensor([0, 0, 0, 1, 1])
    X, ok = triangulate_rays(origins.double(), dirs.double(), point, 3)
    torch.testing.assert_close(X[0], torch.tensor([0.0, 0, 2], dtype=torch.float64))
    torch.testing.assert_close(X[1], torch.tensor([0.0, 0.5, 2], dtype=torch.float64))
    # point 2 has no ray: no solution
    assert ok.tolist() == [True, True, False] and torch.isnan(X[2]).all()
    # one ray, or parallel rays, fix no point
    X, ok = triangulate_rays(origins[:2].double(), dirs[[0, 0]].double(), torch.tensor([0, 0]), 1)
    assert not ok[0]


def test_rays_least_squares_equals_midpoint_for_two_rays():
    g = torch.Generator().manual_seed(0)
    o1, o2 = torch.randn(50, 3, generator=g).double(), torch.randn(50, 3, generator=g).double()
    target = torch.randn(50, 3, generator=g).double() + torch.tensor([0, 0, 5.0], dtype=torch.float64)
    d1 = torch.nn.functional.normalize(target - o1 + 0.01 * torch.randn(50, 3, generator=g).double(), dim=-1)
    d2 = torch.nn.functional.normalize(target - o2 + 0.01 * torch.randn(50, 3, generator=g).double(), dim=-1)
    mid = triangulate_midpoint(o1, d1, o2, d2)
    point = torch.arange(50).repeat(2)
    X, ok = triangulate_rays(torch.cat([o1, o2]), torch.cat([d1, d2]), point, 50)
    assert ok.all()
    torch.testing.assert_close(X, mid.points)


def test_relative_depth_error_hand_worked():
    # 90 degrees, equal distances: one pixel of 500 px focal is 1/500 of the depth; 30 degrees, the source
    # twice as far, half a pixel at 400 px: 0.5 * 4 / (400 * 2 * 0.5) = 0.005; parallel rays: infinite
    err = relative_depth_error(t(math.pi / 2, math.pi / 6, 0.0), t(2, 2, 2), t(2, 4, 2), 500.0, 1.0)
    assert err[0].item() == pytest.approx(0.002)
    assert relative_depth_error(t(math.pi / 6), t(2), t(4), 400.0, 0.5).item() == pytest.approx(0.005)
    assert math.isinf(err[2].item())


def test_relative_depth_error_predicts_a_pixel_shift_along_the_epipolar_line():
    # all at the same height: the epipolar plane is horizontal, so a source pixel moved 1 px in x slides
    # the triangulated point along the reference ray by the predicted amount (first order)
    X = t(0.1, 3.0, 1.0)[None]
    c2w_r, c2w_s = look_at(t(0, 0, 1), X[0], UP), look_at(t(0.3, 0, 1), X[0], UP)
    x_r, _ = project(K, c2w_r, X)
    x_s, _ = project(K, c2w_s, X)
    base = triangulate_midpoint(*camera_rays(K, c2w_r, x_r), *camera_rays(K, c2w_s, x_s))
    moved = triangulate_midpoint(*camera_rays(K, c2w_r, x_r), *camera_rays(K, c2w_s, x_s + t(1.0, 0.0)))
    observed = abs(moved.depth_ref.item() - base.depth_ref.item()) / base.depth_ref.item()
    angle = triangulation_angle(X, c2w_r[:3, 3], c2w_s[:3, 3])
    dist_ref, dist_src = (X - c2w_r[:3, 3]).norm(dim=-1), (X - c2w_s[:3, 3]).norm(dim=-1)
    predicted = relative_depth_error(angle, dist_ref, dist_src, 500.0, 1.0).item()
    assert observed == pytest.approx(predicted, rel=0.05)
