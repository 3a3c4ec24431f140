"""Exact renders of a toy scene by ray casting its analytic surfaces: one ray per pixel centre."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from sparis.data.toy.scene import ToyScene
from sparis.data.toy.textures import sample
from sparis.geometry.camera import camera_rays, pixel_grid


@dataclass
class ToyRender:
    """One view. ``rgb``: ``(H, W, 3)`` uint8; ``depth``: ``(H, W)`` float32 z-depth, metres;
    ``normals``: ``(H, W, 3)`` float32 unit normals in the camera frame (OpenCV axes), facing the camera;
    ``surface``: ``(H, W)`` int16 index of the scene surface hit (-1: none)."""

    rgb: np.ndarray
    depth: np.ndarray
    normals: np.ndarray
    surface: np.ndarray


def cast(scene: ToyScene, origins: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First hits of rays.

    Args:
        origins, dirs: ``(N, 3)`` world rays, unit directions.
    Returns:
        ``t`` ``(N,)`` ray distance (``inf`` for a miss) and ``index`` ``(N,)`` of the surface hit (-1).
    """
    t_best = np.full(len(origins), np.inf)
    index = np.full(len(origins), -1, dtype=np.int64)
    for i, surf in enumerate(scene.surfaces):
        centre, radius = surf.primitive.bounding_sphere()
        if np.isfinite(radius):
            # Cheap rejection: only rays that pass through the bounding sphere get the exact test.
            oc = centre - origins
            along = (oc * dirs).sum(1)
            cand = np.flatnonzero(((oc**2).sum(1) - along**2 <= radius**2) & (along + radius > 0))
        else:
            cand = np.arange(len(origins))
        if len(cand) == 0:
            continue
        t = surf.primitive.hit(origins[cand], dirs[cand])
        closer = t < t_best[cand]
        t_best[cand[closer]] = t[closer]
        index[cand[closer]] = i
    return t_best, index


def render_view(scene: ToyScene, view: int) -> ToyRender:
    """Render RGB, depth and normals of camera ``view`` of the scene."""
    h, w = scene.height, scene.width
    K = torch.from_numpy(scene.K)
    c2w = torch.from_numpy(scene.c2w[view])
    origins_t, dirs_t = camera_rays(K, c2w, pixel_grid(h, w, dtype=torch.float64))
    origins, dirs = origins_t.numpy(), dirs_t.numpy()
    t, index = cast(scene, origins, dirs)
    points = origins + np.where(np.isfinite(t), t, 0.0)[:, None] * dirs

    normals = np.zeros_like(points)
    albedo = np.zeros_like(points)
    for i, surf in enumerate(scene.surfaces):
        sel = np.flatnonzero(index == i)
        if len(sel) == 0:
            continue
        n, uv, face = surf.primitive.surface(points[sel])
        normals[sel] = n
        for f in np.unique(face):
            part = face == f
            albedo[sel[part]] = sample(surf.materials[int(f)], uv[part])
    # Normals face the camera (they already do for closed solids seen from outside and the room inside).
    normals *= np.where((normals * dirs).sum(1, keepdims=True) > 0, -1.0, 1.0)

    light = np.asarray(scene.lighting.direction, dtype=np.float64)
    light /= np.linalg.norm(light)
    ambient = scene.lighting.ambient
    shade = ambient + (1 - ambient) * np.clip(normals @ light, 0.0, None)
    gain = 1.0 if scene.exposure is None else float(scene.exposure[view])
    rgb = np.clip(albedo * shade[:, None] * gain, 0.0, 1.0)

    rot = scene.c2w[view][:3, :3]
    hit = np.isfinite(t)
    z = np.where(hit, t * (dirs @ rot[:, 2]), 0.0)
    normals_cam = normals @ rot  # world -> camera: R^T n, row-vector form
    return ToyRender(
        rgb=(rgb * 255.0 + 0.5).astype(np.uint8).reshape(h, w, 3),
        depth=z.astype(np.float32).reshape(h, w),
        normals=normals_cam.astype(np.float32).reshape(h, w, 3),
        surface=index.astype(np.int16).reshape(h, w),
    )
