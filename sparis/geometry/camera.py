"""Pinhole cameras: pixel grids, rays, projection and back-projection (OpenCV axes, see conventions)."""

from __future__ import annotations

import torch

from sparis.geometry.transforms import invert_pose, rotate_vectors, transform_points


def _check_k(K: torch.Tensor) -> None:
    if K.shape[-2:] != (3, 3):
        raise ValueError(f"K must be (..., 3, 3), got {tuple(K.shape)}")


def pixel_grid(height: int, width: int, dtype=torch.float32, device=None) -> torch.Tensor:
    """Pixel-centre coordinates of an image, row-major.

    Returns:
        ``(height * width, 2)`` pixels ``(u, v)``: pixel ``(row i, col j)`` is ``(j, i)``.
    """
    v, u = torch.meshgrid(
        torch.arange(height, dtype=dtype, device=device),
        torch.arange(width, dtype=dtype, device=device),
        indexing="ij",
    )
    return torch.stack([u.reshape(-1), v.reshape(-1)], dim=-1)


def pixels_to_camera_directions(K: torch.Tensor, pixels: torch.Tensor) -> torch.Tensor:
    """Unnormalised camera-frame directions with ``z = 1``.

    Args:
        K: ``(..., 3, 3)`` intrinsics.
        pixels: ``(..., N, 2)`` pixel coordinates.
    Returns:
        ``(..., N, 3)`` ``K^-1 [u, v, 1]``.
    """
    _check_k(K)
    fx, fy = K[..., 0, 0, None], K[..., 1, 1, None]
    cx, cy, skew = K[..., 0, 2, None], K[..., 1, 2, None], K[..., 0, 1, None]
    y = (pixels[..., 1] - cy) / fy
    x = (pixels[..., 0] - cx - skew * y) / fx
    return torch.stack([x, y, torch.ones_like(x)], dim=-1)


def camera_rays(
    K: torch.Tensor, c2w: torch.Tensor, pixels: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """World-frame rays through pixel coordinates.

    Args:
        K: ``(..., 3, 3)`` intrinsics.
        c2w: ``(..., 4, 4)`` camera-to-world poses.
        pixels: ``(..., N, 2)`` pixel coordinates.
    Returns:
        origins ``(..., N, 3)`` (the camera centre) and unit directions ``(..., N, 3)``, world frame.
    """
    dirs_cam = pixels_to_camera_directions(K, pixels)
    dirs = torch.nn.functional.normalize(rotate_vectors(c2w, dirs_cam), dim=-1)
    origins = c2w[..., None, :3, 3].expand_as(dirs)
    return origins, dirs


def project(K: torch.Tensor, c2w: torch.Tensor, points: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Project world points into a camera.

    Args:
        K: ``(..., 3, 3)`` intrinsics.
        c2w: ``(..., 4, 4)`` camera-to-world poses.
        points: ``(..., N, 3)`` world points, metres.
    Returns:
        pixels ``(..., N, 2)`` and z-depth ``(..., N)`` in metres. Points with ``z <= 0`` are behind the
        camera: their pixels are NaN (their depth is returned as is, so callers can test ``depth > 0``).
    """
    _check_k(K)
    cam = transform_points(invert_pose(c2w), points)
    z = cam[..., 2]
    uvw = cam @ K.transpose(-1, -2)
    safe_z = torch.where(z > 0, uvw[..., 2], torch.full_like(z, float("nan")))
    pixels = uvw[..., :2] / safe_z[..., None]
    return pixels, z


def backproject(
    K: torch.Tensor, c2w: torch.Tensor, pixels: torch.Tensor, z_depth: torch.Tensor
) -> torch.Tensor:
    """Lift pixels with z-depth to world points.

    Args:
        K: ``(..., 3, 3)`` intrinsics.
        c2w: ``(..., 4, 4)`` camera-to-world poses.
        pixels: ``(..., N, 2)`` pixel coordinates.
        z_depth: ``(..., N)`` metres along the camera's +z.
    Returns:
        ``(..., N, 3)`` world points.
    """
    cam = pixels_to_camera_directions(K, pixels) * z_depth[..., None]
    return transform_points(c2w, cam)


def camera_centres(c2w: torch.Tensor) -> torch.Tensor:
    """``(..., 4, 4)`` c2w -> ``(..., 3)`` camera centres in the world frame."""
    return c2w[..., :3, 3]


def viewing_directions(c2w: torch.Tensor) -> torch.Tensor:
    """``(..., 4, 4)`` c2w -> ``(..., 3)`` unit optical axes (+z of the camera) in the world frame."""
    return c2w[..., :3, 2]
