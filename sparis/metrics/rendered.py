"""Metrics that need no ground-truth mesh, so every job reports something: the trained model's colour on
input views it did not train on (PSNR) and its rendered depth against the triangulated priors.

The depth agreement is a fit measure (the priors supervised training), not a held-out one; it flags a
run whose surface drifted from its own evidence. Held-out PSNR exists only when the view sampling left
input views out; otherwise the PSNR of a few training views is reported, named as such.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from sparis.geometry.camera import camera_rays
from sparis.geometry.transforms import transform_points


@dataclass(frozen=True)
class RenderMetricsConfig:
    """How much to render (the metrics stage stays cheap on a CPU)."""

    stride: int = 8  #: render every stride-th pixel of a view
    max_views: int = 4  #: views rendered for PSNR
    priors_per_view: int = 512  #: prior pixels rendered per view for the depth agreement
    chunk: int = 2048  #: rays per forward pass
    tolerance: float = 0.05  #: relative depth error counted as agreeing


def psnr(pred: np.ndarray, target: np.ndarray) -> float:
    """Peak signal-to-noise ratio (dB) of colours in [0, 1]: ``(..., 3)`` each -> scalar (inf if equal)."""
    mse = float(np.mean((np.asarray(pred, np.float64) - np.asarray(target, np.float64)) ** 2))
    return math.inf if mse == 0 else -10.0 * math.log10(mse)


def depth_agreement(rendered: np.ndarray, prior: np.ndarray, weight: np.ndarray, tolerance: float) -> dict:
    """Weighted agreement of ``(N,)`` rendered and prior depths (same units, > 0).

    Returns:
        ``median_rel_error`` (weighted median of ``|D - D~| / D~``), ``within`` (weighted fraction under
        ``tolerance``) and ``count``.
    """
    ok = np.isfinite(rendered) & (prior > 0) & (weight > 0)
    if not ok.any():
        return {"median_rel_error": None, "within": None, "count": 0}
    err = np.abs(rendered[ok] - prior[ok]) / prior[ok]
    w = weight[ok]
    order = np.argsort(err)
    cum = np.cumsum(w[order])
    median = float(err[order][np.searchsorted(cum, cum[-1] / 2)])
    return {
        "median_rel_error": round(median, 5),
        "within": round(float(w[err < tolerance].sum() / w.sum()), 4),
        "count": int(ok.sum()),
    }


def render_pixels(model, K, c2w, norm_from_world, pixels, image_id: int, chunk: int) -> dict[str, np.ndarray]:
    """Render ``(N, 2)`` pixels of one camera; ``rgb (N, 3)`` and ``z (N,)`` z-depth in world units.

    Args:
        K ``(3, 3)``, c2w ``(4, 4)``, norm_from_world ``(4, 4)``: torch tensors on the model's device.
    """
    scale = float(norm_from_world[:3, :3].det().abs() ** (1 / 3))
    rgb, z = [], []
    model.eval()
    for s in range(0, len(pixels), chunk):
        o, d = camera_rays(K, c2w, pixels[s : s + chunk])
        ids = torch.full((len(o),), image_id, dtype=torch.long, device=o.device)
        with torch.no_grad():  # the SDF's gradient (normals) is explicit: no autograd graph needed
            out = model.render(transform_points(norm_from_world, o), d, ids, perturb=False)
        rgb.append(out["rgb"].detach().cpu().numpy())
        # ray distance (normalised) -> z-depth along the camera axis (world units)
        z.append((out["depth"].detach() / scale * (d @ c2w[:3, 2])).cpu().numpy())
    return {"rgb": np.concatenate(rgb), "z": np.concatenate(z)}
