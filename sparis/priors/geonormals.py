"""Normals from the images and the triangulated priors, for captures without normal maps.

No normal network can be loaded offline, so a view's normal map is built from what it has: colour
regions (4-connected grid cells of similar mean colour, as :mod:`sparis.priors.planes` grows them) and
the triangulated priors inside each region. A region's priors are split into planes by sequential
RANSAC (inliers within ``inlier_rel`` of their depth); each cell takes the plane of most of its nearest
priors, or nothing where they are off every plane. A plane must rest on priors spread in two directions
of the image (a row of priors along an edge fixes no plane). The map feeds the plane priors as an input
normal map would; cells without a plane have a zero normal. All in the view's camera frame (OpenCV axes,
metres).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy.spatial import cKDTree

from sparis.priors.planes import (
    PlaneConfig,
    _camera_rays,
    cell_centres,
    cell_grid,
    plane_regions,
    textured_cells,
)
from sparis.priors.scene_planes import ScenePlaneConfig
from sparis.priors.walls import cameras_up

DEFAULT_PLANES = PlaneConfig()


@dataclass(frozen=True)
class GeometryNormalConfig:
    """How normals are fitted to the priors of colour regions."""

    max_planes: int = 3  #: planes per colour region (sequential RANSAC)
    min_inliers: int = 8  #: priors a plane needs
    min_spread_cells: float = 1.5  #: the inliers' second principal spread in the image, in cells
    inlier_rel: float = 0.02  #: a prior is on a plane within this fraction of its depth
    samples: int = 128  #: RANSAC hypotheses per plane
    neighbours: int = 5  #: a cell takes the plane of most of its this many nearest priors
    #: ... when the nearest of them lies within this many cells: colour regions leak into neighbouring
    #: surfaces of similar paint, and on realistic seed 7 cells beyond 8 cells were 37-64 % wrong
    max_reach_cells: float = 6.0
    max_colour: float | None = 0.03  #: colour-region threshold (None: the plane config's)
    #: carry planes into other views' colour regions, onto the cells that land on the plane's cells
    propagate_by_colour: bool = True
    #: a region goes when more of its points lie in another view's free space (its free points always
    #: go): fitted planes reach past their surface a little at the edges, so the whole region is not
    #: dropped for that (realistic seed 7: plane cells 30 % of the image at 0.05, 42 % at 0.2, 93-96 %
    #: within 5 cm either way)
    max_free_fraction: float = 0.2
    seed: int = 0  #: seed of the RANSAC samples (the same priors give the same planes)
    snap_deg: float = 10.0  #: a plane's normal within this of one of the scene's main directions takes it
    #: paint the scene's large planes (floor, walls) into the cells the region planes leave (None: off)
    scene_planes: ScenePlaneConfig | None = field(default_factory=ScenePlaneConfig)
    direction_deg: float = 5.0  #: fitted normals within this of each other count as one main direction
    min_direction_share: float = 0.05  #: a main direction carries at least this share of the inliers
    #: the main direction nearest the cameras' up takes the world axis within this many degrees of it:
    #: SLAM and motion-capture frames are levelled by gravity, and the images alone tilt the floor (the
    #: cabinet's windows at 540 pixels by 3.0-4.3 degrees, past the 3 of stop 48) (None: the images'
    #: direction as fitted; a frame not levelled by gravity, e.g. COLMAP's)
    world_up_deg: float | None = 5.0
    #: once the floor took the world axis, main directions within this many degrees of horizontal (walls,
    #: furniture faces) are made horizontal: walls stand plumb in a levelled frame (None, the default: as
    #: fitted; 3 made the cabinet's wall priors better but not its F, and realistic seed 8 lost 0.009)
    plumb_deg: float | None = None
    #: in a levelled frame (world_up_deg set), the world axis nearest the cameras' up, where it lies
    #: within this many degrees of that up, joins the main directions when none lies within world_up_deg
    #: of it: a plain floor can give no region plane of its own, or one tilted past the snap (the
    #: cabinet's frames 29-57 at 540 pixels across: walls and a diagonal only; under SLAM draw 2 a
    #: direction 10.4 degrees off), and without its direction no level floor is found (None: off)
    up_axis_deg: float | None = 25.0


def _fit(points: np.ndarray) -> tuple[np.ndarray, float]:
    centre = points.mean(0)
    _, _, vt = np.linalg.svd(points - centre, full_matrices=False)
    return vt[-1], float(vt[-1] @ centre)


def region_planes(
    points: np.ndarray,
    pixel: np.ndarray,
    stride: int,
    config: GeometryNormalConfig,
    rng: np.random.Generator,
    directions: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Split one region's priors into planes.

    Args:
        points: ``(N, 3)`` camera-frame prior points (metres); pixel ``(N, 2)`` their pixels.
    Returns:
        ``(N,)`` int64 plane index of each prior (0, 1, ...; in order of support), -1 off every plane,
        and the planes ``(P, 5)`` as rows ``(n, d, inliers)`` with ``n . X = d``.
    """
    label = np.full(len(points), -1, np.int64)
    planes: list[np.ndarray] = []
    z = points[:, 2]
    free = np.flatnonzero(label < 0)
    for _ in range(config.max_planes):
        if len(free) < config.min_inliers:
            break
        best = None
        for _ in range(config.samples):
            idx = rng.choice(free, 3, replace=False)
            n = np.cross(points[idx[1]] - points[idx[0]], points[idx[2]] - points[idx[0]])
            norm = np.linalg.norm(n)
            if norm < 1e-12:
                continue
            n /= norm
            inl = free[np.abs(points[free] @ n - n @ points[idx[0]]) < config.inlier_rel * z[free]]
            if best is None or len(inl) > len(best):
                best = inl
        if best is None or len(best) < config.min_inliers:
            break
        n, d = _fit(points[best])  # refit, then take the refit's inliers once more
        best = free[np.abs(points[free] @ n - d) < config.inlier_rel * z[free]]
        if len(best) < config.min_inliers:
            break
        spread = np.linalg.svd(pixel[best] - pixel[best].mean(0), compute_uv=False)
        if spread[1] / np.sqrt(len(best)) < config.min_spread_cells * stride:
            break  # priors along a line (an edge): no plane
        n, d = _fit(points[best])
        if directions is not None and len(directions):
            cos = directions @ n
            i = int(np.argmax(np.abs(cos)))
            if abs(cos[i]) > np.cos(np.deg2rad(config.snap_deg)):
                # the fitted normal of a few noisy priors tilts; the scene's direction does not
                n = directions[i] * np.sign(cos[i])
                d = float(np.median(points[best] @ n))
                best = free[np.abs(points[free] @ n - d) < config.inlier_rel * z[free]]
                if len(best) < config.min_inliers:
                    break
                d = float(np.median(points[best] @ n))
        if d > 0:  # normals towards the camera (n . X < 0 on the plane), as the normal maps' convention
            n, d = -n, -d
        label[best] = len(planes)
        planes.append(np.concatenate([n, [d, len(best)]]))
        free = np.flatnonzero(label < 0)
    return label, np.asarray(planes).reshape(-1, 5)


def main_directions(normals: np.ndarray, weights: np.ndarray, config: GeometryNormalConfig) -> np.ndarray:
    """The scene's main plane directions (floor, walls, furniture faces) from fitted plane normals.

    Greedy: the direction with the most inlier weight within ``direction_deg`` (sign ignored), its
    weighted mean, then the next among the rest, while a direction carries ``min_direction_share``.

    Args:
        normals: ``(P, 3)`` unit normals, one frame; weights ``(P,)`` their inlier counts.
    Returns:
        ``(D, 3)`` unit directions.
    """
    out = []
    left = np.ones(len(normals), bool)
    cos_min = np.cos(np.deg2rad(config.direction_deg))
    total = weights.sum()
    while left.any():
        near = (np.abs(normals @ normals[left].T) > cos_min) & left[:, None]
        support = (near * weights[:, None]).sum(0)
        i = int(np.argmax(support))
        if support[i] < config.min_direction_share * total:
            break
        n0 = normals[left][i]
        members = near[:, i]
        signed = normals[members] * np.sign(normals[members] @ n0)[:, None]
        d = (signed * weights[members, None]).sum(0)
        out.append(d / np.linalg.norm(d))
        left &= ~members
    return np.asarray(out).reshape(-1, 3)


def geometry_normals(
    image: np.ndarray,
    K: np.ndarray,
    pixel: np.ndarray,
    depth: np.ndarray,
    planes: PlaneConfig = DEFAULT_PLANES,
    config: GeometryNormalConfig = GeometryNormalConfig(),
    directions: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """A view's normal map from its colour regions and priors.

    Args:
        image: ``(H, W, 3)`` colours; K ``(3, 3)``; pixel ``(N, 2)``, depth ``(N,)``: the view's
            triangulated priors (z, metres); directions ``(D, 3)``: main directions, camera frame.
    Returns:
        ``(H, W, 3)`` float32 unit camera-frame normals pointing towards the camera, zero where no plane,
        and the planes found ``(P, 5)``: rows ``(n, d, inliers)``.
    """
    s = planes.stride
    H, W = image.shape[:2]
    out = np.zeros((H, W, 3), np.float32)
    found: list[np.ndarray] = []
    if len(depth) < config.min_inliers:
        return out, np.zeros((0, 5))
    flat = np.zeros_like(image, dtype=np.float32)
    flat[..., 2] = 1.0  # one normal everywhere: regions by colour alone
    colour, cell_n = cell_grid(image, flat, s)
    if config.max_colour is not None:
        planes = replace(planes, max_colour=config.max_colour)
    labels = plane_regions(colour, cell_n, planes, textured_cells(image, planes))
    h, w = labels.shape
    cu = np.clip((pixel[:, 0] // s).astype(int), 0, w - 1)
    cv = np.clip((pixel[:, 1] // s).astype(int), 0, h - 1)
    inside = (pixel[:, 0] < w * s) & (pixel[:, 1] < h * s) & (pixel >= 0).all(-1)
    prior_label = np.where(inside, labels[cv, cu], -1)
    points = _camera_rays(K, pixel) * depth[:, None]
    centres = cell_centres(h, w, s)
    cell_normal = np.zeros((h * w, 3), np.float32)
    rng = np.random.default_rng(config.seed)
    flat_labels = labels.ravel()
    for region in np.unique(prior_label[prior_label >= 0]):
        on = np.flatnonzero(prior_label == region)
        if len(on) < config.min_inliers:
            continue
        plane_of, fitted = region_planes(points[on], pixel[on], s, config, rng, directions)
        if not len(fitted):
            continue
        found.append(fitted)
        cells = np.flatnonzero(flat_labels == region)
        k = min(config.neighbours, len(on))
        dist, near = cKDTree(pixel[on]).query(centres[cells], k=k)
        votes = plane_of[near.reshape(len(cells), k)]
        reach = dist.reshape(len(cells), k)[:, 0] <= config.max_reach_cells * s
        for p in range(len(fitted)):
            mine = ((votes == p).sum(1) * 2 > k) & reach  # most of the nearest priors lie on plane p
            cell_normal[cells[mine]] = fitted[p, :3]
    grid = cell_normal.reshape(h, w, 3)
    out[: h * s, : w * s] = np.repeat(np.repeat(grid, s, axis=0), s, axis=1)
    return out, np.concatenate(found) if found else np.zeros((0, 5))


def scene_directions(
    images: dict[int, np.ndarray],
    K: np.ndarray,
    c2w: np.ndarray,
    priors: dict[int, tuple[np.ndarray, np.ndarray]],
    planes: PlaneConfig = DEFAULT_PLANES,
    config: GeometryNormalConfig = GeometryNormalConfig(),
) -> np.ndarray:
    """The scene's main directions ``(D, 3)`` (world frame) from planes fitted freely in every view.

    Args:
        images: view -> ``(H, W, 3)`` colours; K ``(V, 3, 3)``, c2w ``(V, 4, 4)``: all views; priors:
            view -> triangulated ``(pixel (N, 2), z (N,))``.
    """
    views = [v for v in images if v in priors]
    first = {v: geometry_normals(images[v], K[v], *priors[v], planes, config)[1] for v in views}
    world = [f[:, :3] @ c2w[v][:3, :3].T for v, f in first.items() if len(f)]
    if not world:
        return np.zeros((0, 3))
    weights = np.concatenate([f[:, 4] for f in first.values() if len(f)])
    directions = main_directions(np.concatenate(world), weights, config)
    if config.world_up_deg is not None:
        up = cameras_up(c2w[views])
        if config.up_axis_deg is not None:
            directions = with_up_axis(directions, up, config.world_up_deg, config.up_axis_deg)
        directions = level_up(directions, up, config.world_up_deg, config.plumb_deg)
    return directions


def with_up_axis(directions: np.ndarray, up: np.ndarray, near_deg: float, reach_deg: float) -> np.ndarray:
    """``directions`` ``(D, 3)`` (unit, world frame) with the world axis nearest ``up`` ``(3,)`` (unit)
    appended, signed toward it, where that axis lies within ``reach_deg`` of ``up`` and none of the
    directions lies within ``near_deg`` of the axis (sign ignored); else unchanged. A levelled frame's
    floor lies on that axis whether its images fitted no plane to it or one tilted past ``level_up``'s
    snap (``near_deg``, the same reach): the floor pass then has the level direction to look along."""
    axis = int(np.argmax(np.abs(up)))
    if abs(float(up[axis])) < np.cos(np.deg2rad(reach_deg)):
        return directions
    if len(directions) and np.abs(directions[:, axis]).max() >= np.cos(np.deg2rad(near_deg)):
        return directions
    new = np.zeros(3)
    new[axis] = np.sign(up[axis])
    return np.vstack([directions.reshape(-1, 3), new])


def level_up(
    directions: np.ndarray, up: np.ndarray, max_deg: float, plumb_deg: float | None = None
) -> np.ndarray:
    """``directions`` ``(D, 3)`` (unit, world frame) with the one nearest ``up`` ``(3,)`` replaced by the
    world axis nearest it, sign kept, where that axis lies within ``max_deg`` of it; else unchanged.
    Where it was replaced, the others within ``plumb_deg`` of horizontal (perpendicular to that axis)
    lose their component along it: walls made plumb.

    A gravity-levelled frame (SLAM, motion capture, ScanNet's) has its up on an axis; a frame that is
    not (COLMAP's) has no axis within a few degrees of the floor but by chance, and is left alone."""
    if not len(directions):
        return directions
    k = int(np.argmax(np.abs(directions @ up)))
    axis = int(np.argmax(np.abs(directions[k])))
    if np.degrees(np.arccos(min(1.0, abs(float(directions[k, axis]))))) > max_deg:
        return directions
    out = directions.copy()
    out[k] = 0.0
    out[k, axis] = np.sign(directions[k, axis])
    if plumb_deg is not None:
        along = out[:, axis]  # sin of each direction's angle to horizontal (read before it is zeroed)
        walls = np.abs(along) < np.sin(np.radians(plumb_deg))
        walls[k] = False
        out[walls, axis] = 0.0
        out[walls] /= np.linalg.norm(out[walls], axis=1, keepdims=True)
    return out


def scene_geometry_normals(
    images: dict[int, np.ndarray],
    K: np.ndarray,
    c2w: np.ndarray,
    priors: dict[int, tuple[np.ndarray, np.ndarray]],
    planes: PlaneConfig = DEFAULT_PLANES,
    config: GeometryNormalConfig = GeometryNormalConfig(),
    directions: np.ndarray | None = None,
) -> dict[int, np.ndarray]:
    """Normal maps of every view: planes fitted with normals snapped to the scene's main directions
    (:func:`scene_directions` unless given, world frame).

    Args: as :func:`scene_directions`.
    Returns:
        view -> ``(H, W, 3)`` float32 camera-frame normal map (zero where no plane).
    """
    if directions is None:
        directions = scene_directions(images, K, c2w, priors, planes, config)
    if not len(directions):
        return {}
    # directions are world-frame rows: x_cam = R^T x_world, so rows times R
    return {
        v: geometry_normals(images[v], K[v], *priors[v], planes, config, directions @ c2w[v][:3, :3])[0]
        for v in images
        if v in priors
    }
