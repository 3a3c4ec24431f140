"""Block-wise marching cubes over the SDF (scikit-image), skipping blocks the surface cannot reach, so
512^3 grids stay affordable on a CPU; vertices go back to the input world frame."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import torch
import trimesh
from skimage.measure import marching_cubes

from sparis.mesh.topology import component_labels, submesh

BLOCK = 64  #: cells per block side
COARSE = 9  #: SDF samples per block side for the skip test
SKIP_MARGIN = 1.5  #: a block is skipped when min |sdf| exceeds this times the coarse-sample spacing * sqrt 3


def search_box(
    kinds: list[np.ndarray], bound: float, min_points: int, quantile: float = 0.002, pad: float = 0.1
) -> tuple[np.ndarray, np.ndarray]:
    """Where marching cubes looks for the surface: the union of each point set's box (its
    ``quantile`` to ``1 - quantile`` range along each axis, grown by ``pad`` of its size plus 0.05),
    inside the cube ``[-bound, bound]^3``; the whole cube if no set holds ``min_points``.

    Each kind of prior gets its own box: a plain floor's plane priors reach past its matches, and
    pooled with them the few far matches would fall to the quantile.

    Args:
        kinds: ``(N_k, 3)`` points of each kind, normalised frame.
    Returns:
        ``(3,)`` lower and upper corners.
    """
    lows, highs = [], []
    for pts in kinds:
        if len(pts) < min_points:
            continue
        lo, hi = np.quantile(pts, quantile, axis=0), np.quantile(pts, 1 - quantile, axis=0)
        grow = pad * (hi - lo) + 0.05
        lows.append(lo - grow)
        highs.append(hi + grow)
    if not lows:
        return np.full(3, -bound), np.full(3, bound)
    return np.maximum(np.min(lows, 0), -bound), np.minimum(np.max(highs, 0), bound)


@torch.no_grad()
def evaluate(
    sdf: Callable[[torch.Tensor], torch.Tensor], points: np.ndarray, chunk: int, device: torch.device
) -> np.ndarray:
    """SDF at ``(N, 3)`` normalised points, in chunks -> ``(N,)``."""
    out = np.empty(len(points), dtype=np.float32)
    for s in range(0, len(points), chunk):
        pts = torch.as_tensor(points[s : s + chunk], dtype=torch.float32, device=device)
        out[s : s + chunk] = sdf(pts).float().cpu().numpy()
    return out


def extract_surface(
    sdf: Callable[[torch.Tensor], torch.Tensor],
    box_min: np.ndarray,
    box_max: np.ndarray,
    resolution: int,
    chunk: int = 65536,
    device: torch.device | None = None,
) -> trimesh.Trimesh:
    """The zero level set of ``sdf`` inside ``[box_min, box_max]`` (normalised frame).

    Args:
        resolution: cells along the longest side of the box.
    Returns:
        a mesh in the same frame whose normals point into free space (where the SDF is positive).
    """
    device = device or torch.device("cpu")
    box_min, box_max = np.asarray(box_min, float), np.asarray(box_max, float)
    h = float((box_max - box_min).max()) / resolution
    cells = np.maximum(np.ceil((box_max - box_min) / h).astype(int), 1)
    parts = []
    for bx in range(0, cells[0], BLOCK):
        for by in range(0, cells[1], BLOCK):
            for bz in range(0, cells[2], BLOCK):
                lo = np.array([bx, by, bz])
                hi = np.minimum(lo + BLOCK, cells)
                origin = box_min + lo * h
                extent = (hi - lo) * h
                axes = [np.linspace(0, e, COARSE) for e in extent]
                coarse = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3) + origin
                # Every point of the block is within spacing * sqrt(3) / 2 of a coarse sample; an SDF trained
                # with the eikonal term changes about as fast as distance, so no surface lies there.
                reach = float(np.max(extent)) / (COARSE - 1) * np.sqrt(3)
                if np.abs(evaluate(sdf, coarse, chunk, device)).min() > SKIP_MARGIN * reach:
                    continue
                n = hi - lo + 1
                grid = np.stack(np.meshgrid(*[np.arange(k) * h for k in n], indexing="ij"), -1).reshape(-1, 3)
                values = evaluate(sdf, grid + origin, chunk, device).reshape(tuple(n))
                if values.min() > 0 or values.max() < 0:
                    continue
                # skimage's default winding ('descent') puts face normals towards increasing values:
                # into free space, where our SDF is positive (tested).
                verts, faces, _, _ = marching_cubes(values, level=0.0, spacing=(h, h, h))
                parts.append(trimesh.Trimesh(verts + origin, faces, process=False))
    if not parts:
        return trimesh.Trimesh()
    mesh = trimesh.util.concatenate(parts)
    assert isinstance(mesh, trimesh.Trimesh)
    mesh.merge_vertices()
    return mesh


def remove_small_components(mesh: trimesh.Trimesh, min_fraction: float) -> trimesh.Trimesh:
    """Drop connected parts with fewer than ``min_fraction`` of the faces (floaters)."""
    if len(mesh.faces) == 0 or min_fraction <= 0:
        return mesh
    labels = component_labels(mesh)
    sizes = np.bincount(labels)
    return submesh(mesh, sizes[labels] >= min_fraction * len(mesh.faces))
