"""Plain floor regions painted onto the floor plane (sparis.priors.scene_planes), by hand.

As in test_scene_planes: view 0's camera frame is the world (OpenCV axes: y down), the floor is the
plane y = 1 (1 m below the camera), f = 50 px, principal point (48, 32), so pixel row v sees the floor
at z = 50 / (v - 32); 8-pixel cells on a 64 x 96 image (8 x 12 cells).
"""

import numpy as np

from sparis.priors.build import ViewPriors
from sparis.priors.planes import PlaneConfig
from sparis.priors.scene_planes import (
    SCENE_LABEL,
    ScenePlaneConfig,
    add_scene_planes,
    floor_by_height,
    nearest_depth,
    not_hidden,
    paint_floor_regions,
    region_cores,
)
from sparis.priors.walls import WallConfig, floor_index

H, W = 64, 96
K = np.array([[50.0, 0, 48], [0, 50.0, 32], [0, 0, 1]])
PLANES = np.array([[0, 0, 1.0, 4.0, 50], [0, 1.0, 0, 1.0, 80]])  # a wall z = 4, the floor y = 1


def _floor_z(pixel):
    return K[1, 1] / (np.asarray(pixel)[:, 1] - K[1, 2])


def _labels():
    """Cell rows 0-4: a wall region (0); rows 5-7: the floor region (1)."""
    labels = np.zeros((8, 12), np.int64)
    labels[5:] = 1
    return labels


def test_region_cores_keep_cells_whose_neighbours_share_their_label():
    labels = _labels()
    labels[0, 0] = -1
    core = region_cores(labels, 1)
    # the floor's core: row 6 without its end columns (row 7 touches the image edge, row 5 the wall)
    assert np.argwhere(core == 1).tolist() == [[6, c] for c in range(1, 11)]
    # the wall's: rows 1-3, but not next to the unlabelled cell (0, 0)
    expect = {(r, c) for r in range(1, 4) for c in range(1, 11)} - {(1, 1)}
    assert {tuple(x) for x in np.argwhere(core == 0)} == expect
    assert (region_cores(labels, 0) == labels).all()


def test_nearest_depth_per_cell_and_its_neighbours():
    # points at z 2 and 3 at pixel (20, 12) in cell (1, 2), z 5 at (84, 52) in cell (6, 10), one behind
    pts = np.array([[-1.12, -0.8, 2.0], [-1.68, -1.2, 3.0], [3.6, 2.0, 5.0], [0.0, 0.0, -1.0]])
    near = nearest_depth(pts, K, np.eye(4), (H, W), 8, 0)
    assert near[1, 2] == 2.0 and near[6, 10] == 5.0
    assert np.isinf(near).sum() == near.size - 2
    grown = nearest_depth(pts, K, np.eye(4), (H, W), 8, 1)
    assert (grown[0:3, 1:4] == 2.0).all() and grown[7, 11] == 5.0 and np.isinf(grown[4, 6])


def test_points_behind_a_nearer_surface_are_hidden():
    # a painted face at z = 1.5 over cells (4-5, 4-6); points behind it hidden, beside or in front not
    rows, cols = np.mgrid[4:6, 4:7]
    px = np.c_[cols.ravel() * 8 + 3.5, rows.ravel() * 8 + 3.5]
    rays = np.c_[(px - K[:2, 2]) / 50.0, np.ones(len(px))]
    face = rays * 1.5
    pixel = np.array([[44.0, 36.0], [44.0, 36.0], [44.0, 36.0], [90.0, 60.0]])
    depth = np.array([3.0, 1.55, 1.0, 3.0])
    shown = not_hidden(pixel, depth, face, K, np.eye(4), (H, W), 8, 0.05)
    assert shown.tolist() == [False, True, True, True]


def _steep_floor_cells(cfg):
    """The floor region's cells whose centre ray meets the floor at |cos| >= min_cos (row 5's outer
    columns graze it: the ray through (4, 44) has cos 0.24 / 1.35 = 0.18)."""
    out = set()
    for r in range(5, 8):
        for c in range(12):
            ray = np.array([(c * 8 + 3.5 - 48) / 50, (r * 8 + 3.5 - 32) / 50, 1.0])
            if ray[1] / np.linalg.norm(ray) >= cfg.min_cos:
                out.add((r, c))
    return out


def _floor_points(step=2.0):
    """Floor prior pixels over the floor region's core row (cell row 6: pixel rows 48-55)."""
    ys, xs = np.mgrid[49:55:step, 10:86:step]
    px = np.stack([xs.ravel(), ys.ravel()], -1) + 0.25
    return px, _floor_z(px)


def test_a_floor_region_takes_the_floor_from_the_priors_inside_it():
    labels, cfg = _labels(), ScenePlaneConfig(floor_core_cells=1)
    px, z = _floor_points()
    # the silhouettes of what stands on the floor: many nearer priors in its edge cells (row 5)
    ys, xs = np.mgrid[41:47, 2:94]
    edge = np.stack([xs.ravel(), ys.ravel()], -1) + 0.5
    pixel, depth = np.concatenate([px, edge]), np.concatenate([z, np.full(len(edge), 1.2)])
    taken = np.zeros((8, 12), bool)
    out = paint_floor_regions(
        pixel, depth, np.ones(len(depth)), K, np.eye(4), PLANES, 1, labels, 8, cfg, taken
    )
    # every floor cell whose ray does not graze the floor, at the floor's depth; the wall region
    # (above the horizon: no floor in front) none
    assert {(int(y // 8), int(x // 8)) for x, y in out.pixel} == _steep_floor_cells(cfg)
    np.testing.assert_allclose(out.depth, _floor_z(out.pixel), rtol=1e-5)
    assert (out.region == SCENE_LABEL + 2 * 96 + 1).all()
    # the same priors 30 cm above the floor (a table top): not the floor
    lifted = z * (1 - 0.3) / 1.0  # the ray to y = 0.7
    off = np.concatenate([lifted, np.full(len(edge), 1.2)])
    assert not len(
        paint_floor_regions(
            pixel, off, np.ones(len(off)), K, np.eye(4), PLANES, 1, labels, 8, cfg, taken
        ).depth
    )
    # fewer inner priors than floor_min_priors, or a region mostly painted already: left alone
    few = paint_floor_regions(px[:5], z[:5], np.ones(5), K, np.eye(4), PLANES, 1, labels, 8, cfg, taken)
    assert not len(few.depth)
    taken[5:7] = True
    assert not len(
        paint_floor_regions(px, z, np.ones(len(z)), K, np.eye(4), PLANES, 1, labels, 8, cfg, taken).depth
    )


def test_floor_votes_allow_for_the_depth_error_of_real_priors():
    labels, taken = _labels(), np.zeros((8, 12), bool)
    px, z = _floor_points()  # 2.3-2.9 m deep, the camera 1 m over the floor
    # real priors scatter about the floor: every other one 7 % nearer, the rest 7 % farther, so 7 cm
    # under or over it: more than 2 % of their depth (4.6-5.8 cm), within 4 % (9-12 cm)
    noisy = z * np.where(np.arange(len(z)) % 2, 1.07, 0.93)
    ones = np.ones(len(z))
    tight = ScenePlaneConfig(floor_core_cells=1, floor_inlier_rel=0.02)
    before = paint_floor_regions(px, noisy, ones, K, np.eye(4), PLANES, 1, labels, 8, tight, taken)
    assert not len(before.depth)
    cfg = ScenePlaneConfig(floor_core_cells=1)
    assert cfg.floor_inlier_rel == 0.04
    out = paint_floor_regions(px, noisy, ones, K, np.eye(4), PLANES, 1, labels, 8, cfg, taken)
    assert {(int(y // 8), int(x // 8)) for x, y in out.pixel} == _steep_floor_cells(cfg)
    np.testing.assert_allclose(out.depth, _floor_z(out.pixel), rtol=1e-5)  # the floor's depth, not theirs
    # a box 20 cm high is still no floor: its top lies 20 cm over it, 8-10 % of its 1.8-2.3 m depth
    box = z * 0.8
    assert not len(paint_floor_regions(px, box, ones, K, np.eye(4), PLANES, 1, labels, 8, cfg, taken).depth)


def test_the_floor_index_names_the_floor_among_the_planes():
    c2w = np.eye(4)[None]  # y down: the floor y = 1 lies below the camera, the wall is not upward
    assert floor_index(PLANES, c2w, WallConfig()) == 1
    assert floor_index(PLANES[:1], c2w, WallConfig()) is None


def _cabinet_points():
    """A 2 x 2 m floor y = 1 seen as 400 points, a cabinet top y = 0.45 as 300 (up is -y)."""
    rng = np.random.default_rng(0)
    floor = np.c_[rng.uniform(-1, 1, 400), np.ones(400), rng.uniform(1, 3, 400)]
    top = np.c_[rng.uniform(-0.3, 0.3, 300), np.full(300, 0.45), rng.uniform(1.7, 2.3, 300)]
    return np.concatenate([floor, top])


def test_a_cabinet_top_with_the_floors_priors_under_it_is_not_the_floor():
    # step 1 found only the top y = 0.45 (55 cm above the floor, 55 cm below the camera)
    top = np.array([[0, 1.0, 0, 0.45, 300]])
    points, c2w = _cabinet_points(), np.eye(4)[None]
    assert floor_index(top, c2w, WallConfig()) == 0  # without the points: taken for the floor
    assert floor_index(top, c2w, WallConfig(), points) is None  # 57 % of the priors lie under it
    assert floor_index(top, c2w, WallConfig(max_below_share=0.6), points) == 0
    both = np.array([[0, 1.0, 0, 0.45, 300], [0, 1.0, 0, 1.0, 200]])  # the top has more inliers
    assert floor_index(both, c2w, WallConfig(), points) == 1


def test_the_floor_by_height_alone_is_the_lowest_dense_plane():
    points = _cabinet_points()
    depth = points[:, 2]
    directions = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    c2w, cfg = np.eye(4)[None], ScenePlaneConfig()
    row = floor_by_height(points, depth, directions, c2w, cfg, WallConfig())
    # the main direction nearest the cameras' up (-y), the offset of y = 1 along it, every floor point
    np.testing.assert_allclose(row, [0, -1, 0, -1, 400])
    # noise under the floor: fewer than need (60) per window, more than max_below_share in all: the
    # floor is the lowest dense peak the share allows, and the peak below it is not
    rng = np.random.default_rng(1)
    low = np.c_[rng.uniform(-1, 1, 100), rng.uniform(1.3, 2.3, 100), rng.uniform(1, 3, 100)]
    noisy = np.concatenate([points, low])
    assert floor_by_height(noisy, noisy[:, 2], directions, c2w, cfg, WallConfig()) is None
    loose = WallConfig(max_below_share=0.2)
    np.testing.assert_allclose(floor_by_height(noisy, noisy[:, 2], directions, c2w, cfg, loose)[3], -1)
    # a camera within min_height_m of the plane: no floor; no upward main direction: none
    raised = np.eye(4)[None].copy()
    raised[0, 1, 3] = 0.9
    assert floor_by_height(points, depth, directions, raised, cfg, WallConfig()) is None
    assert floor_by_height(points, depth, directions[[0, 2]], c2w, cfg, WallConfig()) is None


def _view(v, pixels, z):
    n, f = len(z), np.float32
    return ViewPriors(
        v, 1 - v, True, 0.0, pixels.astype(f), pixels.astype(f), z.astype(f), z.astype(f),
        np.ones(n, f), np.ones(n, f), np.full(n, 10.0, f),
    )  # fmt: skip


def _floor_pass(cfg):
    """View 1 sees a wall (cell rows 0-4, z = 4) and a plain floor (rows 5-7) with floor priors only in
    its middle row and the nearer priors of a clutter of objects along its top edge: the plane priors
    of ``add_scene_planes`` without and with the floor pass, the scene planes, and the floor's cells."""
    image = np.zeros((H, W, 3), np.float32)
    image[:40] = [0.8, 0.7, 0.6]
    image[40:] = [0.4, 0.4, 0.4]
    wy, wx = np.mgrid[2:38:3, 2:94:3]
    wall_px = np.stack([wx.ravel(), wy.ravel()], -1) + 0.5
    px, z = _floor_points()
    rng = np.random.default_rng(0)
    ys, xs = np.mgrid[41:47, 2:94]
    edge = np.stack([xs.ravel(), ys.ravel()], -1) + 0.5
    edge_z = rng.uniform(0.8, 1.5, len(edge))
    pixels = np.concatenate([wall_px, px, edge])
    depth = np.concatenate([np.full(len(wall_px), 4.0), z, edge_z])
    priors = [_view(1, pixels, depth)]
    c2w = np.stack([np.eye(4), np.eye(4)])
    args = (priors, np.stack([K, K]), c2w, np.array([[0, 1.0, 0], [0, 0, 1.0]]), (H, W), PlaneConfig())
    without, _, _, _ = add_scene_planes(
        {}, *args, ScenePlaneConfig(**{**cfg.__dict__, "floor_core_cells": None}), {1: image}
    )
    with_floor, found, _, _ = add_scene_planes({}, *args, cfg, {1: image})

    def floor_cells(planes):
        pl = planes.get(1)
        if pl is None:
            return set()
        on = np.abs(pl.depth - _floor_z(pl.pixel)) < 1e-3 * pl.depth
        return {(int(y // 8), int(x // 8)) for x, y in pl.pixel[on]}

    return floor_cells(without), floor_cells(with_floor), found


FLOOR_PASS = ScenePlaneConfig(
    min_points=10, min_share=0.0, max_reach_cells=0.05, region_min_cells=10, walls=None, floor_core_cells=1
)


def test_the_floor_pass_paints_a_plain_floor_its_edges_outvote():
    # paint_regions counts the edge too and finds no plane, the floor pass counts the inner priors only
    without, with_floor, found = _floor_pass(FLOOR_PASS)
    assert any(np.allclose(f[:4], [0, 1, 0, 1], atol=1e-3) for f in found)
    assert len(without) < 5
    assert with_floor == _steep_floor_cells(FLOOR_PASS)


def test_the_floor_pass_paints_past_the_extent_of_the_floors_priors_unless_told_not_to():
    # the floor's priors lie in cell row 6 only (z 2.25-2.9 m): inside their extent (grown 5 cm) the
    # pass paints that row alone; the floor lies beneath everything, so by default it paints the
    # whole floor region (on the TUM cabinet the priors hold the floor near the cabinet only)
    inside = ScenePlaneConfig(**{**FLOOR_PASS.__dict__, "floor_inside_extent": True})
    _, clipped, _ = _floor_pass(inside)
    assert clipped == {(r, c) for r, c in _steep_floor_cells(inside) if r == 6}
    _, anywhere, _ = _floor_pass(FLOOR_PASS)
    assert FLOOR_PASS.extent_margin_m == 0.05 and not FLOOR_PASS.floor_inside_extent
    assert anywhere == _steep_floor_cells(FLOOR_PASS) and len(anywhere) > len(clipped)


def test_the_floor_other_views_painted_votes_once_a_cell_where_this_view_sees_it_first():
    from sparis.priors.scene_planes import _with_carried

    # floor points (y = 1) at four pixels: two in cell (6, 2), one in (6, 7), one in (5, 10) with a
    # prior of some view in front of it at half its depth
    px = np.array([[20.5, 52.5], [21.5, 53.5], [60.5, 52.5], [84.5, 44.5]])
    z = _floor_z(px)
    world = np.c_[(px - K[:2, 2]) / K[0, 0] * z[:, None], z]
    assert np.allclose(world[:, 1], 1.0)
    carried = (np.array([0.3, 0.3, 0.4, 0.5], np.float32), world)
    in_front = world[3:] * 0.5
    own = (np.array([[48.5, 60.5]]), np.array([1.8]), np.array([0.9]))
    pixel, depth, cert = _with_carried(
        own, carried, in_front, np.zeros((0, 3)), K, np.eye(4), (H, W), 8, FLOOR_PASS
    )
    assert len(depth) == 3  # the view's own vote, then one for cell (6, 2) and one for (6, 7)
    np.testing.assert_allclose(pixel[0], [48.5, 60.5])
    assert {(int(y // 8), int(x // 8)) for x, y in pixel[1:]} == {(6, 2), (6, 7)}
    np.testing.assert_allclose(depth[1:], _floor_z(pixel[1:]), rtol=1e-6)
    np.testing.assert_allclose(sorted(cert.tolist()), [0.3, 0.4, 0.9], rtol=1e-6)  # the carried ones'
    assert cert[0] == 0.9
    # a plane prior of any view in front hides the floor too
    hider = world[2:3] * 0.5
    _, depth, _ = _with_carried(own, carried, in_front, hider, K, np.eye(4), (H, W), 8, FLOOR_PASS)
    assert len(depth) == 2
