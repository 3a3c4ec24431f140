"""Plane-sweep stereo (sparis.priors.mvs): the pieces by hand, then a textured plane seen by three cameras."""

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from sparis.priors.mvs import (
    DepthMap,
    MVSConfig,
    StereoPriors,
    _box,
    choose_sources,
    consistent_count,
    depth_range,
    downscale,
    frustum_points,
    full_pixels,
    inverse_depths,
    plane_sweep,
    stereo_depths,
    sweep_ncc,
    warp_grid,
)

F64 = torch.float64


def K_of(f: float, cx: float, cy: float) -> np.ndarray:
    return np.array([[f, 0, cx], [0, f, cy], [0, 0, 1]], np.float64)


def at(x: float, y: float = 0.0, z: float = 0.0) -> np.ndarray:
    """A camera looking down +z (OpenCV axes, world aligned) with its centre at ``(x, y, z)``."""
    c2w = np.eye(4)
    c2w[:3, 3] = (x, y, z)
    return c2w


def test_downscale_keeps_the_principal_point_and_maps_pixels_back():
    K = K_of(100.0, 31.5, 23.5)  # the centre of a 64 x 48 image
    Ks, small = downscale(K, np.zeros((48, 64, 3), np.float32), 2)
    assert small.shape == (24, 32, 3)
    # f halves; the centre pixel of the input is the centre of the half image: (31.5 + 0.5) / 2 - 0.5
    np.testing.assert_allclose(Ks, K_of(50.0, 15.5, 11.5))
    np.testing.assert_allclose(
        full_pixels(np.array([[15.5, 11.5], [0.0, 0.0]]), 2), [[31.5, 23.5], [0.5, 0.5]]
    )


def test_box_means_count_only_the_pixels_inside():
    x = torch.arange(9, dtype=F64).reshape(1, 1, 3, 3)
    got = _box(x, 3)
    assert got[0, 0, 1, 1] == pytest.approx(4.0)  # the whole image
    assert got[0, 0, 0, 0] == pytest.approx((0 + 1 + 3 + 4) / 4)  # a corner: four pixels inside
    x = torch.rand(2, 5, 17, 23, dtype=F64)
    ref = F.avg_pool2d(x.reshape(10, 1, 17, 23), 7, stride=1, padding=3, count_include_pad=False)
    torch.testing.assert_close(_box(x, 7), ref.reshape(2, 5, 17, 23))


def test_warp_grid_is_the_disparity_of_a_sideways_camera():
    # the source 0.5 m to the right: a point 2 m down the reference axis lands at u = 10 - 100 * 0.5 / 2
    K = torch.as_tensor(K_of(100.0, 10.0, 10.0))
    uv, z = warp_grid(
        K, torch.as_tensor(at(0)), K, torch.as_tensor(at(0.5)), torch.tensor([2.0, 4.0], dtype=F64), (21, 21)
    )
    assert uv[0, 10, 10].tolist() == pytest.approx([-15.0, 10.0])
    assert uv[1, 10, 10].tolist() == pytest.approx([-2.5, 10.0])
    # every pixel of a fronto-parallel plane shifts alike, and keeps its depth
    assert (uv[0, ..., 0] - torch.arange(21, dtype=F64)).sub(-25.0).abs().max() < 1e-9
    assert torch.allclose(z, torch.tensor([2.0, 4.0], dtype=F64)[:, None, None].expand(2, 21, 21))
    # a source behind the plane sees it behind itself
    _, z_behind = warp_grid(
        K, torch.as_tensor(at(0)), K, torch.as_tensor(at(0, 0, 3.0)), torch.tensor([2.0], dtype=F64), (5, 5)
    )
    assert (z_behind < 0).all()


def texture(h: int, w: int, seed: int = 0) -> np.ndarray:
    """A smooth random grey texture in [0, 1]."""
    rng = np.random.default_rng(seed)
    t = torch.as_tensor(rng.random((1, 1, h, w)))
    t = F.avg_pool2d(t, 3, stride=1, padding=1, count_include_pad=False)[0, 0].numpy()
    return (t - t.min()) / (t.max() - t.min())


def test_sweep_ncc_peaks_at_the_true_disparity_whatever_the_exposure():
    ref = texture(30, 60)
    # the source sees the plane shifted 5 px to the left (disparity f b / z = 100 * 0.1 / 2), darker
    src = 0.4 * np.roll(ref, -5, axis=1) + 0.1
    K = torch.as_tensor(K_of(100.0, 30.0, 15.0))
    depths = torch.tensor([1.0, 2.0, 4.0], dtype=F64)
    uv, z = warp_grid(K, torch.as_tensor(at(0)), K, torch.as_tensor(at(0.1)), depths, (30, 60))
    ncc = sweep_ncc(torch.as_tensor(ref).float(), torch.as_tensor(src).float(), uv.float(), z.float(), 5)
    inner = ncc[:, 5:-5, 12:-12]
    assert (inner[1] > 0.999).all()  # an affine change of grey levels does not move NCC
    assert inner[0].mean() < 0.5 and inner[2].mean() < 0.5
    # windows that leave the source get -1: at depth 1 the disparity is 10 px, so the first columns
    assert (ncc[0, :, :2] == -1).all()


def _plane_views(z: float = 2.0, f: float = 100.0, b: float = 0.1, size: tuple[int, int] = (40, 64)):
    """Three cameras 0, +b, -b along x facing a textured fronto-parallel plane at depth ``z``: each image
    is the plane's texture shifted by its disparity ``f * b / z`` (an integer here)."""
    h, w = size
    d = round(f * b / z)
    tex = texture(h, w + 4 * d, seed=3)
    images = {0: tex[:, 2 * d : 2 * d + w], 1: tex[:, 3 * d : 3 * d + w], 2: tex[:, d : d + w]}
    K = K_of(f, (w - 1) / 2, (h - 1) / 2)
    return images, K, {0: at(0), 1: at(b), 2: at(-b)}


def test_plane_sweep_finds_a_textured_plane_to_a_fraction_of_a_step():
    images, K, c2w = _plane_views()
    config = MVSConfig(depths=48, window=5, consistent=1)
    depth, ncc = plane_sweep(
        images[0], [images[1], images[2]], K, c2w[0], [K, K], [c2w[1], c2w[2]], (1.0, 4.0), config
    )
    kept = depth > 0
    assert kept[6:-6, 12:-12].mean() > 0.95  # the plane's inside, away from where sources stop seeing it
    assert np.median(np.abs(depth[kept] - 2.0)) < 0.01 and (ncc[kept] >= config.min_ncc).all()
    # a flat image has no texture to match: nothing is kept
    flat = np.full_like(images[0], 0.5)
    none, _ = plane_sweep(flat, [flat, flat], K, c2w[0], [K, K], [c2w[1], c2w[2]], (1.0, 4.0), config)
    assert not none.any()


def test_depths_are_kept_only_where_their_sources_agree():
    K = K_of(100.0, 31.5, 19.5)
    cams = {0: at(0), 1: at(0.1)}
    flat = np.full((40, 64), 2.0, np.float32)
    maps = {0: DepthMap(flat, flat * 0 + 1, [1], 1), 1: DepthMap(flat, flat * 0 + 1, [0], 1)}
    agree = consistent_count(0, maps, {0: K, 1: K}, cams, MVSConfig())
    # the plane at 2 m is seen by both where the source's view covers it (its left 5 columns it does not)
    assert (agree[:, 5:] == 1).all() and (agree[:, :5] == 0).all()
    maps[1] = DepthMap(flat * 1.05, flat * 0 + 1, [0], 1)  # 5 % off: beyond the 1 % tolerance
    assert not consistent_count(0, maps, {0: K, 1: K}, cams, MVSConfig()).any()


def test_sources_are_the_best_seeing_views_within_the_angle_range():
    centres = np.array([[0.0, 0, 0], [0.01, 0, 0], [0.5, 0, 0], [1.0, 0, 0], [-0.5, 0, 0], [5.0, 0, 0]])
    points = np.array([[0.0, 0, 2.0]])
    visible = np.array([0.0, 1.0, 0.9, 0.8, 0.7, 0.95])
    # view 1: 0.3 degrees (too close); 5: 68 degrees (too wide); 2 and 4: 14 degrees; 3: 26.6 degrees
    assert choose_sources(0, points, centres, visible, MVSConfig(sources=4)) == [2, 3, 4]
    assert choose_sources(0, points, centres, visible, MVSConfig(sources=1)) == [2]


def test_depth_range_and_hypotheses():
    near, far = depth_range(np.linspace(1.0, 3.0, 101), 0.25, (0.3, 10.0))
    assert near == pytest.approx(1.04 * 0.75) and far == pytest.approx(2.96 * 1.25)
    assert depth_range(np.ones(5), 0.25, (0.3, 10.0)) == (0.3, 10.0)  # too few priors
    d = inverse_depths(1.0, 4.0, 4)
    np.testing.assert_allclose(1 / d, [1.0, 0.75, 0.5, 0.25])


def test_stereo_depths_of_three_views_and_their_priors():
    images, K, c2w = _plane_views()
    rgb = {v: np.repeat(im[..., None], 3, -1).astype(np.float32) for v, im in images.items()}
    Ks, poses = np.stack([K] * 3), np.stack([c2w[v] for v in range(3)])
    # each view's "priors": a few points on the plane, which set its depth range and its sources
    pts = np.array([[x, y, 2.0] for x in (-0.3, 0.0, 0.3) for y in (-0.2, 0.0, 0.2)] * 2)
    seen = {v: (pts, pts[:, 2]) for v in range(3)}
    config = MVSConfig(depths=48, window=5, min_angle_deg=1.0)
    maps = stereo_depths(rgb, Ks, poses, seen, config)
    assert set(maps) == {0, 1, 2} and sorted(maps[0].sources) == [1, 2]
    priors = StereoPriors.from_map(maps[0])
    assert len(priors.depth) > 0.5 * images[0].size  # the middle view: both sources agree
    assert np.median(np.abs(priors.depth - 2.0)) < 0.01
    v, u = np.nonzero(maps[0].depth > 0)
    np.testing.assert_array_equal(priors.pixel, np.stack([u, v], -1).astype(np.float32))  # scale 1
    assert StereoPriors.empty().pixel.shape == (0, 2)


def test_frustum_points_are_cell_centres_lifted_to_the_depth():
    # a 40 x 20 image in 2 x 2 cells: centres (9.5, 4.5), (29.5, 4.5), (9.5, 14.5), (29.5, 14.5);
    # f = 10, principal point (19.5, 9.5), camera at x = 1: at z = 2 the first is x = 1 + 2 * -10 / 10
    pts = frustum_points(K_of(10.0, 19.5, 9.5), at(1.0), (20, 40), 2.0, grid=2)
    np.testing.assert_allclose(pts, [[-1.0, -1.0, 2.0], [3.0, -1.0, 2.0], [-1.0, 1.0, 2.0], [3.0, 1.0, 2.0]])


def test_a_view_without_priors_still_gets_sources_and_depths():
    # a plain wall gives a view few or no matches: its sources are chosen by its frustum at the scene's
    # median prior depth, and it sweeps the scene's range (the bug: no points, no sources, no depths)
    images, K, c2w = _plane_views()
    rgb = {v: np.repeat(im[..., None], 3, -1).astype(np.float32) for v, im in images.items()}
    Ks, poses = np.stack([K] * 3), np.stack([c2w[v] for v in range(3)])
    pts = np.array([[x, y, 2.0] for x in np.linspace(-0.3, 0.3, 6) for y in np.linspace(-0.2, 0.2, 6)])
    seen = {1: (pts, pts[:, 2]), 2: (pts, pts[:, 2])}
    maps = stereo_depths(rgb, Ks, poses, seen, MVSConfig(depths=48, window=5, min_angle_deg=1.0))
    assert sorted(maps[0].sources) == [1, 2]
    kept = maps[0].depth > 0
    assert kept.mean() > 0.5 and np.median(np.abs(maps[0].depth[kept] - 2.0)) < 0.01


def test_stereo_depths_join_the_plane_fits_after_a_views_own_priors():
    from sparis.pipeline.priors import with_stereo
    from sparis.priors.build import ViewPriors
    from sparis.priors.planes import PlanePriors

    one = np.ones(2, np.float32)
    own = ViewPriors(
        0, 1, True, 0.1, np.zeros((2, 2), np.float32), np.zeros((2, 2), np.float32), one, one, one, one, one
    )
    st = StereoPriors(
        np.arange(10, dtype=np.float32).reshape(5, 2),
        np.full(5, 3.0, np.float32),
        np.full(5, 0.7, np.float32),
    )
    (got,) = with_stereo([own], {0: st}, 2)
    # the view's own 2 rows first, then stereo rows 0, 2, 4: pixel, depth and certainty appended
    np.testing.assert_array_equal(got.pixel[2:], st.pixel[::2])
    np.testing.assert_array_equal(got.depth, [1, 1, 3, 3, 3])
    np.testing.assert_array_equal(got.certainty, np.array([1, 1, 0.7, 0.7, 0.7], np.float32))
    assert all(len(getattr(got, n)) == 5 for n in ("pixel_src", "depth_src", "weight", "angle_deg"))
    assert with_stereo([own], {}, 2)[0] is own
    # off-plane indices of the appended rows name no triangulated prior: only those below 2 stay
    plane = PlanePriors.empty()
    plane.off_plane, plane.off_region = np.array([0, 3, 1, 4]), np.array([5, 6, 7, 8])
    kept = plane.off_plane_below(2)
    np.testing.assert_array_equal(kept.off_plane, [0, 1])
    np.testing.assert_array_equal(kept.off_region, [5, 7])
