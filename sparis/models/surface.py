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
        if cfg.fine_samples > 0:
            with torch.no_grad():
                pts = origins[:, None] + t[..., None] * dirs[:, None]
                sdf = self.sdf.sdf(pts.reshape(-1, 3)).reshape(t.shape)
                w = composite_weights(laplace_density(sdf, self.beta), t, far)
                mids = torch.cat([near[:, None], (t[:, 1:] + t[:, :-1]) / 2, far[:, None]], -1)
                extra = sample_pdf(mids, w, cfg.fine_samples, perturb)
            t, _ = torch.sort(torch.cat([t, extra], -1), -1)
        R, S = t.shape
        pts = (origins[:, None] + t[..., None] * dirs[:, None]).reshape(-1, 3)
        sdf, feats, grad = self.sdf.with_gradient(pts, create_graph=self.training)
        normals = torch.nn.functional.normalize(grad, dim=-1)
        view = dirs[:, None].expand(R, S, 3).reshape(-1, 3)
        ids = image_ids[:, None].expand(R, S).reshape(-1)
        rgb = self.colour(feats, view, normals, ids).reshape(R, S, 3)
        weights = composite_weights(laplace_density(sdf.reshape(R, S), self.beta), t, far)
        opacity = weights.sum(-1)
        return {
            "rgb": (weights[..., None] * rgb).sum(1),
            "depth": (weights * t).sum(-1) / opacity.clamp(min=1e-6),
            "normal": (weights[..., None] * normals.reshape(R, S, 3)).sum(1),
            "opacity": opacity,
            "grad": grad,
        }
