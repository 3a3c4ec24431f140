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
