"""Refining noisy poses from matches: a bundle adjustment of a small rotation and translation per camera
and one depth per track, on the reprojection errors of every observation.

SLAM poses (phones, headsets) are off by about 0.5 deg and 1 cm. At 500 px focal length 0.5 deg is
4 px: matches that are right lie off the given poses' epipolar lines, and two-view triangulation at the
few degrees a room's views subtend turns the rotation error into depth errors of 5-15 % (docs/priors.md).
Epipolar constraints alone cannot fix that: an error along the epipolar line is a depth error they do
not see. A point seen in three or more views can: its depth must agree with all of them.

Each camera ``v`` gets a correction ``(w_v, t_v)``::

    R'_v = exp([w_v]x) R_v        (world-frame rotation about the camera centre)
    C'_v = C_v + t_v

and each track ``i`` a z-depth ``z_i`` along its centre view's ray, so ``X_i = C'_c + z_i R'_c K_c^-1 x_c``.
Levenberg-Marquardt on the observations' reprojection errors (pixels), Cauchy-weighted (IRLS) so wrong
matches fade out, with the depths eliminated (Schur complement: one scalar per track), plus a Gaussian
prior on each correction (``sigma_rot_deg``, ``sigma_t_m``). The result is moved by the similarity that
best fits the given poses: matches fix cameras only up to one, and the given poses' errors average out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from sparis.geometry.camera import pixels_to_camera_directions


@dataclass(frozen=True)
class PoseRefineConfig:
    """How poses are refined (pixels, degrees, metres)."""

    #: prior std-dev of each axis of a camera's rotation correction, for a camera with ``full_observations``
    #: or more (SLAM: ~0.29 per axis, 0.5 in all)
    sigma_rot_deg: float = 0.5
    #: a camera seen in fewer track observations gets a tighter rotation prior, as sqrt of their share: few
    #: tracks overfit their match noise (docs/priors.md 2b)
    full_observations: int = 2000
    sigma_t_m: float = 0.01  #: prior std-dev of a camera's translation correction
    cauchy_px: float = 1.0  #: Cauchy scale of a reprojection error: observations beyond a few fade out
    iterations: int = 15  #: Levenberg-Marquardt iterations at most
    max_tracks: int = 8000  #: tracks used (those seen by the most views first)
    min_views: int = 3  #: tracks seen by fewer views do not take part (two views cannot fix depth)
    gate: float = 0.025  #: matches are taken this far off the given poses' epipolar lines (x width)


@dataclass
class Tracks:
    """Points seen by a centre view and one or more other views (bundle-local camera indices)."""

    centre: torch.Tensor  #: (P,) camera of each track's centre observation
    pixel: torch.Tensor  #: (P, 2) its pixel there
    depth: torch.Tensor  #: (P,) initial z-depth in the centre camera, metres
    point: torch.Tensor  #: (R,) track of each other observation
    view: torch.Tensor  #: (R,) its camera
    observed: torch.Tensor  #: (R, 2) its pixel


def rodrigues(w: torch.Tensor) -> torch.Tensor:
    """Rotation matrices ``(..., 3, 3)`` of rotation vectors ``(..., 3)`` (radians), smooth at 0."""
    theta2 = (w * w).sum(-1)[..., None, None]
    theta = torch.sqrt(theta2 + 1e-30)
    zero = torch.zeros_like(w[..., 0])
    A = torch.stack(
        [
            torch.stack([zero, -w[..., 2], w[..., 1]], -1),
            torch.stack([w[..., 2], zero, -w[..., 0]], -1),
            torch.stack([-w[..., 1], w[..., 0], zero], -1),
        ],
        -2,
    )
    # sin(t)/t and (1 - cos t)/t^2 by their series below 1e-3 rad (no cancellation, smooth gradients)
    small = theta < 1e-3
    a = torch.where(small, 1 - theta2 / 6, torch.sin(theta) / theta)
    b = torch.where(small, 0.5 - theta2 / 24, (1 - torch.cos(theta)) / theta2.clamp(min=1e-30))
    eye = torch.eye(3, dtype=w.dtype, device=w.device).expand_as(A)
    return eye + a * A + b * (A @ A)


def corrected_poses(c2w: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """Apply corrections ``x`` ``(..., 6)`` (rotation vector, translation) to poses ``(..., 4, 4)``."""
    rot = rodrigues(x[..., :3]) @ c2w[..., :3, :3]
    centre = c2w[..., :3, 3] + x[..., 3:]
    top = torch.cat([rot, centre[..., None]], -1)
    bottom = c2w[..., 3:, :].expand(*top.shape[:-2], 1, 4)
    return torch.cat([top, bottom], -2)


def _reprojection(K_c, T_c, ray_c, K_o, T_o, observed, x_c, x_o, z) -> torch.Tensor:
    """Reprojection errors ``(R, 2)`` of each observation, given both cameras' corrections ``(R, 6)``
    and the track's depth ``(R,)``; observations behind their camera give 0 (they are masked)."""
    Tc, To = corrected_poses(T_c, x_c), corrected_poses(T_o, x_o)
    X = Tc[:, :3, 3] + z[:, None] * (Tc[:, :3, :3] @ ray_c[..., None])[..., 0]
    cam = (To[:, :3, :3].transpose(-1, -2) @ (X - To[:, :3, 3])[..., None])[..., 0]
    front = cam[:, 2] > 1e-3
    uvw = (K_o @ torch.where(front[:, None], cam, torch.ones_like(cam))[..., None])[..., 0]
    err = uvw[:, :2] / uvw[:, 2:] - observed
    return torch.where(front[:, None], err, torch.zeros_like(err))


def refine_poses(
    K: torch.Tensor, c2w: torch.Tensor, tracks: Tracks, config: PoseRefineConfig = PoseRefineConfig()
) -> tuple[torch.Tensor, dict]:
    """Refine camera poses from their tracks.

    Args:
        K: ``(V, 3, 3)`` intrinsics; c2w: ``(V, 4, 4)`` camera-to-world poses (metres).
        tracks: the points (indices into ``K``), with initial depths.
    Returns:
        refined ``(V, 4, 4)`` poses (float64) and statistics: cameras and observations used,
        iterations, the median reprojection error before and after (pixels), the largest correction.
    """
    K, c2w = K.double(), c2w.double()
    V, P = len(c2w), len(tracks.centre)
    if P == 0 or len(tracks.point) == 0:
        return c2w, {"cameras": 0, "tracks": 0, "observations": 0, "iterations": 0}
    c = tracks.centre[tracks.point]  # (R,) centre camera of each observation's track
    o, pt = tracks.view, tracks.point
    ray = pixels_to_camera_directions(K[tracks.centre], tracks.pixel.double()[:, None])[:, 0]
    ray = ray / ray[:, 2:]  # unit z: the parameter is the z-depth in the centre camera
    args = (K[c], c2w[c], ray[pt], K[o], c2w[o], tracks.observed.double())
    R = len(pt)
    prior = rotation_prior_scale(c, o, V, config.full_observations)[:, None] * torch.tensor(
        [1 / math.radians(config.sigma_rot_deg) ** 2] * 3 + [0.0] * 3, dtype=torch.float64
    )
    prior[:, 3:] = 1 / config.sigma_t_m**2
    prior = prior.reshape(-1)  # (6V,) precision of each correction component
    s2 = config.cauchy_px**2

    def errors(x: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
        x6 = x.view(V, 6)
        return _reprojection(*args, x6[c], x6[o], z[pt])

    def cost(x: torch.Tensor, e: torch.Tensor) -> float:
        return float(0.5 * s2 * torch.log1p(e.square().sum(-1) / s2).sum() + 0.5 * (prior * x.square()).sum())

    def local_jacobian(x: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
        # (R, 2, 13): an observation depends on its two cameras' corrections and its track's depth only,
        # so 13 forward-mode passes over all observations give every local Jacobian at once
        x6 = x.view(V, 6)
        loc = torch.cat([x6[c], x6[o], z[pt, None]], 1)

        def f(u: torch.Tensor) -> torch.Tensor:
            return _reprojection(*args, u[:, :6], u[:, 6:12], u[:, 12])

        basis = torch.eye(13, dtype=loc.dtype)
        return torch.stack([torch.func.jvp(f, (loc,), (basis[k].expand_as(loc),))[1] for k in range(13)], -1)

    x = torch.zeros(V * 6, dtype=torch.float64)
    z = tracks.depth.double().clone()
    e = errors(x, z)
    before = float(e.norm(dim=-1).median())
    current, lam, done = cost(x, e), 1e-3, 0
    cols = torch.arange(6)
    for done in range(1, config.iterations + 1):  # noqa: B007
        Jl = local_jacobian(x, z)
        w = (1.0 / (1.0 + e.square().sum(-1) / s2))[:, None]  # (R, 1) Cauchy IRLS weight per observation
        Jc = torch.zeros(R, 2, V * 6, dtype=torch.float64)
        Jc[torch.arange(R)[:, None], :, (c[:, None] * 6 + cols)] = Jl[:, :, :6].transpose(1, 2)
        Jc[torch.arange(R)[:, None], :, (o[:, None] * 6 + cols)] += Jl[:, :, 6:12].transpose(1, 2)
        Jp = Jl[:, :, 12]  # (R, 2)
        Jc2, wJp = Jc.reshape(2 * R, -1), (w * Jp).reshape(-1)
        w2 = w.expand(R, 2).reshape(-1)
        Hcc = Jc2.T @ (w2[:, None] * Jc2) + torch.diag(prior)
        Hcp = torch.zeros(P, V * 6, dtype=torch.float64).index_add_(
            0, pt.repeat_interleave(2), Jc2 * wJp[:, None]
        )  # (P, 6V)
        Hpp = torch.zeros(P, dtype=torch.float64).index_add_(0, pt, (w * Jp.square()).sum(-1))
        gc = Jc2.T @ (w2 * e.reshape(-1)) + prior * x
        gp = torch.zeros(P, dtype=torch.float64).index_add_(0, pt, (w * Jp * e).sum(-1))
        improvement = 0.0
        while lam <= 1e6:
            hpp = Hpp * (1 + lam) + 1e-9
            S = Hcc + lam * torch.diag(Hcc.diagonal()) - Hcp.T @ (Hcp / hpp[:, None])
            dx = torch.linalg.solve(S, -gc + Hcp.T @ (gp / hpp))
            dz = -(gp + Hcp @ dx) / hpp
            xt, zt = x + dx, (z + dz).clamp(min=1e-3)
            et = errors(xt, zt)
            ct = cost(xt, et)
            if ct < current:
                x, z, e, lam = xt, zt, et, max(lam / 3, 1e-7)
                improvement, current = current - ct, ct
                break
            lam *= 4
        if improvement <= 1e-7 * current:
            break
    corr = x.view(V, 6)
    used = sorted({int(i) for i in torch.cat([tracks.centre, o])})
    refined = align_to(corrected_poses(c2w, corr), c2w, used)
    info = {
        "cameras": len(used),
        "tracks": P,
        "observations": R,
        "iterations": done,
        "median_error_px_before": round(before, 3),
        "median_error_px_after": round(float(e.norm(dim=-1).median()), 3),
        "max_rotation_deg": round(math.degrees(float(corr[:, :3].norm(dim=-1).max())), 4),
        "max_translation_m": round(float(corr[:, 3:].norm(dim=-1).max()), 4),
    }
    return refined, info


def rotation_prior_scale(centre: torch.Tensor, other: torch.Tensor, V: int, full: int) -> torch.Tensor:
    """``(V,)`` factor on each camera's rotation-prior precision: ``full / n`` for a camera in ``n < full``
    observations (its std-dev shrinks as ``sqrt(n / full)``), 1 from ``full`` on, at most 100.

    ``centre``, ``other``: ``(R,)`` the two cameras of each observation (a track's centre and the view that
    observed it); both count, as both poses move the reprojection."""
    n = torch.bincount(torch.cat([centre, other]), minlength=V).double()
    if full <= 0:
        return torch.ones(V, dtype=torch.float64)
    return (full / n.clamp(min=1)).clamp(1.0, 100.0)


def align_to(poses: torch.Tensor, reference: torch.Tensor, views: list[int]) -> torch.Tensor:
    """``poses`` ``(V, 4, 4)`` moved by the similarity (rotation, translation, scale) that best fits the
    ``views``' orientations and centres to ``reference``'s (matches fix cameras only up to one)."""
    if len(views) < 2:
        return poses
    idx = torch.as_tensor(views)
    R_p, R_r = poses[idx, :3, :3], reference[idx, :3, :3]
    # rotation: the chordal mean of the per-view offsets R_r R_p^T, projected onto SO(3)
    U, _, Vt = torch.linalg.svd((R_r @ R_p.transpose(-1, -2)).sum(0))
    G = U @ torch.diag(torch.tensor([1.0, 1.0, float(torch.linalg.det(U @ Vt))], dtype=poses.dtype)) @ Vt
    c_p = poses[idx, :3, 3] @ G.T
    c_r = reference[idx, :3, 3]
    dp, dr = c_p - c_p.mean(0), c_r - c_r.mean(0)
    scale = float((dp * dr).sum() / dp.square().sum().clamp(min=1e-30))
    t = c_r.mean(0) - scale * c_p.mean(0)
    out = poses.clone()
    out[:, :3, :3] = G @ poses[:, :3, :3]
    out[:, :3, 3] = scale * (poses[:, :3, 3] @ G.T) + t
    return out
