"""Scene planes: the few large planes of a room (floor, walls, ceiling, long furniture faces), found from
every view's triangulated priors at once and painted into each view where its own priors lie on them.

A textured floor breaks into many small colour regions with a handful of priors each, so the region
planes of :mod:`sparis.priors.geonormals` cover under half of it (realistic seed 7: 44 % of the floor
and of the walls), yet the floor is one plane on which thousands of priors from every view agree.
Along each of the scene's main directions the priors' offsets ``n . X`` are histogrammed; each peak
with enough support is a plane, its offset the median of its inliers. A view's grid cell takes a scene
plane when most of its nearest priors of that view lie on it (the reach keeps a plane off surfaces
without priors of their own); its depth is the cell ray's intersection with the plane. World frame
for the planes, each view's camera frame (OpenCV axes) for its cells, metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from sparis.priors.floor_surface import FloorSurface, fit_floor_surface
from sparis.priors.planes import (
    PlaneConfig,
    PlanePriors,
    _camera_rays,
    _cell_map,
    cell_centres,
    cell_grid,
    drop_free_space_regions,
    merge_planes,
    plane_regions,
    seen_depth,
    textured_cells,
)
from sparis.priors.walls import (
    WALL_LABEL,
    WallConfig,
    below_share,
    cameras_up,
    drop_below_floor,
    floor_cells,
    floor_index,
    paint_walls,
    upward,
)

#: region labels of scene planes start here (a view's own region labels are grid-cell indices, below)
SCENE_LABEL = 1 << 40


@dataclass(frozen=True)
class ScenePlaneConfig:
    """How the scene's planes are found and painted."""

    bin_m: float = 0.01  #: histogram bin of the offsets along a direction
    window_bins: int = 2  #: a peak sums this many bins either side
    inlier_rel: float = 0.02  #: a prior lies on a plane within this fraction of its depth
    min_share: float = 0.02  #: a plane carries at least this share of all priors ...
    min_points: int = 60  #: ... and at least this many
    max_per_direction: int = 6  #: planes along one main direction
    neighbours: int = 5  #: a cell looks at its this many nearest priors (of its view) ...
    min_votes: int = 4  #: ... and takes a plane this many of them lie on
    max_reach_cells: float = 4.0  #: ... when the nearest lies within this many cells
    min_cos: float = 0.2  #: no depth where the cell's ray grazes the plane
    certainty: float = 0.5  #: times the median certainty of the view's priors on the plane
    #: a prior counts for a plane only where the plane through its nearest priors (of its view) lies
    #: within this angle of the plane's: wall priors in a 12 cm band of heights are no floor
    max_local_deg: float = 25.0
    local_neighbours: int = 10  #: priors in that local fit
    zbuffer_px: int = 4  #: a view sees the other views' priors nearest to it in blocks of this size ...
    zbuffer_rel: float = 0.05  #: ... within this fraction of the nearest one's depth
    #: whole colour regions (this threshold, None: off) onto the plane of their priors (paint_regions)
    region_colour: float | None = 0.03
    region_min_priors: int = 6  #: ... when at least this many of the priors in and around it are on it
    region_min_share: float = 0.6  #: ... and this share of them
    region_min_cells: int = 40  #: ... in regions of at least this many cells
    #: a plane paints only inside the box its inlier priors span along the main directions (their
    #: 1-99 % range) grown by this (metres; None: anywhere): else the floor's plane, carried up into a
    #: plain wall's cells, lands behind the wall (realistic seed 8: all 609 such priors 7-47 cm deep)
    extent_margin_m: float | None = 0.05
    #: a plain floor region holds no prior near most cells and its edge cells hold the silhouettes of
    #: what stands on it, which outvote its few floor priors in paint_regions (the TUM cabinet: 0-3 % of
    #: its floor cells painted); paint_floor_regions votes with the priors at least this many cells
    #: inside a region, on the floor by distance alone (None: off; needs region_colour)
    floor_core_cells: int | None = 2
    floor_min_priors: int = 6  #: ... when at least this many of them lie on the floor ...
    floor_min_share: float = 0.6  #: ... and this share of them
    #: ... within this fraction of their depth of it: real priors scatter (the cabinet's in its one
    #: large floor region: 5-7 cm either side at 1.5 m), and at 2 % that region's share was a coin
    #: flip (62 % under the motion capture's poses, 31 % under SLAM's: no view took the floor)
    floor_inlier_rel: float = 0.04
    #: ... only inside the extent of the floor's priors (extent_margin_m); False: anywhere, since the
    #: floor lies beneath everything (the TUM cabinet's priors hold its floor near the cabinet only)
    floor_inside_extent: bool = False
    #: the floor pass runs up to this many rounds; from the second on, the floor that earlier rounds
    #: painted in other views votes too where a view sees it first (one vote a cell): a view whose
    #: plain floor holds too few priors takes the floor its neighbours found (1: its own priors only)
    floor_rounds: int = 2
    #: plain colour regions raised as walls from their floor line (sparis.priors.walls; None: off;
    #: needs region_colour)
    walls: WallConfig | None = field(default_factory=WallConfig)
    #: the floor's plane priors take the depth of a quadratic height field fitted to the priors within
    #: this distance of the floor's plane (sparis.priors.floor_surface; None: the plane's depth)
    floor_surface_band_m: float | None = 0.12
    floor_surface_scale_m: float = 0.02  #: ... reweighted by Cauchy's weight at this residual under it
    floor_surface_above_m: float = 0.01  #: ... and this over it (what stands on the floor is over it)
    #: ... curved only where the curve predicts blocks of this size (metres) it was not fitted to
    #: better than a tilted plane does (floor_surface.needs_curvature; None: always curved)
    floor_surface_curvature_cell_m: float | None = 0.5


def local_normals(points: np.ndarray, pixel: np.ndarray, k: int) -> np.ndarray:
    """The normal of the plane through each prior's ``k`` nearest priors in the image.

    Args:
        points: ``(N, 3)`` one view's prior points (any frame); pixel ``(N, 2)`` their pixels.
    Returns:
        ``(N, 3)`` unit normals (sign arbitrary); zero where the neighbours lie along a line or there
        are fewer than three.
    """
    out = np.zeros((len(points), 3))
    k = min(k, len(points))
    if k < 3:
        return out
    _, near = cKDTree(pixel).query(pixel, k=k)
    nb = points[near.reshape(len(points), k)]
    nb = nb - nb.mean(1, keepdims=True)
    values, vectors = np.linalg.eigh(np.einsum("nki,nkj->nij", nb, nb))  # ascending eigenvalues
    flat = values[:, 1] > 4 * values[:, 0]  # a plane, not a line or a blob of noise
    out[flat] = vectors[flat, :, 0]
    return out


def visible_points(
    points: np.ndarray, K: np.ndarray, c2w: np.ndarray, shape: tuple[int, int], cell: int, margin: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The world points one camera sees in front of the rest: each ``cell`` x ``cell`` block of its image
    keeps the points within ``margin`` (a fraction) of the nearest point that lands in it.

    Args:
        points: ``(N, 3)`` world; K ``(3, 3)``, c2w ``(4, 4)``; shape: the image's ``(H, W)``.
    Returns:
        indices ``(M,)`` into ``points``, their pixels ``(M, 2)`` and z-depths ``(M,)``.
    """
    rot, origin = c2w[:3, :3], c2w[:3, 3]
    cam = (points - origin) @ rot
    z = cam[:, 2]
    front = z > 1e-6
    uv = (cam[front] / z[front, None]) @ K.T
    idx = np.flatnonzero(front)
    inside = (uv[:, 0] >= 0) & (uv[:, 0] < shape[1]) & (uv[:, 1] >= 0) & (uv[:, 1] < shape[0])
    idx, uv = idx[inside], uv[inside, :2]
    w = shape[1] // cell + 1
    block = (uv[:, 1] // cell).astype(np.int64) * w + (uv[:, 0] // cell).astype(np.int64)
    nearest = np.full(block.max() + 1 if len(block) else 0, np.inf)
    np.minimum.at(nearest, block, z[idx])
    keep = z[idx] <= nearest[block] * (1 + margin)
    return idx[keep], uv[keep], z[idx][keep]


def colour_regions(
    image: np.ndarray, stride: int, max_colour: float, min_cells: int, texture: PlaneConfig | None = None
) -> np.ndarray:
    """``(h, w)`` labels of 4-connected grid cells of similar mean colour (-1: regions under
    ``min_cells``), as :func:`~sparis.priors.planes.plane_regions` grows them with one normal; plain
    and textured cells apart as ``texture``'s fields say (None: not apart)."""
    flat = np.zeros_like(image, dtype=np.float32)
    flat[..., 2] = 1.0
    colour, cell_n = cell_grid(image, flat, stride)
    config = PlaneConfig(
        stride=stride,
        max_colour=max_colour,
        min_cells=min_cells,
        texture_std=texture.texture_std if texture else None,
        texture_noise=texture.texture_noise if texture else PlaneConfig.texture_noise,
    )
    return plane_regions(colour, cell_n, config, textured_cells(image, config))


def find_scene_planes(
    points: np.ndarray,
    depth: np.ndarray,
    normals: np.ndarray,
    directions: np.ndarray,
    config: ScenePlaneConfig,
) -> np.ndarray:
    """The scene's planes from all views' priors.

    Args:
        points: ``(N, 3)`` world prior points; depth ``(N,)`` their z-depth in their own view (the
            inlier tolerance scales with it); normals ``(N, 3)`` their :func:`local_normals` (world
            frame); directions ``(D, 3)`` unit main directions, world frame.
    Returns:
        ``(P, 5)`` rows ``(n, d, inliers)``: the plane ``n . X = d``, strongest first per direction.
    """
    out: list[np.ndarray] = []
    need = max(config.min_points, config.min_share * len(points))
    cos_min = np.cos(np.deg2rad(config.max_local_deg))
    for n in directions:
        offset = points @ n
        free = np.abs(normals @ n) > cos_min
        for _ in range(config.max_per_direction):
            if free.sum() < need:
                break
            values = offset[free]
            edges = np.arange(values.min(), values.max() + 2 * config.bin_m, config.bin_m)
            hist, _ = np.histogram(values, edges)
            window = np.convolve(hist, np.ones(2 * config.window_bins + 1), mode="same")
            d = edges[int(np.argmax(window))] + config.bin_m / 2
            for _ in range(2):  # the median of the inliers, twice: the peak's bin is coarse
                inlier = free & (np.abs(offset - d) < config.inlier_rel * depth)
                if not inlier.any():
                    break
                d = float(np.median(offset[inlier]))
            if inlier.sum() < need:
                break
            out.append(np.concatenate([n, [d, inlier.sum()]]))
            free &= ~inlier
    return np.asarray(out).reshape(-1, 5)


def floor_by_height(
    points: np.ndarray,
    depth: np.ndarray,
    directions: np.ndarray,
    c2w: np.ndarray,
    config: ScenePlaneConfig,
    walls: WallConfig,
) -> np.ndarray | None:
    """``(5,)`` the floor ``(n, d, inliers)`` found by height alone, for when :func:`find_scene_planes`
    found none (:func:`~sparis.priors.walls.floor_index`): the lowest peak of all priors' offsets
    along the main direction nearest the cameras' up, local normals or not, with at most
    ``walls.max_below_share`` of the priors under it and every camera ``walls.min_height_m`` above.

    A plain floor gives few priors, and those mostly at the feet of what stands on it, whose nearest
    neighbours lie on the objects: their local normals are not the floor's, so step 1 misses it (a
    half-walk round the TUM cabinet: 3,283 of 15,414 priors within 5 cm of the floor, 292 with an
    upward local normal). Args as :func:`find_scene_planes`, ``c2w (V, 4, 4)`` the views'."""
    if not len(points) or not len(directions):
        return None
    up = cameras_up(c2w)
    cos = directions @ up
    k = int(np.argmax(np.abs(cos)))
    if abs(cos[k]) < np.cos(np.deg2rad(walls.max_floor_deg)):
        return None
    n = directions[k] * np.sign(cos[k])
    offset = points @ n
    need = max(config.min_points, config.min_share * len(points))
    edges = np.arange(offset.min(), offset.max() + 2 * config.bin_m, config.bin_m)
    hist, _ = np.histogram(offset, edges)
    window = np.convolve(hist, np.ones(2 * config.window_bins + 1), mode="same")
    lowest_camera = float((c2w[:, :3, 3] @ n).min())
    span = 2 * config.window_bins + 1
    i = 0
    while i < len(window):
        if window[i] < need:
            i += 1
            continue
        j = i + int(np.argmax(window[i : i + span]))  # the peak of this run of dense bins
        d = edges[j] + config.bin_m / 2
        for _ in range(2):  # the median of the inliers, twice, as find_scene_planes
            inlier = np.abs(offset - d) < config.inlier_rel * depth
            d = float(np.median(offset[inlier])) if inlier.any() else d
        if lowest_camera - d < walls.min_height_m:
            return None
        if inlier.sum() >= need and below_share(points, n, d, walls.below_margin_m) <= walls.max_below_share:
            return np.concatenate([n, [d, inlier.sum()]])
        i = j + span
    return None


def plane_extents(
    points: np.ndarray,
    depth: np.ndarray,
    normals: np.ndarray,
    planes: np.ndarray,
    directions: np.ndarray,
    config: ScenePlaneConfig,
) -> np.ndarray:
    """``(P, 2, D)`` the range each plane's inlier priors span along each main direction: their 1st and
    99th percentile, grown by ``extent_margin_m``. Args as :func:`find_scene_planes`, ``planes (P, 5)``
    its result."""
    coords = points @ directions.T  # (N, D)
    out = np.zeros((len(planes), 2, len(directions)))
    margin = config.extent_margin_m or 0.0
    aligned = np.abs(normals @ planes[:, :3].T) > np.cos(np.deg2rad(config.max_local_deg))
    on = (np.abs(points @ planes[:, :3].T - planes[:, 3]) < config.inlier_rel * depth[:, None]) & aligned
    for p in range(len(planes)):
        mine = coords[on[:, p]] if on[:, p].any() else coords
        out[p] = np.percentile(mine, [1, 99], axis=0) + np.array([[-margin], [margin]])
    return out


def within_extents(
    pl: PlanePriors, K: np.ndarray, c2w: np.ndarray, extents: np.ndarray, directions: np.ndarray, cells: int
) -> np.ndarray:
    """``(Q,)`` which of a view's painted scene-plane priors lie inside their plane's extent
    (:func:`plane_extents`); ``cells``: the view's grid cells, which the region labels encode."""
    world = (_camera_rays(K, pl.pixel) * pl.depth[:, None]) @ c2w[:3, :3].T + c2w[:3, 3]
    plane = scene_plane_of(pl.region, cells)
    coords = world @ directions.T
    box = extents[plane]  # (Q, 2, D)
    return ((coords >= box[:, 0]) & (coords <= box[:, 1])).all(1)


def scene_plane_of(region: np.ndarray, cells: int) -> np.ndarray:
    """``(Q,)`` the scene plane each plane prior's ``region`` label ``(Q,)`` names, as
    :func:`paint_scene_planes` and :func:`paint_regions` encode it (``cells``: the view's grid cells);
    -1 for a view's own regions and walls."""
    label = region - SCENE_LABEL
    plane = np.where(label < cells, label, label // cells - 1)
    return np.where((label >= 0) & (region < WALL_LABEL), plane, -1)


def _cells(pl: PlanePriors, h: int, w: int, stride: int) -> np.ndarray:
    """``(h, w)`` bool: the grid cells holding one of ``pl``'s priors."""
    return _cell_map(pl, h, w, stride) >= 0


def _cell_rows(pl: PlanePriors, h: int, w: int, stride: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``(row, col)`` grid cell of each of ``pl``'s priors (for indexing ``(h, w)`` maps)."""
    rows = np.clip((pl.pixel[:, 1] // stride).astype(np.int64), 0, h - 1)
    return rows, np.clip((pl.pixel[:, 0] // stride).astype(np.int64), 0, w - 1)


def _on_planes(
    pixel: np.ndarray,
    depth: np.ndarray,
    normals: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    planes: np.ndarray,
    config: ScenePlaneConfig,
) -> np.ndarray:
    """``(N, P)`` which prior points (pixels, z-depths, world local normals of one view) lie on which
    plane: within ``inlier_rel`` of their depth, their local normal within ``max_local_deg``."""
    world = (_camera_rays(K, pixel) * depth[:, None]) @ c2w[:3, :3].T + c2w[:3, 3]
    n, d = planes[:, :3], planes[:, 3]
    aligned = np.abs(normals @ n.T) > np.cos(np.deg2rad(config.max_local_deg))
    return (np.abs(world @ n.T - d) < config.inlier_rel * depth[:, None]) & aligned


def paint_scene_planes(
    pixel: np.ndarray,
    depth: np.ndarray,
    normals: np.ndarray,
    certainty: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    planes: np.ndarray,
    shape: tuple[int, int],
    stride: int,
    config: ScenePlaneConfig,
    taken: np.ndarray | None = None,
) -> PlanePriors:
    """One view's plane priors from the scene planes.

    Args:
        pixel ``(N, 2)``, depth ``(N,)`` (z, metres), normals ``(N, 3)`` (world, :func:`local_normals`),
        certainty ``(N,)``: the prior points the view sees (:func:`visible_points`);
        K ``(3, 3)``, c2w ``(4, 4)``: its camera; planes ``(P, 5)`` from :func:`find_scene_planes`;
        shape: the image's ``(H, W)``; stride: the grid cell; taken: ``(h, w)`` bool cells that already
        hold a plane prior (left as they are).
    Returns:
        one depth per painted cell centre, region ``SCENE_LABEL + plane index``.
    """
    h, w = shape[0] // stride, shape[1] // stride
    empty = PlanePriors.empty()
    k = min(config.neighbours, len(depth))
    if not len(planes) or k < config.min_votes:
        return empty
    rot, origin = c2w[:3, :3], c2w[:3, 3]
    on = _on_planes(pixel, depth, normals, K, c2w, planes, config)  # (N, P)
    n, d = planes[:, :3], planes[:, 3]
    centres = cell_centres(h, w, stride)
    dist, near = cKDTree(pixel).query(centres, k=k)
    dist, near = dist.reshape(len(centres), k), near.reshape(len(centres), k)
    votes = on[near].sum(1)  # (C, P)
    best = np.argmax(votes, 1)
    ok = (votes[np.arange(len(centres)), best] >= config.min_votes) & (
        dist[:, 0] <= config.max_reach_cells * stride
    )
    if taken is not None:
        ok &= ~taken.ravel()
    rays = _camera_rays(K, centres)
    n_c = n @ rot  # rows: each plane's normal in the camera frame (R^T n)
    d_c = d - n @ origin
    dot = (rays * n_c[best]).sum(1)
    z = d_c[best] / np.where(np.abs(dot) > 1e-9, dot, 1e-9)
    ok &= (np.abs(dot) / np.linalg.norm(rays, axis=1) >= config.min_cos) & (z > 0)
    if not ok.any():
        return empty
    label = best[ok]
    cert = np.zeros(len(planes), np.float32)
    for p in np.unique(label):
        cert[p] = config.certainty * np.median(certainty[on[:, p]]) if on[:, p].any() else 0.0
    return PlanePriors(
        centres[ok].astype(np.float32),
        z[ok].astype(np.float32),
        cert[label],
        SCENE_LABEL + label.astype(np.int64),
        len(np.unique(label)),
    )


def paint_regions(
    pixel: np.ndarray,
    depth: np.ndarray,
    normals: np.ndarray,
    certainty: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    planes: np.ndarray,
    labels: np.ndarray,
    stride: int,
    config: ScenePlaneConfig,
    taken: np.ndarray,
) -> PlanePriors:
    """Whole colour regions onto the scene plane their priors lie on: a plain wall has priors only on
    the pictures hung on it and along its edges, too far from most of its cells for
    :func:`paint_scene_planes`, yet they fix its plane.

    A region (of ``labels``, ``(h, w)``, -1 none) with no more than half its cells ``taken`` takes plane
    ``p`` when, of the priors in its cells or one cell around them, at least ``region_min_priors`` lie
    on ``p`` and they are ``region_min_share`` of them; its cells get ``p``'s depth (not the taken ones).
    Args as :func:`paint_scene_planes`. Region labels: ``SCENE_LABEL + (p + 1) * h * w + region``.
    """
    h, w = labels.shape
    empty = PlanePriors.empty()
    if not len(planes) or not len(depth) or (labels < 0).all():
        return empty
    rot, origin = c2w[:3, :3], c2w[:3, 3]
    on = _on_planes(pixel, depth, normals, K, c2w, planes, config)  # (N, P)
    n, d = planes[:, :3], planes[:, 3]
    cu = np.clip((pixel[:, 0] // stride).astype(int), 0, w - 1)
    cv = np.clip((pixel[:, 1] // stride).astype(int), 0, h - 1)
    # each prior counts for the regions of its cell and of the 8 cells around it
    pad = np.pad(labels, 1, constant_values=-1)
    around = np.stack([pad[cv + 1 + dy, cu + 1 + dx] for dy in (-1, 0, 1) for dx in (-1, 0, 1)], 1)
    centres = cell_centres(h, w, stride)
    rays = _camera_rays(K, centres)
    n_c, d_c = n @ rot, d - n @ origin
    flat = labels.ravel()
    out_px, out_z, out_c, out_r = [], [], [], []
    for region in np.unique(flat[flat >= 0]):
        cells = np.flatnonzero(flat == region)
        if taken.ravel()[cells].mean() > 0.5:
            continue
        mine = (around == region).any(1)
        if mine.sum() < config.region_min_priors:
            continue
        votes = on[mine].sum(0)
        p = int(np.argmax(votes))
        if votes[p] < config.region_min_priors or votes[p] < config.region_min_share * mine.sum():
            continue
        cells = cells[~taken.ravel()[cells]]
        dot = rays[cells] @ n_c[p]
        z = d_c[p] / np.where(np.abs(dot) > 1e-9, dot, 1e-9)
        ok = (np.abs(dot) / np.linalg.norm(rays[cells], axis=1) >= config.min_cos) & (z > 0)
        if not ok.any():
            continue
        out_px.append(centres[cells[ok]])
        out_z.append(z[ok])
        out_c.append(np.full(ok.sum(), config.certainty * np.median(certainty[mine][on[mine, p]])))
        out_r.append(np.full(ok.sum(), SCENE_LABEL + (p + 1) * h * w + int(region), np.int64))
    if not out_px:
        return empty
    return PlanePriors(
        np.concatenate(out_px).astype(np.float32),
        np.concatenate(out_z).astype(np.float32),
        np.concatenate(out_c).astype(np.float32),
        np.concatenate(out_r),
        len(out_px),
    )


def region_cores(labels: np.ndarray, cells: int) -> np.ndarray:
    """``(h, w)`` each cell's label where every cell within ``cells`` (Chebyshev) shares it, else -1."""
    h, w = labels.shape
    pad = np.pad(labels, cells, constant_values=-1)
    same = labels >= 0
    for dy in range(2 * cells + 1):
        for dx in range(2 * cells + 1):
            same &= pad[dy : dy + h, dx : dx + w] == labels
    return np.where(same, labels, -1)


def paint_floor_regions(
    pixel: np.ndarray,
    depth: np.ndarray,
    certainty: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    planes: np.ndarray,
    floor: int,
    labels: np.ndarray,
    stride: int,
    config: ScenePlaneConfig,
    taken: np.ndarray,
) -> PlanePriors:
    """Whole colour regions onto the floor plane (``planes[floor]``) where the priors inside them say
    so: a plain floor gives the matcher and stereo little but it is one plane, and it lies beneath
    everything, so a region whose inner priors lie on it is floor up to the objects' silhouettes.

    A region with no more than half its cells ``taken`` takes the floor when, of the prior points
    (``pixel`` ``(N, 2)``, z ``depth`` ``(N,)``, ``certainty`` ``(N,)``: those the view sees) in its
    cells at least ``floor_core_cells`` inside it (:func:`region_cores`), at least ``floor_min_priors``
    lie within ``floor_inlier_rel`` of their depth from the floor and they are ``floor_min_share`` of
    them.
    Its free cells whose rays meet the floor in front of the camera get that depth. The plane test is
    distance alone: the floor's few priors have their nearest neighbours on the objects standing on
    it, so their local normals (:func:`_on_planes`) are wrong. Region labels as :func:`paint_regions`.
    """
    h, w = labels.shape
    core_cells = config.floor_core_cells
    if core_cells is None or not len(depth):
        return PlanePriors.empty()
    n, d = planes[floor, :3], planes[floor, 3]
    rot, origin = c2w[:3, :3], c2w[:3, 3]
    world = (_camera_rays(K, pixel) * depth[:, None]) @ rot.T + origin
    on = np.abs(world @ n - d) < config.floor_inlier_rel * depth
    cu = np.clip((pixel[:, 0] // stride).astype(int), 0, w - 1)
    cv = np.clip((pixel[:, 1] // stride).astype(int), 0, h - 1)
    core = region_cores(labels, core_cells)[cv, cu]
    size = int(labels.max()) + 1 if (labels >= 0).any() else 0
    inside = np.bincount(core[core >= 0], minlength=size)
    votes = np.bincount(core[(core >= 0) & on], minlength=size)
    centres = cell_centres(h, w, stride)
    rays = _camera_rays(K, centres)
    dot = rays @ (rot.T @ n)
    z = (d - n @ origin) / np.where(np.abs(dot) > 1e-9, dot, 1e-9)
    meets = (z > 0) & (np.abs(dot) / np.linalg.norm(rays, axis=1) >= config.min_cos)
    flat, free = labels.ravel(), ~taken.ravel()
    out_px, out_z, out_c, out_r = [], [], [], []
    for region in np.flatnonzero(
        (votes >= config.floor_min_priors) & (votes >= config.floor_min_share * np.maximum(inside, 1))
    ):
        cells = flat == region
        if free[cells].mean() < 0.5:
            continue
        ok = np.flatnonzero(cells & free & meets)
        if not len(ok):
            continue
        mine = (core == region) & on
        out_px.append(centres[ok])
        out_z.append(z[ok])
        out_c.append(np.full(len(ok), config.certainty * np.median(certainty[mine])))
        out_r.append(np.full(len(ok), SCENE_LABEL + (floor + 1) * h * w + int(region), np.int64))
    if not out_px:
        return PlanePriors.empty()
    return PlanePriors(
        np.concatenate(out_px).astype(np.float32),
        np.concatenate(out_z).astype(np.float32),
        np.concatenate(out_c).astype(np.float32),
        np.concatenate(out_r),
        len(out_px),
    )


def nearest_depth(
    points: np.ndarray, K: np.ndarray, c2w: np.ndarray, shape: tuple[int, int], stride: int, radius: int
) -> np.ndarray:
    """``(h, w)`` the nearest z-depth of the world ``points`` ``(N, 3)`` in each grid cell of one camera
    (``K`` ``(3, 3)``, ``c2w`` ``(4, 4)``, image ``shape`` ``(H, W)``), each point covering the cells
    within ``radius`` of its own (inf: none)."""
    h, w = shape[0] // stride, shape[1] // stride
    cam = (points - c2w[:3, 3]) @ c2w[:3, :3]
    front = cam[:, 2] > 1e-6
    uv = (cam[front] / cam[front, 2:]) @ K.T
    col, row = np.floor(uv[:, 0] / stride).astype(np.int64), np.floor(uv[:, 1] / stride).astype(np.int64)
    inside = (col >= 0) & (col < w) & (row >= 0) & (row < h)
    out = np.full((h, w), np.inf)
    np.minimum.at(out, (row[inside], col[inside]), cam[front, 2][inside])
    return ndimage.minimum_filter(out, size=2 * radius + 1, mode="nearest") if radius else out


def not_hidden(
    pixel: np.ndarray,
    depth: np.ndarray,
    hiders: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    shape: tuple[int, int],
    stride: int,
    margin: float,
) -> np.ndarray:
    """``(N,)`` which of one camera's points (``pixel`` ``(N, 2)``, z ``depth`` ``(N,)``) lie no more
    than ``margin`` (a fraction) behind the nearest of the world points ``hiders`` ``(M, 3)`` in their
    grid cell or the cells around it (:func:`nearest_depth`)."""
    h, w = shape[0] // stride, shape[1] // stride
    near = nearest_depth(hiders, K, c2w, shape, stride, 1)
    col = np.clip((pixel[:, 0] // stride).astype(np.int64), 0, w - 1)
    row = np.clip((pixel[:, 1] // stride).astype(np.int64), 0, h - 1)
    return depth <= near[row, col] * (1 + margin)


def _with_carried(
    votes: tuple[np.ndarray, np.ndarray, np.ndarray],
    carried: tuple[np.ndarray, np.ndarray],
    priors: np.ndarray,
    hiders: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    shape: tuple[int, int],
    stride: int,
    config: ScenePlaneConfig,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A view's floor votes (pixels, z-depths, certainties of the priors it sees) with the floor other
    views painted (``carried``: certainties ``(C,)``, world points ``(C, 3)``) added where this view
    sees it in front of every prior and plane prior (``priors``, ``hiders``: world points), one vote
    a grid cell: a plain floor whose own priors are too few to vote takes the floor its neighbours
    found."""
    pool = np.concatenate([carried[1], priors, hiders])
    idx, px, z = visible_points(pool, K, c2w, shape, config.zbuffer_px, config.zbuffer_rel)
    mine = idx < len(carried[1])
    idx, px, z = idx[mine], px[mine], z[mine]
    w = shape[1] // stride + 1
    cell = (px[:, 1] // stride).astype(np.int64) * w + (px[:, 0] // stride).astype(np.int64)
    _, first = np.unique(cell, return_index=True)
    cert = carried[0][idx[first]]
    return (
        np.concatenate([votes[0], px[first]]),
        np.concatenate([votes[1], z[first]]),
        np.concatenate([votes[2], cert]),
    )


def _world(pl: PlanePriors, K: np.ndarray, c2w: np.ndarray) -> np.ndarray:
    return (_camera_rays(K, pl.pixel) * pl.depth[:, None]) @ c2w[:3, :3].T + c2w[:3, 3]


def add_scene_planes(
    planes: dict[int, PlanePriors],
    priors: list,
    K: np.ndarray,
    c2w: np.ndarray,
    directions: np.ndarray,
    shape: tuple[int, int],
    plane_config: PlaneConfig,
    config: ScenePlaneConfig,
    images: dict[int, np.ndarray] | None = None,
) -> tuple[dict[int, PlanePriors], np.ndarray, np.ndarray | None, FloorSurface | None]:
    """Every view's plane priors with the scene planes painted into the cells they leave, after the
    free-space check of :func:`~sparis.priors.planes.drop_free_space_regions`.

    Two passes. The first paints, per view, the scene planes near its priors, whole colour regions
    onto their priors' plane, and walls on the floor line. The second paints plain floor regions
    (:func:`paint_floor_regions`) with the votes of the priors no plane prior of any view hides (a
    cabinet face plain in this view is painted in another, and hides the floor behind it), then
    raises walls again on the floor found so: where a region could be either, the wall wins.

    Args:
        planes: view -> its plane priors so far; priors: the views'
            :class:`~sparis.priors.build.ViewPriors`; K ``(V, 3, 3)``, c2w ``(V, 4, 4)``: all views;
            directions ``(D, 3)``: the scene's main directions, world frame; shape: images' ``(H, W)``;
            images: view -> ``(H, W, 3)`` colours for :func:`paint_regions` (None: cells near priors only).
    Returns:
        the merged plane priors, the scene planes ``(P, 5)`` (:func:`find_scene_planes`, with the floor
        found by height appended when step 1 found none), the floor ``(4,)`` ``(n, d)``, ``n`` up
        (None: no floor), and the floor's height field whose depths its plane priors took
        (``floor_surface_band_m``; None: off, no floor or too few priors near it).
    """
    with_priors = [p for p in priors if len(p.depth)]
    if not with_priors or not len(directions):
        return planes, np.zeros((0, 5)), None, None
    world, normals = [], []
    for p in with_priors:
        cam = _camera_rays(K[p.view], p.pixel) * p.depth[:, None]
        rot = c2w[p.view][:3, :3]
        world.append(cam @ rot.T + c2w[p.view][:3, 3])
        normals.append(local_normals(cam, p.pixel, config.local_neighbours) @ rot.T)
    world_all, normals_all = np.concatenate(world), np.concatenate(normals)
    depth = np.concatenate([p.depth for p in with_priors])
    certainty = np.concatenate([p.certainty for p in with_priors])
    found = find_scene_planes(world_all, depth, normals_all, directions, config)
    cams = c2w[[p.view for p in with_priors]]
    floor_at = floor_index(found, cams, config.walls or WallConfig(), world_all)
    if floor_at is None:  # floor_by_height checks what floor_index does: the new row is the floor
        lowest = floor_by_height(world_all, depth, directions, cams, config, config.walls or WallConfig())
        if lowest is not None:
            found, floor_at = np.vstack([found, lowest]), len(found)
    extents = plane_extents(world_all, depth, normals_all, found, directions, config)
    up_floor = upward(found[floor_at], cams) if floor_at is not None else None
    floor = up_floor if config.walls else None  # the walls' and the below-floor checks' floor
    s = plane_config.stride
    h, w = shape[0] // s, shape[1] // s
    margin, share = plane_config.free_margin, plane_config.max_free_fraction

    def clean(d: dict[int, PlanePriors], seen: np.ndarray) -> dict[int, PlanePriors]:
        d = {v: pl for v, pl in d.items() if len(pl.depth)}
        if floor is not None:
            d = drop_below_floor(d, K, c2w, floor, margin, share)
        return drop_free_space_regions(d, K, c2w, seen, plane_config)

    if floor is not None:  # a plane under the floor makes the floor itself look free below
        planes = drop_below_floor(planes, K, c2w, floor, margin, share)

    def inside_extents(pl: PlanePriors, v: int) -> PlanePriors:
        if config.extent_margin_m is None or not len(pl.depth):
            return pl
        return pl.subset(within_extents(pl, K[v], c2w[v], extents, directions, h * w))

    def walls(v: int, labels: np.ndarray, floor_priors: PlanePriors, taken: np.ndarray) -> PlanePriors:
        if config.walls is None or floor is None:
            return PlanePriors.empty()
        on_floor = floor_cells(floor_priors, K[v], c2w[v], floor, shape, s, config.walls)
        image = images[v] if images is not None else None
        return paint_walls(labels, on_floor, taken, K[v], c2w[v], floor, directions, s, config.walls, image)

    painted, regions, seen_points = {}, {}, {}
    for p in with_priors:
        v = p.view
        taken = _cells(planes[v], h, w, s) if v in planes else np.zeros((h, w), bool)
        # every view's priors that this view sees: a floor prior of one view supports the floor in all
        idx, px, z = visible_points(world_all, K[v], c2w[v], shape, config.zbuffer_px, config.zbuffer_rel)
        seen_points[v] = (idx, px, z)
        args = (px, z, normals_all[idx], certainty[idx], K[v], c2w[v], found)
        new = paint_scene_planes(*args, shape, s, config, taken)
        image = images[v] if images is not None else None
        if config.region_colour is not None and image is not None:
            regions[v] = colour_regions(image, s, config.region_colour, config.region_min_cells, plane_config)
            new = merge_planes(new, paint_regions(*args, regions[v], s, config, taken | _cells(new, h, w, s)))
        new = inside_extents(new, v)
        if v in regions:
            mine = merge_planes(planes.get(v), new)
            new = merge_planes(new, walls(v, regions[v], mine, taken | _cells(new, h, w, s)))
        painted[v] = new
    seen = seen_depth(priors, planes, len(K), shape, s)
    kept = clean(painted, seen)
    added: dict[int, PlanePriors] = {}
    if floor_at is not None and config.floor_core_cells is not None and regions:
        hiders = np.concatenate(
            [_world(pl, K[v], c2w[v]) for d in (planes, kept) for v, pl in d.items() if len(pl.depth)]
            or [np.zeros((0, 3))]
        )
        own = {}  # each view's votes: the priors it sees that no plane prior hides
        for v in regions:
            idx, px, z = seen_points[v]
            shown = not_hidden(px, z, hiders, K[v], c2w[v], shape, s, config.zbuffer_rel)
            own[v] = (px[shown], z[shown], certainty[idx][shown])
        carried = np.zeros(0, np.float32), np.zeros((0, 3))  # the floor painted so far: certainty, world
        for _ in range(config.floor_rounds):
            cert_now, world_now = [], []
            for v, labels in regions.items():
                votes = own[v]
                if len(carried[1]):  # the floor other views painted, where this view sees it first
                    votes = _with_carried(votes, carried, world_all, hiders, K[v], c2w[v], shape, s, config)
                mine = merge_planes(planes.get(v), kept.get(v, PlanePriors.empty()))
                mine = merge_planes(mine, added.get(v, PlanePriors.empty()))
                taken = _cells(mine, h, w, s)
                floors = paint_floor_regions(*votes, K[v], c2w[v], found, floor_at, labels, s, config, taken)
                if config.floor_inside_extent:
                    floors = inside_extents(floors, v)
                if not len(floors.depth):
                    continue
                more = walls(v, labels, merge_planes(mine, floors), taken)
                floors = floors.subset(~_cells(more, h, w, s)[_cell_rows(floors, h, w, s)])
                added[v] = merge_planes(added.get(v), merge_planes(more, floors))
                cert_now.append(floors.certainty)
                world_now.append(_world(floors, K[v], c2w[v]))
            if not world_now:
                break
            carried = np.concatenate([carried[0], *cert_now]), np.concatenate([carried[1], *world_now])
    out = dict(planes)
    for d in (kept, clean(added, seen)):
        for v, pl in d.items():
            out[v] = merge_planes(out.get(v), pl)
    surface = None
    if floor_at is not None and up_floor is not None and config.floor_surface_band_m is not None:
        surface = fit_floor_surface(
            world_all, up_floor, config.floor_surface_band_m, config.floor_surface_scale_m,
            config.floor_surface_above_m, curvature_cell_m=config.floor_surface_curvature_cell_m,
        )  # fmt: skip
        if surface is not None:
            out = {v: on_surface(pl, K[v], c2w[v], surface, floor_at, h * w) for v, pl in out.items()}
    return out, found, up_floor, surface


def on_surface(
    pl: PlanePriors, K: np.ndarray, c2w: np.ndarray, surface: FloorSurface, floor: int, cells: int
) -> PlanePriors:
    """One view's plane priors with those painted from scene plane ``floor`` moved to where their rays
    meet the floor's ``surface`` (:mod:`sparis.priors.floor_surface`); ``cells``: the view's grid cells,
    which the region labels encode (:func:`scene_plane_of`)."""
    mine = scene_plane_of(pl.region, cells) == floor
    if not mine.any():
        return pl
    dirs = _camera_rays(K, pl.pixel[mine]) @ c2w[:3, :3].T  # camera z 1: t is the z-depth
    z = surface.depth(c2w[:3, 3], dirs)
    depth = pl.depth.copy()
    ok = np.isfinite(z)
    idx = np.flatnonzero(mine)
    depth[idx[ok]] = z[ok]
    return replace(pl, depth=depth.astype(np.float32))
