"""Dense multi-view stereo depth from the known poses: a plane sweep with a windowed NCC cost over
several source views, at reduced resolution, kept where the views' depth maps agree.

Per reference view: source views that see its priors' points at a useful triangulation angle;
fronto-parallel depth hypotheses uniform in inverse depth over the range its priors span; at each
hypothesis every source image is warped into the view (the plane's homography) and compared by
normalised cross-correlation over a square window (NCC ignores a per-view gain and offset, so
auto-exposure does not matter); the cost of a hypothesis is the mean of the best sources' costs (the
others may be occluded). Winner takes all, refined to a sub-step by a parabola, and kept where the
window is textured, the match is good and the peak is unique. Then the geometric check: a depth is
kept where it agrees with enough of its sources' own depth maps (reprojected there and back within a
pixel and a relative depth tolerance). Pixels are at the reduced resolution; :func:`full_pixels` maps
them back. Conventions as everywhere (``sparis.geometry.conventions``): OpenCV axes, z-depth, metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from sparis.geometry.camera import backproject, project


@dataclass(frozen=True)
class MVSConfig:
    """Plane-sweep stereo settings (the defaults: 2 cores, 20 views of 624 x 468 in well under a minute)."""

    max_width: int = 320  #: work at an integer downscale at most this wide
    sources: int = 4  #: source views per reference view
    min_angle_deg: float = 2.0  #: a source sees the view's median prior point at least this far apart
    max_angle_deg: float = 40.0  #: ... and at most this (wider: the window's appearance changes)
    depths: int = 64  #: hypotheses, uniform in inverse depth (96: same accuracy on seed 7, 1.6x the time)
    window: int = 7  #: NCC window, pixels at the working resolution
    best_of: int = 2  #: a hypothesis' cost: the mean of this many best sources (occlusion)
    min_ncc: float = 0.5  #: keep depths whose mean NCC over the best sources reaches this
    min_std: float = 0.02  #: ... whose window's grey level (0-1) varies at least this much
    max_ratio: float = 0.9  #: ... and whose best cost is under this fraction of the runner-up's
    consistent: int = 2  #: views (of its sources) whose depth maps must agree with a depth
    max_reprojection_px: float = 1.0  #: agreement: back within this (working pixels) ...
    max_relative_depth: float = 0.01  #: ... and this relative depth difference
    range_margin: float = 0.25  #: the depth range: the priors' 2-98 % range widened by this fraction
    #: a view with fewer prior points aims its sources at its frustum at the scene's median prior
    #: depth and sweeps the whole scene's depth range
    min_points: int = 32
    #: every so many stereo depths join the plane fits, the scene's main directions and its planes (0:
    #: none). With 10 views the triangulated priors alone gave seed 7 one main direction (no floor) and
    #: scene-plane depths a median 1 m off; at 4: three directions, 1.1 cm, F 0.31 -> 0.40 (seed 8 at
    #: 20 views: 0.69 -> 0.75)
    plane_stride: int = 4


@dataclass
class DepthMap:
    """One view's stereo depth at the working resolution."""

    depth: np.ndarray  #: (h, w) float32 z-depth, metres; 0 where there is none
    ncc: np.ndarray  #: (h, w) float32 mean NCC of the best sources (0 where no depth)
    sources: list[int]  #: the source views used
    scale: int  #: the integer downscale from the input resolution


@dataclass
class StereoPriors:
    """One view's stereo depths as priors: the checked depths of :class:`DepthMap`, at input pixels."""

    pixel: np.ndarray  #: (N, 2) float32 input-resolution pixels (working-pixel centres)
    depth: np.ndarray  #: (N,) float32 z-depth, metres
    certainty: np.ndarray  #: (N,) float32 the mean NCC of the best sources

    @classmethod
    def empty(cls) -> StereoPriors:
        return cls(np.zeros((0, 2), np.float32), np.zeros(0, np.float32), np.zeros(0, np.float32))

    @classmethod
    def from_map(cls, dm: DepthMap) -> StereoPriors:
        v, u = np.nonzero(dm.depth > 0)
        pixel = full_pixels(np.stack([u, v], -1).astype(np.float64), dm.scale).astype(np.float32)
        return cls(pixel, dm.depth[v, u].astype(np.float32), dm.ncc[v, u].astype(np.float32))


def downscale(K: np.ndarray, image: np.ndarray, scale: int) -> tuple[np.ndarray, np.ndarray]:
    """``K (3, 3)`` and an ``(H, W[, C])`` image at ``1/scale`` resolution (area average). A pixel
    ``(u, v)`` there covers input pixels whose centres average to ``scale * (u + 0.5) - 0.5``."""
    h, w = image.shape[0] // scale, image.shape[1] // scale
    small = cv2.resize(image[: h * scale, : w * scale], (w, h), interpolation=cv2.INTER_AREA)
    Ks = K.astype(np.float64).copy()
    Ks[:2, :2] /= scale
    Ks[:2, 2] = (K[:2, 2] + 0.5) / scale - 0.5
    return Ks, small


def full_pixels(pixel: np.ndarray, scale: int) -> np.ndarray:
    """Working-resolution pixels ``(N, 2)`` -> input-resolution pixels (the inverse of :func:`downscale`)."""
    return (pixel + 0.5) * scale - 0.5


def choose_sources(
    view: int, points: np.ndarray, centres: np.ndarray, visible: np.ndarray, config: MVSConfig
) -> list[int]:
    """Source views of ``view``: of the views that see most of its prior points (``visible (V,)``, the
    fraction each view sees) those whose centres (``(V, 3)``) see the points' median ``points (N, 3)``
    within the configured angle range, best-seeing first."""
    target = np.median(points, axis=0) if len(points) else centres[view]
    a = centres[view] - target
    out = []
    for s in np.argsort(-visible, kind="stable"):
        if s == view or visible[s] <= 0:
            continue
        b = centres[s] - target
        cos = a @ b / max(np.linalg.norm(a) * np.linalg.norm(b), 1e-12)
        angle = math.degrees(math.acos(float(np.clip(cos, -1.0, 1.0))))
        if config.min_angle_deg <= angle <= config.max_angle_deg:
            out.append(int(s))
        if len(out) == config.sources:
            break
    return out


def frustum_points(
    K: np.ndarray, c2w: np.ndarray, hw: tuple[int, int], depth: float, grid: int = 8
) -> np.ndarray:
    """``(grid * grid, 3)`` world points: a grid of cell-centre pixels of an ``(h, w)`` image of camera
    ``K (3, 3)``, ``c2w (4, 4)`` at z-depth ``depth`` (what a view without priors is taken to see)."""
    h, w = hw
    us, vs = (np.arange(grid) + 0.5) * w / grid - 0.5, (np.arange(grid) + 0.5) * h / grid - 0.5
    pix = torch.as_tensor(np.stack(np.meshgrid(us, vs), -1).reshape(-1, 2))
    z = torch.full((len(pix),), float(depth), dtype=torch.float64)
    return backproject(torch.as_tensor(K, dtype=torch.float64), torch.as_tensor(c2w), pix, z).numpy()


def _box(x: torch.Tensor, window: int) -> torch.Tensor:
    """Window means of ``(..., h, w)`` over the part of each window inside the image, from running sums
    (constant cost per pixel whatever the window; pooling was most of the sweep's time)."""
    r = window // 2

    def along(a: torch.Tensor, dim: int) -> torch.Tensor:
        n = a.shape[dim]
        c = torch.cumsum(a, dim)
        first = torch.zeros_like(c.narrow(dim, 0, 1)).expand(
            *[r + 1 if d == dim % a.ndim else -1 for d in range(a.ndim)]
        )
        last = c.narrow(dim, n - 1, 1).expand(*[r if d == dim % a.ndim else -1 for d in range(a.ndim)])
        c = torch.cat([first, c, last], dim)  # c[i + r] = sum of a[:i]; clamped at both ends
        i = torch.arange(n, device=a.device)
        count = ((i + r + 1).clamp(max=n) - (i - r).clamp(min=0)).to(a.dtype)
        shape = [n if d == dim % a.ndim else 1 for d in range(a.ndim)]
        return (c.narrow(dim, 2 * r + 1, n) - c.narrow(dim, 0, n)) / count.reshape(shape)

    return along(along(x, -1), -2)


def warp_grid(
    K_r: torch.Tensor, c2w_r: torch.Tensor, K_s: torch.Tensor, c2w_s: torch.Tensor, depths: torch.Tensor, hw
) -> tuple[torch.Tensor, torch.Tensor]:
    """Where each reference pixel at each depth lands in the source view.

    Args:
        K_r, K_s: ``(3, 3)``; c2w_r, c2w_s: ``(4, 4)``; depths: ``(D,)`` z-depths in the reference
        camera; hw: the reference image's ``(h, w)``.
    Returns:
        source pixels ``(D, h, w, 2)`` and their source z-depths ``(D, h, w)``.
    """
    h, w = hw
    v, u = torch.meshgrid(torch.arange(h, dtype=K_r.dtype), torch.arange(w, dtype=K_r.dtype), indexing="ij")
    x = torch.stack([u, v, torch.ones_like(u)], 0).reshape(3, -1)
    R_s_inv = c2w_s[:3, :3].T
    A = K_s @ R_s_inv @ c2w_r[:3, :3] @ torch.linalg.inv(K_r)
    b = K_s @ R_s_inv @ (c2w_r[:3, 3] - c2w_s[:3, 3])
    p = depths[:, None, None] * (A @ x)[None] + b[None, :, None]  # (D, 3, h*w)
    z = p[:, 2]
    uv = p[:, :2] / z[:, None].clamp(min=1e-9)
    return uv.permute(0, 2, 1).reshape(len(depths), h, w, 2), z.reshape(len(depths), h, w)


def sweep_ncc(
    ref: torch.Tensor, src: torch.Tensor, uv: torch.Tensor, z: torch.Tensor, window: int
) -> torch.Tensor:
    """NCC of the reference window with the warped source window at every hypothesis.

    Args:
        ref, src: ``(h, w)`` and ``(h_s, w_s)`` grey images; uv, z: :func:`warp_grid`'s ``(D, h, w, 2)``
        and ``(D, h, w)``; window: odd window size.
    Returns:
        ``(D, h, w)`` NCC in [-1, 1]; -1 where the window leaves the source image or lies behind it.
    """
    D = z.shape[0]
    hs, ws = src.shape
    grid = torch.stack([uv[..., 0] * (2.0 / (ws - 1)) - 1.0, uv[..., 1] * (2.0 / (hs - 1)) - 1.0], -1)
    inside = (grid.abs() <= 1.0).all(-1) & (z > 0)
    # centred grey levels: the running sums stay small, so float32 keeps the variances exact enough
    s = F.grid_sample(
        (src - 0.5).expand(D, 1, hs, ws), grid.to(src.dtype), mode="bilinear", align_corners=True
    )[:, 0]
    r = ref - 0.5
    mu_r = _box(r, window)
    var_r = _box(r * r, window) - mu_r * mu_r
    mu_s = _box(s, window)
    var_s = _box(s * s, window) - mu_s * mu_s
    cov = _box(r * s, window) - mu_r * mu_s
    ncc = cov / torch.sqrt((var_r * var_s).clamp(min=1e-10))
    whole = _box(inside.to(src.dtype), window) > 0.999
    return torch.where(whole, ncc.clamp(-1.0, 1.0), torch.full_like(ncc, -1.0))


def _f(a: np.ndarray) -> torch.Tensor:
    return torch.as_tensor(np.asarray(a, dtype=np.float32))


def inverse_depths(near: float, far: float, n: int) -> np.ndarray:
    """``(n,)`` depths from ``near`` to ``far`` uniform in inverse depth."""
    return 1.0 / np.linspace(1.0 / near, 1.0 / far, n)


def depth_range(prior_depth: np.ndarray, margin: float, fallback: tuple[float, float]) -> tuple[float, float]:
    """The sweep's ``(near, far)``: the priors' 2-98 % depth range widened by ``margin`` (``fallback``
    with fewer than 10 priors)."""
    if len(prior_depth) < 10:
        return fallback
    lo, hi = np.percentile(prior_depth, [2, 98])
    return float(lo) * (1.0 - margin), float(hi) * (1.0 + margin)


def plane_sweep(
    ref: np.ndarray,
    sources: list[np.ndarray],
    K_r: np.ndarray,
    c2w_r: np.ndarray,
    K_s: list[np.ndarray],
    c2w_s: list[np.ndarray],
    near_far: tuple[float, float],
    config: MVSConfig,
) -> tuple[np.ndarray, np.ndarray]:
    """One view's depth and NCC maps (``(h, w)`` float32 each; depth 0 where rejected) from grey
    ``(h, w)`` images in [0, 1] and the working-resolution cameras."""
    h, w = ref.shape
    if not sources:
        return np.zeros((h, w), np.float32), np.zeros((h, w), np.float32)
    d = torch.as_tensor(inverse_depths(*near_far, config.depths))
    r = torch.as_tensor(ref, dtype=torch.float32)
    costs = []
    for img, Ks, Ts in zip(sources, K_s, c2w_s, strict=True):
        uv, z = warp_grid(_f(K_r), _f(c2w_r), _f(Ks), _f(Ts), d.float(), (h, w))
        costs.append(1.0 - sweep_ncc(r, torch.as_tensor(img, dtype=torch.float32), uv, z, config.window))
    cost = torch.stack(costs)  # (S, D, h, w)
    k = min(config.best_of, len(sources))
    cost = cost.topk(k, dim=0, largest=False).values.mean(0)  # (D, h, w)
    best, idx = cost.min(0)
    # runner-up outside the winner's neighbourhood: a repeated pattern gives two near-equal minima
    far = (torch.arange(config.depths)[:, None, None] - idx[None]).abs() > 2
    second = torch.where(far, cost, torch.full_like(cost, 3.0)).min(0).values
    # parabola through the winner and its neighbours, in inverse depth (the sweep's uniform axis)
    i0, i2 = (idx - 1).clamp(min=0), (idx + 1).clamp(max=config.depths - 1)
    c0, c2 = cost.gather(0, i0[None])[0], cost.gather(0, i2[None])[0]
    denom = c0 - 2 * best + c2
    interior = (idx > 0) & (idx < config.depths - 1) & (denom > 1e-9)
    offset = torch.where(interior, 0.5 * (c0 - c2) / denom.clamp(min=1e-9), torch.zeros_like(best)).clamp(
        -0.5, 0.5
    )
    inv = 1.0 / d
    step = (inv[-1] - inv[0]) / (config.depths - 1)
    depth = 1.0 / (inv[idx] + offset.double() * step)
    mu = _box(r - 0.5, config.window)
    std = torch.sqrt((_box((r - 0.5) ** 2, config.window) - mu * mu).clamp(min=0))
    ncc = 1.0 - best
    ok = interior & (ncc >= config.min_ncc) & (std >= config.min_std) & (best < config.max_ratio * second)
    depth = torch.where(ok, depth.float(), torch.zeros_like(best))
    return depth.numpy(), torch.where(ok, ncc, torch.zeros_like(ncc)).numpy()


def consistent_count(
    view: int,
    maps: dict[int, DepthMap],
    K: dict[int, np.ndarray],
    c2w: dict[int, np.ndarray],
    config: MVSConfig,
) -> np.ndarray:
    """``(h, w)`` how many of ``view``'s sources' depth maps agree with its depth at each pixel: its point
    projected into the source, lifted there by the source's depth, and projected back lands within
    ``max_reprojection_px`` with a depth within ``max_relative_depth``. ``K``, ``c2w``: working cameras."""
    dm = maps[view]
    h, w = dm.depth.shape
    count = np.zeros((h, w), np.int32)
    v, u = np.mgrid[0:h, 0:w]
    has = dm.depth > 0
    pix = torch.as_tensor(np.stack([u[has], v[has]], -1), dtype=torch.float64)
    z = torch.as_tensor(dm.depth[has], dtype=torch.float64)
    Kr, Tr = torch.as_tensor(K[view]), torch.as_tensor(c2w[view])
    X = backproject(Kr, Tr, pix, z)
    for s in dm.sources:
        other = maps.get(s)
        if other is None:
            continue
        Ks, Ts = torch.as_tensor(K[s]), torch.as_tensor(c2w[s])
        ps, zs = project(Ks, Ts, X)
        cell = torch.nan_to_num(ps, nan=-1.0).round()  # behind the source: NaN pixels, outside
        hs, ws = other.depth.shape
        inside = (zs > 0) & (cell >= 0).all(-1) & (cell[:, 0] < ws) & (cell[:, 1] < hs)
        zo = torch.zeros_like(z)
        rows, cols = cell[inside, 1].long().numpy(), cell[inside, 0].long().numpy()
        zo[inside] = torch.as_tensor(other.depth[rows, cols], dtype=torch.float64)
        good = zo > 0
        back, zb = project(Kr, Tr, backproject(Ks, Ts, cell[good], zo[good]))
        agree = torch.zeros_like(good)
        agree[good] = ((back - pix[good]).norm(dim=-1) <= config.max_reprojection_px) & (
            (zb - z[good]).abs() <= config.max_relative_depth * z[good]
        )
        count[has] += agree.numpy()
    return count


def stereo_depths(
    images: dict[int, np.ndarray],
    K: np.ndarray,
    c2w: np.ndarray,
    prior_points: dict[int, tuple[np.ndarray, np.ndarray]],
    config: MVSConfig,
) -> dict[int, DepthMap]:
    """Every view's checked stereo depth map.

    Args:
        images: view -> ``(H, W, 3)`` float image in [0, 1]; K ``(V, 3, 3)``, c2w ``(V, 4, 4)`` of all
        bundle views; prior_points: view -> its priors' world points ``(N, 3)`` and z-depths ``(N,)``
        (the sources and the depth range come from them).
    Returns:
        view -> its :class:`DepthMap`, depths that fewer than ``config.consistent`` sources confirm zeroed.
    """
    views = sorted(images)
    width = next(iter(images.values())).shape[1]
    scale = max(1, math.ceil(width / config.max_width))
    grey, Kw = {}, {}
    for v in views:
        Kw[v], small = downscale(K[v], images[v].astype(np.float32), scale)
        grey[v] = cv2.cvtColor(small, cv2.COLOR_RGB2GRAY)
    centres = np.stack([c2w[v][:3, 3] for v in views])
    cams = {v: c2w[v].astype(np.float64) for v in views}
    all_depth = np.concatenate([prior_points[v][1] for v in views if v in prior_points] or [np.zeros(0)])
    fallback = depth_range(all_depth, config.range_margin, (0.3, 10.0))
    nominal = float(np.median(all_depth)) if len(all_depth) else math.sqrt(fallback[0] * fallback[1])
    maps = {}
    for i, v in enumerate(views):
        points, z = prior_points.get(v, (np.zeros((0, 3)), np.zeros(0)))
        if len(points) < config.min_points:  # a plain wall: aim at the frustum, sweep the scene's range
            points, z = frustum_points(Kw[v], cams[v], grey[v].shape, nominal), np.zeros(0)
        visible = np.array(
            [_seen_fraction(points, Kw[s], cams[s], grey[s].shape) if s != v else 0.0 for s in views]
        )
        chosen = [views[j] for j in choose_sources(i, points, centres, visible, config)]
        near_far = depth_range(z, config.range_margin, fallback)
        depth, ncc = plane_sweep(
            grey[v],
            [grey[s] for s in chosen],
            Kw[v],
            cams[v],
            [Kw[s] for s in chosen],
            [cams[s] for s in chosen],
            near_far,
            config,
        )
        maps[v] = DepthMap(depth, ncc, chosen, scale)
    # every view is checked against its sources' unchecked maps, so the order does not matter
    bad = {
        v: consistent_count(v, maps, Kw, cams, config) < min(config.consistent, len(maps[v].sources))
        for v in views
    }
    return {
        v: DepthMap(np.where(bad[v], 0, m.depth), np.where(bad[v], 0, m.ncc), m.sources, scale)
        for v, m in maps.items()
    }


def _seen_fraction(points: np.ndarray, K: np.ndarray, c2w: np.ndarray, hw: tuple[int, int]) -> float:
    """The fraction of ``points (N, 3)`` (world) in front of a camera and inside its ``(h, w)`` image."""
    if not len(points):
        return 0.0
    p, z = project(torch.as_tensor(K), torch.as_tensor(c2w), torch.as_tensor(points, dtype=torch.float64))
    h, w = hw
    p = torch.nan_to_num(p, nan=-1.0)
    inside = (z > 0) & (p >= 0).all(-1) & (p[:, 0] <= w - 1) & (p[:, 1] <= h - 1)
    return float(inside.double().mean())
