"""The floor's height field (sparis.priors.floor_surface): hand-worked fits and ray hits, and the floor's
plane priors following a floor the scene plane misses (add_scene_planes)."""

import json

import numpy as np
import pytest

from sparis.priors.floor_surface import FloorSurface, fit_floor_surface, plane_axes
from sparis.priors.planes import PlaneConfig, PlanePriors
from sparis.priors.scene_planes import (
    SCENE_LABEL,
    ScenePlaneConfig,
    add_scene_planes,
    on_surface,
    scene_plane_of,
)
from sparis.priors.walls import WALL_LABEL
from tests.priors.test_scene_planes import H, K, W, _grid, _view

UP = np.array([0.0, 0.0, 1.0, 0.0])  # the floor z = 0, up +z


def _bowl(n=4000, seed=0, curve=0.02):
    """Points on z = curve * x^2 over [-2, 2]^2."""
    xy = np.random.default_rng(seed).uniform(-2, 2, (n, 2))
    return np.c_[xy, curve * xy[:, 0] ** 2]


def test_plane_axes_are_orthonormal_and_in_the_plane():
    for n in ([0, 0, 1.0], [0, -1.0, 0], np.array([1.0, 2, 3]) / np.sqrt(14)):
        axes = plane_axes(np.asarray(n))
        np.testing.assert_allclose(axes @ axes.T, np.eye(2), atol=1e-12)
        np.testing.assert_allclose(axes @ n, 0, atol=1e-12)


def test_a_bowl_is_fitted_and_what_stands_on_it_does_not_lift_it():
    points = _bowl()
    surface = fit_floor_surface(points, UP, band_m=0.12, scale_m=0.02, above_m=0.01)
    assert surface is not None
    inner = np.abs(points[:, :2]).max(1) < 1.8  # inside the clamp (2-98 % of the fit points)
    # the clamped fit bends a little to its tails (outside the clamp it is flat, they are not)
    np.testing.assert_allclose(surface.residual(points[inner]), 0, atol=1e-3)
    # at x = 1: 0.02 x 1^2
    np.testing.assert_allclose(surface.height(np.array([[1.0, 0.5, 7.0]])), [0.02], atol=1e-3)
    # a box 4-10 cm high over a tenth of the floor (the feet of a cabinet) moves it under 5 mm
    rng = np.random.default_rng(1)
    box = np.c_[rng.uniform(0, 0.6, (400, 2)), rng.uniform(0.04, 0.10, 400)]
    box[:, 2] += 0.02 * box[:, 0] ** 2
    cluttered = fit_floor_surface(np.concatenate([points, box]), UP, band_m=0.12, scale_m=0.02, above_m=0.01)
    assert cluttered is not None
    assert np.abs(cluttered.residual(points[inner])).max() < 0.005


def test_far_from_the_band_or_too_few_points_is_no_surface():
    points = _bowl(n=150)
    assert fit_floor_surface(points, UP, band_m=0.12, scale_m=0.02, above_m=0.01) is None  # under 200
    lifted = _bowl() + np.array([0, 0, 0.5])  # nothing within 12 cm of the plane
    assert fit_floor_surface(lifted, UP, band_m=0.12, scale_m=0.02, above_m=0.01) is None


def test_the_surface_is_flat_beyond_its_points():
    surface = fit_floor_surface(_bowl(), UP, band_m=0.12, scale_m=0.02, above_m=0.01)
    assert surface is not None
    # the fit points' x spans [-2, 2]: its 98th percentile is 1.92, so past it the height holds
    far = surface.height(np.array([[1.95, 0, 0], [10.0, 0, 0], [20.0, 0, 0]]))
    np.testing.assert_allclose(far, far[0], atol=1e-12)  # no curve extrapolated past the points
    assert far[0] < 0.02 * 2.0**2  # the bowl's own 8 cm at x = 2 is not reached


def test_a_ray_meets_the_bowl_where_the_quadratic_says():
    n = UP[:3]
    axes = plane_axes(n)  # (0, 1, 0) and (-1, 0, 0): x^2 is the second coordinate's square
    np.testing.assert_allclose(axes, [[0, 1, 0], [-1, 0, 0]])
    coeffs = np.array([0, 0, 0, 0, 0, 0.02])
    surface = FloorSurface(n, 0.0, axes, np.zeros(2), 1.0, np.full(2, -9.0), np.full(2, 9.0), coeffs)
    # from (0, 0, 2) along (1, 0, -1): 2 - t = 0.02 t^2, t = (-1 + sqrt(1.16)) / 0.04 = 1.925824
    t = surface.depth(np.array([0.0, 0, 2]), np.array([[1.0, 0, -1], [0, 0, -1.0], [1.0, 0, 0], [0, 0, 1.0]]))
    np.testing.assert_allclose(t[:2], [(-1 + np.sqrt(1.16)) / 0.04, 2.0], atol=1e-5)  # 4 rounds: 3 um
    assert np.isnan(t[2]) and np.isnan(t[3])  # along the plane; away from it


def test_on_surface_moves_the_floors_priors_only():
    # OpenCV camera at the origin; the floor y = 1 (up -y), the surface 10 cm above it everywhere
    n = np.array([0.0, -1, 0])
    surface = FloorSurface(
        n, -1.0, plane_axes(n), np.zeros(2), 1.0, np.full(2, -9.0), np.full(2, 9.0),
        np.array([0.1, 0, 0, 0, 0, 0]),
    )  # fmt: skip
    h, w = H // 8, W // 8
    pixel = np.array([[48.0, 52.0], [48.0, 52.0], [48.0, 52.0], [48.0, 52.0]], np.float32)
    region = np.array(
        [SCENE_LABEL + 2, SCENE_LABEL + 3 * h * w + 5, SCENE_LABEL + 1, WALL_LABEL + 2], np.int64
    )  # floor (plane 2) painted near priors; floor by region (plane 2); plane 1; a wall
    pl = PlanePriors(pixel, np.full(4, 2.5, np.float32), np.ones(4, np.float32), region, 4)
    out = on_surface(pl, K, np.eye(4), surface, floor=2, cells=h * w)
    # the ray through row 52 (20 px under cy = 32, fy = 50) meets y = 0.9 at z = 0.9 * 50 / 20 = 2.25
    np.testing.assert_allclose(out.depth, [2.25, 2.25, 2.5, 2.5], rtol=1e-6)


@pytest.mark.parametrize("band", [None, 0.12])
def test_the_floors_plane_priors_follow_a_tilted_floor(band):
    # the floor y = 1 + 0.02 z, 1.1 degrees off the main direction (0, 1, 0) the scene planes are found
    # along: its plane priors in view 1 (0.5 m to the right) lie on it with the surface, not without
    pixels = _grid(2, 94, 40, 64, 2)
    z = 1.0 / ((pixels[:, 1] - K[1, 2]) / K[1, 1] - 0.02)
    c2w = np.stack([np.eye(4), np.eye(4)])
    c2w[1, 0, 3] = 0.5
    wall_px = _grid(4, 92, 4, 28, 3)
    wall = _view(1, wall_px, np.full(len(wall_px), 6.0))
    cfg = ScenePlaneConfig(min_points=10, min_share=0.0, max_reach_cells=2.0, floor_surface_band_m=band)
    planes, found, _, _ = add_scene_planes(
        {}, [_view(0, pixels, z), wall], np.stack([K, K]), c2w, np.array([[0, 1.0, 0], [0, 0, 1.0]]),
        (H, W), PlaneConfig(), cfg,
    )  # fmt: skip
    floor = int(np.flatnonzero(np.abs(found[:, 1]) > 0.9)[0])
    mine = planes[1].region == SCENE_LABEL + floor
    assert mine.sum() >= 20
    truth = 1.0 / ((planes[1].pixel[mine, 1] - K[1, 2]) / K[1, 1] - 0.02)
    error = np.abs(planes[1].depth[mine] / truth - 1)
    if band is None:
        assert error.max() > 0.02  # one horizontal plane cannot follow the tilt
    else:
        assert error.max() < 2e-3


def test_the_surface_survives_json():
    surface = fit_floor_surface(_bowl(), UP, band_m=0.12, scale_m=0.02, above_m=0.01)
    assert surface is not None
    again = FloorSurface.from_json(json.loads(json.dumps(surface.to_json())))
    points = _bowl(n=50, seed=3) * 3  # inside and beyond the clamp
    np.testing.assert_array_equal(again.height(points), surface.height(points))


def test_scene_plane_of_decodes_both_label_forms():
    cells = 48  # a 6 x 8 grid
    region = np.array([5, SCENE_LABEL + 2, SCENE_LABEL + 3 * cells + 5, WALL_LABEL + 2], np.int64)
    # a view's own region, plane 2 near its priors, plane 2 by colour region 5, a wall
    assert scene_plane_of(region, cells).tolist() == [-1, 2, 2, -1]


def test_a_curve_is_kept_only_where_held_out_floor_bears_it_out():
    bowl = _bowl(curve=0.02)
    bowl[:, 2] += np.random.default_rng(1).normal(0, 0.004, len(bowl))  # a real bowl, seen everywhere
    curved = fit_floor_surface(bowl, UP, band_m=0.12, scale_m=0.02, above_m=0.01, curvature_cell_m=0.5)
    assert curved is not None
    np.testing.assert_allclose(curved.height(np.array([[1.0, 0.0, 0.0]])), [0.02], atol=2e-3)
    # a flat floor tilted 1 cm per metre, its points crowded round what the cameras look at: 3,000
    # within 0.5 m of the origin, where they bend down along y (a low object's edge, 10 cm at 0.5 m),
    # and 200 spread to 3 m
    rng = np.random.default_rng(2)
    crowd = rng.uniform(-0.5, 0.5, (3000, 2))
    spread = rng.uniform(-3, 3, (200, 2))
    z = np.r_[0.01 * crowd[:, 0] - 0.4 * crowd[:, 1] ** 2, 0.01 * spread[:, 0]]
    points = np.c_[np.r_[crowd, spread], z + rng.normal(0, 0.004, len(z))]
    always = fit_floor_surface(points, UP, band_m=0.12, scale_m=0.02, above_m=0.01)
    chosen = fit_floor_surface(points, UP, band_m=0.12, scale_m=0.02, above_m=0.01, curvature_cell_m=0.5)
    assert always is not None and chosen is not None
    np.testing.assert_array_equal(chosen.coeffs[3:], 0)  # held-out blocks bear no curve out: a plane
    far = np.array([[0.0, 2.5, 0.0], [0.0, -2.5, 0.0]])  # the true floor is at 0 there
    assert (np.abs(chosen.height(far)) < 0.05).all()
    assert (always.height(far) < -0.25).all()  # the crowd's curve, carried 2 m on
