import math

import torch

from sparis.geometry.transforms import (
    invert_pose,
    is_rigid,
    make_pose,
    rotation_angle,
    skew,
    transform_points,
)


def rot_z(angle: float) -> torch.Tensor:
    c, s = math.cos(angle), math.sin(angle)
    return torch.tensor([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], dtype=torch.float64)


def test_transform_points_hand_worked():
    pose = make_pose(rot_z(math.pi / 2), torch.tensor([1.0, 0.0, 0.0], dtype=torch.float64))
    out = transform_points(pose, torch.tensor([[1.0, 0.0, 0.0]], dtype=torch.float64))
    assert torch.allclose(out, torch.tensor([[1.0, 1.0, 0.0]], dtype=torch.float64))


def test_invert_pose_composes_to_identity():
    pose = make_pose(rot_z(0.7), torch.tensor([1.0, -2.0, 3.0], dtype=torch.float64))
    assert torch.allclose(pose @ invert_pose(pose), torch.eye(4, dtype=torch.float64))


def test_skew_is_the_cross_product():
    a = torch.tensor([1.0, 2.0, 3.0], dtype=torch.float64)
    b = torch.tensor([-1.0, 0.5, 4.0], dtype=torch.float64)
    assert torch.allclose(skew(a) @ b, torch.linalg.cross(a, b))


def test_is_rigid_rejects_scaled_reflected_and_nan():
    good = make_pose(rot_z(0.3), torch.zeros(3, dtype=torch.float64))
    scaled = good.clone()
    scaled[:3, :3] *= 1.01
    reflected = good.clone()
    reflected[:3, 0] *= -1
    nan = good.clone()
    nan[0, 3] = float("nan")
    assert is_rigid(torch.stack([good, scaled, reflected, nan])).tolist() == [True, False, False, False]


def test_rotation_angle():
    assert rotation_angle(rot_z(0.5)).item() == __import__("pytest").approx(0.5)
