import cv2
import numpy as np
import pytest
import torch

from sparis.geometry.camera import project
from sparis.geometry.epipolar import (
    fundamental_from_poses,
    point_line_distances,
    relative_pose,
    sampson_distance,
    symmetric_epipolar_distance,
)
from sparis.geometry.transforms import invert_pose, look_at, make_pose, transform_points

D = torch.float64
K = torch.tensor([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]], dtype=D)
UP = torch.tensor([0.0, 0.0, 1.0], dtype=D)


def two_cameras():
    target = torch.tensor([0.0, 3.0, 1.0], dtype=D)
    c2w_r = look_at(torch.tensor([0.0, 0.0, 1.5], dtype=D), target, UP)
    c2w_s = look_at(torch.tensor([0.6, 0.2, 1.4], dtype=D), target, UP)
    return c2w_r, c2w_s


def test_relative_pose_maps_reference_camera_points_to_source():
    c2w_r, c2w_s = two_cameras()
    R, t = relative_pose(c2w_r, c2w_s)
    X_world = torch.tensor([[0.3, 2.5, 0.8]], dtype=D)
    X_r = transform_points(invert_pose(c2w_r), X_world)
    X_s = transform_points(invert_pose(c2w_s), X_world)
    assert torch.allclose(X_r @ R.T + t, X_s)


def test_fundamental_hand_worked_pure_translation_along_x():
    # Identical cameras, the source shifted 1 m along +x: epipolar lines are the image rows.
    c2w_r = torch.eye(4, dtype=D)
    c2w_s = make_pose(torch.eye(3, dtype=D), torch.tensor([1.0, 0.0, 0.0], dtype=D))
    F = fundamental_from_poses(K, c2w_r, K, c2w_s)
    # t = (-1, 0, 0): E = [t]x = [[0,0,0],[0,0,1],[0,-1,0]]; F = K^-T E K^-1.
    expected = (
        torch.linalg.inv(K).T
        @ torch.tensor([[0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]], dtype=D)
        @ torch.linalg.inv(K)
    )
    assert torch.allclose(F, expected)
    x_r = torch.tensor([[100.0, 200.0]], dtype=D)
    same_row = torch.tensor([[40.0, 200.0]], dtype=D)
    off_row = torch.tensor([[40.0, 203.0]], dtype=D)
    d_src, d_ref = point_line_distances(F, x_r, same_row)
    assert d_src.item() == pytest.approx(0.0, abs=1e-9)
    d_src, d_ref = point_line_distances(F, x_r, off_row)
    assert d_src.item() == pytest.approx(3.0)
    assert d_ref.item() == pytest.approx(3.0)
    assert symmetric_epipolar_distance(F, x_r, off_row).item() == pytest.approx(3.0)
    # Sampson: residual^2 / sum of four squared line coefficients = (3 a)^2 / (2 a^2) = 4.5 px^2.
    assert sampson_distance(F, x_r, off_row).item() == pytest.approx(4.5)


def test_true_correspondences_have_zero_distance():
    c2w_r, c2w_s = two_cameras()
    torch.manual_seed(1)
    X = torch.tensor([0.0, 3.0, 1.0], dtype=D) + torch.randn(50, 3, dtype=D) * 0.5
    x_r, _ = project(K, c2w_r, X)
    x_s, _ = project(K, c2w_s, X)
    F = fundamental_from_poses(K, c2w_r, K, c2w_s)
    assert sampson_distance(F, x_r, x_s).abs().max() < 1e-12
    assert symmetric_epipolar_distance(F, x_r, x_s).abs().max() < 1e-6


def test_sampson_matches_opencv():
    c2w_r, c2w_s = two_cameras()
    F = fundamental_from_poses(K, c2w_r, K, c2w_s)
    rng = np.random.default_rng(2)
    x_r = rng.uniform(0, 640, size=(20, 2))
    x_s = rng.uniform(0, 480, size=(20, 2))
    ours = sampson_distance(F, torch.from_numpy(x_r), torch.from_numpy(x_s)).numpy()
    F_np = F.numpy()
    # cv2.sampsonDistance(pt1, pt2, F) evaluates pt2^T F pt1 with pt1 in the first image.
    ref = [
        cv2.sampsonDistance(np.array([*a, 1.0])[:, None], np.array([*b, 1.0])[:, None], F_np)
        for a, b in zip(x_r, x_s, strict=True)
    ]
    assert np.allclose(ours, ref, rtol=1e-9)


def test_batched_equals_looped():
    c2w_r, c2w_s = two_cameras()
    F = torch.stack([fundamental_from_poses(K, c2w_r, K, c2w_s), fundamental_from_poses(K, c2w_s, K, c2w_r)])
    x = torch.rand(2, 9, 2, dtype=D) * 400
    y = torch.rand(2, 9, 2, dtype=D) * 400
    batched = sampson_distance(F, x, y)
    for i in range(2):
        assert torch.allclose(batched[i], sampson_distance(F[i], x[i], y[i]))


def test_shape_errors_are_clear():
    with pytest.raises(ValueError, match="F must be"):
        sampson_distance(torch.eye(4, dtype=D), torch.zeros(1, 2, dtype=D), torch.zeros(1, 2, dtype=D))
