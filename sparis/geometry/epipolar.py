"""Two-view epipolar geometry from known poses (Hartley & Zisserman, ch. 9 and 11.4.3)."""

from __future__ import annotations

import torch

from sparis.geometry.transforms import invert_pose, skew


def relative_pose(c2w_ref: torch.Tensor, c2w_src: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Motion from the reference camera frame to the source camera frame.

    Args:
        c2w_ref, c2w_src: ``(..., 4, 4)`` camera-to-world poses.
    Returns:
        ``R (..., 3, 3)`` and ``t (..., 3)`` with ``X_src = R X_ref + t`` (camera coordinates).
    """
    rel = invert_pose(c2w_src) @ c2w_ref
    return rel[..., :3, :3], rel[..., :3, 3]


def fundamental_from_poses(
    K_ref: torch.Tensor, c2w_ref: torch.Tensor, K_src: torch.Tensor, c2w_src: torch.Tensor
) -> torch.Tensor:
    """Fundamental matrix of two calibrated, posed cameras (H&Z eq. 9.12).

    ``F = K_src^-T [t]x R K_ref^-1`` so that ``x_src^T F x_ref = 0`` for homogeneous pixels.

    Args:
        K_ref, K_src: ``(..., 3, 3)`` intrinsics.
        c2w_ref, c2w_src: ``(..., 4, 4)`` camera-to-world poses.
    Returns:
        ``(..., 3, 3)`` F (not normalised; scale carries the units of pixels^-2 * metres).
    """
    rot, t = relative_pose(c2w_ref, c2w_src)
    essential = skew(t) @ rot
    return torch.linalg.inv(K_src).transpose(-1, -2) @ essential @ torch.linalg.inv(K_ref)


def _homogeneous(points: torch.Tensor) -> torch.Tensor:
    return torch.cat([points, torch.ones_like(points[..., :1])], dim=-1)


def _epipolar_terms(
    F: torch.Tensor, x_ref: torch.Tensor, x_src: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    if F.shape[-2:] != (3, 3):
        raise ValueError(f"F must be (..., 3, 3), got {tuple(F.shape)}")
    if x_ref.shape[-1] != 2 or x_src.shape[-1] != 2:
        raise ValueError("points must be (..., N, 2) pixels")
    h_ref, h_src = _homogeneous(x_ref), _homogeneous(x_src)
    line_src = h_ref @ F.transpose(-1, -2)  # F x_ref: epipolar lines in the source image
    line_ref = h_src @ F  # F^T x_src: epipolar lines in the reference image
    residual = (h_src * line_src).sum(dim=-1)
    return residual, line_src, line_ref


def sampson_distance(F: torch.Tensor, x_ref: torch.Tensor, x_src: torch.Tensor) -> torch.Tensor:
    """First-order geometric error of correspondences (H&Z eq. 11.9), squared pixels.

    ``d = (x_s^T F x_r)^2 / ((F x_r)_1^2 + (F x_r)_2^2 + (F^T x_s)_1^2 + (F^T x_s)_2^2)``; the same
    quantity as ``cv2.sampsonDistance``.

    Args:
        F: ``(..., 3, 3)`` with ``x_src^T F x_ref = 0``.
        x_ref, x_src: ``(..., N, 2)`` pixels.
    Returns:
        ``(..., N)`` pixels^2.
    """
    residual, line_src, line_ref = _epipolar_terms(F, x_ref, x_src)
    denom = line_src[..., :2].square().sum(-1) + line_ref[..., :2].square().sum(-1)
    return residual.square() / denom


def point_line_distances(
    F: torch.Tensor, x_ref: torch.Tensor, x_src: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """Distances of each point to the epipolar line of its partner, pixels.

    Returns:
        ``(d_src, d_ref)``, each ``(..., N)``: ``x_src`` to the line ``F x_ref``, and ``x_ref`` to
        ``F^T x_src``.
    """
    residual, line_src, line_ref = _epipolar_terms(F, x_ref, x_src)
    d_src = residual.abs() / line_src[..., :2].norm(dim=-1)
    d_ref = residual.abs() / line_ref[..., :2].norm(dim=-1)
    return d_src, d_ref


def symmetric_epipolar_distance(F: torch.Tensor, x_ref: torch.Tensor, x_src: torch.Tensor) -> torch.Tensor:
    """Mean of the two point-to-epipolar-line distances (H&Z 11.4.3), pixels.

    Args:
        F: ``(..., 3, 3)``; x_ref, x_src: ``(..., N, 2)`` pixels.
    Returns:
        ``(..., N)`` ``(d(x_s, F x_r) + d(x_r, F^T x_s)) / 2``.
    """
    d_src, d_ref = point_line_distances(F, x_ref, x_src)
    return 0.5 * (d_src + d_ref)
