"""Which parts of a mesh the cameras see: NeuRIS-style ray-cast culling and Replica-style frustum culling.

Ray casting uses Embree through trimesh (``embreex``); the first hits of each camera's (sub-sampled)
pixel rays within ``[near, far]`` mark triangles visible and give a depth map that points (and vertices)
are tested against.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import trimesh

from sparis.geometry.camera import camera_rays, pixel_grid, project
from sparis.mesh.topology import submesh

#: A point within 1 cm + 0.5 % of its distance behind the first hit still counts as that surface.
TOLERANCE = (0.01, 0.005)
#: Near and far z-depth, metres, when nothing says the range: a typical indoor RGB-D sensor's
#: (Kinect, Structure Sensor, ScanNet's and TUM's captures all stop at 4-5 m).
DEFAULT_RANGE = (0.05, 5.0)


def first_hits(mesh: trimesh.Trimesh, origins: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First hit of each ray: ``(N,)`` triangle index (-1: none) and ``(N,)`` distance (inf: none)."""
    tri = np.full(len(origins), -1, dtype=np.int64)
    dist = np.full(len(origins), np.inf)
    if len(mesh.faces) == 0 or len(origins) == 0:
        return tri, dist
    # mesh.ray is trimesh's cached intersector (Embree through embreex when installed): built once a mesh.
    locations, rays, faces = mesh.ray.intersects_location(origins, dirs, multiple_hits=False)
    tri[rays] = faces
    dist[rays] = np.linalg.norm(locations - origins[rays], axis=1)
    return tri, dist


def _grid(width: int, height: int, stride: int) -> tuple[torch.Tensor, int, int]:
    """Every ``stride``-th pixel (row-major) and the grid's rows and columns."""
    grid = pixel_grid(height, width, dtype=torch.float64)
    grid = grid[(grid[:, 0] % stride == 0) & (grid[:, 1] % stride == 0)]
    return grid, (height + stride - 1) // stride, (width + stride - 1) // stride


@dataclass(frozen=True)
class HitMap:
    """One camera's first hits on one mesh at every ``stride``-th pixel: ``tri`` ``(R, C)`` triangle
    (-1: none), ``distance`` ``(R, C)`` along the ray and ``z`` ``(R, C)`` z-depth (both inf: none),
    ``points`` ``(R, C, 3)`` world hit points (NaN: none)."""

    tri: np.ndarray
    distance: np.ndarray
    z: np.ndarray
    points: np.ndarray
    stride: int

    def in_range(self, near: float, far: float) -> np.ndarray:
        """``(R, C)`` bool: a hit whose z-depth lies in ``[near, far]`` (a depth sensor's range)."""
        return (self.tri >= 0) & (self.z >= near) & (self.z <= far)


def hit_map(
    mesh: trimesh.Trimesh, K: np.ndarray, c2w: np.ndarray, width: int, height: int, stride: int
) -> HitMap:
    """Cast every ``stride``-th pixel ray of one camera (``K`` ``(3, 3)``, ``c2w`` ``(4, 4)``) at ``mesh``."""
    grid, rows, cols = _grid(width, height, stride)
    o, d = camera_rays(torch.as_tensor(K), torch.as_tensor(c2w), grid)
    o_np, d_np = o.numpy(), d.numpy()
    tri, dist = first_hits(mesh, o_np, d_np)
    z = dist * (d_np @ np.asarray(c2w)[:3, 2])
    pts = np.where((tri >= 0)[:, None], o_np + np.where(np.isfinite(dist), dist, 0.0)[:, None] * d_np, np.nan)
    return HitMap(
        tri.reshape(rows, cols),
        dist.reshape(rows, cols),
        z.reshape(rows, cols),
        pts.reshape(rows, cols, 3),
        stride,
    )


@dataclass(frozen=True)
class Projection:
    """Where ``(N, 3)`` points fall in one camera: ``inside`` ``(N,)`` in front and in the image,
    ``z`` ``(N,)`` z-depth, ``distance`` ``(N,)`` from the centre, and ``cells`` ``(N, 4, 2)`` the four
    hit-map cells (row, col) around each point (valid where ``inside``)."""

    inside: np.ndarray
    z: np.ndarray
    distance: np.ndarray
    cells: np.ndarray


def project_points(
    points: np.ndarray, K: np.ndarray, c2w: np.ndarray, width: int, height: int, stride: int
) -> Projection:
    uv_t, z_t = project(
        torch.as_tensor(K), torch.as_tensor(c2w), torch.as_tensor(points, dtype=torch.float64)
    )
    uv, z = np.nan_to_num(uv_t.numpy(), nan=-1e9), z_t.numpy()
    inside = (
        (z > 0)
        & (uv[:, 0] >= -0.5)
        & (uv[:, 0] < width - 0.5)
        & (uv[:, 1] >= -0.5)
        & (uv[:, 1] < height - 0.5)
    )
    rows, cols = (height + stride - 1) // stride, (width + stride - 1) // stride
    gu, gv = np.clip(np.where(inside[:, None], uv, 0.0) / stride, 0, None).T
    cells = np.stack(
        [
            np.stack([np.minimum(cv.astype(int), rows - 1), np.minimum(cu.astype(int), cols - 1)], -1)
            for cu in (np.floor(gu), np.ceil(gu))
            for cv in (np.floor(gv), np.ceil(gv))
        ],
        1,
    )
    distance = np.linalg.norm(points - np.asarray(c2w)[:3, 3], axis=1)
    return Projection(inside, z, distance, cells)


def depth_test(
    proj: Projection, hits: HitMap, near: float, far: float, tolerance: tuple[float, float] = TOLERANCE
) -> np.ndarray:
    """``(N,)`` bool: points in front of the camera, in the image, with z-depth in ``[near, far]``,
    and no farther along their ray than the first hit at one of the four grid pixels around them plus
    ``abs + rel * distance`` (``tolerance``). The four-pixel maximum keeps surfaces seen at a grazing
    angle."""
    tol = tolerance
    ok = proj.inside & (proj.z >= near) & (proj.z <= far)
    first = np.full(len(ok), -np.inf)
    hit_dist = np.where(hits.tri >= 0, hits.distance, -np.inf)
    for k in range(4):
        r, c = proj.cells[:, k, 0], proj.cells[:, k, 1]
        first = np.maximum(first, hit_dist[r, c])
    return ok & (proj.distance <= first + tol[0] + tol[1] * proj.distance)


def any_cell(proj: Projection, mask: np.ndarray) -> np.ndarray:
    """``(N,)`` bool: ``mask`` ``(R, C)`` is true at one of the four cells around each point."""
    out = np.zeros(len(proj.inside), bool)
    for k in range(4):
        out |= mask[proj.cells[:, k, 0], proj.cells[:, k, 1]]
    return out


def visible_points(
    points: np.ndarray,
    mesh: trimesh.Trimesh,
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    stride: int = 2,
    near: float = 0.05,
    far: float = 20.0,
    tolerance: tuple[float, float] = TOLERANCE,
) -> np.ndarray:
    """``(N,)`` bool: which ``(N, 3)`` world points on ``mesh`` some camera sees (a depth test against the
    mesh's first hits of every ``stride``-th pixel ray). Unlike a triangle test it is exact for large
    triangles: a wall made of two triangles is counted only where it is seen."""
    seen = np.zeros(len(points), dtype=bool)
    if len(mesh.faces) == 0 or len(points) == 0:
        return seen
    for k in range(len(c2w)):
        hits = hit_map(mesh, K[k], c2w[k], width, height, stride)
        proj = project_points(points, K[k], c2w[k], width, height, stride)
        seen |= depth_test(proj, hits, near, far, tolerance)
    return seen


def visible_faces(
    mesh: trimesh.Trimesh,
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    stride: int = 2,
    near: float = 0.05,
    far: float = 20.0,
) -> np.ndarray:
    """``(F,)`` bool: triangles some camera sees: first hit by one of its pixel rays (every ``stride``-th
    pixel), or with a vertex that passes its depth test (small or distant triangles the rays miss)."""
    seen = np.zeros(len(mesh.faces), dtype=bool)
    if len(mesh.faces) == 0:
        return seen
    vertex = np.zeros(len(mesh.vertices), dtype=bool)
    verts = np.asarray(mesh.vertices)
    for k in range(len(c2w)):
        hits = hit_map(mesh, K[k], c2w[k], width, height, stride)
        seen[hits.tri[hits.in_range(near, far)]] = True
        vertex |= depth_test(project_points(verts, K[k], c2w[k], width, height, stride), hits, near, far)
    return seen | vertex[mesh.faces].any(axis=1)


def frustum_faces(
    mesh: trimesh.Trimesh, K: np.ndarray, c2w: np.ndarray, width: int, height: int, far: float = 20.0
) -> np.ndarray:
    """``(F,)`` bool: triangles whose centroid lies in some camera's frustum (Replica protocol)."""
    inside = np.zeros(len(mesh.faces), dtype=bool)
    centres = torch.from_numpy(np.array(mesh.triangles_center, dtype=np.float64))
    for k in range(len(c2w)):
        uv, z = project(torch.as_tensor(K[k]), torch.as_tensor(c2w[k]), centres)
        u, v = uv[:, 0].numpy(), uv[:, 1].numpy()
        with np.errstate(invalid="ignore"):
            inside |= (
                (z.numpy() > 0)
                & (z.numpy() < far)
                & (u >= -0.5)
                & (u < width - 0.5)
                & (v >= -0.5)
                & (v < height - 0.5)
            )
    return inside


def crop_to_box(mesh: trimesh.Trimesh, box: np.ndarray, scale: float = 1.1) -> trimesh.Trimesh:
    """Faces whose centroids lie in ``box`` (``(2, 3)`` min, max) grown by ``scale`` about its centre."""
    centre, half = box.mean(0), (box[1] - box[0]) / 2 * scale
    keep = np.all(np.abs(mesh.triangles_center - centre) <= half, axis=1)
    return submesh(mesh, keep)
