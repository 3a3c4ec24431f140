"""Walls from their floor line (beyond the paper): a plain painted wall gives stereo and the matcher
nothing, and no prior lies on it, yet where it meets the floor the floor's plane says where it stands.

Per view, a colour region with no plane priors of its own whose bottom edge rests on floor cells (cells
whose plane priors lie on the floor plane) is taken to be a vertical wall: the rays through that edge
meet the floor plane at its contact points, the wall's normal is the horizontal main direction along
which those points agree best, its offset their median; every cell of the region gets the depth where
its ray meets that wall. The floor is the scene plane (:mod:`sparis.priors.scene_planes`) facing up
(the world's up from the cameras' level x axes, :func:`cameras_up`) below every camera. A wrong wall
is caught by the free-space check that follows (:func:`~sparis.priors.planes.drop_free_space_regions`).
World frame for the planes, the view's camera frame (OpenCV axes) for its cells, metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sparis.priors.planes import PlanePriors, _camera_rays, _cell_map, cell_centres

#: region labels of walls painted from their floor line start here (above the scene planes' labels)
WALL_LABEL = 1 << 41


@dataclass(frozen=True)
class WallConfig:
    """How walls are raised from their floor line."""

    min_contacts: int = 4  #: a region needs this many bottom-edge cells on the floor
    max_spread_m: float = 0.03  #: ... whose contact points agree along the wall's normal this well (MAD)
    max_up_cos: float = 0.1  #: a main direction is horizontal when its |cos| with up is below this
    max_floor_deg: float = 25.0  #: the floor's normal lies within this angle of the cameras' up
    min_height_m: float = 0.2  #: ... and every camera stands at least this high above it
    #: ... and at most this share of the prior points lie under it (a cabinet's or table's top is not)
    max_below_share: float = 0.1
    below_margin_m: float = 0.1  #: ... by more than this, metres
    on_floor_rel: float = 0.02  #: a plane prior lies on the floor within this fraction of its depth
    max_taken: float = 0.5  #: regions with more of their cells holding plane priors are left alone
    min_cos: float = 0.2  #: no depth where the cell's ray grazes the wall
    certainty: float = 0.25  #: the painted cells' certainty


def cameras_up(c2w: np.ndarray, min_spread: float = 0.05) -> np.ndarray:
    """``(3,)`` the world's up axis from the cameras (``c2w (V, 4, 4)``, OpenCV axes), unit.

    People hold cameras level, so up is the direction most orthogonal to every camera's x axis (the
    least eigenvector of their second moment), signed to agree with the cameras' mean -y axis. Their
    mean -y axis alone tilts with the cameras' pitch: on a half-walk round the TUM cabinet, looking
    down at it, it lay 30 degrees off the floor's normal. Where the x axes do not spread (a walk in
    one direction; their second eigenvalue under ``min_spread``), up is the mean -y axis with its part
    along their dominant x direction taken out."""
    minus_y = -c2w[:, :3, 1].mean(0)
    x = c2w[:, :3, 0]
    values, vectors = np.linalg.eigh(x.T @ x / max(len(x), 1))
    if values[1] >= min_spread:
        up = vectors[:, 0]
    else:
        along = vectors[:, 2]
        up = minus_y - (minus_y @ along) * along
    up = up * (1.0 if float(up @ minus_y) >= 0 else -1.0)
    return up / max(float(np.linalg.norm(up)), 1e-12)


def below_share(points: np.ndarray, n: np.ndarray, d: float, margin: float) -> float:
    """The share of ``points (N, 3)`` more than ``margin`` under the plane ``n . X = d`` (``n`` up)."""
    return float((points @ n - d < -margin).mean()) if len(points) else 0.0


def floor_index(
    planes: np.ndarray, c2w: np.ndarray, config: WallConfig, points: np.ndarray | None = None
) -> int | None:
    """Which of the scene ``planes`` ``(P, 5)`` (``n . X = d``, inliers) is the floor: the one with most
    inliers whose normal is within ``max_floor_deg`` of the world's up (:func:`cameras_up`, ``c2w
    (V, 4, 4)``), below every camera and, given the prior ``points (N, 3)``, with at most
    ``max_below_share`` of them under it (nothing a camera sees lies under the floor: a walk round a
    cabinet whose floor gave few priors found the cabinet's top instead); None when none is."""
    up = cameras_up(c2w)
    best = None
    for i, row in enumerate(planes):
        n, d = row[:3], row[3]
        cos = float(n @ up)
        if abs(cos) < np.cos(np.deg2rad(config.max_floor_deg)):
            continue
        s = np.sign(cos)
        heights = c2w[:, :3, 3] @ (s * n) - s * d
        if not (heights >= config.min_height_m).all() or (best is not None and row[4] <= planes[best, 4]):
            continue
        below = 0.0 if points is None else below_share(points, s * n, s * d, config.below_margin_m)
        if below <= config.max_below_share:
            best = i
    return best


def upward(plane: np.ndarray, c2w: np.ndarray) -> np.ndarray:
    """``(4,)`` the plane row ``(n, d, ...)`` as ``(n, d)`` with ``n`` toward :func:`cameras_up`."""
    s = np.sign(float(plane[:3] @ cameras_up(c2w)))
    return np.concatenate([s * plane[:3], [s * plane[3]]])


def below_floor(
    pl: PlanePriors, K: np.ndarray, c2w: np.ndarray, floor: np.ndarray, margin: float
) -> np.ndarray:
    """``(Q,)`` which of a view's plane priors ``pl`` (camera ``K``, ``c2w``) lie beyond the ``floor``
    ``(4,)`` along their rays by more than ``margin`` (a fraction of the floor's depth there): nothing
    a camera sees lies under the floor."""
    rays = _camera_rays(K, pl.pixel)
    dot = rays @ (c2w[:3, :3].T @ floor[:3])
    z = (floor[3] - floor[:3] @ c2w[:3, 3]) / np.where(np.abs(dot) > 1e-9, dot, 1e-9)
    return (z > 0) & (pl.depth > z * (1 + margin))


def drop_below_floor(
    planes: dict[int, PlanePriors],
    K: np.ndarray,
    c2w: np.ndarray,
    floor: np.ndarray,
    margin: float,
    share: float,
) -> dict[int, PlanePriors]:
    """Each view's plane priors without the regions of which more than ``share`` lie under the floor
    (:func:`below_floor`; a plane fitted to a few priors, tilted through the floor) and without the
    under-floor priors of the rest. ``K`` ``(V, 3, 3)``, ``c2w`` ``(V, 4, 4)``: all views."""
    out = {}
    for v, pl in planes.items():
        below = below_floor(pl, K[v], c2w[v], floor, margin)
        keep = ~below
        for label in np.unique(pl.region[below]):
            mine = pl.region == label
            if below[mine].mean() > share:
                keep &= ~mine
        out[v] = pl if keep.all() else pl.subset(keep)
    return out


def floor_cells(
    pl: PlanePriors,
    K: np.ndarray,
    c2w: np.ndarray,
    floor: np.ndarray,
    shape: tuple[int, int],
    stride: int,
    config: WallConfig,
) -> np.ndarray:
    """``(h, w)`` bool: the cells of a view's plane priors ``pl`` (camera ``K``, ``c2w``, image
    ``shape``) that lie on ``floor`` ``(4,)``."""
    h, w = shape[0] // stride, shape[1] // stride
    if not len(pl.depth):
        return np.zeros((h, w), bool)
    world = (_camera_rays(K, pl.pixel) * pl.depth[:, None]) @ c2w[:3, :3].T + c2w[:3, 3]
    on = np.abs(world @ floor[:3] - floor[3]) < config.on_floor_rel * pl.depth
    return _cell_map(pl.subset(on), h, w, stride) >= 0


def floor_line_rows(image: np.ndarray, rows: np.ndarray, cols: np.ndarray, stride: int) -> np.ndarray:
    """Where a wall meets the floor, to the pixel: ``(E,)`` image rows (the edge between two pixel rows,
    in pixel coordinates) of the wall-to-floor step in the two cells ``(rows, cols)`` (the wall's, each
    ``(E,)``) and ``(rows + 1, cols)`` (the floor's below) of an ``(H, W, 3)`` image.

    The cells' bottom edge is up to a cell above the floor line (the cell the line crosses is
    textured, so the floor's), which puts the wall up to a cell's ray behind (realistic seed 9: a median
    0.1-5.8 cm per view; the cell centre below: 0.5-7.7 cm in front). Each pixel row of the two cells
    gets its mean colour and roughness (mean absolute horizontal grey difference); the step is the row
    split with the least squared deviation from the two halves' means, each feature scaled by its spread
    over the two cells."""
    n = 2 * stride
    y = rows[:, None, None] * stride + np.arange(n)[:, None]  # (E, 2s, 1) pixel rows
    x = cols[:, None, None] * stride + np.arange(stride + 1)  # (E, 1, s + 1): the cells' and one more
    x = np.minimum(x, image.shape[1] - 1)  # at the image's edge the extra column repeats the last
    strip = image[y, x].astype(np.float64) / (255.0 if image.dtype == np.uint8 else 1.0)  # (E, 2s, s+1, 3)
    grey = strip.mean(-1)
    rough = np.abs(np.diff(grey, axis=2)).mean(2)  # (E, 2s)
    feats = np.concatenate([strip[:, :, :stride].mean(2), rough[..., None]], -1)
    feats = (feats - feats.mean(1, keepdims=True)) / (feats.std(1, keepdims=True) + 1e-6)
    # squared deviation of every split k (rows [0, k) and [k, 2s)) from the two halves' means
    csum, csq = np.cumsum(feats, 1), np.cumsum(feats**2, 1)
    k = np.arange(1, n)
    top = csq[:, k - 1] - csum[:, k - 1] ** 2 / k[:, None]
    rest_sum, rest_sq = csum[:, -1:] - csum[:, k - 1], csq[:, -1:] - csq[:, k - 1]
    bottom = rest_sq - rest_sum**2 / (n - k)[:, None]
    best = np.argmin((top + bottom).sum(-1), 1) + 1
    best[(feats == 0).all((1, 2))] = stride  # two cells of one flat colour show no line: their edge
    return rows * stride + best - 0.5


def paint_walls(
    labels: np.ndarray,
    on_floor: np.ndarray,
    taken: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    floor: np.ndarray,
    directions: np.ndarray,
    stride: int,
    config: WallConfig,
    image: np.ndarray | None = None,
) -> PlanePriors:
    """One view's wall priors.

    Args:
        labels: ``(h, w)`` colour regions of its grid cells (-1: none); on_floor: ``(h, w)`` its floor
        cells (:func:`floor_cells`); taken: ``(h, w)`` cells that hold plane priors already; K ``(3,
        3)``, c2w ``(4, 4)``; floor ``(4,)`` ``(n, d)``, n up (:func:`upward`); directions ``(D, 3)``
        the scene's main directions, world frame; stride: the grid cell in pixels; image: ``(H, W, 3)``
        its colours, which place the floor line to the pixel (:func:`floor_line_rows`; None: the cells'
        edge).
    Returns:
        one depth per painted cell centre, region ``WALL_LABEL + region``.
    """
    h, w = labels.shape
    rot, origin = c2w[:3, :3], c2w[:3, 3]
    walls = [m for m in directions if abs(float(m @ floor[:3])) < config.max_up_cos]
    centres = cell_centres(h, w, stride)
    flat = labels.ravel()
    out_px, out_z, out_r = [], [], []
    for region in np.unique(flat[flat >= 0]) if walls else []:
        cells = np.flatnonzero(flat == region)
        if taken.ravel()[cells].mean() > config.max_taken:
            continue
        rows, cols = np.divmod(cells, w)
        edge = rows + 1 < h
        edge[edge] = on_floor[rows[edge] + 1, cols[edge]] & (labels[rows[edge] + 1, cols[edge]] != region)
        if edge.sum() < config.min_contacts:
            continue
        # the contact points: the rays through the cells' bottom edges meet the floor
        line = (
            (rows[edge] + 1) * stride - 0.5
            if image is None
            else floor_line_rows(image, rows[edge], cols[edge], stride)
        )
        pixel = np.stack([cols[edge] * stride + (stride - 1) / 2, line], -1)
        rays = _camera_rays(K, pixel) @ rot.T
        denom = rays @ floor[:3]
        t = (floor[3] - origin @ floor[:3]) / np.where(np.abs(denom) > 1e-9, denom, 1e-9)
        contacts = origin + t[t > 0, None] * rays[t > 0]
        if len(contacts) < config.min_contacts:
            continue
        offsets = [contacts @ m for m in walls]
        spread = [float(np.median(np.abs(o - np.median(o)))) for o in offsets]
        k = int(np.argmin(spread))
        if spread[k] > config.max_spread_m:
            continue
        n, d = walls[k], float(np.median(offsets[k]))
        free = cells[~taken.ravel()[cells]]
        cam_rays = _camera_rays(K, centres[free])
        dot = cam_rays @ (rot.T @ n)
        z = (d - origin @ n) / np.where(np.abs(dot) > 1e-9, dot, 1e-9)
        above = (origin + z[:, None] * (cam_rays @ rot.T)) @ floor[:3] - floor[3] > -config.max_spread_m
        ok = (z > 0) & (np.abs(dot) / np.linalg.norm(cam_rays, axis=1) >= config.min_cos) & above
        if ok.any():
            out_px.append(centres[free[ok]])
            out_z.append(z[ok])
            out_r.append(np.full(ok.sum(), WALL_LABEL + int(region), np.int64))
    if not out_px:
        return PlanePriors.empty()
    depth = np.concatenate(out_z).astype(np.float32)
    return PlanePriors(
        np.concatenate(out_px).astype(np.float32),
        depth,
        np.full(len(depth), config.certainty, np.float32),
        np.concatenate(out_r),
        len(out_px),
    )
