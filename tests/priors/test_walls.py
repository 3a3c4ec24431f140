"""Walls raised from their floor line (sparis.priors.walls), by hand.

World z up; the camera stands 1.41 m high at the origin looking along +y (OpenCV axes: x right, y down,
so its y axis is world -z), f = 50 px, principal point (48, 32), 8-pixel cells. A wall y = 3 then meets
the floor at pixel row 32 + 50 * 1.41 / 3 = 55.5: exactly the edge between cell rows 6 and 7.
"""

import numpy as np

from sparis.priors.planes import PlanePriors
from sparis.priors.walls import (
    WALL_LABEL,
    WallConfig,
    below_floor,
    cameras_up,
    drop_below_floor,
    floor_index,
    floor_line_rows,
    paint_walls,
    upward,
)

K = np.array([[50.0, 0, 48], [0, 50.0, 32], [0, 0, 1]])
C2W = np.eye(4)
C2W[:3, :3] = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]]).T  # columns: camera x, y, z in the world
C2W[:3, 3] = (0.0, 0.0, 1.41)
FLOOR = np.array([0.0, 0, 1, 0])  # z = 0, normal up


def test_the_floor_is_the_upward_plane_below_every_camera():
    planes = np.array(
        [
            [1.0, 0, 0, 0.0, 500],  # a wall
            [0, 0, -1.0, 0.0, 300],  # the floor, its normal pointing down as found
            [0, 0, 1.0, 2.5, 400],  # the ceiling: more inliers, but above the cameras
        ]
    )
    i = floor_index(planes, C2W[None], WallConfig())
    assert i is not None
    np.testing.assert_allclose(upward(planes[i], C2W[None]), [0, 0, 1, 0])
    assert floor_index(planes[[0]], C2W[None], WallConfig()) is None  # no upward plane


def _pitched(yaw_deg: float, pitch_deg: float) -> np.ndarray:
    """A level camera (x axis horizontal) turned by ``yaw_deg`` about world z, looking ``pitch_deg`` down."""
    yaw, pitch = np.deg2rad(yaw_deg), np.deg2rad(pitch_deg)
    forward = np.array([np.cos(pitch) * np.cos(yaw), np.cos(pitch) * np.sin(yaw), -np.sin(pitch)])
    x = np.array([np.sin(yaw), -np.cos(yaw), 0.0])
    c2w = np.eye(4)
    c2w[:3, :3] = np.stack([x, np.cross(forward, x), forward], 1)  # y = z cross x: down, in the image
    return c2w


def test_the_worlds_up_is_orthogonal_to_level_cameras_x_axes_whatever_their_pitch():
    assert np.allclose(_pitched(90, 0)[:3, :3], C2W[:3, :3])  # the test camera, by the same rule
    # half a walk round an object, every camera 45 degrees down: their mean -y lies atan(2 / pi) =
    # 32.5 degrees off, past the floor test's 25
    arc = np.stack([_pitched(yaw, 45) for yaw in range(0, 181, 15)])
    minus_y = -arc[:, :3, 1].mean(0)
    tilt = np.degrees(np.arccos(minus_y[2] / np.linalg.norm(minus_y)))
    assert tilt > WallConfig().max_floor_deg
    np.testing.assert_allclose(cameras_up(arc), [0, 0, 1], atol=1e-9)
    # a walk in one direction (the x axes all alike): the mean -y less its part along x
    line = np.stack([_pitched(90, 35)] * 4)
    expect = -line[0, :3, 1]
    np.testing.assert_allclose(cameras_up(line), expect / np.linalg.norm(expect), atol=1e-9)
    # the sign is the cameras' -y: the same cameras turned upside down (y and z flipped) give -z
    flipped = arc * np.array([1, -1, -1, 1])[None, None, :]
    np.testing.assert_allclose(cameras_up(flipped), [0, 0, -1], atol=1e-9)


def test_a_plain_region_resting_on_the_floor_becomes_the_wall_through_its_floor_line():
    labels = np.zeros((8, 12), np.int64)
    labels[7] = 1  # the floor's region
    on_floor = np.zeros((8, 12), bool)
    on_floor[7] = True
    taken = on_floor.copy()  # the floor cells hold plane priors already
    out = paint_walls(labels, on_floor, taken, K, C2W, FLOOR, np.eye(3), 8, WallConfig())
    # every cell of the wall's region, at the wall's depth 3 (head-on: the same for every cell)
    assert len(out.depth) == 7 * 12 and out.regions == 1
    np.testing.assert_allclose(out.depth, 3.0, rtol=1e-9)
    assert (out.region == WALL_LABEL).all() and (out.certainty == WallConfig().certainty).all()
    # a region whose bottom edge rests on no floor cell (a cupboard's front, a doorway) gets nothing
    none = paint_walls(labels, np.zeros_like(on_floor), taken, K, C2W, FLOOR, np.eye(3), 8, WallConfig())
    assert len(none.depth) == 0
    # turned 45 degrees the floor line runs along no main direction: its points spread, no wall
    turn = np.eye(4)
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    turn[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    out = paint_walls(labels, on_floor, taken, K, turn @ C2W, FLOOR, np.eye(3), 8, WallConfig())
    assert len(out.depth) == 0
    loose = WallConfig(max_spread_m=10.0)  # (it is the spread that refuses it)
    assert len(paint_walls(labels, on_floor, taken, K, turn @ C2W, FLOOR, np.eye(3), 8, loose).depth) > 0


def test_floor_cells_are_the_cells_of_plane_priors_on_the_floor():
    from sparis.priors.planes import PlanePriors
    from sparis.priors.walls import floor_cells

    # pixel (20, 60) sees the floor at z-depth 50 * 1.41 / (60 - 32) = 2.518; pixel (20, 10) the wall
    pixel = np.array([[20.0, 60.0], [20.0, 10.0]], np.float32)
    depth = np.array([50 * 1.41 / 28, 3.0], np.float32)
    pl = PlanePriors(pixel, depth, np.ones(2, np.float32), np.zeros(2, np.int64), 1)
    cells = floor_cells(pl, K, C2W, FLOOR, (64, 96), 8, WallConfig())
    assert cells.shape == (8, 12) and cells.sum() == 1 and cells[7, 2]


def _wall_over_floor(line: int) -> np.ndarray:
    """A 64 x 96 image: plain grey above pixel row ``line``, a checkered floor of the same mean below."""
    image = np.full((64, 96, 3), 0.5)
    checker = np.indices((64 - line, 96)).sum(0) % 2 == 0
    image[line:] = np.where(checker[..., None], 0.2, 0.8)
    return image


def test_the_floor_line_is_found_to_the_pixel_inside_the_cells():
    rows, cols = np.array([6, 6, 6]), np.array([0, 5, 11])
    # the floor starts at pixel row 60, inside cell row 7 (rows 56-63): the line is the edge 59.5
    np.testing.assert_allclose(floor_line_rows(_wall_over_floor(60), rows, cols, 8), 59.5)
    # ... at row 52, inside the wall's own cell row 6 (rows 48-55)
    np.testing.assert_allclose(floor_line_rows(_wall_over_floor(52), rows, cols, 8), 51.5)
    # uint8 images (0-255) give the same rows
    image = (_wall_over_floor(58) * 255).astype(np.uint8)
    np.testing.assert_allclose(floor_line_rows(image, rows, cols, 8), 57.5)
    # two cells of one flat colour show no line: the cells' edge
    np.testing.assert_allclose(floor_line_rows(np.full((64, 96, 3), 0.5), rows, cols, 8), 55.5)


def test_the_wall_stands_on_the_floor_line_the_image_shows_not_on_the_cells_edge():
    # the wall at y = 50 * 1.41 / (59.5 - 32) = 2.564 m meets the floor at the edge between pixel rows
    # 59 and 60, half-way down cell row 7, which the floor's region holds (its cell is textured)
    labels = np.zeros((8, 12), np.int64)
    labels[7] = 1
    on_floor = np.zeros((8, 12), bool)
    on_floor[7] = True
    args = (labels, on_floor, on_floor.copy(), K, C2W, FLOOR, np.eye(3), 8, WallConfig())
    np.testing.assert_allclose(paint_walls(*args).depth, 3.0, rtol=1e-9)  # the cells' edge 55.5
    out = paint_walls(*args, _wall_over_floor(60))
    assert len(out.depth) == 7 * 12
    np.testing.assert_allclose(out.depth, 50 * 1.41 / (59.5 - 32), rtol=1e-6)  # float32 depths


def _plane_priors(pixel, depth, region):
    n = len(depth)
    return PlanePriors(
        np.asarray(pixel, np.float32), np.asarray(depth, np.float32), np.ones(n, np.float32),
        np.asarray(region, np.int64), len(set(region)),
    )  # fmt: skip


def test_priors_beyond_the_floor_along_their_rays_lie_under_it():
    # pixel row 57 sees the floor at z = 1.41 * 50 / 25 = 2.82; row 20 looks above the horizon
    pixel = [[48, 57], [48, 57], [10, 57], [48, 20]]
    pl = _plane_priors(pixel, [2.82 * 1.04, 2.82 * 1.10, 3.5, 50.0], [0] * 4)
    assert below_floor(pl, K, C2W, FLOOR, 0.05).tolist() == [False, True, True, False]


def test_regions_mostly_under_the_floor_go_and_the_rest_lose_their_under_floor_priors():
    # region 1: 2 of its 3 priors under the floor (a plane tilted through it): all go; region 2: 1 of
    # 10 (10 %, under the share of 20 %): only that one goes; view 1 has nothing under the floor
    px = [[48, 57]] * 13
    z = [2.82 * 1.2] * 2 + [2.0] + [2.82 * 1.2] + [2.0] * 9
    planes = {0: _plane_priors(px, z, [1] * 3 + [2] * 10), 1: _plane_priors(px[:2], [1.0, 2.0], [5, 5])}
    Ks, c2ws = np.stack([K, K]), np.stack([C2W, C2W])
    out = drop_below_floor(planes, Ks, c2ws, FLOOR, margin=0.05, share=0.2)
    assert out[0].region.tolist() == [2] * 9 and out[0].regions == 1
    np.testing.assert_allclose(out[0].depth, 2.0)
    assert out[1] is planes[1]
