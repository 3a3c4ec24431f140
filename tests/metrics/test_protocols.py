"""The culling protocols' rules by hand: the depth range, NeuRIS's GT mask, the first-hit protocol."""

import numpy as np
import pytest
import trimesh

from sparis.metrics.evaluate import (
    Cameras,
    EvalConfig,
    evaluate_meshes,
    first_hit_points,
    neuris_points,
    range_config,
    sensor_range,
)


def camera_down_x() -> Cameras:
    """One 64 x 48 camera at the origin looking down +x (f = 50: |y| < 0.64 x, |z| < 0.48 x in view)."""
    K = np.array([[[50.0, 0, 31.5], [0, 50.0, 23.5], [0, 0, 1]]])
    c2w = np.eye(4)
    c2w[:3, :3] = np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]], dtype=float)
    return Cameras(K, c2w[None], 64, 48)


def wall(x: float, half: float = 5.0) -> trimesh.Trimesh:
    """A square wall at ``x`` facing the origin, ``2 half`` wide."""
    v = [[x, -half, -half], [x, half, -half], [x, half, half], [x, -half, half]]
    return trimesh.Trimesh(vertices=v, faces=[[0, 2, 1], [0, 3, 2]])


def patch(x: float, y: float, z: float, size: float = 0.4) -> trimesh.Trimesh:
    return trimesh.creation.box(extents=[0.02, size, size]).apply_translation([x, y, z])


def test_gt_beyond_the_range_does_not_count():
    cams = camera_down_x()
    gt = wall(6.0)  # 6 m away: beyond a 5 m sensor
    near_only = evaluate_meshes(gt, gt, cams, EvalConfig(pixel_stride=1, far=5.0))
    assert near_only["gt_points_counted"] == 0 and near_only["range_m"] == [0.05, 5.0]
    far_ok = evaluate_meshes(gt, gt, cams, EvalConfig(pixel_stride=1, far=7.0))
    # the seen part of the wall: 2 * 0.64 * 6 by 2 * 0.48 * 6 metres at one point per 2 cm voxel
    expected = (1.28 * 6) * (0.96 * 6) / 0.02**2
    assert far_ok["fscore"] == 1.0 and abs(far_ok["gt_points_counted"] - expected) / expected < 0.08
    assert EvalConfig().depth_range == (0.05, 5.0)  # the documented default


def test_range_is_z_depth_not_ray_length():
    cams = camera_down_x()
    gt = wall(4.9)
    # the frustum's corner rays are 1.27 x longer than z, so a ray-length test would drop the corners
    values = evaluate_meshes(gt, gt, cams, EvalConfig(pixel_stride=1, far=5.0))
    full = evaluate_meshes(gt, gt, cams, EvalConfig(pixel_stride=1, far=9.0))
    assert values["gt_points_counted"] == full["gt_points_counted"]


def test_neuris_drops_prediction_where_the_gt_has_nothing():
    cams = camera_down_x()
    # GT: a wall with a window (no surface) where |y| < 0.5, |z| < 0.5
    gt = trimesh.util.concatenate(
        [
            patch(3.0, -1.25, 0, 1.5),
            patch(3.0, 1.25, 0, 1.5),
            trimesh.creation.box(extents=[0.02, 1.0, 1.0]).apply_translation([3.0, 0, 1.0]),
            trimesh.creation.box(extents=[0.02, 1.0, 1.0]).apply_translation([3.0, 0, -1.0]),
            patch(1.0, 3.0, 0.0),  # out of view: the GT box (the prediction is cropped to) reaches x = 1
        ]
    )
    in_window = patch(2.0, 0, 0, 0.3)  # seen through the window: NeuRIS's 2D mask removes it
    in_front = patch(2.0, -0.9, 0.0, 0.3)  # in front of GT wall: a real error, it must count
    pred = trimesh.util.concatenate([gt, in_window, in_front])
    pred_points, _ = neuris_points(pred, gt, cams, EvalConfig(pixel_stride=1))
    pts = pred_points.points
    near_plane = pts[np.abs(pts[:, 0] - 1.99) < 0.02]
    assert len(near_plane) > 0
    assert (near_plane[:, 1] < -0.5).all()  # only the patch in front of the wall survives
    m = evaluate_meshes(pred, gt, cams, EvalConfig(pixel_stride=1))
    assert m["precision"] < 0.99  # the patch in front costs precision (and hides a little GT: recall)


def test_first_hit_points_by_hand():
    cams = camera_down_x()
    scene = trimesh.util.concatenate([wall(3.0), patch(2.0, 0, 0, 0.5)])
    pts = first_hit_points(scene, cams, EvalConfig(protocol="firsthit", pixel_stride=1, spacing=0.01))
    # every pixel ray hits: the patch's front face at x = 1.99 or the wall at x = 3
    xs = np.round(pts.points[:, 0], 3)
    assert set(np.unique(xs)) <= {1.99, 3.0}
    assert (np.abs(pts.points[xs == 3.0][:, 1:]) > 0.24).any(axis=1).all()  # nothing behind the patch
    m = evaluate_meshes(scene, scene, cams, EvalConfig(protocol="firsthit", pixel_stride=1))
    assert m["fscore"] == 1.0 and m["protocol"] == "firsthit"
    shifted = scene.copy().apply_translation([0.1, 0, 0])
    assert evaluate_meshes(shifted, scene, cams, EvalConfig(protocol="firsthit"))["fscore"] == 0.0


def test_sensor_range_and_range_config():
    maps = [np.array([[0.0, 1.0], [np.nan, 2.0]]), np.array([[3.0, 0.0], [0.0, 0.0]])]
    assert sensor_range(maps, quantile=1.0) == pytest.approx(3.0)
    assert sensor_range([np.zeros((2, 2))]) is None
    config = range_config(EvalConfig(), maps)
    assert config.far == pytest.approx(sensor_range(maps)) and "depth maps" in config.range_source
    assert range_config(EvalConfig(far=4.0), maps).far == 4.0  # given: kept
    assert range_config(EvalConfig(), None).far is None
