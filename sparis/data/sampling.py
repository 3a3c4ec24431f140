"""Sparse-view sampling: choose the K views of a dense sequence that a job uses.

- ``all``: every view (the default when no count is given).
- ``uniform``: evenly by index (the paper's Replica protocol: 10 of 2000).
- ``coverage``: greedy maximum coverage of the scene the whole sequence sees, where each new view must
  overlap an already chosen one (the paper's ScanNet protocol keeps 15-20 views per scene); ties go to
  the view farthest in pose. So every chosen view has an overlapping partner whenever the sequence
  allows it.

What a view sees is estimated from the cameras alone: a grid of pixels is lifted to a few depths and
the points that project into another view (in front of it) count as seen by it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from sparis.geometry.camera import backproject, project

METHODS = ("all", "uniform", "coverage")


@dataclass(frozen=True)
class SamplingConfig:
    """How to choose views."""

    method: str = "all"  #: all | uniform | coverage
    views: int | None = None  #: number of views to keep (None: all)
    min_overlap: float = 0.15  #: coverage: least estimated overlap with an already chosen view
    grid: int = 12  #: pixels per image side lifted to estimate overlap
    depths: tuple[float, ...] = (0.5, 1.0, 2.0)  #: depths as fractions of the nominal scene depth


def frustum_visibility(
    K: np.ndarray, c2w: np.ndarray, width: int, height: int, depth: float | np.ndarray, config: SamplingConfig
) -> np.ndarray:
    """Which view sees which sample point of every view's frustum.

    Args:
        K: ``(V, 3, 3)``; c2w: ``(V, 4, 4)``; depth: nominal scene depth in metres, scalar or ``(V,)``.
    Returns:
        ``(V, V, N)`` bool: ``[j, i, n]`` is True when view j sees sample point n of view i.
    """
    V = len(c2w)
    # Cell centres, so no sample sits on the image border where rounding would decide visibility.
    us = (np.arange(config.grid) + 0.5) * width / config.grid - 0.5
    vs = (np.arange(config.grid) + 0.5) * height / config.grid - 0.5
    pix = torch.from_numpy(np.stack(np.meshgrid(us, vs), -1).reshape(-1, 2))
    depth = np.broadcast_to(np.asarray(depth, dtype=np.float64), (V,))
    Kt, Tt = torch.from_numpy(K), torch.from_numpy(c2w)
    points = []
    for i in range(V):
        pts = [
            backproject(Kt[i], Tt[i], pix, torch.full((len(pix),), depth[i] * f, dtype=torch.float64))
            for f in config.depths
        ]
        points.append(torch.cat(pts))
    P = torch.stack(points)  # (V, N, 3)
    seen = []
    for j in range(V):
        uv, z = project(Kt[j].expand(V, 3, 3), Tt[j].expand(V, 4, 4), P)
        u, v = uv[..., 0], uv[..., 1]
        seen.append((z > 0) & (u >= 0) & (u <= width - 1) & (v >= 0) & (v <= height - 1))
    return torch.stack(seen).numpy()


def overlap_from_visibility(visibility: np.ndarray) -> np.ndarray:
    """``(V, V, N)`` visibility -> ``(V, V)`` overlap: fraction of view i's points seen by view j."""
    return visibility.mean(-1).T


def pose_distance(c2w: np.ndarray) -> np.ndarray:
    """``(V, 4, 4)`` -> ``(V, V)``: centre distance over the sequence's extent plus viewing angle over pi."""
    centres = c2w[:, :3, 3]
    axes = c2w[:, :3, 2]
    extent = max(float(np.ptp(centres, axis=0).max()), 1e-9)
    d_pos = np.linalg.norm(centres[:, None] - centres[None], axis=-1) / extent
    d_ang = np.arccos(np.clip(axes @ axes.T, -1.0, 1.0)) / np.pi
    return d_pos + d_ang


def nominal_depth(c2w: np.ndarray, depth_maps: np.ndarray | None = None) -> np.ndarray:
    """Per-view depth used for overlap: the median of a depth map when given, else the camera extent."""
    if depth_maps is not None:
        med = np.array([np.median(d[d > 0]) if (d > 0).any() else np.nan for d in depth_maps])
        if np.isfinite(med).all():
            return med
    extent = float(np.ptp(c2w[:, :3, 3], axis=0).max()) if len(c2w) > 1 else 1.0
    return np.full(len(c2w), max(extent, 1e-3))


def sample_views(
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    config: SamplingConfig,
    depth_maps: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Choose views.

    Args:
        K: ``(V, 3, 3)``; c2w: ``(V, 4, 4)``; depth_maps: optional ``(V, H, W)`` z-depth for overlap.
    Returns:
        ``selected (K,)`` ascending indices, ``scores (K,)``, ``partner (K,)`` (the selected view each
        overlaps most, -1 if alone) and the ``(V, V)`` overlap estimate.
    """
    if config.method not in METHODS:
        raise ValueError(f"unknown sampling method {config.method!r}; use one of {METHODS}")
    V = len(c2w)
    k = V if config.views is None else int(config.views)
    if k < 1:
        raise ValueError(f"views must be >= 1, got {k}")
    if k > V:
        raise ValueError(f"asked for {k} views but the input has {V}")
    visibility = frustum_visibility(K, c2w, width, height, nominal_depth(c2w, depth_maps), config)
    overlap = overlap_from_visibility(visibility)
    sym = np.minimum(overlap, overlap.T)
    if config.method == "all" or k == V:
        selected = np.arange(V)
        scores = np.zeros(V)
    elif config.method == "uniform":
        selected = np.unique(np.round(np.linspace(0, V - 1, k)).astype(np.int64))
        scores = np.zeros(len(selected))
    else:
        selected, scores = _coverage(visibility, pose_distance(c2w), sym, k, config.min_overlap)
    partner = np.full(len(selected), -1, dtype=np.int64)
    for n, i in enumerate(selected):
        others = [j for j in selected if j != i]
        if others:
            partner[n] = max(others, key=lambda j: sym[i, j])
    return selected, scores, partner, overlap


def _coverage(
    visibility: np.ndarray, dist: np.ndarray, sym: np.ndarray, k: int, min_overlap: float
) -> tuple[np.ndarray, np.ndarray]:
    """Greedy max coverage of all sample points under the overlap constraint; score = points gained."""
    V = len(dist)
    seen = visibility.reshape(V, -1)  # (V, V * N): which view sees which point of the whole sequence
    start = int(np.argmin(dist.sum(1)))  # the medoid: a view central to the sequence
    chosen, score = [start], [float(seen[start].sum())]
    covered = seen[start].copy()
    while len(chosen) < k:
        rest = np.array([i for i in range(V) if i not in chosen])
        gain = (seen[rest] & ~covered).sum(1).astype(np.float64)
        picked = np.asarray(chosen)
        spread = dist[np.ix_(rest, picked)].min(1)
        linked = sym[np.ix_(rest, picked)].max(1)
        ok = linked >= min_overlap
        # Most new coverage among views that overlap a chosen one (pose spread breaks ties);
        # if none overlaps, the best-linked view keeps the set connected as far as possible.
        key = gain + 1e-3 * spread
        pick = int(np.argmax(np.where(ok, key, -np.inf))) if ok.any() else int(np.argmax(linked))
        chosen.append(int(rest[pick]))
        score.append(float(gain[pick]))
        covered |= seen[rest[pick]]
    order = np.argsort(chosen)
    return np.asarray(chosen, dtype=np.int64)[order], np.asarray(score)[order]
