"""Accuracy of depth samples (priors, MVS maps) against a ground-truth depth map: the same figures for
every source, per view and pooled, so the priors stage, the benchmark and the docs quote one thing.

Errors are along the reference camera's z axis (metres, and relative to the GT depth); a pixel whose
GT depth is 0 or not finite (a sensor hole) is not counted.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np

#: The thresholds the issues set: within 5 cm, and within 5 % of the depth.
ABS_TOLERANCE_M = 0.05
REL_TOLERANCE = 0.05


def depth_at(pixel: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """GT depth ``(N,)`` at pixels ``(N, 2)`` (x, y; nearest pixel centre) of a ``(H, W)`` map; 0 outside."""
    h, w = depth.shape
    cols = np.round(pixel[:, 0]).astype(np.int64)
    rows = np.round(pixel[:, 1]).astype(np.int64)
    inside = (cols >= 0) & (cols < w) & (rows >= 0) & (rows < h)
    out = np.zeros(len(pixel), np.float64)
    out[inside] = depth[rows[inside], cols[inside]]
    return out


def valid_depth(pred: np.ndarray, gt: np.ndarray) -> np.ndarray:
    """``(N,)`` which samples count: finite prediction, finite positive GT (not a sensor hole)."""
    return np.isfinite(gt) & (gt > 0) & np.isfinite(pred)


def depth_errors(pred: np.ndarray, gt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Absolute (metres) and relative errors ``(M,)`` of ``pred`` ``(N,)`` where ``gt`` ``(N,)`` is valid."""
    pred, gt = np.asarray(pred, np.float64), np.asarray(gt, np.float64)
    valid = valid_depth(pred, gt)
    err = np.abs(pred[valid] - gt[valid])
    return err, err / gt[valid]


def accuracy(abs_err: np.ndarray, rel_err: np.ndarray) -> dict[str, Any]:
    """Median, p90 and the fraction within tolerance of both errors (None for an empty set)."""
    n = len(abs_err)
    if n == 0:
        return {"count": 0, **dict.fromkeys(_KEYS)}
    return {
        "count": n,
        "median_m": round(float(np.median(abs_err)), 4),
        "p90_m": round(float(np.quantile(abs_err, 0.9)), 4),
        "within_5cm": round(float(np.mean(abs_err <= ABS_TOLERANCE_M)), 4),
        "median_rel": round(float(np.median(rel_err)), 5),
        "p90_rel": round(float(np.quantile(rel_err, 0.9)), 5),
        "within_5pct": round(float(np.mean(rel_err <= REL_TOLERANCE)), 4),
    }


_KEYS = ("median_m", "p90_m", "within_5cm", "median_rel", "p90_rel", "within_5pct")


def sample_accuracy(
    samples: dict[int, tuple[np.ndarray, np.ndarray]], depth: dict[int, np.ndarray]
) -> tuple[dict[int, dict[str, Any]], dict[str, Any]]:
    """Per view and pooled accuracy of depth samples ``{view: (pixel (N, 2), z-depth (N,))}`` against
    GT maps ``{view: (H, W)}`` (views without a map are left out)."""
    per_view: dict[int, dict[str, Any]] = {}
    pooled_abs, pooled_rel = [], []
    for view, (pixel, z) in samples.items():
        if view not in depth:
            continue
        a, r = depth_errors(z, depth_at(pixel, depth[view]))
        per_view[view] = accuracy(a, r)
        pooled_abs.append(a)
        pooled_rel.append(r)
    if not pooled_abs:
        return per_view, accuracy(np.zeros(0), np.zeros(0))
    return per_view, accuracy(np.concatenate(pooled_abs), np.concatenate(pooled_rel))


def accuracy_by(
    samples: dict[int, tuple[np.ndarray, np.ndarray]],
    depth: dict[int, np.ndarray],
    values: dict[int, np.ndarray],
    edges: tuple[float, ...],
) -> list[dict[str, Any]]:
    """Pooled accuracy of depth samples (as :func:`sample_accuracy`) split by a per-sample value
    ``{view: (N,)}`` into the bins ``[edges[i], edges[i + 1])``; one row per bin, with its edges."""
    errs, rels, vals = [], [], []
    for view, (pixel, z) in samples.items():
        if view not in depth:
            continue
        gt = depth_at(pixel, depth[view])
        a, r = depth_errors(z, gt)
        errs.append(a)
        rels.append(r)
        vals.append(np.asarray(values[view], np.float64)[valid_depth(np.asarray(z, np.float64), gt)])
    a, r, v = (np.concatenate(x) if x else np.zeros(0) for x in (errs, rels, vals))
    rows = []
    for lo, hi in itertools.pairwise(edges):
        inside = (v >= lo) & (v < hi)
        rows.append({"from": lo, "to": hi, **accuracy(a[inside], r[inside])})
    return rows
