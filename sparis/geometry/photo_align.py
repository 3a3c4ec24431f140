"""Dense photometric alignment of posed views: a small rotation and translation per camera and a depth per
point, fitted so that image patches of each view agree with where their points land in its neighbours.

A plain room gives a keypoint matcher little to hold: on the TUM cabinet the bundle adjustment of
``pose_refine`` has 472-674 tracks for 19 views and leaves SLAM poses 0.35-0.44 degree off (docs/priors.md
2b). Every pixel on an edge still constrains the poses across it. So each view's patches around such
pixels, at the depths dense stereo gave them, are projected into the view's stereo sources and compared
there by normalised cross-correlation (NCC ignores a per-view gain and offset: auto-exposure does not
matter), coarse to fine over blurred images (a wider basin first). The cost per patch is robust
(``log(1 + e / robust)`` of ``e = 2 (1 - NCC)``: occluded and view-dependent patches stop pulling), plus
the poses stage's Gaussian prior on each correction and one on each point's log-depth.
Levenberg-Marquardt steps minimise it, the depths eliminated (Schur complement) as in the bundle
adjustment, whose gauge it takes too: the result is moved by the similarity that best fits the given
poses.

Corrections and conventions are ``pose_refine``'s (``R' = exp([w]x) R``, ``C' = C + t``; OpenCV axes,
z-depth, metres). A patch is taken fronto-parallel at its point's depth: at 7 px that costs a fraction of
a pixel on a plane seen 60 degrees off-axis.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from sparis.geometry.camera import backproject
from sparis.geometry.pose_refine import align_to, corrected_poses


@dataclass(frozen=True)
class PhotoAlignConfig:
    """How views are aligned photometrically (pixels at the input resolution, degrees, metres)."""

    #: patches per view at most, drawn from its textured stereo depths (800: the same poses, twice the time)
    points: int = 400
    window: int = 7  #: patch side, pixels (odd)
    #: coarse to fine: the Gaussian blur of each level (pixels); a patch's samples are spaced by
    #: ``max(1, blur)`` so the coarse level sees a wider neighbourhood
    blur: tuple[float, ...] = (2.0, 1.0)
    iterations: int = 5  #: Levenberg-Marquardt steps per level at most
    noise: float = 0.1  #: a right patch's error ``e = 2 (1 - NCC)`` (NCC 0.95): the data's scale
    robust: float = 0.5  #: Cauchy scale of ``e``: a patch at NCC 0.75 pulls half as hard (occlusion)
    min_gradient: float = 0.6  #: patches at pixels whose grey gradient is above this quantile of the view's
    #: ... and at least this (grey levels 0-1 per pixel): a plain floor's top gradients are its noise
    min_gradient_abs: float = 0.0
    sigma_rot_deg: float = 0.5  #: prior std-dev of each rotation axis of a correction
    sigma_t_m: float = 0.01  #: prior std-dev of each translation axis of a correction
    max_depth_step: float = 0.03  #: a patch's stereo depths within this of its centre's (relative)
    sigma_log_depth: float = 0.05  #: prior std-dev of a point's log-depth change (stereo depths are good)
    seed: int = 0  #: which patches are drawn


@dataclass
class Patches:
    """Points to align: each at a pixel of its host view with a depth, seen in one or more other views."""

    host: torch.Tensor  #: (P,) camera of each point (index into the cameras aligned)
    pixel: torch.Tensor  #: (P, 2) its pixel there
    depth: torch.Tensor  #: (P,) its initial z-depth there, metres
    point: torch.Tensor  #: (R,) point of each observation
    view: torch.Tensor  #: (R,) the camera it is compared in


def sample_grey(image: torch.Tensor, xy: torch.Tensor) -> torch.Tensor:
    """Bilinear values of ``image`` ``(H, W)`` or ``(C, H, W)`` at pixels ``xy`` ``(..., 2)`` (centres at
    integers): ``(...)`` or ``(..., C)``; 0 outside."""
    planes = image if image.dim() == 3 else image[None]
    H, W = planes.shape[1:]
    grid = torch.stack([xy[..., 0] * (2.0 / (W - 1)) - 1.0, xy[..., 1] * (2.0 / (H - 1)) - 1.0], -1)
    flat = grid.reshape(1, 1, -1, 2).to(image.dtype)
    out = F.grid_sample(planes[None], flat, mode="bilinear", align_corners=True)[0, :, 0]  # (C, N)
    if image.dim() == 2:
        return out[0].reshape(xy.shape[:-1])
    return out.T.reshape(*xy.shape[:-1], len(planes))


def sample_views(images: torch.Tensor, view: torch.Tensor, xy: torch.Tensor) -> torch.Tensor:
    """Values ``(R, S)`` of ``images`` ``(V, H, W)`` (``(R, S, C)`` of ``(V, C, H, W)``), observation
    ``r`` sampled in ``images[view[r]]`` at ``xy[r]`` ``(R, S, 2)``."""
    out = torch.zeros(xy.shape[:-1] + images.shape[1:-2], dtype=images.dtype)
    for v in torch.unique(view).tolist():
        rows = view == v
        out[rows] = sample_grey(images[v], xy[rows])
    return out


def patch_offsets(window: int, spacing: float, dtype=torch.float64) -> torch.Tensor:
    """``(window^2, 2)`` pixel offsets of a square patch's samples, ``spacing`` apart, centred on 0."""
    r = torch.arange(window, dtype=dtype) - (window - 1) / 2
    v, u = torch.meshgrid(r, r, indexing="ij")
    return torch.stack([u, v], -1).reshape(-1, 2) * spacing


def blurred(images: torch.Tensor, sigma: float) -> torch.Tensor:
    """``images`` ``(V, H, W)`` under a Gaussian blur of ``sigma`` pixels (none below 0.3)."""
    if sigma < 0.3:
        return images
    r = max(1, math.ceil(3 * sigma))
    x = torch.arange(-r, r + 1, dtype=images.dtype)
    k = torch.exp(-0.5 * (x / sigma) ** 2)
    k = k / k.sum()
    out = F.conv2d(F.pad(images[:, None], (r, r, 0, 0), mode="replicate"), k.view(1, 1, 1, -1))
    out = F.conv2d(F.pad(out, (0, 0, r, r), mode="replicate"), k.view(1, 1, -1, 1))
    return out[:, 0]


def _normalised(b: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Patches ``(..., S)`` at zero mean and unit standard deviation, and their deviations ``(..., 1)``."""
    c = b - b.mean(-1, keepdim=True)
    std = torch.sqrt(c.square().mean(-1, keepdim=True) + 1e-10)
    return c / std, std


def _project_safe(K: torch.Tensor, c2w: torch.Tensor, X: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Pixels ``(R, S, 2)`` and z-depths ``(R, S)`` of points ``X`` ``(R, S, 3)`` in cameras ``(R, ...)``;
    a point behind its camera gets a finite pixel (its depth says so), so no NaN reaches a gradient."""
    cam = (X - c2w[:, None, :3, 3]) @ c2w[:, :3, :3]
    z = cam[..., 2]
    safe = torch.where(z > 1e-3, z, torch.ones_like(z))
    uvw = cam @ K.transpose(-1, -2)
    return uvw[..., :2] / safe[..., None], z


class _Problem:
    """The alignment's residuals and their Jacobians at one level of blur.

    An observation's residuals are its host patch and its samples in the observing view, each at zero
    mean and unit deviation, subtracted: ``e = mean(r^2) = 2 (1 - NCC)``.
    """

    def __init__(self, images, K, c2w, patches: Patches, config: PhotoAlignConfig, sigma: float):
        self.K, self.c2w, self.p, self.config = K, c2w, patches, config
        self.images = blurred(images, sigma)
        gy, gx = torch.gradient(self.images, dim=(1, 2))
        self.stack = torch.stack([self.images, gx, gy], 1)  # (V, 3, H, W): one sampling pass per view
        self.offsets = patch_offsets(config.window, max(1.0, sigma))
        pix = patches.pixel[:, None] + self.offsets
        self.ref, _ = _normalised(sample_views(self.images, patches.host, pix))  # (P, S)
        unit = [math.radians(config.sigma_rot_deg)] * 3 + [config.sigma_t_m] * 3
        self.scale = torch.tensor(unit, dtype=torch.float64)

    def uv(self, loc: torch.Tensor, offsets: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """Sample pixels ``(R, S, 2)`` and z-depths ``(R, S)`` in the observing views, from each
        observation's unknowns ``loc`` ``(R, 13)``: the host's correction and the observer's (in prior
        std-devs), the point's log-depth change. ``offsets``: the samples (default: the patch's)."""
        p = self.p
        offsets = self.offsets if offsets is None else offsets
        h, o = p.host[p.point], p.view
        Th = corrected_poses(self.c2w[h], loc[:, :6] * self.scale)
        To = corrected_poses(self.c2w[o], loc[:, 6:12] * self.scale)
        z = p.depth[p.point] * torch.exp(loc[:, 12])
        pix = p.pixel[p.point][:, None] + offsets
        X = backproject(self.K[h], Th, pix, z[:, None].expand(pix.shape[:-1]))
        return _project_safe(self.K[o], To, X)

    def local(self, x: torch.Tensor, s: torch.Tensor) -> torch.Tensor:
        p = self.p
        return torch.cat([x[p.host[p.point]], x[p.view], s[p.point, None]], 1)

    def residuals(self, x: torch.Tensor, s: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Residuals ``(R, S)``, each observation's ``e`` ``(R,)`` and whether it is usable ``(R,)`` (all
        its samples in front of the camera and inside the image)."""
        uv, z = self.uv(self.local(x, s))
        H, W = self.images.shape[1:]
        ok = (z > 1e-3).all(-1) & uv.ge(0).all(-1).all(-1)
        ok &= (uv[..., 0] <= W - 1).all(-1) & (uv[..., 1] <= H - 1).all(-1)
        b, _ = _normalised(sample_views(self.images, self.p.view, uv))
        r = b - self.ref[self.p.point]
        return r, r.square().mean(-1), ok

    def jacobian(self, x: torch.Tensor, s: torch.Tensor) -> torch.Tensor:
        """``(R, S, 13)`` d residual / d unknowns: image gradient times d pixel, through the patch
        normalisation. The pixel's derivative is the patch centre's for every sample (a 7 px patch moves
        almost rigidly; 13 forward-mode passes over one point per observation instead of the patch's)."""
        loc = self.local(x, s)
        uv, _ = self.uv(loc)
        sampled = sample_views(self.stack, self.p.view, uv)  # (R, S, 3): grey, d/dx, d/dy
        g = sampled[..., 1:]
        b, std = _normalised(sampled[..., 0])
        basis = torch.eye(13, dtype=loc.dtype)
        centre = torch.zeros(1, 2, dtype=loc.dtype)
        cols = []
        for k in range(13):
            duv = torch.func.jvp(lambda u: self.uv(u, centre)[0], (loc,), (basis[k].expand_as(loc),))[1]
            db = (g * duv).sum(-1)  # (R, S)
            dc = db - db.mean(-1, keepdim=True)
            cols.append((dc - b * (b * dc).mean(-1, keepdim=True)) / std)
        return torch.stack(cols, -1)


def _cost(e, ok, x, s, config: PhotoAlignConfig) -> float:
    """Cauchy-robust patch errors (``noise``: a right patch's ``e``; ``robust``: where its weight halves)
    plus the Gaussian priors on the corrections and the log-depths."""
    tau, noise = config.robust, config.noise
    data = torch.where(ok, (tau / noise) * torch.log1p(e / tau), torch.zeros_like(e)).sum()
    return float(data + 0.5 * x.square().sum() + 0.5 * (s / config.sigma_log_depth).square().sum())


def _step(problem: _Problem, x, s, lam: float, config: PhotoAlignConfig):
    """One Levenberg-Marquardt step with the log-depths eliminated (Schur complement, one scalar each).
    Returns the unknowns, the next damping, the cost's decrease and the cost before."""
    p = problem.p
    V, P, R = len(x), len(s), len(p.point)
    r, e, ok = problem.residuals(x, s)
    J = problem.jacobian(x, s)
    # IRLS: d cost / d e of each observation, times d e / d r^2 = 1 / S
    w = torch.where(ok, (1.0 / config.noise) / (1.0 + e / config.robust), torch.zeros_like(e)) / r.shape[1]
    JtJ = torch.einsum("rsi,rsj->rij", J, J) * w[:, None, None]  # (R, 13, 13)
    Jtr = torch.einsum("rsi,rs->ri", J, r) * w[:, None]
    ar6 = torch.arange(6)
    idx = torch.cat([p.host[p.point, None] * 6 + ar6, p.view[:, None] * 6 + ar6], 1)  # (R, 12)
    n = 6 * V
    Hcc = torch.eye(n, dtype=torch.float64)  # the corrections' prior: unit precision
    Hcc.index_put_(
        (idx[:, :, None].expand(R, 12, 12), idx[:, None, :].expand(R, 12, 12)),
        JtJ[:, :12, :12],
        accumulate=True,
    )
    Hcp = torch.zeros(P, n, dtype=torch.float64)
    Hcp.index_put_((p.point[:, None].expand(R, 12), idx), JtJ[:, :12, 12], accumulate=True)
    prec = 1.0 / config.sigma_log_depth**2
    Hpp = torch.zeros(P, dtype=torch.float64).index_add_(0, p.point, JtJ[:, 12, 12]) + prec
    gc = torch.zeros(n, dtype=torch.float64).index_add_(0, idx.reshape(-1), Jtr[:, :12].reshape(-1))
    gc += x.reshape(-1)
    gp = torch.zeros(P, dtype=torch.float64).index_add_(0, p.point, Jtr[:, 12]) + prec * s
    current = _cost(e, ok, x, s, config)
    while lam <= 1e6:
        hpp = Hpp * (1 + lam)
        S = Hcc + lam * torch.diag(Hcc.diagonal()) - Hcp.T @ (Hcp / hpp[:, None])
        dx = torch.linalg.solve(S, -gc + Hcp.T @ (gp / hpp))
        ds = -(gp + Hcp @ dx) / hpp
        xt, st = x + dx.view(V, 6), s + ds
        _, et, okt = problem.residuals(xt, st)
        trial = _cost(et, okt & ok, xt, st, config)
        if trial < _cost(e, okt & ok, x, s, config):  # the same observations on both sides
            return xt, st, max(lam / 3, 1e-7), current - trial, current
        lam *= 4
    return x, s, lam, 0.0, current


def photometric_align(
    images: torch.Tensor,
    K: torch.Tensor,
    c2w: torch.Tensor,
    patches: Patches,
    config: PhotoAlignConfig = PhotoAlignConfig(),
) -> tuple[torch.Tensor, dict]:
    """Align cameras photometrically.

    Args:
        images: ``(V, H, W)`` grey levels in [0, 1]; K: ``(V, 3, 3)``; c2w: ``(V, 4, 4)`` (metres);
        patches: the points (indices into ``images``) with their initial depths.
    Returns:
        refined ``(V, 4, 4)`` poses (float64) and statistics: points, observations, Levenberg-Marquardt
        steps, the median NCC before and after, the largest correction.
    """
    K, c2w, images = K.double(), c2w.double(), images.double()
    patches = Patches(
        patches.host, patches.pixel.double(), patches.depth.double(), patches.point, patches.view
    )
    V, P = len(c2w), len(patches.host)
    if P == 0 or len(patches.point) == 0:
        return c2w, {"points": 0, "observations": 0}
    x = torch.zeros(V, 6, dtype=torch.float64)
    s = torch.zeros(P, dtype=torch.float64)
    before, steps = float("nan"), 0
    problem = None
    for sigma in config.blur:
        problem = _Problem(images, K, c2w, patches, config, sigma)
        if steps == 0:
            _, e, ok = problem.residuals(x, s)
            before = float((1 - e[ok] / 2).median())
        lam = 1e-3
        for _ in range(config.iterations):
            x, s, lam, gain, current = _step(problem, x, s, lam, config)
            steps += 1
            if gain <= 1e-5 * current:
                break
    assert problem is not None
    _, e, ok = problem.residuals(x, s)
    corr = x * problem.scale
    used = sorted({int(i) for i in torch.cat([patches.host, patches.view])})
    refined = align_to(corrected_poses(c2w, corr), c2w, used)
    info = {
        "points": P,
        "observations": len(patches.point),
        "iterations": steps,
        "median_ncc_before": round(before, 4),
        "median_ncc_after": round(float((1 - e[ok] / 2).median()), 4),
        "max_rotation_deg": round(math.degrees(float(corr[:, :3].norm(dim=-1).max())), 4),
        "max_translation_m": round(float(corr[:, 3:].norm(dim=-1).max()), 4),
    }
    return refined, info


def textured_patches(
    grey: Sequence[np.ndarray],
    depth_pixels: Sequence[np.ndarray],
    depths: Sequence[np.ndarray],
    sources: Sequence[Sequence[int]],
    config: PhotoAlignConfig,
) -> Patches:
    """Up to ``config.points`` points per view among its depths at pixels whose grey gradient is in the
    top ``1 - min_gradient`` of them, each observed in the view's sources.

    Args (one entry per camera): grey ``(H, W)`` in [0, 1]; depth_pixels ``(N, 2)`` input-resolution
    pixels with a depth; depths ``(N,)``; sources: the cameras (indices into these lists) to compare in.
    """
    rng = np.random.default_rng(config.seed)
    cols: dict[str, list[np.ndarray]] = {k: [] for k in ("host", "pixel", "depth", "point", "view")}
    base = 0
    margin = config.window * max(1.0, max(config.blur, default=1.0))
    for v, (g, pix, z) in enumerate(zip(grey, depth_pixels, depths, strict=True)):
        if not len(pix) or not len(sources[v]):
            continue
        H, W = g.shape
        gy, gx = np.gradient(g.astype(np.float64))
        ij = np.rint(pix).astype(np.int64)
        inside = (pix[:, 0] >= margin) & (pix[:, 0] <= W - 1 - margin)
        inside &= (pix[:, 1] >= margin) & (pix[:, 1] <= H - 1 - margin) & (z > 0)
        ij, pix, z = ij[inside], pix[inside], z[inside]
        if not len(pix):
            continue
        grad = np.hypot(gx, gy)[ij[:, 1], ij[:, 0]]
        cut = max(float(np.quantile(grad, config.min_gradient)), config.min_gradient_abs)
        strong = np.nonzero(grad >= cut)[0]
        pick = rng.choice(strong, size=min(config.points, len(strong)), replace=False)
        n = len(pick)
        cols["host"].append(np.full(n, v))
        cols["pixel"].append(pix[pick])
        cols["depth"].append(z[pick])
        cols["point"].append(np.repeat(base + np.arange(n), len(sources[v])))
        cols["view"].append(np.tile(np.asarray(sources[v], np.int64), n))
        base += n
    if not base:
        e = torch.zeros(0, dtype=torch.long)
        return Patches(e, torch.zeros(0, 2, dtype=torch.float64), torch.zeros(0, dtype=torch.float64), e, e)
    cat = {k: np.concatenate(v) for k, v in cols.items()}
    return Patches(
        host=torch.as_tensor(cat["host"], dtype=torch.long),
        pixel=torch.as_tensor(cat["pixel"], dtype=torch.float64),
        depth=torch.as_tensor(cat["depth"], dtype=torch.float64),
        point=torch.as_tensor(cat["point"], dtype=torch.long),
        view=torch.as_tensor(cat["view"], dtype=torch.long),
    )


def smooth_depth(depth: np.ndarray, radius: int, max_step: float, min_filled: float = 0.5) -> np.ndarray:
    """``(h, w)`` bool: pixels of ``depth`` ``(h, w)`` (0: none) whose square of ``radius`` has depths at
    ``min_filled`` or more of its pixels, all within ``max_step`` (relative) of the centre's. A patch
    across an occluding edge (a cabinet against the floor) does not move as one plane: its samples must
    lie on one surface, as far as the stereo depths tell."""
    size = 2 * radius + 1
    kernel = np.ones((size, size), np.uint8)
    valid = depth > 0
    hi = cv2.dilate(np.where(valid, depth, 0).astype(np.float32), kernel)
    lo = cv2.erode(np.where(valid, depth, np.inf).astype(np.float32), kernel)
    full = cv2.blur(valid.astype(np.float32), (size, size), borderType=cv2.BORDER_CONSTANT) >= min_filled
    return valid & full & (hi <= depth * (1 + max_step)) & (lo >= depth * (1 - max_step))
