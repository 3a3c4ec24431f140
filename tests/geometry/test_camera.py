import math

import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from sparis.geometry.camera import backproject, camera_rays, pixel_grid, project
from sparis.geometry.transforms import look_at, make_pose

K = torch.tensor([[100.0, 0.0, 50.0], [0.0, 100.0, 40.0], [0.0, 0.0, 1.0]], dtype=torch.float64)


def test_pixel_grid_is_row_major_with_integer_centres():
    grid = pixel_grid(2, 3, dtype=torch.float64)
    assert grid.tolist() == [[0, 0], [1, 0], [2, 0], [0, 1], [1, 1], [2, 1]]


def test_principal_point_ray_is_the_optical_axis():
    c2w = torch.eye(4, dtype=torch.float64)
    origins, dirs = camera_rays(K, c2w, torch.tensor([[50.0, 40.0]], dtype=torch.float64))
    assert origins.tolist() == [[0.0, 0.0, 0.0]]
    assert torch.allclose(dirs, torch.tensor([[0.0, 0.0, 1.0]], dtype=torch.float64))


def test_opencv_axes_right_and_down():
    # A pixel right of and below the principal point looks along +x and +y of the camera.
    c2w = torch.eye(4, dtype=torch.float64)
    _, dirs = camera_rays(K, c2w, torch.tensor([[150.0, 140.0]], dtype=torch.float64))
    assert torch.allclose(dirs, torch.tensor([[1.0, 1.0, 1.0]], dtype=torch.float64) / math.sqrt(3))


def test_project_hand_worked():
    # Camera at (0, 0, -2) looking along +z world: X = (0.2, -0.1, 0) is 2 m in front.
    c2w = make_pose(torch.eye(3, dtype=torch.float64), torch.tensor([0.0, 0.0, -2.0], dtype=torch.float64))
    pix, z = project(K, c2w, torch.tensor([[0.2, -0.1, 0.0]], dtype=torch.float64))
    assert torch.allclose(pix, torch.tensor([[60.0, 35.0]], dtype=torch.float64))
    assert z.item() == pytest.approx(2.0)


def test_point_behind_camera_projects_to_nan_with_negative_depth():
    pix, z = project(
        K, torch.eye(4, dtype=torch.float64), torch.tensor([[0.0, 0.0, -1.0]], dtype=torch.float64)
    )
    assert torch.isnan(pix).all()
    assert z.item() == -1.0


def test_look_at_points_the_optical_axis_at_the_target():
    eye = torch.tensor([1.0, 2.0, 1.5], dtype=torch.float64)
    target = torch.tensor([3.0, 2.0, 1.0], dtype=torch.float64)
    c2w = look_at(eye, target, torch.tensor([0.0, 0.0, 1.0], dtype=torch.float64))
    pix, z = project(K, c2w, target[None])
    assert torch.allclose(pix, K[:2, 2][None])
    assert z.item() == pytest.approx((target - eye).norm().item())
    # World up appears towards the top of the image (smaller v).
    above = target + torch.tensor([0.0, 0.0, 0.1], dtype=torch.float64)
    assert project(K, c2w, above[None])[0][0, 1] < K[1, 2]
    assert torch.linalg.det(c2w[:3, :3]).item() == pytest.approx(1.0)


@settings(max_examples=50, deadline=None)
@given(
    st.lists(st.floats(-3, 3), min_size=3, max_size=3),
    st.floats(0.2, 10.0),
    st.floats(0, 99),
    st.floats(0, 79),
)
def test_backproject_then_project_roundtrip(eye, depth, u, v):
    eye_t = torch.tensor(eye, dtype=torch.float64)
    c2w = look_at(
        eye_t,
        eye_t + torch.tensor([1.0, 0.3, -0.2], dtype=torch.float64),
        torch.tensor([0.0, 0.0, 1.0], dtype=torch.float64),
    )
    pixels = torch.tensor([[u, v]], dtype=torch.float64)
    X = backproject(K, c2w, pixels, torch.tensor([depth], dtype=torch.float64))
    pix, z = project(K, c2w, X)
    assert torch.allclose(pix, pixels, atol=1e-8)
    assert z.item() == pytest.approx(depth)
    # The ray through the pixel passes through X.
    o, d = camera_rays(K, c2w, pixels)
    along = ((X - o) * d).sum(-1)
    assert torch.allclose(o + along[..., None] * d, X, atol=1e-9)


def test_batched_equals_looped():
    torch.manual_seed(0)
    eyes = torch.randn(5, 3, dtype=torch.float64)
    c2ws = look_at(
        eyes,
        eyes + torch.randn(5, 3, dtype=torch.float64),
        torch.tensor([0.0, 0.0, 1.0], dtype=torch.float64),
    )
    pts = torch.randn(5, 7, 3, dtype=torch.float64) * 3
    pix_b, z_b = project(K.expand(5, 3, 3), c2ws, pts)
    for i in range(5):
        pix_i, z_i = project(K, c2ws[i], pts[i])
        assert torch.allclose(pix_b[i], pix_i, equal_nan=True)
        assert torch.allclose(z_b[i], z_i)
