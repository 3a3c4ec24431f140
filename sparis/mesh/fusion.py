"""TSDF fusion of depth maps (the benchmark's baseline: the priors fused directly, without training).

Curless & Levoy-style: each voxel averages the truncated signed distance ``depth(pixel) - z(voxel)``
over the views that see it; the surface is the zero level set. Numpy only; no learning.
"""

from __future__ import annotations

import numpy as np
import trimesh
from skimage.measure import marching_cubes


def splat_depths(
    pixels: np.ndarray,
    depths: np.ndarray,
    width: int,
    height: int,
    radius: int = 2,
    smallest: bool = False,
) -> np.ndarray:
    """Sparse z-depths at ``(N, 2)`` pixels (x, y; centres at integers) -> an ``(H, W)`` map, NaN where
    unknown; each depth fills a ``(2 r + 1)^2`` square. Where squares overlap the sample nearest the
    pixel wins, or with ``smallest`` the smallest depth (what a view saw at least that far)."""
    out = np.full((height, width), np.inf if smallest else np.nan, np.float32)
    best = np.full((height, width), np.inf, np.float32)
    cx, cy = np.round(pixels[:, 0]).astype(int), np.round(pixels[:, 1]).astype(int)
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            x, y = cx + dx, cy + dy
            ok = (x >= 0) & (x < width) & (y >= 0) & (y < height)
            xs, ys, d = x[ok], y[ok], depths[ok].astype(np.float32)
            if smallest:
                np.minimum.at(out, (ys, xs), d)
                continue
            dist = float(dx * dx + dy * dy)
            closer = dist < best[ys, xs]
            out[ys[closer], xs[closer]] = d[closer]
            best[ys[closer], xs[closer]] = dist
    if smallest:
        out[np.isinf(out)] = np.nan
    return out


def tsdf_fuse(
    depth_maps: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    voxel: float,
    truncation: float,
    chunk: int = 1 << 20,
) -> tuple[np.ndarray, np.ndarray]:
    """Fuse ``(V, H, W)`` z-depth maps (NaN = unknown) into a grid over the box ``lo``..``hi`` (metres).

    Args:
        K: ``(V, 3, 3)``; c2w: ``(V, 4, 4)`` OpenCV axes.
    Returns:
        ``tsdf (X, Y, Z)`` in [-1, 1] (positive in front of the surface) and ``weight (X, Y, Z)``.
    """
    V, H, W = depth_maps.shape
    axes = [lo[i] + voxel * (np.arange(int(np.ceil((hi[i] - lo[i]) / voxel)) + 1)) for i in range(3)]
    shape = tuple(len(a) for a in axes)
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    tsdf = np.zeros(len(grid), np.float32)
    weight = np.zeros(len(grid), np.float32)
    w2c = np.linalg.inv(c2w)
    for s in range(0, len(grid), chunk):
        pts = grid[s : s + chunk]
        acc, cnt = np.zeros(len(pts), np.float32), np.zeros(len(pts), np.float32)
        for v in range(V):
            cam = pts @ w2c[v, :3, :3].T + w2c[v, :3, 3]
            z = cam[:, 2]
            front = z > 1e-6
            uv = cam[:, :2] / np.where(front, z, 1.0)[:, None] * K[v, [0, 1], [0, 1]] + K[v, :2, 2]
            u, w_ = np.round(uv[:, 0]).astype(int), np.round(uv[:, 1]).astype(int)
            inside = front & (u >= 0) & (u < W) & (w_ >= 0) & (w_ < H)
            d = np.full(len(pts), np.nan, np.float32)
            d[inside] = depth_maps[v, w_[inside], u[inside]]
            sdf = d - z
            use = np.isfinite(sdf) & (sdf > -truncation)
            acc[use] += np.minimum(sdf[use] / truncation, 1.0)
            cnt[use] += 1
        tsdf[s : s + chunk] = np.where(cnt > 0, acc / np.maximum(cnt, 1), 1.0)
        weight[s : s + chunk] = cnt
    return tsdf.reshape(shape), weight.reshape(shape)


def tsdf_mesh(tsdf: np.ndarray, weight: np.ndarray, lo: np.ndarray, voxel: float) -> trimesh.Trimesh:
    """The zero level set where some view saw the voxel, in world coordinates (metres)."""
    if weight.max() == 0 or tsdf.min() > 0 or tsdf.max() < 0:
        return trimesh.Trimesh()
    verts, faces, _, _ = marching_cubes(tsdf, level=0.0, mask=weight > 0)
    return trimesh.Trimesh(verts * voxel + lo, faces, process=False)


def prior_tsdf(
    pixels: list[np.ndarray],
    depths: list[np.ndarray],
    points: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    voxel: float = 0.03,
    truncation: float = 0.09,
    radius: int = 3,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sparse per-view prior depths (metres) fused into a TSDF over the box their world points span.

    Args:
        pixels: per view ``(N_v, 2)``; depths: per view ``(N_v,)`` z-depth; points: ``(N, 3)`` the priors'
        world points (they set the box); K ``(V, 3, 3)`` and c2w ``(V, 4, 4)`` of those views.
    Returns:
        ``tsdf (X, Y, Z)``, ``weight (X, Y, Z)`` (as :func:`tsdf_fuse`) and the grid origin ``lo (3,)``.
    """
    depth = np.stack([splat_depths(p, d, width, height, radius) for p, d in zip(pixels, depths, strict=True)])
    # quantiles: a few bad triangulations must not blow the grid up
    lo = np.quantile(points, 0.005, axis=0) - 0.1
    hi = np.quantile(points, 0.995, axis=0) + 0.1
    tsdf, weight = tsdf_fuse(depth, K, c2w, lo, hi, voxel, truncation)
    return tsdf, weight, lo


def depth_box(
    depth_maps: np.ndarray, K: np.ndarray, c2w: np.ndarray, margin: float = 0.1, stride: int = 8
) -> tuple[np.ndarray, np.ndarray]:
    """The box ``(lo (3,), hi (3,))`` spanned by every ``stride``-th pixel of ``(V, H, W)`` z-depth maps
    (NaN or 0: none) lifted to the world, 0.1-99.9 % quantiles grown by ``margin`` metres."""
    V, H, W = depth_maps.shape
    v, u = np.mgrid[0:H:stride, 0:W:stride]
    pts = []
    for k in range(V):
        z = depth_maps[k, v, u]
        ok = np.isfinite(z) & (z > 0)
        x = (u[ok] - K[k, 0, 2]) / K[k, 0, 0] * z[ok]
        y = (v[ok] - K[k, 1, 2]) / K[k, 1, 1] * z[ok]
        cam = np.stack([x, y, z[ok]], -1)
        pts.append(cam @ c2w[k, :3, :3].T + c2w[k, :3, 3])
    allp = np.concatenate(pts) if pts else np.zeros((0, 3))
    if len(allp) == 0:
        raise ValueError("no valid depth to fuse")
    return np.quantile(allp, 0.001, axis=0) - margin, np.quantile(allp, 0.999, axis=0) + margin


def fuse_depth_maps(
    depth_maps: np.ndarray,
    K: np.ndarray,
    c2w: np.ndarray,
    voxel: float = 0.02,
    truncation: float = 0.06,
    depth_range: tuple[float, float] = (0.3, 4.0),
    min_observations: int = 3,
) -> trimesh.Trimesh:
    """A mesh from dense sensor depth: the ground truth of a real RGB-D capture, or what a depth camera
    alone gives (the best a method could hope for from the same views).

    Args:
        depth_maps: ``(V, H, W)`` z-depth, metres (0 or NaN: no reading); K ``(V, 3, 3)``; c2w
            ``(V, 4, 4)`` OpenCV axes.
        voxel, truncation: TSDF grid spacing and truncation distance, metres.
        depth_range: readings outside ``[near, far]`` are dropped (a Kinect's error grows as z^2:
            about 1 cm at 2 m and 4.5 cm at 4 m).
        min_observations: the surface is kept only where at least this many views saw the voxel (one
            stray reading makes no surface).
    Returns:
        The zero level set, world frame, metres.
    """
    depth = np.where(
        np.isfinite(depth_maps) & (depth_maps >= depth_range[0]) & (depth_maps <= depth_range[1]),
        depth_maps,
        np.nan,
    ).astype(np.float32)
    lo, hi = depth_box(np.nan_to_num(depth, nan=0.0), K, c2w, margin=2 * truncation)
    tsdf, weight = tsdf_fuse(depth, K, c2w, lo, hi, voxel, truncation)
    weight = np.where(weight >= min_observations, weight, 0.0)
    return tsdf_mesh(tsdf, weight, lo, voxel)
