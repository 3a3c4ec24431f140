"""Two-view triangulation with known cameras: midpoint (closest points on the rays) and linear DLT.

Defined behaviour for degenerate input (tested):
- near-parallel rays (angle below ``min_angle_rad``): point, depths and gap are NaN, ``valid`` is False;
- a point behind either camera (ray parameter ``<= 0``): the point is returned, ``valid`` is False;
- NaN or infinite inputs: NaN outputs, ``valid`` is False.
"""

from __future__ import annotations

from typing import NamedTuple

import torch

from sparis.geometry.transforms import invert_pose


class Triangulation(NamedTuple):
    """Result of triangulating ``N`` ray pairs; every field has the batch shape ``(..., N)``."""

    points: torch.Tensor  #: ``(..., N, 3)`` world points (midpoint of the closest points), metres.
    depth_ref: torch.Tensor  #: ``(..., N)`` distance along the reference ray (unit direction), metres.
    depth_src: torch.Tensor  #: ``(..., N)`` distance along the source ray, metres.
    gap: torch.Tensor  #: ``(..., N)`` distance between the two closest points, metres.
    valid: torch.Tensor  #: ``(..., N)`` bool: finite, not near-parallel, in front of both cameras.


def triangulate_midpoint(
    origins_ref: torch.Tensor,
    dirs_ref: torch.Tensor,
    origins_src: torch.Tensor,
    dirs_src: torch.Tensor,
    min_angle_rad: float = 1e-3,
) -> Triangulation:
    """Midpoint triangulation of ray pairs (H&Z 12.1; closest points of two lines).

    Solves for ``s, t`` minimising ``|o_r + s d_r - (o_s + t d_s)|``; the point is the midpoint.

    Args:
        origins_ref, dirs_ref: ``(..., N, 3)`` reference rays, directions unit length.
        origins_src, dirs_src: ``(..., N, 3)`` source rays, directions unit length.
        min_angle_rad: rays closer to parallel than this are rejected.
    Returns:
        :class:`Triangulation`.
    """
    w0 = origins_ref - origins_src
    b = (dirs_ref * dirs_src).sum(-1)
    d = (dirs_ref * w0).sum(-1)
    e = (dirs_src * w0).sum(-1)
    denom = 1.0 - b.square()  # sin^2 of the angle between the rays
    finite = torch.isfinite(denom) & torch.isfinite(d) & torch.isfinite(e)
    parallel = ~(denom > torch.sin(torch.tensor(min_angle_rad, dtype=denom.dtype)) ** 2)
    ok = finite & ~parallel
    safe = torch.where(ok, denom, torch.ones_like(denom))
    nan = torch.full_like(denom, float("nan"))
    s = torch.where(ok, (b * e - d) / safe, nan)
    t = torch.where(ok, (e - b * d) / safe, nan)
    p_ref = origins_ref + s[..., None] * dirs_ref
    p_src = origins_src + t[..., None] * dirs_src
    gap = (p_ref - p_src).norm(dim=-1)
    valid = ok & (s > 0) & (t > 0)
    return Triangulation((p_ref + p_src) / 2.0, s, t, gap, valid)


def projection_matrix(K: torch.Tensor, c2w: torch.Tensor) -> torch.Tensor:
    """``(..., 3, 3)`` K and ``(..., 4, 4)`` c2w -> ``(..., 3, 4)`` ``P = K [R | t]`` (world to pixels)."""
    return K @ invert_pose(c2w)[..., :3, :]


def triangulate_dlt(
    P_ref: torch.Tensor, P_src: torch.Tensor, x_ref: torch.Tensor, x_src: torch.Tensor
) -> torch.Tensor:
    """Linear (DLT) triangulation (H&Z 12.2), the method of ``cv2.triangulatePoints``.

    Args:
        P_ref, P_src: ``(3, 4)`` or ``(..., 3, 4)`` projection matrices.
        x_ref, x_src: ``(..., N, 2)`` pixels.
    Returns:
        ``(..., N, 3)`` world points; NaN where an input is not finite or the point is at infinity.
    """
    P_ref = P_ref[..., None, :, :]
    P_src = P_src[..., None, :, :]
    rows = [
        x_ref[..., 0:1] * P_ref[..., 2, :] - P_ref[..., 0, :],
        x_ref[..., 1:2] * P_ref[..., 2, :] - P_ref[..., 1, :],
        x_src[..., 0:1] * P_src[..., 2, :] - P_src[..., 0, :],
        x_src[..., 1:2] * P_src[..., 2, :] - P_src[..., 1, :],
    ]
    A = torch.stack(torch.broadcast_tensors(*rows), dim=-2)  # (..., N, 4, 4)
    finite = torch.isfinite(A).all(dim=-1).all(dim=-1)
    A = torch.where(finite[..., None, None], A, torch.eye(4, dtype=A.dtype, device=A.device))
    X = torch.linalg.svd(A).Vh[..., -1, :]
    w = X[..., 3]
    at_infinity = w.abs() <= torch.finfo(X.dtype).eps * X.norm(dim=-1)
    points = X[..., :3] / torch.where(at_infinity, torch.ones_like(w), w)[..., None]
    bad = ~finite | at_infinity
    return torch.where(bad[..., None], torch.full_like(points, float("nan")), points)


def triangulation_angle(
    points: torch.Tensor, centre_ref: torch.Tensor, centre_src: torch.Tensor
) -> torch.Tensor:
    """Angle subtended at each point by the two camera centres, radians.

    Args:
        points: ``(..., N, 3)`` world points.
        centre_ref, centre_src: ``(..., 3)`` camera centres.
    Returns:
        ``(..., N)`` in ``[0, pi]``; NaN for NaN points.
    """
    a = torch.nn.functional.normalize(centre_ref[..., None, :] - points, dim=-1)
    b = torch.nn.functional.normalize(centre_src[..., None, :] - points, dim=-1)
    return torch.acos((a * b).sum(-1).clamp(-1.0, 1.0))


def relative_depth_error(
    angle: torch.Tensor,
    dist_ref: torch.Tensor,
    dist_src: torch.Tensor,
    focal_src: torch.Tensor | float,
    pixel_noise: float,
) -> torch.Tensor:
    """Expected relative error of a two-view depth from ``pixel_noise`` px of noise in the source pixel.

    The source ray turns by ``pixel_noise / focal_src`` radians, so at the point it moves sideways by
    ``dist_src`` times that; the intersection slides along the reference ray by that over ``sin(angle)``.
    Relative to the reference distance: ``pixel_noise * dist_src / (focal_src * dist_ref * sin(angle))``
    (a z-depth along the same ray has the same relative error).

    Args:
        angle: ``(..., N)`` triangulation angles, radians; dist_ref, dist_src: ``(..., N)`` distances of
            the points from the two camera centres; focal_src: the source focal length, pixels.
    Returns:
        ``(..., N)`` fractions of the depth; ``inf`` for parallel rays.
    """
    sin = torch.sin(angle).abs()
    err = pixel_noise * dist_src / (focal_src * dist_ref * sin)
    return torch.where(sin > 0, err, torch.full_like(err, float("inf")))


def triangulate_rays(
    origins: torch.Tensor, dirs: torch.Tensor, point: torch.Tensor, count: int
) -> tuple[torch.Tensor, torch.Tensor]:
    """Multi-view midpoint triangulation: for each point, the position nearest (least squares) to all of
    its rays, ``sum |(I - d d^T)(X - o)|^2`` minimal (H&Z 12.1 for two rays).

    Args:
        origins, dirs: ``(R, 3)`` rays, directions unit length; point: ``(R,)`` int64 the point each ray
            sees, in ``[0, count)``.
    Returns:
        ``(count, 3)`` points and ``(count,)`` bool ``valid``: finite, at least two rays that are not all
        parallel (the system is well conditioned). Points without a solution are NaN.
    """
    eye = torch.eye(3, dtype=dirs.dtype, device=dirs.device)
    proj = eye - dirs[:, :, None] * dirs[:, None, :]  # (R, 3, 3) onto the plane normal to the ray
    A = torch.zeros(count, 3, 3, dtype=dirs.dtype, device=dirs.device).index_add_(0, point, proj)
    b = torch.zeros(count, 3, dtype=dirs.dtype, device=dirs.device).index_add_(
        0, point, (proj @ origins[:, :, None])[:, :, 0]
    )
    # smallest eigenvalue of A: 0 for one ray or parallel rays, about n sin^2(angle) otherwise
    ok = torch.linalg.eigvalsh(A)[:, 0] > 1e-9
    safe = torch.where(ok[:, None, None], A, eye.expand_as(A))
    X = torch.linalg.solve(safe, b)
    X = torch.where(ok[:, None], X, torch.full_like(X, float("nan")))
    return X, ok & torch.isfinite(X).all(-1)
