"""VolSDF volume rendering: Laplace-CDF density, compositing weights, ray-box bounds, samplers.

References: Yariv et al., "Volume Rendering of Neural Implicit Surfaces" (VolSDF, NeurIPS 2021), Eq. 2-3;
importance up-sampling as in NeuS (Wang et al., NeurIPS 2021).
"""

from __future__ import annotations

import torch


def laplace_density(sdf: torch.Tensor, beta: torch.Tensor) -> torch.Tensor:
    """VolSDF density ``sigma = (1 / beta) * Psi_beta(-sdf)`` with ``Psi`` the Laplace(0, beta) CDF.

    Args:
        sdf: ``(...,)`` signed distance, positive in free space; beta: scalar > 0.
    Returns:
        ``(...,)`` density: about 0 far in free space, ``1 / beta`` deep inside matter.
    """
    s = -sdf
    psi = torch.where(
        s <= 0, 0.5 * torch.exp(s.clamp(max=0) / beta), 1 - 0.5 * torch.exp(-s.clamp(min=0) / beta)
    )
    return psi / beta


def composite_weights(
    density: torch.Tensor, t: torch.Tensor, far: torch.Tensor | None = None
) -> torch.Tensor:
    """Rendering weights ``w_i = T_i (1 - exp(-sigma_i delta_i))``, ``T_i = exp(-sum_{j<i} sigma_j delta_j)``.

    Args:
        density: ``(R, S)``; t: ``(R, S)`` sorted sample distances; far: ``(R,)`` end of the last interval
        (default: the last interval repeats the one before it).
    Returns:
        ``(R, S)`` weights (each row sums to at most 1).
    """
    delta = t[:, 1:] - t[:, :-1]
    last = (far - t[:, -1])[:, None] if far is not None else delta[:, -1:]
    delta = torch.cat([delta, last.clamp(min=0)], dim=-1)
    tau = density * delta
    alpha = 1 - torch.exp(-tau)
    # exclusive cumulative sum: transmittance before each sample
    trans = torch.exp(-torch.cat([torch.zeros_like(tau[:, :1]), torch.cumsum(tau, -1)[:, :-1]], -1))
    return trans * alpha


def composite_weights_loop(
    density: torch.Tensor, t: torch.Tensor, far: torch.Tensor | None = None
) -> torch.Tensor:
    """The slow, obviously correct reference for :func:`composite_weights`."""
    R, S = density.shape
    out = torch.zeros_like(density)
    for r in range(R):
        trans = torch.ones((), dtype=density.dtype)
        for i in range(S):
            end = (
                t[r, i + 1]
                if i + 1 < S
                else (far[r] if far is not None else t[r, i] + (t[r, i] - t[r, i - 1]))
            )
            alpha = 1 - torch.exp(-density[r, i] * (end - t[r, i]).clamp(min=0))
            out[r, i] = trans * alpha
            trans = trans * (1 - alpha)
    return out


def ray_box(origins: torch.Tensor, dirs: torch.Tensor, bound: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Entry and exit distances of rays in the cube ``[-bound, bound]^3``: ``(R,)`` each (entry >= 0)."""
    inv = 1.0 / torch.where(dirs.abs() < 1e-12, torch.full_like(dirs, 1e-12), dirs)
    t0 = (-bound - origins) * inv
    t1 = (bound - origins) * inv
    near = torch.minimum(t0, t1).amax(-1).clamp(min=0)
    far = torch.maximum(t0, t1).amin(-1)
    return near, far


def stratified(near: torch.Tensor, far: torch.Tensor, n: int, perturb: bool) -> torch.Tensor:
    """``(R, n)`` sample distances, one per equal interval (jittered in training)."""
    u = torch.linspace(0, 1, n + 1, device=near.device, dtype=near.dtype)[:-1]
    u = u + (torch.rand(near.shape[0], n, device=near.device, dtype=near.dtype) if perturb else 0.5) / n
    return near[:, None] + (far - near)[:, None] * u


def sample_pdf(bins: torch.Tensor, weights: torch.Tensor, n: int, perturb: bool) -> torch.Tensor:
    """Inverse-CDF sampling of ``n`` distances per ray from piecewise-constant ``weights`` on ``bins``.

    Args:
        bins: ``(R, S + 1)`` interval edges; weights: ``(R, S)``.
    Returns:
        ``(R, n)`` new sample distances.
    """
    w = weights + 1e-5
    pdf = w / w.sum(-1, keepdim=True)
    cdf = torch.cat([torch.zeros_like(pdf[:, :1]), torch.cumsum(pdf, -1)], -1)
    if perturb:
        u = torch.rand(cdf.shape[0], n, device=cdf.device, dtype=cdf.dtype)
    else:
        u = torch.linspace(0.5 / n, 1 - 0.5 / n, n, device=cdf.device, dtype=cdf.dtype).expand(
            cdf.shape[0], n
        )
    idx = torch.searchsorted(cdf.contiguous(), u.contiguous(), right=True).clamp(1, cdf.shape[-1] - 1)
    lo, hi = idx - 1, idx
    c_lo, c_hi = cdf.gather(1, lo), cdf.gather(1, hi)
    b_lo, b_hi = bins.gather(1, lo), bins.gather(1, hi)
    frac = (u - c_lo) / (c_hi - c_lo).clamp(min=1e-8)
    return b_lo + frac * (b_hi - b_lo)
