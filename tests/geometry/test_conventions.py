import numpy as np
import pytest
import torch
import trimesh

from sparis.geometry import conventions
from sparis.geometry.camera import camera_rays
from sparis.geometry.conventions import (
    normalisation_from_camera_centres,
    opengl_to_opencv_c2w,
    ray_distance_to_z_depth,
    sdf_from_trimesh,
    z_depth_to_ray_distance,
)


def test_opengl_camera_looks_down_minus_z():
    # An OpenGL camera at the origin with identity pose looks along world -z; in OpenCV axes the
    # optical axis (+z of the camera) must then be world -z, and image-down world -y.
    c2w_cv = opengl_to_opencv_c2w(np.eye(4))
    assert np.allclose(c2w_cv[:3, 2], [0, 0, -1])
    assert np.allclose(c2w_cv[:3, 1], [0, -1, 0])
    assert np.allclose(opengl_to_opencv_c2w(c2w_cv), np.eye(4))


def test_sdf_sign_is_positive_outside():
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    points = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    sdf = sdf_from_trimesh(trimesh.proximity.signed_distance(sphere, points))
    assert conventions.SDF_POSITIVE_OUTSIDE
    assert sdf[0] < 0 < sdf[1]
    assert sdf[1] == pytest.approx(1.0, abs=1e-2)


def test_pixel_centre_convention():
    # The centre of the top-left pixel is (0, 0): with cx = cy = 0 its ray is the optical axis.
    K = torch.tensor([[10.0, 0, 0], [0, 10.0, 0], [0, 0, 1]], dtype=torch.float64)
    _, d = camera_rays(K, torch.eye(4, dtype=torch.float64), torch.zeros(1, 2, dtype=torch.float64))
    assert conventions.PIXEL_CENTER_OFFSET == 0.0
    assert torch.allclose(d, torch.tensor([[0.0, 0.0, 1.0]], dtype=torch.float64))


def test_depth_conversions_roundtrip():
    d = torch.nn.functional.normalize(torch.tensor([[0.3, -0.2, 1.0]], dtype=torch.float64), dim=-1)
    z = torch.tensor([2.0], dtype=torch.float64)
    dist = z_depth_to_ray_distance(z, d)
    assert dist.item() == pytest.approx(2.0 / d[0, 2].item())
    assert ray_distance_to_z_depth(dist, d).item() == pytest.approx(2.0)


def test_normalisation_hand_worked():
    centres = np.array([[0.0, 0.0, 1.0], [2.0, 1.0, 1.5]])
    m = normalisation_from_camera_centres(centres)
    # centre (1, 0.5, 1.25); extent max 2 -> scale 2 / 5 = 0.4, so world = normalised / 0.4 + centre.
    assert np.allclose(m[:3, 3], [1.0, 0.5, 1.25])
    assert np.allclose(np.diag(m)[:3], 2.5)
    to_norm = np.linalg.inv(m)
    x_n = (to_norm @ np.array([2.0, 1.0, 1.5, 1.0]))[:3]
    assert np.allclose(x_n, [0.4, 0.2, 0.1])
    with pytest.raises(ValueError):
        normalisation_from_camera_centres(np.array([[0.0, np.nan, 0.0]]))
