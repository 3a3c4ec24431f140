"""Scene planes (the floor, walls): found from all views' priors, painted per view; hand-worked cases.

Camera frame = world frame for view 0 (OpenCV axes: y down), so the floor 1 m below the camera is the
plane y = 1, normal (0, 1, 0); a pixel row v below the centre sees it at z = fy / (v - cy).
"""

import numpy as np

from sparis.priors.build import ViewPriors
from sparis.priors.planes import PlaneConfig, PlanePriors
from sparis.priors.scene_planes import (
    SCENE_LABEL,
    ScenePlaneConfig,
    add_scene_planes,
    colour_regions,
    find_scene_planes,
    local_normals,
    paint_regions,
    paint_scene_planes,
    plane_extents,
    visible_points,
    within_extents,
)

H, W = 64, 96
K = np.array([[50.0, 0, 48], [0, 50.0, 32], [0, 0, 1]])
FLOOR = np.array([0.0, 1.0, 0.0, 1.0])  # y = 1
CFG = ScenePlaneConfig(min_points=10, min_share=0.0, max_reach_cells=1.0)


def _floor(pixels):
    """World points, pixels and z of the floor seen by view 0 at ``pixels`` (rows below 32)."""
    pixels = np.asarray(pixels, np.float64)
    z = K[1, 1] / (pixels[:, 1] - K[1, 2])
    rays = np.c_[(pixels - K[:2, 2]) / K[[0, 1], [0, 1]], np.ones(len(pixels))]
    return rays * z[:, None], pixels, z


def _grid(x0, x1, y0, y1, step=4):
    ys, xs = np.mgrid[y0:y1:step, x0:x1:step]
    return np.stack([xs.ravel(), ys.ravel()], -1) + 0.5


def test_local_normals_of_a_plane_and_of_a_line():
    points, pixels, _ = _floor(_grid(4, 92, 40, 64))
    n = local_normals(points, pixels, 8)
    np.testing.assert_allclose(np.abs(n @ [0, 1, 0]), 1.0, atol=1e-9)
    line = np.c_[np.linspace(0, 1, 20), np.zeros(20), np.full(20, 2.0)]
    assert not local_normals(line, line[:, :2] * 50, 8).any()  # collinear: no normal


def test_planes_along_the_main_directions_and_no_band_of_wall_heights():
    rng = np.random.default_rng(0)
    floor = np.c_[rng.uniform(-2, 2, 300), np.ones(300), rng.uniform(1, 4, 300)]
    wall = np.c_[rng.uniform(-2, 2, 300), rng.uniform(-1, 1, 300), np.full(300, 4.0)]  # z = 4
    noise = rng.normal(0, 0.003, (600, 3))
    points = np.concatenate([floor, wall]) + noise
    normals = np.concatenate([np.tile([0, 1.0, 0], (300, 1)), np.tile([0, 0, 1.0], (300, 1))])
    depth = points[:, 2]
    planes = find_scene_planes(points, depth, normals, np.array([[0, 1.0, 0], [0, 0, 1.0]]), CFG)
    # one plane per direction: the wall's 300 points spread over 2 m of y, and without their local
    # normals a 2 %-of-depth band of them would pass for a horizontal plane
    assert len(planes) == 2
    np.testing.assert_allclose(planes[0, :4], [0, 1, 0, 1.0], atol=2e-3)
    np.testing.assert_allclose(planes[1, :4], [0, 0, 1, 4.0], atol=2e-3)
    assert planes[0, 4] == 300 and planes[1, 4] == 300
    # with every local normal vertical (a flat wall would have none of it), the band comes back
    fake = find_scene_planes(points, depth, np.tile([0, 1.0, 0], (600, 1)), np.array([[0, 1.0, 0]]), CFG)
    assert len(fake) > 1


def test_visible_points_keep_the_nearest_per_block():
    c2w = np.eye(4)
    ray = np.array([0.1, 0.05, 1.0])
    points = np.stack([ray * 2.0, ray * 2.05, ray * 3.0, [0, 0, -1.0], [100.0, 0, 1.0]])
    idx, px, z = visible_points(points, K, c2w, (H, W), 4, 0.05)
    # 2.0 and 2.05 (within 5 %) stay, 3.0 is hidden, behind the camera and outside the image go
    assert idx.tolist() == [0, 1]
    np.testing.assert_allclose(px, [[53.0, 34.5], [53.0, 34.5]])
    np.testing.assert_allclose(z, [2.0, 2.05])


def test_paint_gives_the_planes_depth_near_its_priors_only():
    _, pixels, z = _floor(_grid(2, 30, 42, 64, 3))  # floor priors in the left third, rows 42-63
    normals = np.tile([0, 1.0, 0], (len(z), 1))
    taken = np.zeros((H // 8, W // 8), bool)
    taken[7, 0] = True
    plane = np.array([[*FLOOR, 100]])  # (n, d, inliers)
    out = paint_scene_planes(pixels, z, normals, np.ones(len(z)), K, np.eye(4), plane, (H, W), 8, CFG, taken)
    assert len(out.depth) and (out.region == SCENE_LABEL).all()
    cells = {(int(x // 8), int(y // 8)) for x, y in out.pixel}
    # priors at x 2.5-29.5, y 42.5-63.5; the reach is one cell (8 px): columns 0-4 (centre 35.5 is 6 px
    # from x = 29.5), rows 4-7 (centre 35.5 is 7 px from y = 42.5). Row 4's rays graze the floor
    # (|cos| < 0.2), as do row 5's in columns 0-2 (column 2: 0.23 / 1.174 = 0.196); row 3 and above
    # look over the horizon; the taken cell keeps what it has.
    expected = {(3, 5), (4, 5)} | {(c, r) for c in range(5) for r in (6, 7)}
    assert cells == expected - {(0, 7)}
    np.testing.assert_allclose(out.depth, K[1, 1] / (out.pixel[:, 1] - K[1, 2]), rtol=1e-6)
    np.testing.assert_allclose(out.certainty, CFG.certainty)  # 0.5 x the priors' median 1


def _view(v, pixels, z):
    n = len(z)
    f = np.float32
    return ViewPriors(
        v, 1 - v, True, 0.0, pixels.astype(f), pixels.astype(f), z.astype(f), z.astype(f),
        np.ones(n, f), np.ones(n, f), np.full(n, 10.0, f),
    )  # fmt: skip


def test_a_floor_seen_by_one_views_priors_is_painted_in_another():
    # view 0 has floor priors; view 1 (0.5 m to the right) has priors only on a wall at z = 6, so its
    # floor cells rest on view 0's priors seen from view 1
    points, pixels, z = _floor(_grid(4, 92, 40, 64, 3))
    c2w = np.stack([np.eye(4), np.eye(4)])
    c2w[1, 0, 3] = 0.5
    wall_px = _grid(4, 92, 4, 28, 3)
    wall = _view(1, wall_px, np.full(len(wall_px), 6.0))
    cfg = ScenePlaneConfig(min_points=10, min_share=0.0, max_reach_cells=2.0)
    planes, found, floor, surface = add_scene_planes(
        {}, [_view(0, pixels, z), wall], np.stack([K, K]), c2w, np.array([[0, 1.0, 0], [0, 0, 1.0]]),
        (H, W), PlaneConfig(), cfg,
    )  # fmt: skip
    assert {tuple(np.round(f[:4], 6)) for f in found} == {(0, 1, 0, 1), (0, 0, 1, 6)}
    # the floor y = 1 with its normal up (OpenCV axes: up is -y), as the priors summary records it
    np.testing.assert_allclose(floor, [0, -1, 0, -1], atol=1e-6)
    # the floor's height field over a flat floor is the plane itself
    assert surface is not None and np.abs(surface.height(points)).max() < 1e-6  # float32 depths
    floor_label = SCENE_LABEL + int(np.flatnonzero(np.isclose(found[:, 3], 1.0))[0])
    mine = planes[1].region == floor_label
    assert mine.sum() >= 20
    # the floor in view 1's frame is y = 1 as well (a sideways shift): z = fy / (v - cy)
    np.testing.assert_allclose(
        planes[1].depth[mine], K[1, 1] / (planes[1].pixel[mine, 1] - K[1, 2]), rtol=1e-5
    )


def test_a_plain_region_takes_the_plane_of_the_priors_on_and_around_it():
    # a grey wall at z = 4 (normal (0, 0, 1) facing away: the camera looks along +z) with a picture in
    # cells (1-2, 1-2) that holds all the priors; the wall's region touches them only at its edges
    image = np.full((H, W, 3), 0.5, np.float32)
    image[8:24, 8:24] = [0.9, 0.1, 0.1]
    labels = colour_regions(image, 8, 0.03, 4)
    wall_label = labels[0, 0]
    assert wall_label >= 0 and labels[1, 1] != wall_label
    pixels = _grid(9, 23, 9, 23, 3)
    z = np.full(len(pixels), 4.0)
    normals = np.tile([0, 0, 1.0], (len(z), 1))
    plane = np.array([[0, 0, 1.0, 4.0, 100]])
    cfg = ScenePlaneConfig(region_min_priors=4)
    taken = np.zeros((H // 8, W // 8), bool)
    out = paint_regions(pixels, z, normals, np.ones(len(z)), K, np.eye(4), plane, labels, 8, cfg, taken)
    cells = {(int(y // 8), int(x // 8)) for x, y in out.pixel}
    # every wall cell; the picture's own region (4 cells, at min_cells) too: its priors lie on the wall
    assert cells == {(r, c) for r in range(H // 8) for c in range(W // 8)}
    np.testing.assert_allclose(out.depth, 4.0, rtol=1e-6)
    assert len(np.unique(out.region)) == 2 and (out.region > SCENE_LABEL).all()
    # the same priors 30 cm in front of the plane: no region takes it
    off = paint_regions(pixels, z - 0.3, normals, np.ones(len(z)), K, np.eye(4), plane, labels, 8, cfg, taken)
    assert len(off.depth) == 0
    # a region mostly painted already is left as it is
    taken[:, :] = True
    assert (
        len(
            paint_regions(
                pixels, z, normals, np.ones(len(z)), K, np.eye(4), plane, labels, 8, cfg, taken
            ).depth
        )
        == 0
    )


def test_a_plane_paints_only_inside_the_extent_of_its_priors():
    # floor priors (y = 1) at z = 3 with x evenly 0-2 m: their 1-99 % range 0.02-1.98 grown by 5 cm
    x = np.linspace(0.0, 2.0, 101)
    points = np.c_[x, np.ones_like(x), np.full_like(x, 3.0)]
    normals = np.tile([0, 1.0, 0], (len(x), 1))
    cfg = ScenePlaneConfig(extent_margin_m=0.05)
    box = plane_extents(
        points, np.full(len(x), 3.0), normals, np.array([[0, 1.0, 0, 1.0, 101]]), np.eye(3), cfg
    )
    np.testing.assert_allclose(box[0], [[-0.03, 0.95, 2.95], [2.03, 1.05, 3.05]], atol=1e-9)
    # painted at x = 1 (a cell of the plane), 2.2 (past the priors: a floor carried behind a wall) and
    # 1.5 (a whole region's paint, labelled SCENE_LABEL + (p + 1) * cells + region)
    wx = np.array([1.0, 2.2, 1.5])
    pixel = np.c_[K[0, 0] * wx / 3 + K[0, 2], np.full(3, K[1, 1] / 3 + K[1, 2])]
    cells = 96
    region = SCENE_LABEL + np.array([0, 0, cells + 5])
    pl = PlanePriors(pixel.astype(np.float32), np.full(3, 3.0, np.float32), np.ones(3, np.float32), region, 2)
    assert within_extents(pl, K, np.eye(4), box, np.eye(3), cells).tolist() == [True, False, True]
