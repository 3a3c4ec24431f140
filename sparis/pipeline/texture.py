"""Textured meshes: a UV atlas (xatlas) baked from the input views, each texel from the view that sees
its surface point most squarely among those where the mesh itself does not hide it (a depth test
against the mesh's own first hits), then OBJ + MTL + PNG or a textured GLB.

Conventions: mesh in the world frame (metres), cameras ``K (V, 3, 3)`` and ``c2w (V, 4, 4)`` in OpenCV
axes, pixel centres at integer coordinates; UV ``(0, 0)`` is the atlas image's bottom left (OBJ/glTF
as trimesh writes them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from PIL import Image

from sparis.metrics.visibility import hit_map


@dataclass(frozen=True)
class TextureConfig:
    size: int = 1024  #: atlas side in texels
    depth_tolerance: float = (
        0.02  #: a texel is seen when within this (metres, + 1 % of depth) of the first hit
    )
    min_cos: float = 0.1  #: views that see the surface more obliquely than this are not used
    dilate: int = 4  #: texels the baked colours grow into the atlas's gutters (no seams when filtered)
    #: blend: every view that sees a texel, weighted by cos^sharpness; best: the most frontal view only
    mode: str = "blend"
    sharpness: float = 6.0  #: how strongly blending prefers frontal views
    #: scale each view's colours to the mesh's vertex colours where both see the surface: phones and
    #: headsets expose each photo differently, and a texture must not change brightness at each seam
    gains: bool = True


def unwrap(mesh: trimesh.Trimesh) -> tuple[trimesh.Trimesh, np.ndarray]:
    """The mesh cut along an xatlas UV atlas: ``(mesh with vertices split at seams, uv (N, 2) in [0, 1])``;
    the split vertices keep their colours."""
    import xatlas

    vmapping, faces, uv = xatlas.parametrize(np.asarray(mesh.vertices, np.float32), np.asarray(mesh.faces))
    cut = trimesh.Trimesh(np.asarray(mesh.vertices)[vmapping], faces, process=False)
    colours = getattr(mesh.visual, "vertex_colors", None)
    if colours is not None and len(colours) == len(mesh.vertices):
        cut.visual = trimesh.visual.ColorVisuals(cut, vertex_colors=np.asarray(colours)[vmapping])
    return cut, np.asarray(uv, np.float64)


def texel_points(
    mesh: trimesh.Trimesh, uv: np.ndarray, size: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every texel centre the atlas's triangles cover: ``rows (T,)``, ``cols (T,)`` in the image (row 0 at
    the top), their world ``points (T, 3)`` and face ``normals (T, 3)`` (barycentric in UV space)."""
    tri_uv = uv[mesh.faces] * size - 0.5  # (F, 3, 2) in texel-centre units
    lo = np.floor(tri_uv.min(1)).astype(np.int64)
    hi = np.ceil(tri_uv.max(1)).astype(np.int64)
    span = hi - lo + 1  # (F, 2)
    counts = span[:, 0] * span[:, 1]
    face = np.repeat(np.arange(len(mesh.faces)), counts)
    start = np.repeat(np.cumsum(counts) - counts, counts)
    k = np.arange(len(face)) - start
    x = lo[face, 0] + k % span[face, 0]
    y = lo[face, 1] + k // span[face, 0]
    a, b, c = tri_uv[face, 0], tri_uv[face, 1], tri_uv[face, 2]
    p = np.stack([x, y], -1).astype(np.float64)
    v0, v1, v2 = b - a, c - a, p - a
    den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    den = np.where(np.abs(den) < 1e-12, np.nan, den)
    w1 = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / den
    w2 = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / den
    w0 = 1 - w1 - w2
    eps = -1e-6
    inside = (w0 >= eps) & (w1 >= eps) & (w2 >= eps) & (x >= 0) & (x < size) & (y >= 0) & (y < size)
    face, x, y = face[inside], x[inside], y[inside]
    w = np.stack([w0[inside], w1[inside], w2[inside]], -1)
    corners = np.asarray(mesh.vertices)[mesh.faces[face]]  # (T, 3, 3)
    points = (w[:, :, None] * corners).sum(1)
    # one texel per (row, col): the last face drawn wins where triangles share an edge
    rows = size - 1 - y
    key = rows * size + x
    _, first = np.unique(key[::-1], return_index=True)
    pick = len(key) - 1 - first
    return rows[pick], x[pick], points[pick], np.asarray(mesh.face_normals)[face[pick]]


def bake(
    mesh: trimesh.Trimesh,
    uv: np.ndarray,
    images: list[np.ndarray],
    K: np.ndarray,
    c2w: np.ndarray,
    config: TextureConfig = TextureConfig(),
) -> tuple[np.ndarray, float]:
    """The atlas ``(size, size, 3)`` uint8 of an unwrapped mesh from ``images`` (``(H, W, 3)`` uint8 per
    view) and the fraction of covered texels some view saw (the rest keep the vertex colours)."""
    size = config.size
    rows, cols, points, normals = texel_points(mesh, uv, size)
    best = np.full(len(points), -np.inf)
    colour = np.zeros((len(points), 3))
    weight = np.zeros(len(points))
    reference = _vertex_colour(mesh, points) if config.gains else None
    h, w = images[0].shape[:2]
    for v, image in enumerate(images):
        ok, u, vv, cos = _visible(mesh, points, normals, K[v], c2w[v], w, h, config)
        if not ok.any():
            continue
        sample = _bilinear(image, u[ok], vv[ok])
        if reference is not None:
            sample = sample * exposure_gain(sample, reference[ok].astype(np.float64))
        if config.mode == "best":
            take = np.zeros(len(points), bool)
            take[ok] = cos[ok] > best[ok]
            best[take] = cos[take]
            colour[take] = sample[take[ok]]
        else:
            wv = cos[ok] ** config.sharpness
            colour[ok] += wv[:, None] * sample
            weight[ok] += wv
            best[ok] = np.maximum(best[ok], cos[ok])
    if config.mode != "best":
        colour /= np.maximum(weight, 1e-12)[:, None]
    seen = np.isfinite(best)
    atlas = np.zeros((size, size, 3), np.uint8)
    filled = np.zeros((size, size), bool)
    atlas[rows[seen], cols[seen]] = np.clip(np.round(colour[seen]), 0, 255).astype(np.uint8)
    filled[rows[seen], cols[seen]] = True
    fallback = _vertex_colour(mesh, points[~seen])
    if fallback is not None:
        atlas[rows[~seen], cols[~seen]] = fallback
        filled[rows[~seen], cols[~seen]] = True
    _dilate(atlas, filled, config.dilate)
    return atlas, float(seen.mean()) if len(seen) else 0.0


def _visible(
    mesh: trimesh.Trimesh,
    points: np.ndarray,
    normals: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    w: int,
    h: int,
    config: TextureConfig,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Which of ``points`` ``(N, 3)`` one camera sees (in its image, not hidden by the mesh, no more
    oblique than ``min_cos``), their pixel ``u``, ``v`` and the cosine of the viewing angle ``(N,)``."""
    hits = hit_map(mesh, K, c2w, w, h, 1)
    w2c = np.linalg.inv(c2w)
    cam = points @ w2c[:3, :3].T + w2c[:3, 3]
    z = cam[:, 2]
    front = z > 1e-6
    u = np.where(front, K[0, 0] * cam[:, 0] / np.where(front, z, 1) + K[0, 2], -1)
    vv = np.where(front, K[1, 1] * cam[:, 1] / np.where(front, z, 1) + K[1, 2], -1)
    ok = front & (u >= 0) & (u <= w - 1) & (vv >= 0) & (vv <= h - 1)
    ui, vi = np.clip(np.round(u).astype(int), 0, w - 1), np.clip(np.round(vv).astype(int), 0, h - 1)
    ok &= np.abs(hits.z[vi, ui] - z) <= config.depth_tolerance + 0.01 * z  # not hidden by the mesh
    to_cam = c2w[:3, 3] - points
    cos = np.abs((normals * to_cam).sum(1)) / np.maximum(np.linalg.norm(to_cam, axis=1), 1e-9)
    return ok & (cos >= config.min_cos), u, vv, cos


def exposure_gain(sample: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Per-channel gain ``(3,)`` that brings one view's colours ``(N, 3)`` to the reference's (the
    mesh's vertex colours at the same points): the ratio of their medians, clipped to 0.25..4."""
    if len(sample) < 16:
        return np.ones(3)
    gain = (np.median(reference, axis=0) + 1.0) / (np.median(sample, axis=0) + 1.0)
    return np.clip(gain, 0.25, 4.0)


def textured(mesh: trimesh.Trimesh, uv: np.ndarray, atlas: np.ndarray) -> trimesh.Trimesh:
    """The mesh with its atlas as a texture (trimesh writes OBJ + MTL + PNG, or GLB, from it)."""
    material = trimesh.visual.material.SimpleMaterial(image=Image.fromarray(atlas))
    out = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    out.visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    return out


def render_texture(
    mesh: trimesh.Trimesh,
    uv: np.ndarray,
    atlas: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
) -> tuple[np.ndarray, np.ndarray]:
    """The textured mesh seen by one camera (ray-cast, nearest texel): ``(H, W, 3)`` float RGB and the
    ``(H, W)`` mask of pixels that hit it (for a PSNR against a photo)."""
    hits = hit_map(mesh, K, c2w, width, height, 1)
    mask = hits.tri >= 0
    tri = hits.tri[mask]
    pts = hits.points[mask]
    corners = np.asarray(mesh.vertices)[mesh.faces[tri]]
    bary = trimesh.triangles.points_to_barycentric(corners, pts)
    t = (bary[:, :, None] * uv[mesh.faces[tri]]).sum(1)
    size = atlas.shape[0]
    cols = np.clip(np.round(t[:, 0] * size - 0.5).astype(int), 0, size - 1)
    rows = np.clip(size - 1 - np.round(t[:, 1] * size - 0.5).astype(int), 0, size - 1)
    out = np.zeros((height, width, 3))
    out[mask] = atlas[rows, cols]
    return out, mask


def psnr(a: np.ndarray, b: np.ndarray, mask: np.ndarray) -> float:
    """PSNR (dB, 8-bit range) of two ``(H, W, 3)`` images over ``mask``."""
    err = ((a[mask].astype(np.float64) - b[mask].astype(np.float64)) ** 2).mean()
    return float(10 * np.log10(255.0**2 / max(err, 1e-12)))


def _bilinear(image: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    h, w = image.shape[:2]
    x0, y0 = np.floor(u).astype(int), np.floor(v).astype(int)
    x1, y1 = np.minimum(x0 + 1, w - 1), np.minimum(y0 + 1, h - 1)
    fx, fy = (u - x0)[:, None], (v - y0)[:, None]
    img = image.astype(np.float64)
    top = img[y0, x0] * (1 - fx) + img[y0, x1] * fx
    bottom = img[y1, x0] * (1 - fx) + img[y1, x1] * fx
    return top * (1 - fy) + bottom * fy


def _vertex_colour(mesh: trimesh.Trimesh, points: np.ndarray) -> np.ndarray | None:
    colours = getattr(mesh.visual, "vertex_colors", None)
    if colours is None or len(points) == 0 or len(colours) != len(mesh.vertices):
        return None
    _, nearest = mesh.kdtree.query(points)
    return np.asarray(colours)[nearest, :3]


def _dilate(atlas: np.ndarray, filled: np.ndarray, steps: int) -> None:
    """Grow the baked texels into empty neighbours ``steps`` times (in place)."""
    for _ in range(steps):
        grown = filled.copy()
        for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
            src = np.roll(filled, (dy, dx), axis=(0, 1)) & ~grown
            if src.any():
                atlas[src] = np.roll(atlas, (dy, dx), axis=(0, 1))[src]
                grown |= src
        filled[:] = grown
