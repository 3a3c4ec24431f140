"""Normals from colour regions and priors (no normal map): planes split by RANSAC, hand-worked maps."""

import numpy as np

from sparis.priors.geonormals import (
    GeometryNormalConfig,
    geometry_normals,
    level_up,
    main_directions,
    region_planes,
    scene_geometry_normals,
    with_up_axis,
)
from sparis.priors.planes import PlaneConfig

H, W = 64, 96
K = np.array([[50.0, 0, 48], [0, 50.0, 32], [0, 0, 1]])
PLANES = PlaneConfig(stride=8, min_cells=10, min_priors=3)
CFG = GeometryNormalConfig(min_inliers=6, min_spread_cells=1.0, max_colour=None, max_reach_cells=3)


def _ray(px):
    return np.array([(px[0] - K[0, 2]) / K[0, 0], (px[1] - K[1, 2]) / K[1, 1], 1.0])


def _on_plane(n, d, pixels):
    """Pixels and z-depths of the points of the plane n . X = d seen at ``pixels``."""
    pixels = np.asarray(pixels, np.float64)
    return pixels, np.array([d / (n @ _ray(p)) for p in pixels])


def _grid(x0, x1, y0, y1, step=6):
    ys, xs = np.mgrid[y0:y1:step, x0:x1:step]
    return np.stack([xs.ravel(), ys.ravel()], -1) + 0.5


def test_two_planes_in_one_region_are_split():
    wall = np.array([0.0, 0.0, -1.0])  # z = 2, facing the camera
    tilted = np.array([0.6, 0.0, -0.8])  # 0.6 x - 0.8 z = -2
    pa, za = _on_plane(wall, -2.0, _grid(4, 44, 4, 60))
    pb, zb = _on_plane(tilted, -2.0, _grid(52, 92, 4, 60))
    pixel, z = np.concatenate([pa, pb]), np.concatenate([za, zb])
    points = np.stack([_ray(p) for p in pixel]) * z[:, None]
    label, planes = region_planes(points, pixel, 8, CFG, np.random.default_rng(0))
    assert len(planes) == 2
    normals = {tuple(np.round(p[:3], 6)) for p in planes}
    assert normals == {(0.0, 0.0, -1.0), (0.6, 0.0, -0.8)}
    for p in range(2):  # each plane holds exactly one side's priors, d as hand-worked
        side = label == p
        first = np.arange(len(label)) < len(pa)
        assert (side == first).all() or (side == ~first).all()
        np.testing.assert_allclose(planes[p, 3], -2.0, atol=1e-9)
        assert planes[p, 4] == side.sum()


def test_priors_along_a_line_fix_no_plane():
    n = np.array([0.0, 0.0, -1.0])
    pixel, z = _on_plane(n, -2.0, [[x + 0.5, 30.5] for x in range(4, 90, 4)])
    points = np.stack([_ray(p) for p in pixel]) * z[:, None]
    label, planes = region_planes(points, pixel, 8, CFG, np.random.default_rng(0))
    assert len(planes) == 0 and (label == -1).all()


def test_a_normal_near_a_main_direction_snaps_to_it():
    # priors on z = 2 with a 2-degree tilt in their fit would come out tilted; with the direction given
    # the normal is exactly it and d the median of n . X
    n = np.array([np.sin(np.radians(2)), 0.0, -np.cos(np.radians(2))])
    pixel, z = _on_plane(n, -2.0, _grid(4, 92, 4, 60))
    points = np.stack([_ray(p) for p in pixel]) * z[:, None]
    cfg = GeometryNormalConfig(min_inliers=6, min_spread_cells=1.0, inlier_rel=0.05)
    _, planes = region_planes(points, pixel, 8, cfg, np.random.default_rng(0), np.array([[0.0, 0, 1]]))
    np.testing.assert_allclose(planes[0, :3], [0, 0, -1])
    np.testing.assert_allclose(planes[0, 3], np.median(points @ [0, 0, -1.0]))


def test_main_directions_by_hand():
    deg = np.radians(2)
    normals = np.array(
        [[1, 0, 0], [np.cos(deg), np.sin(deg), 0], [-1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float64
    )
    weights = np.array([10.0, 10.0, 20.0, 30.0, 1.0])  # the z plane carries 1/71 < 5 %
    out = main_directions(normals, weights, GeometryNormalConfig())
    assert len(out) == 2
    # the x family (weight 40, sign ignored) before the y plane (30); the mean is signed to the first
    expected_x = (10 * normals[0] + 10 * normals[1] + 20 * -normals[2]) / 40
    np.testing.assert_allclose(out[0], expected_x / np.linalg.norm(expected_x))
    np.testing.assert_allclose(out[1], [0, 1, 0])


def test_geometry_normal_map_paints_cells_near_their_priors():
    image = np.full((H, W, 3), 0.5, np.float32)
    image[:, 48:] = 0.9  # two colour regions
    wall = np.array([0.0, 0.0, -1.0])
    pixel, z = _on_plane(wall, -2.0, _grid(4, 36, 4, 60))  # left of x = 36 only
    cfg = GeometryNormalConfig(min_inliers=6, min_spread_cells=1.0, max_colour=None, max_reach_cells=1)
    out, planes = geometry_normals(image, K, pixel, z, PLANES, cfg)
    assert out.shape == (H, W, 3) and len(planes) == 1
    painted = np.abs(out).sum(-1) > 0
    np.testing.assert_allclose(out[painted], np.broadcast_to(wall, out[painted].shape), atol=1e-6)
    # priors at x = 4.5 ... 34.5; a cell is painted when its centre lies within one cell (8 px) of a
    # prior: cells 0-4 (centre 35.5), not cell 5 (centre 43.5, 9 px away), nor the other colour region
    assert painted[:, :40].all()
    assert not painted[:, 40:].any()


def test_scene_normals_come_out_in_every_views_camera_frame():
    image = np.full((H, W, 3), 0.5, np.float32)
    wall = np.array([0.0, 0.0, -1.0])
    pixel, z = _on_plane(wall, -2.0, _grid(4, 92, 4, 60))
    c2w = np.stack([np.eye(4), np.eye(4)])
    out = scene_geometry_normals(
        {0: image, 1: image}, np.stack([K, K]), c2w, {0: (pixel, z), 1: (pixel, z)}, PLANES
    )
    assert set(out) == {0, 1}
    for m in out.values():
        painted = np.abs(m).sum(-1) > 0
        assert painted.mean() > 0.9
        np.testing.assert_allclose(m[painted], np.broadcast_to(wall, m[painted].shape), atol=1e-6)


def test_level_up_takes_the_world_axis_within_its_reach():
    tilt = np.radians(1.0)
    floor = np.array([np.sin(tilt), 0.0, -np.cos(tilt)])  # 1 degree off -z, pointing down
    wall = np.array([0.0, 1.0, 0.0])
    directions = np.stack([wall, floor])
    up = np.array([0.1, 0.0, -0.995])  # the cameras' up, itself 6 degrees off: only a guide
    levelled = level_up(directions, up / np.linalg.norm(up), 3.0)
    np.testing.assert_allclose(levelled, [[0, 1, 0], [0, 0, -1]])  # the sign kept, the wall untouched
    assert np.array_equal(directions[1], floor)  # the input is not changed in place
    # 4 degrees off is beyond a 3 degree reach: a frame not levelled by gravity keeps its directions
    far = np.array([np.sin(np.radians(4.0)), 0.0, np.cos(np.radians(4.0))])
    np.testing.assert_array_equal(level_up(np.stack([wall, far]), np.array([0, 0, 1.0]), 3.0)[1], far)
    assert level_up(np.zeros((0, 3)), np.array([0, 0, 1.0]), 3.0).shape == (0, 3)
    # the default reach (5 degrees) takes it: the cabinet's frames 0-28 at 540 pixels fitted their
    # floor 3.03 degrees off z on one machine (4.3 on another), past the 3 degrees of stop 48
    reach = GeometryNormalConfig().world_up_deg
    np.testing.assert_allclose(level_up(np.stack([wall, far]), np.array([0, 0, 1.0]), reach)[1], [0, 0, 1])
    fitted = np.array([0.0384, 0.0363, 0.9986])
    fitted /= np.linalg.norm(fitted)
    assert 3.0 < np.degrees(np.arccos(fitted[2])) < 3.1
    np.testing.assert_allclose(level_up(fitted[None], np.array([0, 0, 1.0]), reach), [[0, 0, 1]])


def test_with_up_axis_adds_the_floor_axis_only_where_no_direction_is_near_it():
    wall_x, wall_y = np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    diagonal = np.array([0.0, np.sqrt(0.5), np.sqrt(0.5)])  # 45 degrees off up: no floor
    up = np.array([np.sin(np.radians(10.0)), 0.0, -np.cos(np.radians(10.0))])  # 10 degrees off -z
    out = with_up_axis(np.stack([wall_x, wall_y, diagonal]), up, 5.0, 25.0)
    np.testing.assert_array_equal(out, [wall_x, wall_y, diagonal, [0, 0, -1]])  # signed toward up
    # a direction 4 degrees off z (sign ignored) is within 5 of the axis: level_up snaps it, nothing added
    near = -np.array([np.sin(np.radians(4.0)), 0.0, np.cos(np.radians(4.0))])
    np.testing.assert_array_equal(with_up_axis(np.stack([wall_y, near]), up, 5.0, 25.0), [wall_y, near])
    # one 10 degrees off z (the cabinet's frames 29-57 at 540 pixels, SLAM draw 2: 10.4) is past the
    # snap: the level axis joins it, the tilted direction is kept
    tilted_floor = np.array([0.0, np.sin(np.radians(10.0)), np.cos(np.radians(10.0))])
    out = with_up_axis(np.stack([wall_x, tilted_floor]), up, 5.0, 25.0)
    np.testing.assert_array_equal(out, [wall_x, tilted_floor, [0, 0, -1]])
    # cameras' up 30 degrees off every axis: no axis to trust, unchanged
    tilted = np.array([np.sin(np.radians(30.0)), 0.0, np.cos(np.radians(30.0))])
    np.testing.assert_array_equal(with_up_axis(np.stack([wall_y]), tilted, 5.0, 25.0), [wall_y])
    np.testing.assert_array_equal(with_up_axis(np.zeros((0, 3)), up, 5.0, 25.0), [[0, 0, -1]])


def test_level_up_makes_walls_within_reach_plumb():
    up = np.array([0.0, 0.0, 1.0])
    floor = np.array([0.0, np.sin(np.radians(1.0)), np.cos(np.radians(1.0))])
    # a wall leaning 2 degrees (its normal 2 degrees above horizontal), one leaning 5, a bevel at 45
    lean = np.array([np.cos(np.radians(2.0)), 0.0, np.sin(np.radians(2.0))])
    far = np.array([0.0, np.cos(np.radians(5.0)), -np.sin(np.radians(5.0))])
    bevel = np.array([np.sqrt(0.5), 0.0, np.sqrt(0.5)])
    out = level_up(np.stack([floor, lean, far, bevel]), up, 3.0, plumb_deg=3.0)
    np.testing.assert_allclose(out[:2], [[0, 0, 1], [1, 0, 0]], atol=1e-12)  # levelled, then plumb
    np.testing.assert_array_equal(out[2:], [far, bevel])  # beyond reach: as fitted
    # without a levelled floor nothing is made plumb: the frame may not be gravity's
    tilted = np.array([np.sin(np.radians(10.0)), 0.0, np.cos(np.radians(10.0))])
    np.testing.assert_array_equal(level_up(np.stack([tilted, lean]), up, 3.0, 3.0)[1], lean)
    # plumb_deg None: the walls as fitted
    np.testing.assert_array_equal(level_up(np.stack([floor, lean]), up, 3.0, None)[1], lean)
