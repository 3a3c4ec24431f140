"""The evaluation protocols: which surfaces count, then the metric family of ``sparis.metrics.mesh``."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import trimesh

from sparis.mesh.topology import submesh
from sparis.metrics.mesh import (
    SurfacePoints,
    mesh_statistics,
    point_metrics,
    surface_points,
    voxel_downsample,
)
from sparis.metrics.visibility import (
    DEFAULT_RANGE,
    any_cell,
    crop_to_box,
    depth_test,
    frustum_faces,
    hit_map,
    project_points,
)

PROTOCOLS = ("neuris", "firsthit", "replica", "none")


@dataclass(frozen=True)
class EvalConfig:
    """How a predicted mesh is compared with the GT mesh."""

    protocol: str = "neuris"  #: neuris (ray-cast culling) | firsthit (pixel-ray hits) | replica | none
    threshold: float = 0.05  #: precision / recall distance, metres
    spacing: float = 0.02  #: neuris / none: point spacing on each surface, metres
    replica_samples: int = 200_000  #: replica: points sampled on each surface
    pixel_stride: int = 2  #: neuris: cast every n-th pixel ray
    gt_box_scale: float = 1.1  #: neuris, replica: the prediction is cropped to the GT box grown by this
    near: float = DEFAULT_RANGE[0]  #: neuris, firsthit: nearest z-depth that counts, metres
    far: float | None = None  #: neuris, firsthit: farthest z-depth that counts (None: DEFAULT_RANGE)
    range_source: str = "default"  #: where ``far`` came from, recorded with the metrics

    @property
    def depth_range(self) -> tuple[float, float]:
        return self.near, DEFAULT_RANGE[1] if self.far is None else self.far


@dataclass(frozen=True)
class Cameras:
    """``K`` ``(V, 3, 3)``, ``c2w`` ``(V, 4, 4)`` (OpenCV axes, metres), image size in pixels."""

    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int


def cull(mesh: trimesh.Trimesh, cameras: Cameras, config: EvalConfig) -> trimesh.Trimesh:
    """The part of ``mesh`` the Replica protocol counts (triangles with their centroid in a frustum)."""
    if config.protocol == "none" or len(mesh.faces) == 0:
        return mesh
    if config.protocol != "replica":
        raise ValueError(f"cull() is the replica protocol's; got {config.protocol!r}")
    return submesh(mesh, frustum_faces(mesh, cameras.K, cameras.c2w, cameras.width, cameras.height))


def _points(mesh: trimesh.Trimesh, config: EvalConfig) -> SurfacePoints:
    if config.protocol == "replica":
        if len(mesh.faces) == 0:
            return SurfacePoints(np.zeros((0, 3)), np.zeros((0, 3)))
        pts, faces = trimesh.sample.sample_surface(mesh, config.replica_samples, seed=0)
        return SurfacePoints(pts, mesh.face_normals[faces])
    return surface_points(mesh, config.spacing)


def neuris_points(
    pred: trimesh.Trimesh, gt: trimesh.Trimesh, cameras: Cameras, config: EvalConfig
) -> tuple[SurfacePoints, SurfacePoints]:
    """NeuRIS's ScanNet culling (``evaluation/EvalScanNet.py``), per surface point, with a depth range.

    GT: the points some camera sees (depth test against the GT's first hits, z in range). Prediction:
    cropped to the GT box grown ``gt_box_scale``; a point counts when some camera sees it (depth test
    against the prediction's own first hits, z in range) at a pixel where that camera's ray hits the GT,
    and no camera that has it in its frustum looks at a pixel whose ray misses the GT (NeuRIS's 2D mask:
    surfaces in front of windows and open doors, where the GT has nothing, do not count).
    """
    near, far = config.depth_range
    gt_pts = _points(gt, config)
    pred = crop_to_box(pred, gt.bounds, config.gt_box_scale)
    pred_pts = _points(pred, config)
    gt_seen = np.zeros(len(gt_pts.points), bool)
    pred_seen = np.zeros(len(pred_pts.points), bool)
    pred_off_gt = np.zeros(len(pred_pts.points), bool)
    w, h, stride = cameras.width, cameras.height, config.pixel_stride
    for k in range(len(cameras.c2w)):
        K, c2w = cameras.K[k], cameras.c2w[k]
        gt_hits = hit_map(gt, K, c2w, w, h, stride)
        gt_seen |= depth_test(project_points(gt_pts.points, K, c2w, w, h, stride), gt_hits, near, far)
        if len(pred_pts.points):
            proj = project_points(pred_pts.points, K, c2w, w, h, stride)
            on_gt = any_cell(proj, gt_hits.tri >= 0)
            pred_seen |= depth_test(proj, hit_map(pred, K, c2w, w, h, stride), near, far) & on_gt
            pred_off_gt |= proj.inside & ~on_gt
    keep = pred_seen & ~pred_off_gt
    return (
        SurfacePoints(pred_pts.points[keep], pred_pts.normals[keep]),
        SurfacePoints(gt_pts.points[gt_seen], gt_pts.normals[gt_seen]),
    )


def first_hit_points(mesh: trimesh.Trimesh, cameras: Cameras, config: EvalConfig) -> SurfacePoints:
    """Where every ``pixel_stride``-th pixel ray of every camera first hits ``mesh`` with z in range,
    thinned to one point per ``spacing`` voxel (what the views' depth sensor would have measured)."""
    near, far = config.depth_range
    points, normals = [], []
    for k in range(len(cameras.c2w)):
        hits = hit_map(mesh, cameras.K[k], cameras.c2w[k], cameras.width, cameras.height, config.pixel_stride)
        ok = hits.in_range(near, far)
        points.append(hits.points[ok])
        normals.append(mesh.face_normals[hits.tri[ok]] if ok.any() else np.zeros((0, 3)))
    pts = np.concatenate(points) if points else np.zeros((0, 3))
    nrm = np.concatenate(normals) if normals else np.zeros((0, 3))
    keep = voxel_downsample(pts, config.spacing)
    return SurfacePoints(pts[keep], nrm[keep])


def evaluation_points(
    pred: trimesh.Trimesh, gt: trimesh.Trimesh, cameras: Cameras | None, config: EvalConfig = EvalConfig()
) -> tuple[SurfacePoints, SurfacePoints]:
    """The predicted and GT surface points the protocol counts (both in the input world frame, metres).

    Without cameras only the ``none`` protocol applies.
    """
    if config.protocol not in PROTOCOLS:
        raise ValueError(f"unknown protocol {config.protocol!r}; use one of {PROTOCOLS}")
    if cameras is None and config.protocol != "none":
        raise ValueError(f"protocol {config.protocol!r} needs the cameras")
    if config.protocol == "neuris":
        assert cameras is not None
        pred_points, gt_points = neuris_points(pred, gt, cameras, config)
    elif config.protocol == "firsthit":
        assert cameras is not None
        gt_points, pred_points = (
            first_hit_points(gt, cameras, config),
            first_hit_points(pred, cameras, config),
        )
    elif config.protocol == "replica":
        assert cameras is not None
        gt_points = _points(cull(gt, cameras, config), config)
        pred_points = _points(
            cull(crop_to_box(pred, gt.bounds, config.gt_box_scale), cameras, config), config
        )
    else:
        gt_points, pred_points = _points(gt, config), _points(pred, config)
    return pred_points, gt_points


def evaluate_meshes(
    pred: trimesh.Trimesh,
    gt: trimesh.Trimesh,
    cameras: Cameras | None,
    config: EvalConfig = EvalConfig(),
    points: tuple[SurfacePoints, SurfacePoints] | None = None,
) -> dict:
    """Metrics of ``pred`` against ``gt`` (both in the input world frame, metres); ``points``: the
    :func:`evaluation_points` of the pair when the caller has them already."""
    pred_points, gt_points = points or evaluation_points(pred, gt, cameras, config)
    extra: dict = {}
    if config.protocol in ("neuris", "firsthit"):
        extra = {"range_m": list(config.depth_range), "range_source": config.range_source}
    metrics = point_metrics(pred_points, gt_points, config.threshold)
    return {
        **metrics,
        "protocol": config.protocol,
        **extra,
        "pred_mesh": mesh_statistics(pred),
        "gt_points_counted": len(gt_points.points),
        "pred_points_counted": len(pred_points.points),
    }


def sensor_range(depth_maps: np.ndarray | list[np.ndarray], quantile: float = 0.999) -> float | None:
    """The farthest z-depth a capture's depth maps measure (the ``quantile`` of their valid values, so a
    few stray far readings do not set it), metres; None when no map has a valid value."""
    values = [np.asarray(d, dtype=np.float32) for d in depth_maps]
    valid = np.concatenate([v[np.isfinite(v) & (v > 0)] for v in values]) if values else np.zeros(0)
    if len(valid) == 0:
        return None
    return float(np.quantile(valid, quantile))


def range_config(config: EvalConfig, depth_maps: np.ndarray | list[np.ndarray] | None) -> EvalConfig:
    """``config`` with ``far`` from the input's depth maps where it is not set and the maps exist."""
    if config.far is not None or depth_maps is None:
        return config
    far = sensor_range(depth_maps)
    if far is None:
        return config
    return dataclasses.replace(config, far=round(far, 3), range_source="input depth maps (99.9th percentile)")
