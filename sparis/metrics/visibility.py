"""Which parts of a mesh the cameras see: NeuRIS-style ray-cast culling and Replica-style frustum culling.

Ray casting uses Embree through trimesh (``embreex``); the first hit of each (sub-sampled) pixel ray
within ``[near, far]`` marks its triangle visible.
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
    """``(F,)`` bool: triangles first hit by some camera's pixel ray (every ``stride``-th pixel)."""
    seen = np.zeros(len(mesh.faces), dtype=bool)
    grid = pixel_grid(height, width, dtype=torch.float64)
    grid = grid[(grid[:, 0] % stride == 0) & (grid[:, 1] % stride == 0)]
    for k in range(len(c2w)):
        o, d = camera_rays(torch.as_tensor(K[k]), torch.as_tensor(c2w[k]), grid)
        tri, dist = first_hits(mesh, o.numpy(), d.numpy())
        ok = (tri >= 0) & (dist >= near) & (dist <= far)
        seen[tri[ok]] = True
    return seen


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
