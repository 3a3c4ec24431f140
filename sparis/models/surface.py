"""The surface model: SDF + colour fields, VolSDF density with learnable beta, up-sampling renderer."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch
from torch import nn

from sparis.fields.sdf import ColourField, FieldConfig, SDFField
from sparis.models.batch import Outputs, RayBatch
from sparis.models.losses import LossConfig, surface_points, total_loss
from sparis.rendering.volume import composite_weights, laplace_density, ray_box, sample_pdf, stratified


@dataclass(frozen=True)
class RenderConfig:
    """Sampling and rendering settings (normalised units)."""

    coarse_samples: int = 48  #: stratified samples per ray, evaluated without gradients
    fine_samples: int = 32  #: samples added by importance up-sampling of the coarse weights
    near: float = 0.02  #: ray start, normalised units
    bound: float = 2.0  #: the scene cube's half-size (matches the priors' scene_bound)
    beta_init: float = 0.1  #: VolSDF beta at start
    beta_min: float = 1e-4  #: floor of beta
    #: skip the samples behind where the coarse pass's transmittance falls below this (two coarse
    #: intervals on): they add nothing to a ray's colour, depth or normal, and cost the gradient pass
    #: most of its work on rays that cross a wall early (0: every sample)
    cull_transmittance: float = 0.0
    #: skip the coarse samples whose SDF (coarse pass) exceeds this many betas: deep in free space their
    #: density and its gradient are below exp(-this) of a surface's (0: keep them)
    cull_free_betas: float = 0.0


@dataclass(frozen=True)
class TrainingCallback:
    """A schedule step the trainer runs before every iteration: ``run(iteration)``."""

    name: str
    run: Callable[[int], None]


def active_levels(
    iteration: int, iterations: int, levels: int, coarse_to_fine: float, start_levels: int
) -> int:
    """Grid levels in use at ``iteration``: coarse-to-fine adds levels evenly until ``coarse_to_fine``
    of the schedule, so the coarse levels first fit what the sparse priors and colour agree on."""
    if coarse_to_fine <= 0:
        return levels
    start = min(start_levels, levels)
    ramp = iteration / max(1.0, coarse_to_fine * iterations)
    return min(levels, start + int(ramp * (levels - start + 1)))


class SurfaceModel(nn.Module):
    """SDF + colour fields rendered by VolSDF; owns its outputs, losses and schedules (nerfstudio's
    ``get_outputs`` / ``get_loss_dict`` / training callbacks)."""

    def __init__(
        self, field: FieldConfig, render: RenderConfig, num_images: int, loss: LossConfig | None = None
    ):
        super().__init__()
        self.render_config = render
        self.loss_config = loss or LossConfig()
        self.sdf = SDFField(field, render.bound)
        self.colour = ColourField(field, num_images)
        self.beta_param = nn.Parameter(torch.tensor(render.beta_init))

    @property
    def beta(self) -> torch.Tensor:
        return self.beta_param.abs() + self.render_config.beta_min

    def set_beta(self, beta: float) -> None:
        """Start the density's sharpness at ``beta`` (the warm start fits the SDF at a known one)."""
        with torch.no_grad():
            self.beta_param.fill_(max(beta - self.render_config.beta_min, 0.0))

    def use_levels(self, levels: int) -> None:
        """Hash-grid levels in use (the rest give zero features); no-op without a grid."""
        if self.sdf.grid is not None:
            self.sdf.grid.active_levels = levels

    def get_training_callbacks(
        self, iterations: int, coarse_to_fine: float, start_levels: int
    ) -> list[TrainingCallback]:
        """The schedules of a run: coarse-to-fine grid levels (when the field has a grid)."""
        if self.sdf.grid is None:
            return []
        levels = self.sdf.grid.config.levels

        def coarse(iteration: int) -> None:
            self.use_levels(active_levels(iteration, iterations, levels, coarse_to_fine, start_levels))

        return [TrainingCallback("coarse_to_fine", coarse)]

    def get_outputs(self, batch: RayBatch) -> Outputs:
        """Render every group of ``batch`` in one pass, split back by group; the SDF at the prior surface
        points and the gradients at uniform points when their losses are on."""
        cfg = self.loss_config
        rays = batch.rays()
        rendered = self.render(rays.origins, rays.dirs, rays.image_ids)
        grad = rendered.pop("grad")
        out = Outputs(batch.split(rendered), grad)
        if cfg.surface_sdf > 0:
            out.surface_sdf = self.sdf.sdf(surface_points(batch))
        if cfg.eikonal > 0 and cfg.eikonal_points > 0:
            b = self.render_config.bound
            pts = (torch.rand(cfg.eikonal_points, 3, device=rays.origins.device) * 2 - 1) * b
            _, _, out.eikonal_grad = self.sdf.with_gradient(pts)
        return out

    def get_loss_dict(self, outputs: Outputs, batch: RayBatch) -> dict[str, torch.Tensor]:
        """The gated loss terms and their sum (``"total"``)."""
        return total_loss(outputs, batch, self.loss_config)

    def render(
        self, origins: torch.Tensor, dirs: torch.Tensor, image_ids: torch.Tensor, perturb: bool = True
    ) -> dict[str, torch.Tensor]:
        """Render ``(R, 3)`` rays (normalised frame, unit dirs). Returns rgb ``(R, 3)``, depth ``(R,)`` (ray
        distance, weight-normalised), normal ``(R, 3)``, opacity ``(R,)`` and the sample gradients."""
        cfg = self.render_config
        near, far = ray_box(origins, dirs, cfg.bound)
        near = torch.maximum(near, torch.full_like(near, cfg.near))
        far = torch.maximum(far, near + 1e-3)
        t = stratified(near, far, cfg.coarse_samples, perturb)
        skip = None
        if cfg.fine_samples > 0:
            with torch.no_grad():
                pts = origins[:, None] + t[..., None] * dirs[:, None]
                sdf = self.sdf.sdf(pts.reshape(-1, 3)).reshape(t.shape)
                w = composite_weights(laplace_density(sdf, self.beta), t, far)
                mids = torch.cat([near[:, None], (t[:, 1:] + t[:, :-1]) / 2, far[:, None]], -1)
                extra = sample_pdf(mids, w, cfg.fine_samples, perturb)
                coarse_t = t
                t, order = torch.sort(torch.cat([coarse_t, extra], -1), -1)
                if cfg.cull_transmittance > 0 or cfg.cull_free_betas > 0:
                    skip = skipped_samples(coarse_t, sdf, w, far, t, order, self.beta, cfg)
        R, S = t.shape
        pts = (origins[:, None] + t[..., None] * dirs[:, None]).reshape(-1, 3)
        view = dirs[:, None].expand(R, S, 3).reshape(-1, 3)
        ids = image_ids[:, None].expand(R, S).reshape(-1)
        # only the kept samples are evaluated; the skipped ones get no density, colour or normal
        keep = None if skip is None else (~skip).reshape(-1).nonzero().squeeze(1)
        sdf, feats, grad = self.sdf.with_gradient(_pick(pts, keep), create_graph=self.training)
        unit = torch.nn.functional.normalize(grad, dim=-1)
        colour = self.colour(feats, _pick(view, keep), unit, _pick(ids, keep))
        density = _spread(laplace_density(sdf, self.beta), keep, R * S).reshape(R, S)
        rgb = _spread(colour, keep, R * S).reshape(R, S, 3)
        normals = _spread(unit, keep, R * S).reshape(R, S, 3)
        weights = composite_weights(density, t, far)
        opacity = weights.sum(-1)
        return {
            "rgb": (weights[..., None] * rgb).sum(1),
            "depth": (weights * t).sum(-1) / opacity.clamp(min=1e-6),
            "normal": (weights[..., None] * normals).sum(1),
            "opacity": opacity,
            "grad": grad,
        }


def transmittance_cut(t: torch.Tensor, weights: torch.Tensor, far: torch.Tensor, eps: float) -> torch.Tensor:
    """``(R,)`` ray distance past which a ray's transmittance is below ``eps``, from the coarse pass's
    ``(R, S)`` samples ``t`` and weights, two sample intervals on (the coarse samples see a surface only
    roughly); ``far`` ``(R,)`` where it never falls that low or the margin runs past the last sample."""
    after = 1 - weights.cumsum(-1)  # transmittance after each sample: T_(i+1) = T_i - w_i
    below = after < eps
    beyond = below.to(torch.uint8).argmax(-1) + 2
    S = t.shape[1]
    at = t.gather(1, beyond.clamp(max=S - 1)[:, None]).squeeze(1)
    return torch.where(below.any(-1) & (beyond < S), at, far)


def skipped_samples(
    coarse_t: torch.Tensor,
    coarse_sdf: torch.Tensor,
    weights: torch.Tensor,
    far: torch.Tensor,
    t: torch.Tensor,
    order: torch.Tensor,
    beta: torch.Tensor,
    config: RenderConfig,
) -> torch.Tensor:
    """``(R, S)`` which of the sorted samples ``t`` (coarse then fine, sorted by ``order``) the gradient
    pass can skip: those past :func:`transmittance_cut` (``config.cull_transmittance``) and the coarse
    ones whose SDF exceeds ``config.cull_free_betas`` betas. ``coarse_t``, ``coarse_sdf``, ``weights``:
    ``(R, Sc)`` from the coarse pass; ``far`` ``(R,)``."""
    skip = torch.zeros_like(t, dtype=torch.bool)
    if config.cull_transmittance > 0:
        skip |= t > transmittance_cut(coarse_t, weights, far, config.cull_transmittance)[:, None]
    if config.cull_free_betas > 0:
        free = coarse_sdf > config.cull_free_betas * beta
        fine = torch.zeros(t.shape[0], t.shape[1] - coarse_t.shape[1], dtype=torch.bool, device=t.device)
        skip |= torch.cat([free, fine], -1).gather(1, order)
    return skip


def _pick(values: torch.Tensor, keep: torch.Tensor | None) -> torch.Tensor:
    """The rows ``keep`` ``(K,)`` of ``values`` (all of them when None)."""
    return values if keep is None else values[keep]


def _spread(values: torch.Tensor, keep: torch.Tensor | None, rows: int) -> torch.Tensor:
    """``values`` ``(K, ...)`` back at rows ``keep`` of ``rows`` zero rows, differentiable (as they are
    when None)."""
    if keep is None:
        return values
    return values.new_zeros((rows, *values.shape[1:])).index_put((keep,), values)
