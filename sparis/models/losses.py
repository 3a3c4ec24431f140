"""The Sparis losses (paper Sec. 3.3-3.4 and Eq. 6-15) over a named batch; each runs only when its
batch keys are present and its weight is positive. Constants are fields of :class:`LossConfig`."""

from __future__ import annotations

from dataclasses import dataclass

import torch

from sparis.geometry.camera import project
from sparis.geometry.transforms import transform_points
from sparis.models.batch import Group, Key, Outputs, RayBatch


@dataclass(frozen=True)
class LossConfig:
    """Loss weights (paper defaults) and variants."""

    rgb: float = 1.0  #: colour L1
    depth: float = 0.01  #: lambda_1, relative depth (Eq. 6 / 12)
    reprojection: float = 0.01  #: lambda_2, cross-view reprojection (Eq. 8 / 13)
    normal: float = 0.05  #: lambda_3, monocular normal (Eq. 15)
    eikonal: float = 0.05  #: lambda_4, eikonal
    plane: float = 0.0  #: beyond the paper: relative depth to the plane priors (sparis.priors.planes)
    surface_sdf: float = 0.0  #: beyond the paper (Geo-NeuS): |SDF| at the prior points, normalised units
    plane_normal: float = 0.0  #: beyond the paper: the normal loss (Eq. 15) on plane rays, to their plane
    stereo: float = 0.0  #: beyond the paper: relative depth to the stereo priors (sparis.priors.mvs)
    depth_both_rays: bool = True  #: authors' code: depth loss on the reference and the source ray
    reprojection_both_ways: bool = True  #: authors' code: reprojection in both directions
    reprojection_l2: bool = True  #: authors' code: L2 pixel distance (paper: L1)
    use_epipolar_weight: bool = True  #: False: the "without epipolar weight" ablation
    eikonal_points: int = 512  #: extra uniform points in the scene cube for the eikonal term


def rgb_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Colour L1 (Eq. 4): ``(N, 3)`` each -> scalar."""
    return (pred - target).abs().mean()


def relative_depth_loss(depth: torch.Tensor, prior: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """Eq. 12: ``sum c w |D - D~| / D~`` normalised by the number of prior rays. ``(P,)`` each."""
    return (weight * (depth - prior).abs() / prior.clamp(min=1e-6)).mean()


def reprojection_loss(
    surface_world: torch.Tensor,
    K: torch.Tensor,
    c2w: torch.Tensor,
    target: torch.Tensor,
    weight: torch.Tensor,
    l2: bool,
) -> torch.Tensor:
    """Eq. 13: project rendered surface points ``(P, 3)`` into the other view, compare with ``(P, 2)``.
    ``K`` ``(P, 3, 3)`` or ``(3, 3)``, ``c2w`` ``(P, 4, 4)`` or ``(4, 4)``, ``weight`` ``(P,)``.

    NaN-safe in value and gradient: a point behind (or on) the other camera, or a non-finite one, is
    swapped for a point in front of it before projecting, so no NaN enters the graph (masking after the
    projection keeps the value finite but ``0 * NaN`` still poisons every gradient)."""
    with torch.no_grad():
        _, z = project(K, c2w, surface_world)
        front = (z > 1e-4) & torch.isfinite(surface_world).all(-1)
    ahead = (c2w[..., :3, 3] + c2w[..., :3, 2]).expand_as(surface_world)  # 1 m down the optical axis
    uv, _ = project(K, c2w, torch.where(front[..., None], surface_world, ahead.detach()))
    diff = uv - target
    err = diff.norm(dim=-1) if l2 else diff.abs().sum(-1)
    ok = front & torch.isfinite(err)
    err = torch.where(ok, err, torch.zeros_like(err))
    return (weight * err).sum() / ok.sum().clamp(min=1)


def normal_loss(pred: torch.Tensor, prior: torch.Tensor) -> torch.Tensor:
    """Eq. 15: L1 plus ``1 - cos`` between rendered and prior normals, ``(N, 3)`` each."""
    pred = torch.nn.functional.normalize(pred, dim=-1)
    return (pred - prior).abs().sum(-1).mean() + (1 - (pred * prior).sum(-1)).mean()


def masked_normal_loss(pred: torch.Tensor, prior: torch.Tensor) -> torch.Tensor:
    """:func:`normal_loss` over the rows whose prior is a normal: ``(N, 3)`` each, zero rows unknown."""
    known = prior.norm(dim=-1) > 0.5
    if not known.any():
        return pred.sum() * 0.0
    return normal_loss(pred[known], prior[known])


def surface_sdf_loss(sdf: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """Weighted mean ``|f(p)|`` at prior surface points: ``(P,)`` each -> scalar. The rendered depth of a
    Laplace density lies behind the zero crossing (by about a third of beta head-on), so depth losses
    alone leave the surface in front of its priors; this term pins the zero crossing itself."""
    return (weight * sdf.abs()).sum() / weight.sum().clamp(min=1e-6)


def eikonal_loss(grad: torch.Tensor) -> torch.Tensor:
    """``(|grad f| - 1)^2`` averaged, ``(M, 3)`` -> scalar."""
    return (grad.norm(dim=-1) - 1).square().mean()


def prior_weight(batch: RayBatch, config: LossConfig) -> torch.Tensor:
    """``(P,)`` weight of each prior ray: its certainty, times its epipolar weight unless ablated."""
    return batch[Key.PRIOR_CERTAINTY] * (batch[Key.PRIOR_WEIGHT] if config.use_epipolar_weight else 1.0)


#: The groups whose rays carry a prior depth, with its key, in :func:`surface_points` order.
SURFACE_GROUPS = (
    (Group.PRIOR_REF, Key.PRIOR_DEPTH),
    (Group.PRIOR_SRC, Key.PRIOR_DEPTH_SRC),
    (Group.PLANE, Key.PLANE_DEPTH),
    (Group.STEREO, Key.STEREO_DEPTH),
)


def surface_points(batch: RayBatch) -> torch.Tensor:
    """The prior surface points of a batch, ``(2P + Q + S, 3)`` normalised frame: each prior ray
    (reference, then source), each plane ray and each stereo ray at its prior depth, in the order
    :func:`surface_weights` uses."""
    parts = [batch.groups[g].at(batch[k]) for g, k in SURFACE_GROUPS if k in batch and g in batch.groups]
    return torch.cat(parts) if parts else batch.rays().origins[:0]


def surface_weights(batch: RayBatch, config: LossConfig) -> torch.Tensor:
    """``(2P + Q + S,)`` weights of :func:`surface_points`: certainty (times the epipolar weight)."""
    parts = []
    if Key.PRIOR_DEPTH in batch:
        w = prior_weight(batch, config)
        parts += [w, w]
    if Key.PLANE_DEPTH in batch:
        parts.append(batch[Key.PLANE_CERTAINTY])
    if Key.STEREO_DEPTH in batch:
        parts.append(batch[Key.STEREO_CERTAINTY])
    return torch.cat(parts) if parts else batch.rays().origins[:0, 0]


def total_loss(out: Outputs, batch: RayBatch, config: LossConfig) -> dict[str, torch.Tensor]:
    """All gated terms and their weighted sum (``"total"``)."""
    terms: dict[str, torch.Tensor] = {}
    rgb = out.rays.get(Group.RGB, {})
    if config.rgb > 0 and Key.RGB in batch:
        terms["rgb"] = config.rgb * rgb_loss(rgb["rgb"], batch[Key.RGB])
    if Key.PRIOR_DEPTH in batch and len(batch[Key.PRIOR_DEPTH]):
        w = prior_weight(batch, config)
        d_ref, d_src = out.rays[Group.PRIOR_REF]["depth"], out.rays[Group.PRIOR_SRC]["depth"]
        if config.depth > 0:
            loss = relative_depth_loss(d_ref, batch[Key.PRIOR_DEPTH], w)
            if config.depth_both_rays:
                loss = loss + relative_depth_loss(d_src, batch[Key.PRIOR_DEPTH_SRC], w)
            terms["depth"] = config.depth * loss
        if config.reprojection > 0:
            world_from_norm = batch[Key.WORLD_FROM_NORM]
            p_ref = batch.groups[Group.PRIOR_REF].at(d_ref)
            p_src = batch.groups[Group.PRIOR_SRC].at(d_src)
            loss = reprojection_loss(
                transform_points(world_from_norm, p_ref),
                batch[Key.K_SRC],
                batch[Key.C2W_SRC],
                batch[Key.PIXEL_SRC],
                w,
                config.reprojection_l2,
            )
            if config.reprojection_both_ways:
                loss = loss + reprojection_loss(
                    transform_points(world_from_norm, p_src),
                    batch[Key.K_REF],
                    batch[Key.C2W_REF],
                    batch[Key.PIXEL_REF],
                    w,
                    config.reprojection_l2,
                )
            terms["reprojection"] = config.reprojection * loss
    if config.plane > 0 and Key.PLANE_DEPTH in batch and len(batch[Key.PLANE_DEPTH]):
        terms["plane"] = config.plane * relative_depth_loss(
            out.rays[Group.PLANE]["depth"], batch[Key.PLANE_DEPTH], batch[Key.PLANE_CERTAINTY]
        )
    if config.stereo > 0 and Key.STEREO_DEPTH in batch and len(batch[Key.STEREO_DEPTH]):
        terms["stereo"] = config.stereo * relative_depth_loss(
            out.rays[Group.STEREO]["depth"], batch[Key.STEREO_DEPTH], batch[Key.STEREO_CERTAINTY]
        )
    if config.plane_normal > 0 and Key.PLANE_NORMAL in batch and len(batch[Key.PLANE_NORMAL]):
        terms["plane_normal"] = config.plane_normal * masked_normal_loss(
            out.rays[Group.PLANE]["normal"], batch[Key.PLANE_NORMAL]
        )
    if config.surface_sdf > 0 and out.surface_sdf is not None and len(out.surface_sdf):
        terms["surface_sdf"] = config.surface_sdf * surface_sdf_loss(
            out.surface_sdf, surface_weights(batch, config)
        )
    if config.normal > 0 and Key.NORMAL in batch:
        terms["normal"] = config.normal * normal_loss(rgb["normal"], batch[Key.NORMAL])
    if config.eikonal > 0:
        grads = out.grad if out.eikonal_grad is None else torch.cat([out.grad, out.eikonal_grad])
        terms["eikonal"] = config.eikonal * eikonal_loss(grads)
    terms["total"] = torch.stack(list(terms.values())).sum()
    return terms
