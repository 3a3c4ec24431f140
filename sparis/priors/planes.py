"""Plane priors (beyond the paper): spread the sparse triangulated depths over textureless planes.

Matches are rare on painted walls, so the depth and reprojection losses leave them to colour alone and
they drift. A normal map (input or estimated) shows where the image is one plane: grid cells whose
normals and colours agree with their neighbours join one region. A region holding enough triangulated
priors that agree on one plane (normal from the map, offset the median of the priors) gets a depth at
every cell by intersecting the cell's ray with that plane, unless the cell's nearest prior is off the
plane (the region leaked into another surface). Regions whose priors disagree (two parallel surfaces at
different depths) get nothing. All in one view's camera frame (OpenCV axes, metres).

A region can still span two parallel surfaces of one colour with priors on only one of them; its plane
then floats in front of the other. Such planes cross space other views saw through to their own priors:
:func:`drop_free_space_regions` removes regions with points there.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import torch
from scipy.ndimage import median_filter
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from sparis.geometry.camera import pixels_to_camera_directions, project
from sparis.mesh.fusion import splat_depths


@dataclass(frozen=True)
class PlaneConfig:
    """How plane priors are grown (angles in degrees, colours in [0, 1])."""

    stride: int = 8  #: grid cell size in pixels
    max_angle_deg: float = 4.0  #: neighbouring cells join when their normals differ by less
    max_colour: float = 0.06  #: ... and their mean colours differ by less (mean absolute, per channel)
    min_cells: int = 40  #: smaller regions are ignored
    min_priors: int = 4  #: a region needs this many triangulated priors on its plane
    inlier_rel: float = 0.03  #: a prior is on the plane within this fraction of its depth
    min_inlier_fraction: float = 0.6  #: of the region's priors, else the region is not one plane
    min_cos: float = 0.2  #: skip cells whose ray grazes the plane (|cos| below this)
    certainty: float = 0.5  #: plane priors get this times the median certainty of their inliers
    free_margin: float = 0.05  #: a point this fraction nearer than another view's prior is in free space
    max_free_fraction: float = 0.05  #: regions with more of their checked points in free space are dropped
    drop_off_plane: bool = True  #: leave out triangulated priors inside a plane's region but off it
    propagate: bool = True  #: carry planes into other views' regions that see the same plane
    min_overlap_cells: int = 10  #: ... when this many of the region's cells land on the plane there
    max_colour_views: float = 0.1  #: ... and the two regions' mean colours differ by less
    #: plain and textured cells never join one region (None: off): a cell is textured when the standard
    #: deviation of its grey levels (0-1, the median over its 3 x 3 cells) exceeds this, or
    #: ``texture_noise`` times the image's 10th percentile of it (its noise, which on real cameras may
    #: exceed this floor). A dark textured floor's mean colour runs into a dark plain wall's: on
    #: realistic seed 9 the floor's region, and its plane, rose 5-6 cells up two walls, 40-50 cm behind
    #: them (floor cells' deviation 3.5-27 / 255, plain walls' 0.5-2.1 / 255, 5th to 95th percentile)
    texture_std: float | None = 3 / 255
    texture_noise: float = 2.0  #: see texture_std


@dataclass
class PlanePriors:
    """Depths one view's plane regions give its grid cells."""

    pixel: np.ndarray  #: (Q, 2) float32 cell-centre pixels
    depth: np.ndarray  #: (Q,) float32 z-depth, metres
    certainty: np.ndarray  #: (Q,) float32
    region: np.ndarray  #: (Q,) int64 the region (plane) of each point
    regions: int  #: planes accepted
    #: (M,) int64 indices of the view's triangulated priors inside a region but off its plane
    off_plane: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    off_region: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  #: (M,) their regions

    @classmethod
    def empty(cls) -> PlanePriors:
        """No plane priors."""
        f32 = np.zeros(0, np.float32)
        return cls(np.zeros((0, 2), np.float32), f32, f32.copy(), np.zeros(0, np.int64), 0)

    def off_plane_below(self, n: int) -> PlanePriors:
        """These priors with only the off-plane indices below ``n`` (the view's own triangulated priors,
        when the plane fits ran on more points than those)."""
        keep = self.off_plane < n
        return replace(self, off_plane=self.off_plane[keep], off_region=self.off_region[keep])

    def subset(self, keep: np.ndarray) -> PlanePriors:
        region = self.region[keep]
        off = np.isin(self.off_region, region)
        return PlanePriors(
            self.pixel[keep],
            self.depth[keep],
            self.certainty[keep],
            region,
            len(np.unique(region)),
            self.off_plane[off],
            self.off_region[off],
        )


def cell_grid(image: np.ndarray, normals: np.ndarray, stride: int) -> tuple[np.ndarray, np.ndarray]:
    """Block means of an ``(H, W, 3)`` image (0-255 or 0-1) and ``(H, W, 3)`` unit normal map over
    ``stride`` x ``stride`` cells -> colours ``(h, w, 3)`` in [0, 1] and unit normals ``(h, w, 3)``
    (zero where the map has no normal)."""
    h, w = image.shape[0] // stride, image.shape[1] // stride

    def blocks(a: np.ndarray) -> np.ndarray:
        a = a[: h * stride, : w * stride].astype(np.float64)
        return a.reshape(h, stride, w, stride, 3).mean(axis=(1, 3))

    colour = blocks(image) / (255.0 if image.dtype == np.uint8 else 1.0)
    n = blocks(normals)
    norm = np.linalg.norm(n, axis=-1, keepdims=True)
    return colour, np.where(norm > 0.5, n / np.maximum(norm, 1e-9), 0.0)


def textured_cells(image: np.ndarray, config: PlaneConfig) -> np.ndarray | None:
    """``(h, w)`` bool: which ``stride`` x ``stride`` cells of an ``(H, W, 3)`` image (0-255 or 0-1) are
    textured (``config.texture_std``, None when that is off)."""
    if config.texture_std is None:
        return None
    s = config.stride
    h, w = image.shape[0] // s, image.shape[1] // s
    grey = image[: h * s, : w * s].astype(np.float64).mean(-1) / (255.0 if image.dtype == np.uint8 else 1.0)
    std = grey.reshape(h, s, w, s).std(axis=(1, 3))
    # the median of each cell's 3 x 3 neighbourhood: a mottled wall's cells straddle any threshold one by
    # one, and the classes, salt and pepper, would break it into specks; the median keeps edges
    std = median_filter(std, size=3, mode="nearest")
    noise = float(np.percentile(std, 10)) if std.size else 0.0
    return std > max(config.texture_std, config.texture_noise * noise)


def plane_regions(
    colour: np.ndarray, normals: np.ndarray, config: PlaneConfig, textured: np.ndarray | None = None
) -> np.ndarray:
    """Label ``(h, w)`` cells: 4-connected cells with agreeing normals and colours (and, given
    ``textured (h, w)`` from :func:`textured_cells`, both textured or both plain) share a label; cells
    in regions smaller than ``min_cells`` (and cells without a normal) get -1."""
    h, w = colour.shape[:2]
    ids = np.arange(h * w).reshape(h, w)
    cos_min = np.cos(np.deg2rad(config.max_angle_deg))
    valid = np.linalg.norm(normals, axis=-1) > 0.5
    rows, cols = [], []
    for a, b in (
        ((slice(None), slice(0, -1)), (slice(None), slice(1, None))),
        ((slice(0, -1),), (slice(1, None),)),
    ):
        same = (normals[a] * normals[b]).sum(-1) > cos_min
        same &= np.abs(colour[a] - colour[b]).mean(-1) < config.max_colour
        same &= valid[a] & valid[b]
        if textured is not None:
            same &= textured[a] == textured[b]
        rows.append(ids[a][same])
        cols.append(ids[b][same])
    r, c = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(len(r)), (r, c)), shape=(h * w, h * w))
    _, labels = connected_components(graph, directed=False)
    counts = np.bincount(labels)
    labels = np.where((counts[labels] >= config.min_cells) & valid.ravel(), labels, -1)
    return labels.reshape(h, w)


def cell_centres(h: int, w: int, stride: int) -> np.ndarray:
    """Pixel centres ``(h * w, 2)`` of an ``(h, w)`` cell grid, row-major."""
    ys, xs = np.mgrid[0:h, 0:w]
    return np.stack([xs * stride + (stride - 1) / 2, ys * stride + (stride - 1) / 2], -1).reshape(-1, 2)


def _camera_rays(K: np.ndarray, pixel: np.ndarray) -> np.ndarray:
    """``(N, 2)`` pixels -> ``(N, 3)`` camera-frame directions with z = 1 (float64)."""
    Kt = torch.as_tensor(K, dtype=torch.float64)
    return pixels_to_camera_directions(Kt, torch.as_tensor(pixel, dtype=torch.float64)).numpy()


def plane_priors(
    image: np.ndarray,
    normals: np.ndarray,
    K: np.ndarray,
    pixel: np.ndarray,
    depth: np.ndarray,
    certainty: np.ndarray,
    config: PlaneConfig = PlaneConfig(),
) -> PlanePriors:
    """Plane priors of one view.

    Args:
        image: ``(H, W, 3)`` colours; normals: ``(H, W, 3)`` unit normals, camera frame.
        K: ``(3, 3)``; pixel ``(N, 2)``, depth ``(N,)`` (z, metres), certainty ``(N,)``: the view's
            triangulated priors.
    """
    s = config.stride
    colour, cell_n = cell_grid(image, normals, s)
    labels = plane_regions(colour, cell_n, config, textured_cells(image, config))
    h, w = labels.shape
    empty = PlanePriors.empty()
    if len(depth) == 0 or (labels < 0).all():
        return empty
    cu, cv = (
        np.clip((pixel[:, 0] // s).astype(int), 0, w - 1),
        np.clip((pixel[:, 1] // s).astype(int), 0, h - 1),
    )
    inside = (pixel[:, 0] < w * s) & (pixel[:, 1] < h * s) & (pixel >= 0).all(-1)
    # priors in cells on a region's border may lie on the neighbouring surface: only interior cells count
    pad = np.pad(labels, 1, mode="edge")
    interior = (
        (pad[:-2, 1:-1] == labels)
        & (pad[2:, 1:-1] == labels)
        & (pad[1:-1, :-2] == labels)
        & (pad[1:-1, 2:] == labels)
    )
    prior_label = np.where(inside & interior[cv, cu], labels[cv, cu], -1)
    points = _camera_rays(K, pixel) * depth[:, None]  # z-depth lifts the z = 1 direction
    centres = cell_centres(h, w, s)
    cell_rays = _camera_rays(K, centres)
    out_px, out_z, out_c, out_r, off, off_r, regions = [], [], [], [], [], [], 0
    flat_labels, flat_n = labels.ravel(), cell_n.reshape(-1, 3)
    for label in np.unique(prior_label[prior_label >= 0]):
        on = prior_label == label
        if on.sum() < config.min_priors:
            continue
        cells = flat_labels == label
        n = flat_n[cells].mean(0)
        n /= np.linalg.norm(n)
        offsets = points[on] @ n  # the plane is n . X = offset
        offset = np.median(offsets)
        inlier = np.abs(offsets - offset) < config.inlier_rel * depth[on]
        if inlier.sum() < config.min_priors or inlier.mean() < config.min_inlier_fraction:
            continue
        offset = np.median(offsets[inlier])
        r = cell_rays[cells]
        cos = (r @ n) / np.linalg.norm(r, axis=-1)
        z = offset / np.where(np.abs(cos) > 1e-9, r @ n, 1e-9)
        ok = (np.abs(cos) >= config.min_cos) & (z > 0)
        # a region can leak into another surface of the same normal (a table top into the floor): cells
        # whose nearest prior in the region (border cells included) is off the plane are left out
        near = inside & (labels[cv, cu] == label)
        agree = np.abs(points[near] @ n - offset) < config.inlier_rel * depth[near]
        _, nearest = cKDTree(pixel[near]).query(centres[cells])
        ok &= agree[nearest]
        if not ok.any():
            continue
        regions += 1
        out_px.append(centres[cells][ok])
        out_z.append(z[ok])
        out_c.append(np.full(ok.sum(), config.certainty * np.median(certainty[on][inlier])))
        out_r.append(np.full(ok.sum(), label, np.int64))
        off.append(np.flatnonzero(near)[~agree])
        off_r.append(np.full((~agree).sum(), label, np.int64))
    if not out_px:
        return empty
    f32 = lambda parts: np.concatenate(parts).astype(np.float32)  # noqa: E731
    return PlanePriors(
        f32(out_px),
        f32(out_z),
        f32(out_c),
        np.concatenate(out_r),
        regions,
        np.concatenate(off).astype(np.int64),
        np.concatenate(off_r),
    )


def sample_view_maps(
    points: np.ndarray, K: np.ndarray, c2w: np.ndarray, maps: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Each view's z-depth of world points and its map's value at their (rounded) pixel.

    Args:
        points: ``(Q, 3)`` world, metres; K ``(V, 3, 3)``, c2w ``(V, 4, 4)``; maps ``(V, H, W)``.
    Returns:
        ``z (V, Q)`` and ``value (V, Q)``, NaN where the point is behind the view or outside its image.
    """
    h, w = maps.shape[1:]
    X = torch.as_tensor(points, dtype=torch.float64)
    zs = np.full((len(K), len(points)), np.nan)
    values = np.full((len(K), len(points)), np.nan)
    for v in range(len(K)):
        uv_t, z_t = project(
            torch.as_tensor(K[v], dtype=torch.float64), torch.as_tensor(c2w[v], dtype=torch.float64), X
        )
        z = z_t.numpy()
        uv = np.nan_to_num(uv_t.numpy(), nan=-1.0, posinf=-1.0, neginf=-1.0)
        uv[z <= 0] = -1.0  # behind the camera: no pixel
        u = np.round(np.clip(uv[:, 0], -1, w)).astype(int)
        r = np.round(np.clip(uv[:, 1], -1, h)).astype(int)
        ok = (z > 0) & (u >= 0) & (u < w) & (r >= 0) & (r < h)
        zs[v, ok] = z[ok]
        values[v, ok] = maps[v][r[ok], u[ok]]
    return zs, values


def in_free_space(
    points: np.ndarray, K: np.ndarray, c2w: np.ndarray, depth_maps: np.ndarray, margin: float
) -> tuple[np.ndarray, np.ndarray]:
    """Which world points lie where some view saw past them to a prior.

    Args:
        points: ``(Q, 3)`` world, metres; K ``(V, 3, 3)``, c2w ``(V, 4, 4)``; depth_maps ``(V, H, W)``
            z-depth, NaN where the view has no prior.
        margin: a point counts as free when nearer than ``(1 - margin)`` times the view's depth there.
    Returns:
        ``free (Q,)`` bool and ``checked (Q,)`` bool (some view has a prior depth where the point projects).
    """
    z, seen = sample_view_maps(points, K, c2w, depth_maps)
    known = np.isfinite(seen)
    with np.errstate(invalid="ignore"):
        free = known & (z < (1 - margin) * seen)
    return free.any(0), known.any(0)


def drop_free_space_regions(
    planes: dict[int, PlanePriors],
    K: np.ndarray,
    c2w: np.ndarray,
    depth_maps: np.ndarray,
    config: PlaneConfig = PlaneConfig(),
) -> dict[int, PlanePriors]:
    """Drop each view's regions whose checked points lie in free space more often than
    ``max_free_fraction``, and the free points of the rest.

    Args:
        planes: view -> its plane priors; K, c2w, depth_maps: all views, indexed by view (see
            :func:`in_free_space`).
    """
    out = {}
    for v, pl in planes.items():
        if not len(pl.depth):
            continue
        cam = _camera_rays(K[v], pl.pixel) * pl.depth[:, None]
        world = cam @ c2w[v][:3, :3].T + c2w[v][:3, 3]
        free, checked = in_free_space(world, K, c2w, depth_maps, config.free_margin)
        keep = ~free
        for label in np.unique(pl.region):
            m = pl.region == label
            if free[m].sum() > config.max_free_fraction * max(1, checked[m].sum()):
                keep &= ~m
        if keep.any():
            out[v] = pl.subset(keep)
    return out


def _world_planes(pl: PlanePriors, K: np.ndarray, c2w: np.ndarray) -> dict[int, tuple[np.ndarray, float]]:
    """Each region of one view's plane priors as a world plane ``n . X = d`` (unit ``n``)."""
    world = (_camera_rays(K, pl.pixel) * pl.depth[:, None]) @ c2w[:3, :3].T + c2w[:3, 3]
    out = {}
    for label in np.unique(pl.region):
        pts = world[pl.region == label]
        if len(pts) < 3:
            continue
        centre = pts.mean(0)
        _, sv, vt = np.linalg.svd(pts - centre, full_matrices=False)
        if sv[1] < 1e-6 * max(sv[0], 1e-12):  # collinear cells: no plane
            continue
        out[int(label)] = (vt[-1], float(vt[-1] @ centre))
    return out


def plane_normals(pl: PlanePriors, K: np.ndarray) -> np.ndarray:
    """``(Q,)`` camera-frame unit normal of each plane prior's plane, towards the camera (``n . X < 0``),
    from the plane through its region's cells (exact: each cell's depth is its ray's intersection with
    that plane); zero for regions of collinear cells. K ``(3, 3)``."""
    out = np.zeros((len(pl.depth), 3), np.float32)
    cam = _camera_rays(K, pl.pixel) * pl.depth[:, None]
    for label in np.unique(pl.region):
        m = pl.region == label
        pts = cam[m]
        if len(pts) < 3:
            continue
        centre = pts.mean(0)
        _, sv, vt = np.linalg.svd(pts - centre, full_matrices=False)
        if sv[1] < 1e-6 * max(sv[0], 1e-12):
            continue
        n = vt[-1] * (-1.0 if vt[-1] @ centre > 0 else 1.0)
        out[m] = n
    return out


def _cell_map(pl: PlanePriors, h: int, w: int, stride: int) -> np.ndarray:
    """``(h, w)`` region label of each cell holding a plane depth, -1 elsewhere."""
    out = np.full((h, w), -1, np.int64)
    out[(pl.pixel[:, 1] // stride).astype(int), (pl.pixel[:, 0] // stride).astype(int)] = pl.region
    return out


def propagate_planes(
    planes: dict[int, PlanePriors],
    images: dict[int, np.ndarray],
    normals: dict[int, np.ndarray],
    priors: dict[int, tuple[np.ndarray, np.ndarray]],
    K: np.ndarray,
    c2w: np.ndarray,
    config: PlaneConfig = PlaneConfig(),
    colour_regions: float | None = None,
) -> dict[int, PlanePriors]:
    """Carry planes found in some views into regions of other views that see the same plane.

    A plain wall has few matches, so most views that see it find no plane of their own. A region of view
    t without a plane takes view s's plane when the normals agree, the mean colours agree, and of the
    region's cells that land (on that plane) in front of camera s inside its image, at least
    ``min_overlap_cells`` and ``min_inlier_fraction`` fall on the cells of that plane in s. Cells that land
    inside s's image elsewhere (occluded there, or another surface) get nothing; cells outside it extend
    the plane. Where the region has priors of its own they must agree, as in :func:`plane_priors`.

    With ``colour_regions`` (normal maps fitted to the priors, which have no normal where a view has no
    priors) the target's regions are grown by colour alone at that threshold, no normal is compared,
    and only cells that land on the plane's cells in s take it: colour regions leak into neighbouring
    surfaces, so nothing is extended past what s saw.

    Args:
        planes: view -> its plane priors; images, normals: view -> ``(H, W, 3)`` colours and camera-frame
            unit normals (the candidate views); priors: view -> triangulated ``(pixel (N, 2), z (N,))``;
            K ``(V, 3, 3)``, c2w ``(V, 4, 4)``: all views.
    Returns:
        view -> plane priors of the regions that took a plane (region labels are the target view's).
    """
    s = config.stride
    cos_min = np.cos(np.deg2rad(config.max_angle_deg))
    sources = []  # (view, label, world normal, offset, region colour, certainty)
    maps = {}
    for v, pl in planes.items():
        h, w = images[v].shape[0] // s, images[v].shape[1] // s
        maps[v] = _cell_map(pl, h, w, s)
        colour, _ = cell_grid(images[v], normals[v], s)
        for label, (n, d) in _world_planes(pl, K[v], c2w[v]).items():
            sources.append(
                (v, label, n, d, colour[maps[v] == label].mean(0), float(pl.certainty[pl.region == label][0]))
            )
    out = {}
    for t in images:
        colour, cell_n = cell_grid(images[t], normals[t], s)
        if colour_regions is not None:
            cell_n = np.zeros_like(cell_n)
            cell_n[..., 2] = 1.0
            labels = plane_regions(
                colour, cell_n, replace(config, max_colour=colour_regions), textured_cells(images[t], config)
            )
            h, w = labels.shape
            if t in maps:  # cells with a plane of t's own keep it; labels past t's own ones
                labels = np.where((labels >= 0) & (maps[t] < 0), labels + h * w, -1)
        else:
            labels = plane_regions(colour, cell_n, config, textured_cells(images[t], config))
        h, w = labels.shape
        centres = cell_centres(h, w, s)
        rays = _camera_rays(K[t], centres)
        rot, origin = c2w[t][:3, :3], c2w[t][:3, 3]
        own = set(planes[t].region.tolist()) if t in planes else set()
        px_t, z_t = priors.get(t, (np.zeros((0, 2)), np.zeros(0)))
        prior_cell = np.clip((px_t[:, 1] // s).astype(int), 0, h - 1) * w + np.clip(
            (px_t[:, 0] // s).astype(int), 0, w - 1
        )
        parts: list[tuple[np.ndarray, np.ndarray, float, int, np.ndarray]] = []
        for label in np.unique(labels[labels >= 0]):
            if label in own:
                continue
            cells = np.flatnonzero(labels.ravel() == label)
            n_t = rot @ cell_n.reshape(-1, 3)[cells].mean(0)
            n_t /= np.linalg.norm(n_t)
            mean_colour = colour.reshape(-1, 3)[cells].mean(0)
            best = None
            for v, src_label, n, d, src_colour, cert in sources:
                if v == t or (colour_regions is None and abs(n @ n_t) < cos_min):
                    continue
                if np.abs(mean_colour - src_colour).mean() >= config.max_colour_views:
                    continue
                # the plane in t's camera frame: n_c . X = d_c
                n_c, d_c = rot.T @ n, d - n @ origin
                r = rays[cells]
                z = d_c / np.where(np.abs(r @ n_c) > 1e-9, r @ n_c, 1e-9)
                ok = (np.abs(r @ n_c) / np.linalg.norm(r, axis=-1) >= config.min_cos) & (z > 0)
                world = (r * z[:, None]) @ rot.T + origin
                uv_t, zs_t = project(
                    torch.as_tensor(K[v], dtype=torch.float64),
                    torch.as_tensor(c2w[v], dtype=torch.float64),
                    torch.as_tensor(world, dtype=torch.float64),
                )
                uv = np.nan_to_num(uv_t.numpy(), nan=-1.0)
                hs, ws = maps[v].shape
                cu, cv = np.floor(uv[:, 0] / s).astype(int), np.floor(uv[:, 1] / s).astype(int)
                inside = (zs_t.numpy() > 0) & (cu >= 0) & (cu < ws) & (cv >= 0) & (cv < hs)
                member = np.zeros(len(cells), bool)
                member[inside] = maps[v][cv[inside], cu[inside]] == src_label
                member &= ok
                seen = (inside & ok).sum()
                if (
                    member.sum() < config.min_overlap_cells
                    or member.sum() < config.min_inlier_fraction * seen
                ):
                    continue
                if best is None or member.sum() > best[0]:
                    extend = ~inside if colour_regions is None else np.zeros_like(inside)
                    best = (member.sum(), z, ok & (member | extend), n_c, d_c, cert)
            if best is None:
                continue
            _, z, keep, n_c, d_c, cert = best
            near = np.isin(prior_cell, cells)
            off = np.zeros(0, np.int64)
            if near.any():  # the region's own priors must agree with the carried plane
                pts = _camera_rays(K[t], px_t[near]) * z_t[near][:, None]
                agree = np.abs(pts @ n_c - d_c) < config.inlier_rel * z_t[near]
                if agree.mean() < config.min_inlier_fraction:
                    continue
                _, nearest = cKDTree(px_t[near]).query(centres[cells])
                keep &= agree[nearest]
                off = np.flatnonzero(near)[~agree]
            if keep.any():
                parts.append((centres[cells][keep], z[keep], cert, int(label), off))
        if parts:
            out[t] = PlanePriors(
                np.concatenate([p[0] for p in parts]).astype(np.float32),
                np.concatenate([p[1] for p in parts]).astype(np.float32),
                np.concatenate([np.full(len(p[1]), p[2]) for p in parts]).astype(np.float32),
                np.concatenate([np.full(len(p[1]), p[3], np.int64) for p in parts]),
                len(parts),
                np.concatenate([p[4] for p in parts]),
                np.concatenate([np.full(len(p[4]), p[3], np.int64) for p in parts]),
            )
    return out


def merge_planes(a: PlanePriors | None, b: PlanePriors) -> PlanePriors:
    """One view's plane priors from two sets (``a`` may be None)."""
    if a is None:
        return b
    return PlanePriors(
        np.concatenate([a.pixel, b.pixel]),
        np.concatenate([a.depth, b.depth]),
        np.concatenate([a.certainty, b.certainty]),
        np.concatenate([a.region, b.region]),
        a.regions + b.regions,
        np.concatenate([a.off_plane, b.off_plane]),
        np.concatenate([a.off_region, b.off_region]),
    )


def seen_depth(
    priors: list, planes: dict[int, PlanePriors], views: int, shape: tuple[int, int], stride: int
) -> np.ndarray:
    """``(views, H, W)`` what each view saw, for :func:`in_free_space`: its triangulated priors (5 px
    splats) and, where those leave a gap, its plane cells (stride-wide squares); NaN elsewhere."""
    h, w = shape
    seen = np.full((views, h, w), np.nan, np.float32)
    for pri in priors:
        v = pri.view
        seen[v] = splat_depths(pri.pixel, pri.depth, w, h, radius=2)
        if v in planes:
            cells = splat_depths(planes[v].pixel, planes[v].depth, w, h, stride // 2)
            seen[v] = np.where(np.isfinite(seen[v]), seen[v], cells)
    return seen


def view_plane_priors(
    priors: list,
    normals: dict[int, np.ndarray],
    images: dict[int, np.ndarray],
    K: np.ndarray,
    c2w: np.ndarray,
    config: PlaneConfig = PlaneConfig(),
    colour_regions: float | None = None,
) -> dict[int, PlanePriors]:
    """Plane priors of every view with a normal map and triangulated priors, after the free-space check,
    then (``config.propagate``) the planes carried into the other views with images and normal maps
    (``colour_regions``: into colour regions, see :func:`propagate_planes`).

    Args:
        priors: the views' :class:`~sparis.priors.build.ViewPriors`; normals, images: view -> ``(H, W, 3)``
            camera-frame normal map and colours; K ``(V, 3, 3)``, c2w ``(V, 4, 4)``: all bundle views.
    """
    out = {}
    for pri in priors:
        v = pri.view
        if v in normals and v in images and len(pri.depth):
            planes = plane_priors(images[v], normals[v], K[v], pri.pixel, pri.depth, pri.certainty, config)
            if len(planes.depth):
                out[v] = planes
    if not out:
        return {}
    seen = seen_depth(priors, out, len(K), next(iter(images.values())).shape[:2], config.stride)
    kept = drop_free_space_regions(out, K, c2w, seen, config)
    if not config.propagate or not kept:
        return kept
    views = [v for v in images if v in normals]
    carried = propagate_planes(
        kept,
        {v: images[v] for v in views},
        {v: normals[v] for v in views},
        {p.view: (p.pixel, p.depth) for p in priors},
        K,
        c2w,
        config,
        colour_regions,
    )
    for v, pl in drop_free_space_regions(carried, K, c2w, seen, config).items():
        kept[v] = merge_planes(kept.get(v), pl)
    return kept
