"""Plane priors: regions from normal and colour maps, planes from the priors on them, depths by hand."""

import numpy as np

from sparis.priors.planes import (
    PlaneConfig,
    PlanePriors,
    cell_grid,
    drop_free_space_regions,
    in_free_space,
    plane_normals,
    plane_priors,
    plane_regions,
    propagate_planes,
    textured_cells,
)

H, W = 64, 96
K = np.array([[50.0, 0, 48], [0, 50.0, 32], [0, 0, 1]])
CFG = PlaneConfig(stride=8, min_cells=10, min_priors=3)


def _maps(normal, colour=0.5):
    image = np.full((H, W, 3), colour, np.float32)
    normals = np.broadcast_to(np.asarray(normal, np.float32), (H, W, 3)).copy()
    return image, normals


def _ray(px):
    return np.array([(px[0] - K[0, 2]) / K[0, 0], (px[1] - K[1, 2]) / K[1, 1], 1.0])


def _priors_on(n, offset, pixels):
    """Priors at ``pixels`` on the plane n . X = offset: z = offset / (n . K^-1 [u, v, 1])."""
    pixels = np.asarray(pixels, np.float32)
    z = np.array([offset / (n @ _ray(p)) for p in pixels], np.float32)
    return pixels, z, np.ones(len(z), np.float32)


def test_cell_grid_block_means():
    image = np.zeros((16, 16, 3), np.uint8)
    image[:8, :8] = 255
    normals = np.zeros((16, 16, 3))
    normals[..., 2] = -2.0  # not unit: the cell normal is normalised
    colour, n = cell_grid(image, normals, 8)
    assert colour.shape == (2, 2, 3)
    np.testing.assert_allclose(colour[0, 0], 1.0)
    np.testing.assert_allclose(colour[1, 1], 0.0)
    np.testing.assert_allclose(n[..., 2], -1.0)


def test_fronto_parallel_wall_gets_its_depth_everywhere():
    image, normals = _maps([0, 0, -1])
    pixel, z, c = _priors_on(np.array([0, 0, -1.0]), -2.0, [[10, 10], [50, 30], [80, 50], [30, 40]])
    out = plane_priors(image, normals, K, pixel, z, c, CFG)
    assert out.regions == 1
    assert len(out.depth) == (H // 8) * (W // 8)
    np.testing.assert_allclose(out.depth, 2.0, rtol=1e-6)
    np.testing.assert_allclose(out.certainty, CFG.certainty)


def test_tilted_plane_depth_by_hand():
    n = np.array([0.6, 0.0, -0.8])  # unit; the plane 0.6 x - 0.8 z = -2
    image, normals = _maps(n)
    pixel, z, c = _priors_on(n, -2.0, [[12, 12], [60, 20], [84, 52], [20, 50]])
    out = plane_priors(image, normals, K, pixel, z, c, CFG)
    # the cell at pixel (3.5, 3.5): x = -44.5 / 50 z, so z (-0.534 - 0.8) = -2
    first = np.flatnonzero((out.pixel == [3.5, 3.5]).all(-1))
    assert len(first) == 1
    np.testing.assert_allclose(out.depth[first[0]], -2.0 / (0.6 * -44.5 / 50 - 0.8), rtol=1e-5)
    for px, depth in zip(out.pixel, out.depth, strict=True):
        np.testing.assert_allclose(n @ (_ray(px) * depth), -2.0, rtol=1e-5)


def test_priors_that_disagree_give_no_plane():
    image, normals = _maps([0, 0, -1])
    n = np.array([0, 0, -1.0])
    near = _priors_on(n, -2.0, [[10, 10], [50, 30], [80, 50]])
    far = _priors_on(n, -3.0, [[20, 10], [60, 30], [70, 50]])
    pixel, z, c = (np.concatenate(a) for a in zip(near, far, strict=True))
    out = plane_priors(image, normals, K, pixel, z, c, CFG)
    assert out.regions == 0 and len(out.depth) == 0


def test_colour_edge_splits_regions_and_only_the_supported_one_grows():
    image, normals = _maps([0, 0, -1], colour=0.2)
    image[:, W // 2 :] = 0.8
    labels = plane_regions(*cell_grid(image, normals, 8), CFG)
    assert len(np.unique(labels)) == 2 and (labels[:, 0] != labels[:, -1]).all()
    pixel, z, c = _priors_on(np.array([0, 0, -1.0]), -2.0, [[5, 5], [20, 30], [30, 50]])
    # a prior in a border cell may belong to the neighbouring surface: it does not count
    pixel, z, c = np.r_[pixel, [[44, 20]]], np.r_[z, 1.0], np.r_[c, 1.0]
    out = plane_priors(
        image,
        normals,
        K,
        pixel,
        z,
        c,
        PlaneConfig(stride=8, min_cells=10, min_priors=3, min_inlier_fraction=0.9),
    )
    assert out.regions == 1 and (out.pixel[:, 0] < W // 2).all()
    np.testing.assert_allclose(out.depth, 2.0, rtol=1e-6)
    # the cells nearest the off-plane border prior are left out, the rest of the left half is kept
    nearest_bad = [
        (x, y) for x in range(4, 48, 8) for y in range(4, 64, 8) if (x - 44) ** 2 + (y - 20) ** 2 < 20**2
    ]
    assert (H // 8) * (W // 16) - len(nearest_bad) <= len(out.depth) < (H // 8) * (W // 16)


def test_plain_and_textured_cells_of_one_mean_colour_are_apart():
    # a plain grey wall above a floor whose pixels alternate 0.3 / 0.7 (a mean of 0.5 too, std 0.2)
    image, normals = _maps([0, 0, -1], colour=0.5)
    floor = np.indices((H // 2, W)).sum(0) % 2 == 0
    image[H // 2 :] = np.where(floor[..., None], 0.3, 0.7)
    textured = textured_cells(image, CFG)
    assert textured.shape == (H // 8, W // 8)
    assert textured[H // 16 :].all() and not textured[: H // 16].any()
    labels = plane_regions(*cell_grid(image, normals, 8), CFG, textured)
    assert labels[0, 0] >= 0 and labels[-1, 0] >= 0 and labels[0, 0] != labels[-1, 0]
    assert len(np.unique(labels)) == 2
    # without the texture test the two are one region
    assert len(np.unique(plane_regions(*cell_grid(image, normals, 8), CFG))) == 1
    assert textured_cells(image, PlaneConfig(texture_std=None)) is None


def test_the_texture_threshold_rises_with_the_images_noise():
    # noise of std 0.02 everywhere (above the 3 / 255 floor): the plain half stays plain at twice it
    rng = np.random.default_rng(0)
    image, _ = _maps([0, 0, -1], colour=0.5)
    image += rng.normal(0, 0.02, image.shape[:2])[..., None].astype(np.float32)
    image[H // 2 :, ::2] += 0.3  # columns of a stripe texture: std about 0.15
    textured = textured_cells(image, CFG)
    assert textured[H // 16 :].all() and not textured[: H // 16].any()
    assert textured_cells(image, PlaneConfig(stride=8, texture_noise=0.0))[: H // 16].all()


def test_cells_nearest_an_off_plane_prior_are_left_out():
    # one region (same normal, same colour) holds a wall at 2 m and, on its right, a patch at 1.5 m
    image, normals = _maps([0, 0, -1])
    n = np.array([0, 0, -1.0])
    wall = _priors_on(n, -2.0, [[10, 10], [20, 50], [30, 30], [40, 12], [12, 40]])
    patch = _priors_on(n, -1.5, [[84, 28], [84, 36]])
    pixel, z, c = (np.concatenate(a) for a in zip(wall, patch, strict=True))
    out = plane_priors(image, normals, K, pixel, z, c, CFG)
    assert out.regions == 1
    np.testing.assert_allclose(out.depth, 2.0, rtol=1e-6)
    assert not ((out.pixel[:, 0] > 76) & (np.abs(out.pixel[:, 1] - 32) < 8)).any()
    assert (out.pixel[:, 0] < 40).sum() == 5 * (H // 8)  # the left cells all keep the wall
    # the two patch priors are inside the wall's region but off its plane
    assert out.off_plane.tolist() == [5, 6] and (out.off_region == out.region[0]).all()
    # they follow their region: kept with it, dropped without it
    assert out.subset(np.ones(len(out.depth), bool)).off_plane.tolist() == [5, 6]
    assert len(out.subset(np.zeros(len(out.depth), bool)).off_plane) == 0


def test_small_regions_and_missing_normals_are_ignored():
    image, normals = _maps([0, 0, -1])
    normals[:, : W - 16] = 0  # only a 2-cell-wide strip (16 cells) has normals
    labels = plane_regions(*cell_grid(image, normals, 8), PlaneConfig(stride=8, min_cells=20))
    assert (labels == -1).all()
    labels = plane_regions(*cell_grid(image, normals, 8), PlaneConfig(stride=8, min_cells=16))
    assert (labels[:, -2:] >= 0).all() and (labels[:, :-2] == -1).all()


def test_grazing_cells_are_skipped():
    n = np.array([0.0, -0.995, -np.sqrt(1 - 0.995**2)])  # a floor seen almost edge-on
    image, normals = _maps(n)
    pixel, z, c = _priors_on(n, -1.0, [[10, 60], [50, 62], [80, 58]])
    out = plane_priors(image, normals, K, pixel, z, c, CFG)
    cos = np.array([abs(n @ _ray(p)) / np.linalg.norm(_ray(p)) for p in out.pixel])
    assert 0 < len(out.depth) < (H // 8) * (W // 8)  # the cells near the horizon and above it are skipped
    assert (cos >= CFG.min_cos).all() and (out.depth > 0).all()


def test_in_free_space_by_hand():
    c2w = np.eye(4)[None]
    maps = np.full((1, H, W), np.nan, np.float32)
    maps[0, :, : W // 2] = 2.0  # the view saw a surface 2 m away on its left half
    # left half: 1 m (free, in front of what was seen), 1.95 m (within the 5 % margin), 3 m (occluded);
    # right half: nothing seen; behind the camera: not checked
    points = np.array([[-0.5, 0, 1.0], [-0.9, 0, 1.95], [-1.5, 0, 3.0], [0.5, 0, 1.0], [0, 0, -1.0]])
    free, checked = in_free_space(points, K[None], c2w, maps, margin=0.05)
    assert free.tolist() == [True, False, False, False, False]
    assert checked.tolist() == [True, True, True, False, False]


def test_a_plane_floating_in_front_of_what_another_view_saw_is_dropped():
    image, normals = _maps([0, 0, -1])
    n = np.array([0, 0, -1.0])
    near = plane_priors(image, normals, K, *_priors_on(n, -1.0, [[10, 10], [50, 30], [80, 50]]), CFG)
    far = plane_priors(image, normals, K, *_priors_on(n, -2.0, [[10, 10], [50, 30], [80, 50]]), CFG)
    Ks, c2w = np.stack([K, K]), np.stack([np.eye(4), np.eye(4)])
    maps = np.full((2, H, W), np.nan, np.float32)
    maps[1] = 2.0  # view 1, at the same place, saw the wall at 2 m: a plane at 1 m is in its free space
    kept = drop_free_space_regions({0: near}, Ks, c2w, maps, CFG)
    assert kept == {}
    kept = drop_free_space_regions({0: far}, Ks, c2w, maps, CFG)
    assert len(kept[0].depth) == len(far.depth) and kept[0].regions == 1


def _two_views(shift=0.4):
    """View 1 is view 0 moved ``shift`` metres along x: at 2 m, its pixel u sees view 0's u + 50 shift / 2."""
    c2w = np.stack([np.eye(4), np.eye(4)])
    c2w[1, 0, 3] = shift
    return np.stack([K, K]), c2w


def _wall_view0(image):
    n = np.array([0, 0, -1.0])
    pixel, z, c = _priors_on(n, -2.0, [[10, 10], [50, 30], [20, 50], [30, 30]])
    return plane_priors(image, np.broadcast_to(n, (H, W, 3)).copy(), K, pixel, z, c, CFG)


def test_a_plane_is_carried_into_a_view_without_priors():
    image, normals = _maps([0, 0, -1])
    Ks, c2w = _two_views()
    planes = {0: _wall_view0(image)}
    none = (np.zeros((0, 2)), np.zeros(0))
    out = propagate_planes(
        planes, {0: image, 1: image}, {0: normals, 1: normals}, {0: none, 1: none}, Ks, c2w, CFG
    )
    assert list(out) == [1] and out[1].regions == 1
    assert len(out[1].depth) == (H // 8) * (W // 8)  # overlap on the plane, the rest extends it
    np.testing.assert_allclose(out[1].depth, 2.0, rtol=1e-6)
    np.testing.assert_allclose(out[1].certainty, CFG.certainty)


def test_cells_landing_off_the_plane_in_the_source_view_get_nothing():
    image, normals = _maps([0, 0, -1])
    source = image.copy()
    source[:, 72:] = 0.8  # view 0's right quarter is another region without priors: no plane there
    Ks, c2w = _two_views()
    planes = {0: _wall_view0(source)}
    assert (planes[0].pixel[:, 0] < 72).all()
    none = (np.zeros((0, 2)), np.zeros(0))
    out = propagate_planes(
        planes, {0: source, 1: image}, {0: normals, 1: normals}, {0: none, 1: none}, Ks, c2w, CFG
    )
    # view 1's cell centre u lands at u + 10 in view 0: columns 0-7 on the plane (8 of the 11 that land
    # inside, over the 0.6 needed), 8-10 on the other region (left out), 11 outside view 0 (extends)
    cols = np.unique(out[1].pixel[:, 0] // 8).astype(int).tolist()
    assert cols == [0, 1, 2, 3, 4, 5, 6, 7, 11]
    np.testing.assert_allclose(out[1].depth, 2.0, rtol=1e-6)


def test_no_plane_is_carried_against_other_colours_or_the_views_own_priors():
    image, normals = _maps([0, 0, -1])
    Ks, c2w = _two_views()
    planes = {0: _wall_view0(image)}
    none = (np.zeros((0, 2)), np.zeros(0))
    other = np.full_like(image, 0.8)
    out = propagate_planes(
        planes, {0: image, 1: other}, {0: normals, 1: normals}, {0: none, 1: none}, Ks, c2w, CFG
    )
    assert out == {}
    # view 1's own priors put its wall at 3 m: the carried plane (2 m) disagrees with them
    own = _priors_on(np.array([0, 0, -1.0]), -3.0, [[10, 10], [50, 30], [80, 50]])[:2]
    out = propagate_planes(
        planes, {0: image, 1: image}, {0: normals, 1: normals}, {0: none, 1: own}, Ks, c2w, CFG
    )
    assert out == {}


def test_by_colour_a_plane_reaches_only_cells_on_its_cells_and_ignores_normals():
    image, normals = _maps([0, 0, -1])
    source = image.copy()
    source[:, 72:] = 0.8
    Ks, c2w = _two_views()
    planes = {0: _wall_view0(source)}
    none = (np.zeros((0, 2)), np.zeros(0))
    unknown = np.zeros_like(normals)  # a fitted normal map with no plane in view 1
    out = propagate_planes(
        planes, {0: source, 1: image}, {0: normals, 1: unknown}, {0: none, 1: none}, Ks, c2w, CFG, 0.06
    )
    # as above, but column 11 (outside view 0) is not extended: colour regions leak past surfaces
    cols = np.unique(out[1].pixel[:, 0] // 8).astype(int).tolist()
    assert cols == [0, 1, 2, 3, 4, 5, 6, 7]
    np.testing.assert_allclose(out[1].depth, 2.0, rtol=1e-6)


def test_plane_normals_face_the_camera_and_skip_collinear_regions():
    n = np.array([0.6, 0.0, -0.8])
    image, normals = _maps(n)
    pixel, z, c = _priors_on(n, -2.0, [[12, 12], [60, 20], [84, 52], [20, 50]])
    out = plane_priors(image, normals, K, pixel, z, c, CFG)
    # 0.6 x - 0.8 z = -2: the camera (origin) lies on the side n . X > -2, so the normal towards it is n
    np.testing.assert_allclose(plane_normals(out, K), np.broadcast_to(n, (len(out.depth), 3)), atol=1e-6)
    line = PlanePriors(
        np.array([[4.0, 4.0], [12.0, 4.0], [20.0, 4.0]], np.float32),
        np.full(3, 2.0, np.float32),
        np.ones(3, np.float32),
        np.zeros(3, np.int64),
        1,
    )
    # cells of one row at one depth lie on a line: no plane, no normal
    assert not plane_normals(line, K).any()
