"""The conventions Sparis uses everywhere, written once. `docs/conventions.md` is the prose version.

- World units are metres.
- Poses are camera-to-world 4x4 matrices ``c2w`` whose camera axes are OpenCV's: +x right, +y down,
  +z forward (the viewing direction). ``X_world = c2w @ X_cam``.
- Pixel coordinates ``(u, v)`` are (column, row) in pixels with OpenCV's centre convention: the centre of
  the top-left pixel is ``(0, 0)``, so a pixel's area is ``[u - 0.5, u + 0.5) x [v - 0.5, v + 0.5)``.
  COLMAP and nerfstudio put that centre at ``(0.5, 0.5)``; their importers shift the principal point.
- Intrinsics ``K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]`` in pixels; ``[u, v, 1]^T ~ K X_cam``.
- Depth maps hold z-depth: the +z coordinate of the surface point in the camera frame, in metres, and
  0 where a ray hits nothing. Rendered "ray depth" is the distance along a unit ray; convert with
  :func:`z_depth_to_ray_distance`.
- Normal maps hold unit normals in the camera frame (OpenCV axes), pointing towards the camera side.
- Signed distance is positive outside the surface (in free space, where cameras are) and negative inside
  solid matter. trimesh's ``signed_distance`` is positive *inside*: use :func:`sdf_from_trimesh`.
- Normalisation (MonoSDF): the working frame is ``x_n = (x_w - centre) * scale`` with ``centre`` the
  midpoint of the bounding box of the camera centres and ``scale = 2 / (max extent + 3 m)``; the
  4x4 ``world_from_normalised`` matrix takes meshes back to the input frame.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # torch-free at import: the service's API process reads these conventions
    import torch

#: Camera axes: OpenCV (+x right, +y down, +z forward).
CAMERA_AXES = "opencv"
#: Pixel centre of the top-left pixel in pixel coordinates.
PIXEL_CENTER_OFFSET = 0.0
#: Offset to add to COLMAP / nerfstudio pixel coordinates (centre at 0.5) to get ours.
HALF_PIXEL_CONVENTION_SHIFT = -0.5
#: SDF sign: positive in free space.
SDF_POSITIVE_OUTSIDE = True
#: World units.
UNITS = "metres"
#: MonoSDF normalisation: margin added to the camera extent (metres) and target cube size.
NORMALISATION_MARGIN_M = 3.0
NORMALISATION_TARGET_EXTENT = 2.0

#: Multiplying an OpenGL-axes c2w (+x right, +y up, +z backward) on the right by this gives OpenCV axes,
#: and vice versa (the matrix is its own inverse).
OPENGL_TO_OPENCV = np.diag([1.0, -1.0, -1.0, 1.0])


def opengl_to_opencv_c2w(c2w: np.ndarray) -> np.ndarray:
    """Flip the camera axes of camera-to-world poses between OpenGL and OpenCV.

    Args:
        c2w: ``(..., 4, 4)`` poses in one convention.
    Returns:
        ``(..., 4, 4)`` the same cameras in the other convention (the world frame is unchanged).
    """
    return np.asarray(c2w, dtype=np.float64) @ OPENGL_TO_OPENCV


def sdf_from_trimesh(signed_distance: np.ndarray) -> np.ndarray:
    """Turn trimesh's ``signed_distance`` (positive inside) into the Sparis sign (positive outside)."""
    return -np.asarray(signed_distance)


def z_depth_to_ray_distance(z_depth: torch.Tensor, directions_cam: torch.Tensor) -> torch.Tensor:
    """Convert z-depth to distance along unit rays.

    Args:
        z_depth: ``(...,)`` metres along +z.
        directions_cam: ``(..., 3)`` unit ray directions in the camera frame.
    Returns:
        ``(...,)`` metres along the ray: ``z / d_z``.
    """
    return z_depth / directions_cam[..., 2]


def ray_distance_to_z_depth(distance: torch.Tensor, directions_cam: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`z_depth_to_ray_distance`: ``(...,)`` ray distance -> ``(...,)`` z-depth."""
    return distance * directions_cam[..., 2]


def normalisation_from_camera_centres(centres: np.ndarray) -> np.ndarray:
    """MonoSDF-style scene normalisation from camera centres.

    Args:
        centres: ``(N, 3)`` camera centres in the world frame, metres.
    Returns:
        ``(4, 4)`` ``world_from_normalised``: ``x_w = M @ [x_n, 1]``. Its inverse maps the scene into the
        working cube (half-size about 1.5 for the cameras' neighbourhood).
    """
    centres = np.asarray(centres, dtype=np.float64)
    if centres.ndim != 2 or centres.shape[1] != 3 or len(centres) == 0:
        raise ValueError(f"centres must be (N, 3) with N >= 1, got {centres.shape}")
    if not np.isfinite(centres).all():
        raise ValueError("camera centres must be finite")
    lo, hi = centres.min(axis=0), centres.max(axis=0)
    centre = (lo + hi) / 2.0
    scale = NORMALISATION_TARGET_EXTENT / (float((hi - lo).max()) + NORMALISATION_MARGIN_M)
    m = np.eye(4)
    m[:3, :3] /= scale
    m[:3, 3] = centre
    return m
