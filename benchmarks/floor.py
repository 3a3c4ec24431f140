"""The floor the priors stage found (its scene planes' floor, ``summary["scene_planes"]["floor"]``) held
against the GT mesh's floor: how far the GT floor the views see lies from that plane, how planar the GT
floor itself is, and how its height over the found floor changes with the distance from the cameras.

A floor plane 1 degree off lies 5 cm off at 3 m, and on the TUM cabinet's windows the floor is most of
the ground truth, so this decides their F. A sensor's depth bias that grows with range bends a fused GT
floor into a dome round the cameras, which no plane follows: the profile by distance tells the two
apart. World frame, metres; ``floor`` is ``(n, d)`` with ``n . X = d`` and ``n`` up.
"""

from __future__ import annotations

import itertools

import numpy as np

from sparis.priors.floor_surface import FloorSurface

#: GT faces within this angle of the found floor's normal and ...
FLOOR_DEG = 15.0
#: ... within this height of it are the GT floor
FLOOR_BAND_M = 0.15
#: the GT floor's height over the found floor is reported by distance to the nearest camera seeing it,
#: the true depth over the floor's plane priors' depth by their depth (metres)
DISTANCE_EDGES = (0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 100.0)
#: plane priors within this distance of the found floor (its height field, where one was fitted) are its cells
ON_FLOOR_M = 0.01


def seen_by(
    points: np.ndarray, K: np.ndarray, c2w: np.ndarray, size: tuple[int, int], far: float
) -> np.ndarray:
    """``(N,)`` distance from each of ``points (N, 3)`` to the nearest camera that sees it (in its image,
    z-depth 0.05 to ``far``; OpenCV axes, ``K (V, 3, 3)``, ``c2w (V, 4, 4)``, ``size`` (width, height)),
    ``inf`` where none does."""
    from sparis.metrics.visibility import project_points

    best = np.full(len(points), np.inf)
    for k, t in zip(K, c2w, strict=True):
        proj = project_points(points, k, t, size[0], size[1], stride=1)
        inside = proj.inside & (proj.z > 0.05) & (proj.z <= far)
        best = np.where(inside, np.minimum(best, proj.distance), best)
    return best


def _medians_by(key: np.ndarray, values: np.ndarray, name: str, min_count: int = 20) -> dict:
    """The median of ``values`` per bin ``[lo, hi)`` of :data:`DISTANCE_EDGES` of ``key`` (``(N,)``
    each), under ``name``, for the bins holding at least ``min_count``."""
    out = {}
    for lo, hi in itertools.pairwise(DISTANCE_EDGES):
        m = (key >= lo) & (key < hi)
        if m.sum() >= min_count:
            out[f"{lo:g}-{hi:g}"] = {"points": int(m.sum()), name: round(float(np.median(values[m])), 4)}
    return out


def robust_plane(points: np.ndarray, scale: float = 0.01, rounds: int = 8) -> np.ndarray:
    """``(4,)`` ``(n, d)`` the plane through ``points (N, 3)``, N >= 3, by least squares reweighted with
    Cauchy weights of scale ``scale`` metres (what lies off the floor fades out); ``n`` has a positive
    largest component's sign as the first fit gives it (callers orient it)."""
    w = np.ones(len(points))
    n, d = np.array([0.0, 0.0, 1.0]), 0.0
    for _ in range(rounds):
        c = (w[:, None] * points).sum(0) / w.sum()
        n = np.linalg.svd((points - c) * np.sqrt(w[:, None]), full_matrices=False)[2][-1]
        d = float(n @ c)
        w = 1.0 / (1.0 + ((points @ n - d) / scale) ** 2)
    return np.concatenate([n, [d]])


def gt_floor(mesh, floor: np.ndarray, samples: int = 200_000) -> np.ndarray:
    """``(M, 3)`` points of the GT ``mesh``'s floor near the found ``floor`` (:data:`FLOOR_DEG`,
    :data:`FLOOR_BAND_M`), drawn evenly over its surface (seeded)."""
    import trimesh

    points, faces = trimesh.sample.sample_surface_even(mesh, samples, seed=0)
    n, d = floor[:3], floor[3]
    flat = np.abs(mesh.face_normals[faces] @ n) > np.cos(np.deg2rad(FLOOR_DEG))
    return points[flat & (np.abs(points @ n - d) < FLOOR_BAND_M)]


def floor_report(
    floor: np.ndarray, gt_points: np.ndarray, distance: np.ndarray, surface: FloorSurface | None = None
) -> dict:
    """The found ``floor`` ``(4,)`` against the GT floor points the views see (``gt_points (M, 3)``, each
    ``distance (M,)`` from its nearest seeing camera, :func:`seen_by`), and so the floor's height field
    (``surface``, :mod:`sparis.priors.floor_surface`) where the priors stage fitted one."""
    seen = np.isfinite(distance)
    pts, dist = gt_points[seen], distance[seen]
    if len(pts) < 3:
        return {"gt_points": len(pts)}
    n, d = floor[:3] / np.linalg.norm(floor[:3]), floor[3] / np.linalg.norm(floor[:3])
    gt = robust_plane(pts)
    gt = gt if gt[:3] @ n >= 0 else -gt
    height = pts @ n - d  # the GT floor over the found floor
    own = np.abs(pts @ gt[:3] - gt[3])  # the GT floor off its own plane
    extra = {}
    if surface is not None:
        over = surface.residual(pts)  # the GT floor over the found surface
        extra = {
            "surface_median_abs_m": round(float(np.median(np.abs(over))), 4),
            "surface_within_2cm": round(float((np.abs(over) < 0.02).mean()), 4),
            "surface_within_5cm": round(float((np.abs(over) < 0.05).mean()), 4),
            "surface_height_by_camera_distance_m": _medians_by(dist, over, "median_m"),
        }
    return {
        "gt_points": len(pts),
        "angle_deg": round(float(np.degrees(np.arccos(np.clip(gt[:3] @ n, -1.0, 1.0)))), 3),
        "median_abs_m": round(float(np.median(np.abs(height))), 4),
        "within_2cm": round(float((np.abs(height) < 0.02).mean()), 4),
        "within_5cm": round(float((np.abs(height) < 0.05).mean()), 4),
        "gt_plane_median_abs_m": round(float(np.median(own)), 4),
        "gt_plane_within_5cm": round(float((own < 0.05).mean()), 4),
        "height_by_camera_distance_m": _medians_by(dist, height, "median_m"),
        **extra,
    }


def ratio_by_depth(prior: np.ndarray, truth: np.ndarray, min_count: int = 20) -> dict:
    """The true depth over the prior depth (``(N,)`` each; a true depth of 0, a sensor hole, is left
    out), its median per bin of :data:`DISTANCE_EDGES` of the prior depth: 1.0 where the two agree, and
    rising with depth where the sensor's depth bias grows with range (or the prior's plane tilts away)."""
    ok = truth > 0
    return _medians_by(prior[ok], truth[ok] / prior[ok], "median", min_count)


#: the sensor check's floor cells (metres), the least spread of z-depth among a cell's views that
#: tells near readings from far ones, and the views a cell needs
SENSOR_CELL_M = 0.1
SENSOR_SPREAD_M = 0.8
SENSOR_MIN_VIEWS = 3


def sensor_depth_bias(
    depths: list[np.ndarray], K: np.ndarray, c2w: np.ndarray, floor: np.ndarray, stride: int = 4
) -> dict:
    """Whether a depth sensor reads the floor deeper the farther it is, from its own maps alone: the same
    10 cm cell of floor read by views at different depths. ``depths``: each view's z-depth map (metres,
    0 a hole), ``K (V, 3, 3)``, ``c2w (V, 4, 4)`` (OpenCV axes, the poses the GT was fused with),
    ``floor (4,)`` ``(n, d)``, ``n`` up.

    A reading ``z (1 + k z)`` of a floor point seen from a camera ``H`` over the floor puts the point
    ``H k z`` under it: so a cell's heights, view by view, fall with ``H z`` and ``k`` (per metre) is
    their least-squares slope once each cell's mean is taken out (to first order: the reading's depth
    stands for the true one, which puts ``k`` a few % low at 3-5 m). ``k`` 0: the sensor agrees with itself
    at every range; a fused GT floor then lies where the floor is. ``k`` 0.01: at 3 m it reads 9 cm (3 %)
    deep, the far floor of a GT fused from it bows down round the cameras."""
    n, d = floor[:3] / np.linalg.norm(floor[:3]), float(floor[3]) / np.linalg.norm(floor[:3])
    rows = []
    for v, depth in enumerate(depths):
        h, w = depth.shape
        vv, uu = np.mgrid[0:h:stride, 0:w:stride]
        z = depth[vv, uu].ravel()
        ok = np.isfinite(z) & (z > 0)
        rays = np.linalg.solve(K[v], np.stack([uu.ravel()[ok], vv.ravel()[ok], np.ones(ok.sum())]))
        world = (c2w[v, :3, :3] @ (rays * z[ok])).T + c2w[v, :3, 3]
        height = world @ n - d
        near = np.abs(height) < FLOOR_BAND_M
        if not near.any():
            continue
        cam_h = float(c2w[v, :3, 3] @ n - d)
        cell = np.floor((world[near] - np.outer(height[near], n)) / SENSOR_CELL_M).astype(np.int64)
        keys, inv = np.unique(cell, axis=0, return_inverse=True)
        order = np.argsort(inv.ravel(), kind="stable")
        groups = np.split(order, np.cumsum(np.bincount(inv.ravel()))[:-1])
        hn, zn = height[near], z[ok][near]
        for key, g in zip(keys, groups, strict=True):
            if len(g) >= 3:  # a view's own reading of the cell: the median of its pixels there
                rows.append((*key, v, np.median(hn[g]), np.median(zn[g]), cam_h))
    if not rows:
        return {"cells": 0}
    table = np.asarray(rows, float)
    _, cell_id = np.unique(table[:, :3], axis=0, return_inverse=True)
    cell_id = cell_id.ravel()
    keep = np.zeros(len(table), bool)
    for c in np.unique(cell_id):
        m = cell_id == c
        keep |= m & (m.sum() >= SENSOR_MIN_VIEWS) & (np.ptp(table[m, 5]) >= SENSOR_SPREAD_M)
    if not keep.any():
        return {"cells": 0}
    table, cell_id = table[keep], np.unique(cell_id[keep], return_inverse=True)[1].ravel()
    hh, xx = table[:, 4], table[:, 6] * table[:, 5]
    # h = f_c - k x per reading, each cell its own floor f_c: least squares reweighted by Cauchy's weight
    # at 1 cm (a cell's reading that holds an object's foot is no floor)
    k, w = 0.0, np.ones(len(hh))
    for _ in range(10):
        sw = np.bincount(cell_id, w)
        hm, xm = np.bincount(cell_id, w * hh) / sw, np.bincount(cell_id, w * xx) / sw
        dh, dx = hh - hm[cell_id], xx - xm[cell_id]
        k = float(-((w * dh) @ dx) / max((w * dx) @ dx, 1e-12))
        w = 1.0 / (1.0 + ((dh + k * dx) / 0.01) ** 2)
    under = hh - (hm + k * xm)[cell_id]  # each reading's height over its cell's floor at zero depth
    return {
        "cells": int(cell_id.max()) + 1,
        "readings": len(hh),
        "k_per_m": round(k, 5),
        "height_by_depth_m": _medians_by(table[:, 5], under, "median_m"),
    }
