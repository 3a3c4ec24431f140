"""The evaluation protocols: which surfaces count, then the metric family of ``sparis.metrics.mesh``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from sparis.mesh.topology import submesh
from sparis.metrics.mesh import SurfacePoints, mesh_statistics, point_metrics, surface_points
from sparis.metrics.visibility import crop_to_box, frustum_faces, visible_faces, visible_points

PROTOCOLS = ("neuris", "replica", "none")


@dataclass(frozen=True)
class EvalConfig:
    """How a predicted mesh is compared with the GT mesh."""

    protocol: str = "neuris"  #: neuris (ray-cast visibility) | replica (frustum, 200k samples) | none
    threshold: float = 0.05  #: precision / recall distance, metres
    spacing: float = 0.02  #: neuris / none: point spacing on each surface, metres
    replica_samples: int = 200_000  #: replica: points sampled on each surface
    pixel_stride: int = 2  #: neuris: cast every n-th pixel ray
    gt_box_scale: float = 1.1  #: the prediction is cropped to the GT bounding box grown by this


@dataclass(frozen=True)
class Cameras:
    """``K`` ``(V, 3, 3)``, ``c2w`` ``(V, 4, 4)`` (OpenCV axes, metres), image size in pixels."""

    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int


def cull(mesh: trimesh.Trimesh, cameras: Cameras, config: EvalConfig) -> trimesh.Trimesh:
    """The part of ``mesh`` that counts under the protocol."""
    if config.protocol == "none" or len(mesh.faces) == 0:
        return mesh
    if config.protocol == "neuris":
        keep = visible_faces(
            mesh, cameras.K, cameras.c2w, cameras.width, cameras.height, stride=config.pixel_stride
        )
    elif config.protocol == "replica":
        keep = frustum_faces(mesh, cameras.K, cameras.c2w, cameras.width, cameras.height)
    else:
        raise ValueError(f"unknown protocol {config.protocol!r}; use one of {PROTOCOLS}")
    return submesh(mesh, keep)


def _points(mesh: trimesh.Trimesh, config: EvalConfig) -> SurfacePoints:
    if config.protocol == "replica":
        if len(mesh.faces) == 0:
            return SurfacePoints(np.zeros((0, 3)), np.zeros((0, 3)))
        pts, faces = trimesh.sample.sample_surface(mesh, config.replica_samples, seed=0)
        return SurfacePoints(pts, mesh.face_normals[faces])
    return surface_points(mesh, config.spacing)


def _seen_points(mesh: trimesh.Trimesh, cameras: Cameras, config: EvalConfig) -> SurfacePoints:
    """NeuRIS: the surface points some camera sees (a per-point depth test, not per triangle)."""
    pts = _points(mesh, config)
    keep = visible_points(
        pts.points, mesh, cameras.K, cameras.c2w, cameras.width, cameras.height, stride=config.pixel_stride
    )
    return SurfacePoints(pts.points[keep], pts.normals[keep])


def evaluate_meshes(
    pred: trimesh.Trimesh, gt: trimesh.Trimesh, cameras: Cameras | None, config: EvalConfig = EvalConfig()
) -> dict:
    """Metrics of ``pred`` against ``gt`` (both in the input world frame, metres).

    Without cameras only the ``none`` protocol applies.
    """
    if cameras is None and config.protocol != "none":
        raise ValueError(f"protocol {config.protocol!r} needs the cameras")
    if config.protocol == "neuris":
        assert cameras is not None
        gt_points = _seen_points(gt, cameras, config)
        pred_points = _seen_points(crop_to_box(pred, gt.bounds, config.gt_box_scale), cameras, config)
    elif config.protocol != "none":
        assert cameras is not None
        gt_points = _points(cull(gt, cameras, config), config)
        pred_points = _points(
            cull(crop_to_box(pred, gt.bounds, config.gt_box_scale), cameras, config), config
        )
    else:
        gt_points, pred_points = _points(gt, config), _points(pred, config)
    metrics = point_metrics(pred_points, gt_points, config.threshold)
    return {
        **metrics,
        "protocol": config.protocol,
        "pred_mesh": mesh_statistics(pred),
        "gt_points_counted": len(gt_points.points),
        "pred_points_counted": len(pred_points.points),
    }
