"""Warm start (beyond the paper): fit the SDF to a TSDF fused from the triangulated priors, before the
rendering-based training. Points only, no rendering, so it costs seconds; the renderer then starts from a
surface near the priors instead of from the inside-out sphere.

The TSDF is projective (distance along camera rays, averaged over views), truncated at ``truncation``.
Near the surface (``|tsdf| < 1``) the SDF regresses to it (L1); observed free space (``tsdf = 1``) only
asks the SDF to be at least the truncation; unobserved space is left to the initial sphere and eikonal.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from sparis.engine.optim import grid_adam
from sparis.fields.sdf import SDFField
from sparis.mesh.fusion import prior_tsdf
from sparis.priors.build import ViewPriors, view_points_world


@dataclass(frozen=True)
class WarmStartConfig:
    """Warm-start settings (lengths in metres)."""

    iterations: int = 0  #: fitting steps before rendering-based training (0: off)
    points: int = 4096  #: points per step (half near the surface, half in observed free space)
    voxel: float = 0.03  #: TSDF voxel size
    truncation: float = 0.09  #: TSDF truncation distance
    splat_radius: int = 3  #: each prior depth fills a (2 r + 1)^2 pixel square before fusion
    eikonal: float = 0.1  #: eikonal weight during the fit
    beta: float = 0.01  #: VolSDF beta after the fit (normalised units): the fitted SDF is already sharp
    lr: float = 5e-4  #: Adam learning rate of the MLP
    lr_grid: float = 1e-2  #: Adam learning rate of the hash-grid features


@dataclass
class FitTargets:
    """Samples of the prior TSDF in the normalised frame."""

    band: torch.Tensor  #: (B, 3) voxel centres near the surface
    band_sdf: torch.Tensor  #: (B,) their signed distance, normalised units
    free: torch.Tensor  #: (F, 3) observed free-space voxel centres
    free_min: float  #: the SDF there is at least this (the truncation, normalised units)
    half_voxel: float  #: jitter half-width, normalised units


def fit_targets(
    priors: list[ViewPriors],
    K: np.ndarray,
    c2w: np.ndarray,
    width: int,
    height: int,
    norm_from_world: np.ndarray,
    config: WarmStartConfig,
) -> FitTargets | None:
    """The prior TSDF's near-surface and free-space samples; None when the priors are empty."""
    priors = [p for p in priors if len(p.depth)]
    if not priors:
        return None
    views = [p.view for p in priors]
    pts = np.concatenate([view_points_world(p, K, c2w) for p in priors])
    tsdf, weight, lo = prior_tsdf(
        [p.pixel for p in priors],
        [p.depth for p in priors],
        pts,
        K[views],
        c2w[views],
        width,
        height,
        config.voxel,
        config.truncation,
        config.splat_radius,
    )
    idx = np.stack(np.nonzero(weight > 0), -1)
    values = tsdf[tuple(idx.T)]
    world = lo + idx * config.voxel
    norm = world @ norm_from_world[:3, :3].T + norm_from_world[:3, 3]
    scale = float(np.cbrt(abs(np.linalg.det(norm_from_world[:3, :3]))))
    near = values < 1.0
    as_t = lambda a: torch.as_tensor(a, dtype=torch.float32)  # noqa: E731
    return FitTargets(
        band=as_t(norm[near]),
        band_sdf=as_t(values[near] * config.truncation * scale),
        free=as_t(norm[~near]),
        free_min=config.truncation * scale,
        half_voxel=config.voxel * scale / 2,
    )


def fit_step(
    sdf: SDFField, targets: FitTargets, config: WarmStartConfig, generator: torch.Generator
) -> dict[str, torch.Tensor]:
    """One fitting step's losses (``"total"`` included) on random samples jittered within their voxel."""
    device = next(sdf.parameters()).device
    n = config.points // 2
    nb = n if len(targets.band) else 0
    nf = n if len(targets.free) else 0
    band = torch.randint(0, max(1, len(targets.band)), (nb,), generator=generator)
    free = torch.randint(0, max(1, len(targets.free)), (nf,), generator=generator)
    x = torch.cat([targets.band[band], targets.free[free]])
    x = x + (torch.rand(x.shape, generator=generator) * 2 - 1) * targets.half_voxel
    value, _, grad = sdf.with_gradient(x.to(device))
    losses: dict[str, torch.Tensor] = {}
    if nb:
        losses["fit"] = (value[:nb] - targets.band_sdf[band].to(device)).abs().mean()
    if nf:
        losses["free"] = torch.relu(targets.free_min - value[nb:]).mean()
    losses["eikonal"] = config.eikonal * (grad.norm(dim=-1) - 1).square().mean()
    losses["total"] = torch.stack(list(losses.values())).sum()
    return losses


def warm_start(
    sdf: SDFField,
    targets: FitTargets,
    config: WarmStartConfig,
    seed: int = 0,
    on_step: Callable[[int, dict[str, float]], None] | None = None,
) -> dict[str, float]:
    """Fit ``sdf`` to the targets for ``config.iterations`` steps (own Adam); the last losses.
    ``on_step(steps_done, losses)`` is called every 10 steps and after the last."""
    optim = grid_adam(sdf, config.lr, config.lr_grid)
    generator = torch.Generator().manual_seed(seed)
    last: dict[str, float] = {}
    for step in range(1, config.iterations + 1):
        terms = fit_step(sdf, targets, config, generator)
        optim.zero_grad(set_to_none=True)
        terms["total"].backward()
        optim.step()
        last = {k: float(v.detach()) for k, v in terms.items()}
        if on_step is not None and (step % 10 == 0 or step == config.iterations):
            on_step(step, last)
    return last
