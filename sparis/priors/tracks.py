"""Star tracks from pair matches: one point per keypoint of a centre view with every view it was matched
to, the input of the pose refinement (``sparis.geometry.pose_refine``).

A pair ``(a, b)`` (``a < b``) keeps view ``a``'s keypoint coordinates exactly (sub-pixel refinement moves
only ``b``'s), so the matches of one keypoint of ``a`` in several pairs share its coordinates: grouping
by them gives the views that see it, without a union-find over all views.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import torch

from sparis.geometry.camera import camera_rays
from sparis.geometry.pose_refine import Tracks
from sparis.geometry.triangulation import triangulate_midpoint
from sparis.priors.build import PairMatches


def star_tracks(
    matches: Sequence[PairMatches],
    views: Sequence[int],
    K: np.ndarray,
    c2w: np.ndarray,
    max_tracks: int,
    min_angle_deg: float = 1.0,
    min_views: int = 2,
    seed: int = 0,
) -> Tracks:
    """Tracks of ``views`` (bundle indices; the result's cameras index into ``views``) with an initial
    depth each: the median of its two-view midpoint triangulations under the given poses (tracks with
    none in front of the centre camera go). At most ``max_tracks`` of those seen by ``min_views`` or more
    (the centre included), those seen by the most views first."""
    index = {v: i for i, v in enumerate(views)}
    by_centre: dict[int, list[PairMatches]] = {}
    for pm in matches:
        if pm.a in index and pm.b in index and len(pm.xy_a):
            by_centre.setdefault(pm.a, []).append(pm)
    cols: dict[str, list[np.ndarray]] = {k: [] for k in ("centre", "pixel", "point", "view", "obs", "depth")}
    base = 0
    for a, pms in sorted(by_centre.items()):
        xy = np.concatenate([pm.xy_a for pm in pms]).astype(np.float64)
        other = np.concatenate([np.full(len(pm.xy_a), pm.b) for pm in pms])
        obs = np.concatenate([pm.xy_b for pm in pms]).astype(np.float64)
        keys, inverse = np.unique(xy, axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        depth = _pair_depths(a, xy, other, obs, K, c2w, min_angle_deg)
        ok = np.isfinite(depth) & (depth > 0)
        med = _group_median(inverse[ok], depth[ok], len(keys))  # over the track's pairs
        keep = np.isfinite(med)
        renum = np.cumsum(keep) - 1
        rows = keep[inverse]
        cols["centre"].append(np.full(int(keep.sum()), index[a]))
        cols["pixel"].append(keys[keep])
        cols["depth"].append(med[keep])
        cols["point"].append(base + renum[inverse[rows]])
        cols["view"].append(np.array([index[int(b)] for b in other[rows]], dtype=np.int64))
        cols["obs"].append(obs[rows])
        base += int(keep.sum())
    if base == 0 or not any(len(p) for p in cols["point"]):
        empty = torch.zeros(0, dtype=torch.long)
        return Tracks(empty, torch.zeros(0, 2), torch.zeros(0), empty, empty, torch.zeros(0, 2))
    cat = {k: np.concatenate(v) for k, v in cols.items()}
    seen = np.bincount(cat["point"], minlength=base)
    rng = np.random.default_rng(seed)
    order = np.lexsort((rng.random(base), -seen))[:max_tracks]  # most views first, ties at random
    keep_pt = np.zeros(base, bool)
    keep_pt[order] = True
    keep_pt &= seen + 1 >= min_views
    renum = np.cumsum(keep_pt) - 1
    rows = keep_pt[cat["point"]]
    return Tracks(
        centre=torch.as_tensor(cat["centre"][keep_pt]),
        pixel=torch.as_tensor(cat["pixel"][keep_pt]),
        depth=torch.as_tensor(cat["depth"][keep_pt]),
        point=torch.as_tensor(renum[cat["point"][rows]]),
        view=torch.as_tensor(cat["view"][rows]),
        observed=torch.as_tensor(cat["obs"][rows]),
    )


def _group_median(groups: np.ndarray, values: np.ndarray, n: int) -> np.ndarray:
    """``(n,)`` the median of ``values`` in each group (NaN for an empty one), without a Python loop."""
    order = np.lexsort((values, groups))
    g, v = groups[order], values[order]
    counts = np.bincount(g, minlength=n)
    start = np.concatenate([[0], np.cumsum(counts)[:-1]])
    out = np.full(n, np.nan)
    has = counts > 0
    lo = start[has] + (counts[has] - 1) // 2
    hi = start[has] + counts[has] // 2
    out[has] = 0.5 * (v[lo] + v[hi])
    return out


def _pair_depths(a, xy, other, obs, K, c2w, min_angle_deg) -> np.ndarray:
    """z-depth in view ``a`` of each match's two-view midpoint triangulation (NaN where it fails)."""
    t = lambda m: torch.as_tensor(np.asarray(m, np.float64))  # noqa: E731
    o_a, d_a = camera_rays(t(K[a]), t(c2w[a]), t(xy))
    o_b, d_b = camera_rays(t(K[other]), t(c2w[other]), t(obs)[:, None])
    tri = triangulate_midpoint(o_a, d_a, o_b[:, 0], d_b[:, 0], math.radians(min_angle_deg))
    cam = (tri.points - t(c2w[a][:3, 3])) @ t(c2w[a][:3, :3])
    return torch.where(tri.valid, cam[:, 2], torch.full_like(cam[:, 2], float("nan"))).numpy()


def chained_tracks(
    matches: Sequence[PairMatches],
    views: Sequence[int],
    K: np.ndarray,
    c2w: np.ndarray,
    max_tracks: int,
    min_angle_deg: float = 1.0,
    min_views: int = 3,
    link_px: float = 1.0,
    seed: int = 0,
) -> Tracks:
    """Tracks chained through every pair, not only from one centre view: matches ``a-b`` and ``b-c`` of
    one point join through view ``b`` (its two pixels lie within ``link_px``: sub-pixel refinement moves
    a ``b`` side a little), so a point seen in views 2, 3 and 4 is one track even where pair ``2-4``
    missed it. Sparse captures need this: their views share few points, and most that three views see
    were matched pair by pair along the chain (the 10-view room: 127 star tracks of three views or more).

    A track whose pixels in one view lie farther apart than ``2 * link_px`` (two different points chained
    by a wrong match) goes. The centre is the track's lowest view, its pixel the mean of its pixels
    there; the initial depth is the median of the two-view triangulations with the centre (as
    :func:`star_tracks`). At most ``max_tracks`` seen by ``min_views`` or more, those seen by the most
    views first (ties at random)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    index = {v: i for i, v in enumerate(views)}
    pms = [pm for pm in matches if pm.a in index and pm.b in index and len(pm.xy_a)]
    if not pms:
        return _empty_tracks()
    # nodes: both ends of every match (2i: view a's, 2i + 1: view b's)
    cam = np.stack([np.concatenate([np.full(len(pm.xy_a), index[pm.a]) for pm in pms]),
                    np.concatenate([np.full(len(pm.xy_a), index[pm.b]) for pm in pms])], 1).reshape(-1)
    xy = np.stack([np.concatenate([pm.xy_a for pm in pms]), np.concatenate([pm.xy_b for pm in pms])], 1)
    xy = xy.reshape(-1, 2).astype(np.float64)
    n = len(cam)
    src, dst = [np.arange(0, n, 2)], [np.arange(1, n, 2)]
    for v in np.unique(cam):
        rows = np.flatnonzero(cam == v)
        close = cKDTree(xy[rows]).query_pairs(link_px, output_type="ndarray")
        src.append(rows[close[:, 0]])
        dst.append(rows[close[:, 1]])
    s, d = np.concatenate(src), np.concatenate(dst)
    graph = coo_matrix((np.ones(len(s), np.int8), (s, d)), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    # one observation per (track, view): the mean pixel; its spread finds chains through wrong matches
    key = label.astype(np.int64) * len(views) + cam
    groups, inverse, count = np.unique(key, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    mean = np.stack([np.bincount(inverse, xy[:, k]) for k in range(2)], 1) / count[:, None]
    spread = np.zeros(len(groups))
    np.maximum.at(spread, inverse, np.linalg.norm(xy - mean[inverse], axis=1))
    track, view = groups // len(views), groups % len(views)
    bad = np.unique(track[spread > 2 * link_px])
    ok = ~np.isin(track, bad)
    track, view, pixel = track[ok], view[ok], mean[ok]
    order = np.lexsort((view, track))  # each track's observations, its lowest view (the centre) first
    track, view, pixel = track[order], view[order], pixel[order]
    first = np.concatenate([[True], track[1:] != track[:-1]])
    tid = np.cumsum(first) - 1
    seen = np.bincount(tid)
    # initial depth: median of the two-view triangulations with the centre
    centre_of = np.flatnonzero(first)[tid]
    other = ~first
    depth = _pair_depths_multi(
        view[centre_of[other]], pixel[centre_of[other]], view[other], pixel[other], K[list(views)],
        c2w[list(views)], min_angle_deg,
    )
    good = np.isfinite(depth) & (depth > 0)
    med = _group_median(tid[other][good], depth[good], len(seen))
    usable = np.isfinite(med) & (seen >= min_views)
    rng = np.random.default_rng(seed)
    rank = np.lexsort((rng.random(len(seen)), -seen))
    rank = rank[usable[rank]][:max_tracks]
    keep = np.zeros(len(seen), bool)
    keep[rank] = True
    renum = np.cumsum(keep) - 1
    cen = first & keep[tid]
    obs = other & keep[tid]
    if not cen.any():
        return _empty_tracks()
    return Tracks(
        centre=torch.as_tensor(view[cen]),
        pixel=torch.as_tensor(pixel[cen]),
        depth=torch.as_tensor(med[tid[cen]]),
        point=torch.as_tensor(renum[tid[obs]]),
        view=torch.as_tensor(view[obs]),
        observed=torch.as_tensor(pixel[obs]),
    )


def _empty_tracks() -> Tracks:
    empty = torch.zeros(0, dtype=torch.long)
    return Tracks(empty, torch.zeros(0, 2), torch.zeros(0), empty, empty, torch.zeros(0, 2))


def _pair_depths_multi(ca, xa, cb, xb, K, c2w, min_angle_deg) -> np.ndarray:
    """z-depth in camera ``ca`` of each two-view midpoint triangulation of ``xa`` in ``ca`` with ``xb``
    in ``cb`` (camera indices into ``K``, ``c2w``; NaN where it fails)."""
    t = lambda m: torch.as_tensor(np.asarray(m, np.float64))  # noqa: E731
    o_a, d_a = camera_rays(t(K[ca]), t(c2w[ca]), t(xa)[:, None])
    o_b, d_b = camera_rays(t(K[cb]), t(c2w[cb]), t(xb)[:, None])
    tri = triangulate_midpoint(o_a[:, 0], d_a[:, 0], o_b[:, 0], d_b[:, 0], math.radians(min_angle_deg))
    R, C = t(c2w[ca][:, :3, :3]), t(c2w[ca][:, :3, 3])
    z = ((tri.points - C)[:, None, :] @ R)[:, 0, 2]
    return torch.where(tri.valid, z, torch.full_like(z, float("nan"))).numpy()
