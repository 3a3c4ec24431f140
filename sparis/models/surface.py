"""The surface model: SDF + colour fields, VolSDF density with learnable beta, up-sampling renderer."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from sparis.fields.sdf import ColourField, FieldConfig, SDFField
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


class SurfaceModel(nn.Module):
    def __init__(self, field: FieldConfig, render: RenderConfig, num_images: int):
        super().__init__()
        self.render_config = render
        self.sdf = SDFField(field, render.bound)
        self.colour = ColourField(field, num_images)
        self.beta_param = nn.Parameter(torch.tensor(render.beta_init))

    @property
    def beta(self) -> torch.Tensor:
        return self.beta_param.abs() + self.render_config.beta_min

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
