"""Free-space carving: a triangle that some view saw past is in free space and goes.

A view that has a prior depth D at a pixel saw empty space up to D along that ray, so a triangle
that projects there at z < (1 - margin) D is a floater. Sparse views leave such floaters where the
colour loss is satisfied by a blob in front of a wall (the 10-view realistic room: a quarter of its
predicted points, docs/reconstruction.md). Every prior kind counts (triangulated, plane and stereo
depths); each depth stands for a small square of pixels, and where squares overlap the *nearest* depth
wins, so an object's silhouette is not carved by the wall behind it. Conventions as everywhere
(``sparis.geometry.conventions``): OpenCV axes, z-depth, metres, world frame.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import trimesh

from sparis.mesh.fusion import splat_depths
from sparis.metrics.visibility import hit_map
from sparis.priors.codec import PriorSet
from sparis.priors.planes import sample_view_maps

MAX_WIDTH = 640  #: depth maps are kept at an integer downscale at most this wide (memory on big inputs)
NOISE_STRIDE = 4  #: :func:`prior_noise` casts every so many pixels' rays
MIN_NOISE_SAMPLES = 50  #: a kind with fewer samples keeps the floor margin
CHUNK = 65536  #: triangles checked at a time


KINDS = ("triangulated", "plane", "stereo")


def _kinds(priors: PriorSet, view: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The view's ``(pixel (N, 2), depth (N,))`` of each prior kind it has."""
    out = {}
    for kind in KINDS:
        p = getattr(priors, kind).get(view)
        if p is not None and len(p.depth):
            out[kind] = (p.pixel.astype(np.float64), p.depth.astype(np.float64))
    return out


def prior_noise(
    mesh: trimesh.Trimesh, priors: PriorSet, K: np.ndarray, c2w: np.ndarray, width: int, height: int
) -> dict[str, float]:
    """Each prior kind's relative depth noise where the mesh agrees with it: the robust spread
    (1.4826 x median absolute deviation) of ``prior depth / mesh depth - 1`` at its pixels (the mesh's
    first hit on every ``NOISE_STRIDE``-th pixel ray). Floaters in front of a prior are outliers of that
    spread, so they do not widen it. Kinds without samples are left out."""
    residuals: dict[str, list[np.ndarray]] = {k: [] for k in KINDS}
    for v in sorted(set().union(*(getattr(priors, k) for k in KINDS))):
        hits = hit_map(mesh, K[v], c2w[v], width, height, NOISE_STRIDE)
        rows, cols = hits.z.shape
        for kind, (pixel, depth) in _kinds(priors, v).items():
            c = np.clip(np.round(pixel[:, 0] / NOISE_STRIDE).astype(int), 0, cols - 1)
            r = np.clip(np.round(pixel[:, 1] / NOISE_STRIDE).astype(int), 0, rows - 1)
            z = hits.z[r, c]
            ok = np.isfinite(z) & (z > 0)
            residuals[kind].append(depth[ok] / z[ok] - 1.0)
    out = {}
    for kind, parts in residuals.items():
        res = np.concatenate(parts) if parts else np.zeros(0)
        if len(res) >= MIN_NOISE_SAMPLES:
            out[kind] = float(1.4826 * np.median(np.abs(res - np.median(res))))
    return out


def seen_limits(
    priors: PriorSet,
    views: Sequence[int],
    width: int,
    height: int,
    margins: dict[str, float],
    radius: int,
    scale: int = 1,
    side: float = -1.0,
) -> np.ndarray:
    """``(len(views), H // scale, W // scale)``: every prior depth D of kind k gives ``D (1 + side *
    margins[k])`` (``side`` -1: how far the view saw free space; +1: how far its surface may lie),
    splatted by ``splat_depths(smallest=True)`` at ``1 / scale`` resolution (``radius`` in those pixels); NaN
    where a view has no prior."""
    w, h = width // scale, height // scale
    maps = np.full((len(views), h, w), np.nan, np.float32)
    for i, v in enumerate(views):
        kinds = _kinds(priors, v)
        if kinds:
            pixel = np.concatenate([p for p, _ in kinds.values()])
            limit = np.concatenate([d * (1.0 + side * margins[k]) for k, (_, d) in kinds.items()])
            maps[i] = splat_depths((pixel + 0.5) / scale - 0.5, limit, w, h, radius, smallest=True)
    return maps


def free_space_faces(
    mesh: trimesh.Trimesh,
    priors: PriorSet,
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    margins: dict[str, float],
    radius: int,
) -> np.ndarray:
    """``(F,)`` bool: the triangles of a world-frame ``mesh`` that some view with priors saw past (their
    centre nearer than ``(1 - margin)`` times a prior depth there) and that no view's priors support
    (a prior depth within the margin either side). A prior far behind a true surface (a wrong stereo
    depth on the real cabinet) would carve it; another view's prior on it keeps it.

    Args:
        priors: the bundle's priors, by view index into ``K (V, 3, 3)`` and ``c2w (V, 4, 4)``.
        margins: kind (``triangulated``, ``plane``, ``stereo``) -> relative margin (see :func:`margins`).
        radius: each prior depth covers a square this many input pixels around it (plane priors sit
            on a stride-8 grid: 4 and more leave no gaps between them).
    """
    views = sorted(set().union(*(getattr(priors, k) for k in KINDS)))
    if len(mesh.faces) == 0 or not views:
        return np.zeros(len(mesh.faces), bool)
    scale = max(1, math.ceil(width / MAX_WIDTH))
    r = max(1, round(radius / scale))
    near = seen_limits(priors, views, width, height, margins, r, scale, side=-1.0)
    far = seen_limits(priors, views, width, height, margins, r, scale, side=1.0)
    Ks = K[views].astype(np.float64)
    Ks[:, :2, :2] /= scale
    Ks[:, :2, 2] = (Ks[:, :2, 2] + 0.5) / scale - 0.5
    centres = np.array(mesh.triangles_center, np.float64)
    out = np.zeros(len(centres), bool)
    for s in range(0, len(centres), CHUNK):  # (views, chunk) arrays: bounded memory on big meshes
        z, lo = sample_view_maps(centres[s : s + CHUNK], Ks, c2w[views], near)
        _, hi = sample_view_maps(centres[s : s + CHUNK], Ks, c2w[views], far)
        with np.errstate(invalid="ignore"):  # NaN: the view has no prior there
            free = (z < lo).any(0)
            supported = ((z >= lo) & (z <= hi)).any(0)
        out[s : s + CHUNK] = free & ~supported
    return out


def margins(noise: dict[str, float], floor: float, sigmas: float) -> dict[str, float]:
    """Each kind's carving margin: ``floor``, or ``sigmas`` times its measured noise where that is wider
    (a kind without a measurement gets ``floor``)."""
    return {k: max(floor, sigmas * noise.get(k, 0.0)) for k in KINDS}
