"""Mesh-to-mesh metrics as in the paper's supplementary Table 1 (and NeuRIS / MonoSDF evaluation).

- Accuracy: mean distance from predicted points to the GT surface points, metres.
- Completeness: mean distance from GT points to the predicted points, metres.
- Precision / Recall: fraction of predicted / GT points within ``threshold`` (5 cm) of the other set.
- F-score: ``2 P R / (P + R)``.
- Chamfer-L1: ``(Accuracy + Completeness) / 2`` of *unsquared* distances.
- Normal consistency: mean ``|n_a . n_b|`` of nearest-neighbour point normals, both directions averaged.

Points are sampled uniformly on each surface and thinned to one per ``spacing`` voxel (2 cm, NeuRIS's
down-sampling), so both meshes are compared at the same density whatever their triangulation.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from sparis.mesh.topology import component_labels


@dataclass(frozen=True)
class SurfacePoints:
    """``points`` ``(N, 3)`` metres and their unit ``normals`` ``(N, 3)``."""

    points: np.ndarray
    normals: np.ndarray


def voxel_downsample(points: np.ndarray, spacing: float) -> np.ndarray:
    """Indices keeping the first point of each ``spacing``-sized voxel: ``(N, 3)`` -> ``(M,)``."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    keys = np.floor(points / spacing).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return np.sort(first)


def surface_points(
    mesh: trimesh.Trimesh, spacing: float = 0.02, oversample: float = 4.0, seed: int = 0
) -> SurfacePoints:
    """Points spread evenly on a mesh: area-proportional samples thinned to one per voxel."""
    if len(mesh.faces) == 0:
        return SurfacePoints(np.zeros((0, 3)), np.zeros((0, 3)))
    count = int(np.ceil(mesh.area / spacing**2 * oversample)) + 1
    points, faces = trimesh.sample.sample_surface(mesh, count, seed=seed)
    keep = voxel_downsample(points, spacing)
    return SurfacePoints(points[keep], mesh.face_normals[faces[keep]])


def nearest(source: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance from each ``(N, 3)`` source point to the nearest ``(M, 3)`` target point, and its index."""
    if len(target) == 0:
        return np.full(len(source), np.inf), np.full(len(source), -1)
    dist, index = cKDTree(target).query(source, workers=-1)
    return dist, index


def surface_distance(points: np.ndarray, mesh: trimesh.Trimesh, chunk: int = 2000) -> np.ndarray:
    """Exact distance ``(N,)`` from each ``(N, 3)`` point to the surface of ``mesh`` (metres), in chunks:
    trimesh tests every triangle whose box is near a point, and a room's large walls are near all."""
    out = np.empty(len(points))
    for s in range(0, len(points), chunk):
        out[s : s + chunk] = trimesh.proximity.closest_point(mesh, points[s : s + chunk])[1]
    return out


def nearest_brute_force(source: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The slow, obviously correct reference for :func:`nearest` (used by the tests)."""
    return np.sqrt(((source[:, None, :] - target[None, :, :]) ** 2).sum(-1)).min(1)


def point_metrics(pred: SurfacePoints, gt: SurfacePoints, threshold: float = 0.05) -> dict[str, Any]:
    """The metric family between two point sets (see the module docstring)."""
    if len(pred.points) == 0 or len(gt.points) == 0:
        return {
            "accuracy": float("inf"),
            "completeness": float("inf"),
            "precision": 0.0,
            "recall": 0.0,
            "fscore": 0.0,
            "chamfer_l1": float("inf"),
            "normal_consistency": 0.0,
            "pred_points": len(pred.points),
            "gt_points": len(gt.points),
            "threshold": threshold,
        }
    d_pred, i_pred = nearest(pred.points, gt.points)
    d_gt, i_gt = nearest(gt.points, pred.points)
    precision = float((d_pred < threshold).mean())
    recall = float((d_gt < threshold).mean())
    fscore = 2 * precision * recall / (precision + recall) if precision + recall > 0 else 0.0
    nc_pred = np.abs((pred.normals * gt.normals[i_pred]).sum(1)).mean()
    nc_gt = np.abs((gt.normals * pred.normals[i_gt]).sum(1)).mean()
    return {
        "accuracy": float(d_pred.mean()),
        "completeness": float(d_gt.mean()),
        "precision": precision,
        "recall": recall,
        "fscore": float(fscore),
        "chamfer_l1": float((d_pred.mean() + d_gt.mean()) / 2),
        "normal_consistency": float((nc_pred + nc_gt) / 2),
        "pred_points": len(pred.points),
        "gt_points": len(gt.points),
        "threshold": threshold,
        "curve": pr_curve(d_pred, d_gt),
    }


def split_metrics(
    pred: np.ndarray, gt: np.ndarray, labels: np.ndarray, names: tuple[str, ...], threshold: float = 0.05
) -> dict[str, dict[str, float | int]]:
    """Precision and recall per part of the GT: ``labels (M,)`` names each of the ``gt (M, 3)`` points'
    part (an index into ``names``); a predicted point ``(N, 3)`` belongs to the part of its nearest GT
    point. So a blob counts against the part it floats nearest, and a part's recall is its own."""
    out: dict[str, dict[str, float | int]] = {}
    if len(gt) == 0:
        return out
    d_pred, i_pred = nearest(pred, gt)
    d_gt, _ = nearest(gt, pred)
    pred_labels = labels[i_pred] if len(pred) else np.zeros(0, labels.dtype)
    for k, name in enumerate(names):
        mine, theirs = pred_labels == k, labels == k
        if not theirs.any():
            continue
        out[name] = {
            "precision": round(float((d_pred[mine] < threshold).mean()), 4) if mine.any() else 0.0,
            "recall": round(float((d_gt[theirs] < threshold).mean()), 4),
            "pred_points": int(mine.sum()),
            "gt_points": int(theirs.sum()),
        }
    return out


#: thresholds of the precision/recall curve, metres (0.5 cm steps to 20 cm)
CURVE_M = tuple(round(0.005 * i, 3) for i in range(1, 41))


def pr_curve(d_pred: np.ndarray, d_gt: np.ndarray) -> dict[str, list[float]]:
    """Precision and recall at each of :data:`CURVE_M`, from the distances :func:`point_metrics` takes
    (so the curve passes through its values at its threshold)."""
    pred, gt = np.sort(d_pred), np.sort(d_gt)
    t = np.asarray(CURVE_M)
    return {
        "threshold_m": list(CURVE_M),
        "precision": np.round(np.searchsorted(pred, t, side="left") / len(pred), 4).tolist(),
        "recall": np.round(np.searchsorted(gt, t, side="left") / len(gt), 4).tolist(),
    }


def mesh_statistics(mesh: trimesh.Trimesh) -> dict:
    """Facts about a mesh that need no ground truth."""
    labels = component_labels(mesh)
    return {
        "vertices": len(mesh.vertices),
        "faces": len(mesh.faces),
        "components": int(labels.max()) + 1 if len(labels) else 0,
        "watertight": bool(mesh.is_watertight) if len(mesh.faces) else False,
        "area_m2": float(mesh.area),
        "bounds_m": mesh.bounds.tolist() if len(mesh.vertices) else None,
    }
