"""Which parts of a mesh the cameras see: NeuRIS-style ray-cast culling and Replica-style frustum culling.

Ray casting uses Embree through trimesh (``embreex``); the first hits of each camera's (sub-sampled)
pixel rays within ``[near, far]`` mark triangles visible and give a depth map that points (and vertices)
are tested against.
"""

from __future__ import annotations

import numpy as np
import torch
import trimesh

from sparis.geometry.camera import camera_rays, pixel_grid, project
from sparis.mesh.topology import submesh


def _intersector(mesh: trimesh.Trimesh):
    try:
        from trimesh.ray.ray_pyembree import RayMeshIntersector

        return RayMeshIntersector(mesh)
    except ImportError:  # embreex missing: trimesh's pure-Python intersector (slow, correct)
        return trimesh.ray.ray_triangle.RayMeshIntersector(mesh)


def first_hits(mesh: trimesh.Trimesh, origins: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First hit of each ray: ``(N,)`` triangle index (-1: none) and ``(N,)`` distance (inf: none)."""
    tri = np.full(len(origins), -1, dtype=np.int64)
    dist = np.full(len(origins), np.inf)
    if len(mesh.faces) == 0 or len(origins) == 0:
        return tri, dist
    locations, rays, faces = _intersector(mesh).intersects_location(origins, dirs, multiple_hits=False)
    tri[rays] = faces
    dist[rays] = np.linalg.norm(locations - origins[rays], axis=1)
    return tri, dist


def _grid(width: int, height: int, stride: int) -> tuple[torch.Tensor, int, int]:
    """Every ``stride``-th pixel (row-major) and the grid's rows and columns."""
    grid = pixel_grid(height, width, dtype=torch.float64)
    grid = grid[(grid[:, 0] % stride == 0) & (grid[:, 1] % stride == 0)]
    return grid, (height + stride - 1) // stride, (width + stride - 1) // stride


def _seen_from(
    mesh: trimesh.Trimesh,
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    stride: int,
    near: float,
    far: float,
    tolerance: tuple[float, float],
    points: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """One camera: the triangles its grid rays hit first, and which ``points`` pass its depth test.

    A point is seen when it projects into the image within ``[near, far]`` and is no farther along its
    ray than the mesh's first hit at one of the four grid pixels around it, plus ``abs + rel * distance``
    (``tolerance``). The four-pixel maximum keeps surfaces seen at a grazing angle.
    """
    grid, rows, cols = _grid(width, height, stride)
    o, d = camera_rays(torch.as_tensor(K), torch.as_tensor(c2w), grid)
    tri, dist = first_hits(mesh, o.numpy(), d.numpy())
    hit = (tri >= 0) & (dist >= near) & (dist <= far)
    seen_points = np.zeros(len(points), bool)
    if len(points):
        depth = np.where(hit, dist, -np.inf).reshape(rows, cols)
        uv_t, z_t = project(
            torch.as_tensor(K), torch.as_tensor(c2w), torch.as_tensor(points, dtype=torch.float64)
        )
        uv, z = np.nan_to_num(uv_t.numpy(), nan=-1e9), z_t.numpy()
        ray = np.linalg.norm(points - c2w[:3, 3], axis=1)
        ok = (
            (z > 0)
            & (uv[:, 0] >= -0.5)
            & (uv[:, 0] < width - 0.5)
            & (uv[:, 1] >= -0.5)
            & (uv[:, 1] < height - 0.5)
        )
        ok &= (ray >= near) & (ray <= far)
        gu, gv = np.clip(uv[ok] / stride, 0, None).T
        first = np.full(ok.sum(), -np.inf)
        for cu in (np.floor(gu), np.ceil(gu)):
            for cv in (np.floor(gv), np.ceil(gv)):
                r, c = np.minimum(cv.astype(int), rows - 1), np.minimum(cu.astype(int), cols - 1)
                first = np.maximum(first, depth[r, c])
        seen_points[ok] = ray[ok] <= first + tolerance[0] + tolerance[1] * ray[ok]
    return tri[hit], seen_points


#: A point within 1 cm + 0.5 % of its distance behind the first hit still counts as that surface.
TOLERANCE = (0.01, 0.005)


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
    if len(mesh.faces) == 0:
        return seen
    for k in range(len(c2w)):
        seen |= _seen_from(mesh, K[k], c2w[k], width, height, stride, near, far, tolerance, points)[1]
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
    for k in range(len(c2w)):
        tri, v = _seen_from(mesh, K[k], c2w[k], width, height, stride, near, far, TOLERANCE, mesh.vertices)
        seen[tri] = True
        vertex |= v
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
