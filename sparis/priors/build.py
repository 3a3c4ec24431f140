"""Prior building: match view pairs, filter and weight matches with the known poses, triangulate them,
pick one source view per reference view, and collect the per-pixel depth priors the losses read."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import cv2
import numpy as np
import torch

from sparis.geometry.camera import backproject, camera_rays, project
from sparis.geometry.epipolar import fundamental_from_poses, symmetric_epipolar_distance
from sparis.geometry.photo_align import PhotoAlignConfig
from sparis.geometry.pose_refine import PoseRefineConfig
from sparis.geometry.transforms import transform_points
from sparis.geometry.triangulation import relative_depth_error, triangulate_midpoint
from sparis.priors.angular import angular_score, choose_source
from sparis.priors.geonormals import GeometryNormalConfig
from sparis.priors.matching import Matcher, MatcherConfig, refine_subpixel
from sparis.priors.multiview import MultiViewConfig
from sparis.priors.mvs import MVSConfig
from sparis.priors.planes import PlaneConfig
from sparis.priors.weights import epipolar_weight

D = torch.float64


@dataclass(frozen=True)
class PriorConfig:
    """How priors are built from matches (defaults follow the paper and the authors' code)."""

    matcher: MatcherConfig = field(default_factory=MatcherConfig)  #: the matcher and its settings
    all_pairs_up_to: int = 8  #: match every pair when there are at most this many views
    neighbours: int = 6  #: otherwise match each view with its most overlapping views
    max_epipolar_px: float = 2.0  #: drop matches farther than this from their epipolar lines
    epipolar_variant: str = "code"  #: epipolar weight: code (symmetric distance) | paper (Sampson)
    gamma: float = 0.1  #: epipolar weight sharpness (paper gamma)
    angular_eps: float = 0.001  #: angular filter threshold (paper epsilon)
    use_angular_filter: bool = True  #: False: the source is the view with most matches (ablation)
    min_angle_deg: float = 1.0  #: reject triangulations with rays closer to parallel than this
    max_reprojection_px: float = 1.5  #: reject triangulated points that reproject farther than this
    pixel_noise_px: float = 1.0  #: keypoints' localisation noise, for each prior's expected depth error
    #: drop priors whose expected relative depth error at ``pixel_noise_px`` exceeds this (small
    #: triangulation angles at far depths; :func:`expected_depth_error`); None keeps all
    max_depth_error: float | None = None
    #: scale each prior's certainty by ``min(1, (depth_error_scale / e)^2)`` for its expected relative
    #: depth error ``e`` (inverse variance); None leaves the matcher's certainty
    depth_error_scale: float | None = 0.01
    scene_bound: float = 2.0  #: reject points outside this half-size cube of the normalised frame
    #: refine the poses from the matches before triangulating (None: use the input poses as given)
    poses: PoseRefineConfig | None = field(default_factory=PoseRefineConfig)
    #: after the bundle adjustment, align the views photometrically at their stereo depths
    #: (sparis.geometry.photo_align; needs ``stereo``; None: not)
    photometric: PhotoAlignConfig | None = None
    #: plane priors where normal maps exist (None: none built); used when the loss weights them
    planes: PlaneConfig | None = field(default_factory=PlaneConfig)
    #: where the input has no normal maps and no normal model is given, the plane priors' normal maps
    #: come from colour regions and the priors (None: no plane priors then)
    geometry_normals: GeometryNormalConfig | None = field(default_factory=GeometryNormalConfig)
    #: depths of points matched in 3+ views from all of them (sparis.priors.multiview; None: two-view)
    multiview: MultiViewConfig | None = field(default_factory=MultiViewConfig)
    #: dense plane-sweep stereo depths from the known poses (sparis.priors.mvs; None: none)
    stereo: MVSConfig | None = field(default_factory=MVSConfig)


@dataclass
class PairMatches:
    """Matches of views ``a < b`` (bundle view indices) that passed the epipolar filter."""

    a: int
    b: int
    xy_a: np.ndarray  #: (N, 2) float32 pixels in view a
    xy_b: np.ndarray  #: (N, 2) float32 pixels in view b
    certainty: np.ndarray  #: (N,) float32
    weight: np.ndarray  #: (N,) float32 epipolar weight
    raw: int  #: matches the matcher returned before the epipolar filter


@dataclass
class ViewPriors:
    """Depth priors of one reference view from its chosen source view."""

    view: int
    source: int
    passed: bool  #: the angular filter accepted the source (else: fallback to most matches)
    score: float  #: angular score S(view, source)
    pixel: np.ndarray  #: (N, 2) float32 pixels in the reference view
    pixel_src: np.ndarray  #: (N, 2) float32 matched pixels in the source view
    depth: np.ndarray  #: (N,) float32 z-depth in the reference camera, metres
    depth_src: np.ndarray  #: (N,) float32 z-depth in the source camera, metres
    #: (N,) float32 the match's certainty, times the expected depth error's factor
    #: (:func:`weigh_by_depth_error`) once the priors stage has applied it
    certainty: np.ndarray
    weight: np.ndarray  #: (N,) float32
    angle_deg: np.ndarray  #: (N,) float32 triangulation angle
    candidates: dict[int, tuple[float, int]] = field(default_factory=dict)  #: view -> (S, H)

    def subset(self, keep: np.ndarray) -> ViewPriors:
        """The priors selected by ``keep`` (a boolean mask or indices)."""
        arrays = ("pixel", "pixel_src", "depth", "depth_src", "certainty", "weight", "angle_deg")
        return replace(self, **{name: getattr(self, name)[keep] for name in arrays})


def select_pairs(views: Sequence[int], overlap: np.ndarray, config: PriorConfig) -> list[tuple[int, int]]:
    """Unordered view pairs to match: all pairs for small sets, else each view's best-overlapping views.

    Args:
        views: bundle indices of the views in use; overlap: ``(V, V)`` over all bundle views.
    """
    views = list(views)
    if len(views) <= config.all_pairs_up_to:
        return [(a, b) for i, a in enumerate(views) for b in views[i + 1 :]]
    sym = np.minimum(overlap, overlap.T)
    pairs = set()
    for a in views:
        others = sorted((v for v in views if v != a), key=lambda v: -sym[a, v])
        for b in others[: config.neighbours]:
            pairs.add((min(a, b), max(a, b)))
    return sorted(pairs)


def _t(x: np.ndarray) -> torch.Tensor:
    return torch.as_tensor(np.asarray(x, dtype=np.float64))


def match_gate_px(config: PriorConfig, width: int) -> float:
    """How far off the given poses' epipolar lines the matches stage searches and keeps matches: the
    strict filter when the poses are taken as given, wider when they are refined from the matches
    (true matches lie several pixels off the lines of SLAM poses)."""
    if config.poses is None:
        return config.max_epipolar_px
    return max(config.max_epipolar_px, config.poses.gate * width)


def match_pairs(
    images: Callable[[int], np.ndarray],
    pairs: Sequence[tuple[int, int]],
    K: np.ndarray,
    c2w: np.ndarray,
    matcher: Matcher,
    config: PriorConfig,
    progress: Callable[[int, int], None] | None = None,
    gate_px: float | None = None,
) -> list[PairMatches]:
    """Match each pair (guided within ``gate_px`` of the epipolar lines), drop matches farther off their
    lines than ``gate_px`` (default: ``config.max_epipolar_px``), and weight the rest."""
    gate = config.max_epipolar_px if gate_px is None else gate_px
    needed = sorted({v for p in pairs for v in p})
    feats, grey = {}, {}
    for v in needed:
        image = images(v)
        feats[v] = matcher.features(image)
        if config.matcher.refine:
            grey[v] = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
    out = []
    for n, (a, b) in enumerate(pairs):
        F = fundamental_from_poses(_t(K[a]), _t(c2w[a]), _t(K[b]), _t(c2w[b]))
        m = matcher.match(feats[a], feats[b], F.numpy(), gate)
        if config.matcher.refine:
            m = refine_subpixel(
                grey[a],
                grey[b],
                m,
                config.matcher.refine_window,
                config.matcher.refine_max_shift,
                config.matcher.refine_exposure,
            )
        raw = PairMatches(a, b, m.xy_a, m.xy_b, m.certainty, np.ones_like(m.certainty), len(m.certainty))
        out.append(_gated(raw, F, gate, config))
        if progress:
            progress(n + 1, len(pairs))
    return out


def verify_matches(
    matches: Sequence[PairMatches], K: np.ndarray, c2w: np.ndarray, config: PriorConfig
) -> list[PairMatches]:
    """The matches within ``config.max_epipolar_px`` of their epipolar lines under poses ``c2w`` (the
    refined ones), weighted under them."""
    out = []
    for pm in matches:
        F = fundamental_from_poses(_t(K[pm.a]), _t(c2w[pm.a]), _t(K[pm.b]), _t(c2w[pm.b]))
        out.append(_gated(pm, F, config.max_epipolar_px, config))
    return out


def _gated(pm: PairMatches, F: torch.Tensor, gate_px: float, config: PriorConfig) -> PairMatches:
    """``pm`` less the matches farther than ``gate_px`` from their epipolar lines under ``F``, weighted."""
    if not len(pm.xy_a):
        return pm
    xa, xb = _t(pm.xy_a), _t(pm.xy_b)
    keep = (symmetric_epipolar_distance(F, xa, xb) <= gate_px).numpy()
    w = epipolar_weight(F, xa[keep], xb[keep], config.epipolar_variant, config.gamma).numpy()
    return PairMatches(
        pm.a, pm.b, pm.xy_a[keep], pm.xy_b[keep], pm.certainty[keep], w.astype(np.float32), pm.raw
    )


def _oriented(pm: PairMatches, ref: int) -> tuple[np.ndarray, np.ndarray]:
    return (pm.xy_a, pm.xy_b) if pm.a == ref else (pm.xy_b, pm.xy_a)


def build_view_priors(
    views: Sequence[int],
    matches: Sequence[PairMatches],
    K: np.ndarray,
    c2w: np.ndarray,
    world_from_normalised: np.ndarray,
    config: PriorConfig,
) -> list[ViewPriors]:
    """For each reference view: choose its source (angular filter), triangulate, filter, collect priors."""
    by_view: dict[int, list[PairMatches]] = {v: [] for v in views}
    for pm in matches:
        by_view[pm.a].append(pm)
        by_view[pm.b].append(pm)
    to_norm = _t(np.linalg.inv(world_from_normalised))
    out = []
    for ref in views:
        candidates: dict[int, tuple[float, int]] = {}
        for pm in by_view[ref]:
            other = pm.b if pm.a == ref else pm.a
            x_ref, x_src = _oriented(pm, ref)
            _, d_ref = camera_rays(_t(K[ref]), _t(c2w[ref]), _t(x_ref))
            _, d_src = camera_rays(_t(K[other]), _t(c2w[other]), _t(x_src))
            s = float(angular_score(d_ref, d_src, _t(pm.certainty)))
            candidates[other] = (s, len(pm.certainty))
        if not candidates:
            continue
        scores = {i: s for i, (s, _) in candidates.items()}
        counts = {i: h for i, (_, h) in candidates.items()}
        eps = config.angular_eps if config.use_angular_filter else -math.inf
        source, passed = choose_source(scores, counts, eps)
        pm = next(p for p in by_view[ref] if source in (p.a, p.b))
        x_ref, x_src = _oriented(pm, ref)
        out.append(
            _triangulate(
                ref, source, passed, scores[source], x_ref, x_src, pm, K, c2w, to_norm, config, candidates
            )
        )
    return out


def _triangulate(
    ref, src, passed, score, x_ref, x_src, pm, K, c2w, to_norm, config, candidates
) -> ViewPriors:
    Kr, Tr, Ks, Ts = _t(K[ref]), _t(c2w[ref]), _t(K[src]), _t(c2w[src])
    xr, xs = _t(x_ref), _t(x_src)
    tri = triangulate_midpoint(
        *camera_rays(Kr, Tr, xr), *camera_rays(Ks, Ts, xs), min_angle_rad=math.radians(config.min_angle_deg)
    )
    uv_r, z_r = project(Kr, Tr, tri.points)
    uv_s, z_s = project(Ks, Ts, tri.points)
    reproj = torch.maximum((uv_r - xr).norm(dim=-1), (uv_s - xs).norm(dim=-1))
    inside = transform_points(to_norm, tri.points).abs().amax(-1) <= config.scene_bound
    a = torch.nn.functional.normalize(Tr[:3, 3] - tri.points, dim=-1)
    b = torch.nn.functional.normalize(Ts[:3, 3] - tri.points, dim=-1)
    angle = torch.rad2deg(torch.acos((a * b).sum(-1).clamp(-1, 1)))
    ok = tri.valid & (reproj <= config.max_reprojection_px) & inside & (z_r > 0) & (z_s > 0)
    ok &= angle >= config.min_angle_deg
    k = ok.numpy()
    f32 = np.float32
    return ViewPriors(
        view=ref,
        source=src,
        passed=passed,
        score=score,
        pixel=x_ref[k].astype(f32),
        pixel_src=x_src[k].astype(f32),
        depth=z_r.numpy()[k].astype(f32),
        depth_src=z_s.numpy()[k].astype(f32),
        certainty=pm.certainty[k],
        weight=pm.weight[k],
        angle_deg=angle.numpy()[k].astype(f32),
        candidates=candidates,
    )


def expected_depth_error(
    priors: ViewPriors, K: np.ndarray, c2w: np.ndarray, pixel_noise: float
) -> np.ndarray:
    """``(N,)`` each prior's expected relative depth error from ``pixel_noise`` px in its source pixel
    (:func:`sparis.geometry.triangulation.relative_depth_error` at its angle; K ``(V, 3, 3)``, c2w
    ``(V, 4, 4)`` of all views)."""
    X = _t(view_points_world(priors, K, c2w))
    dist_ref = (X - _t(c2w[priors.view, :3, 3])).norm(dim=-1)
    dist_src = (X - _t(c2w[priors.source, :3, 3])).norm(dim=-1)
    focal = math.sqrt(K[priors.source, 0, 0] * K[priors.source, 1, 1])
    angle = torch.deg2rad(_t(priors.angle_deg))
    return relative_depth_error(angle, dist_ref, dist_src, focal, pixel_noise).numpy()


def weigh_by_depth_error(
    priors: list[ViewPriors], K: np.ndarray, c2w: np.ndarray, config: PriorConfig
) -> tuple[list[ViewPriors], int]:
    """The priors with their expected depth error applied, and how many were dropped: those above
    ``config.max_depth_error`` go, the rest's certainty is scaled by ``config.depth_error_scale``.

    A pixel of match noise at a few degrees is several per cent of the depth: on the TUM cabinet the
    priors under 4 degrees (half of them, the far room) lay a median 15-21 cm off."""
    if config.max_depth_error is None and config.depth_error_scale is None:
        return priors, 0
    out, dropped = [], 0
    for p in priors:
        if not len(p.depth):
            out.append(p)
            continue
        err = expected_depth_error(p, K, c2w, config.pixel_noise_px)
        if config.depth_error_scale is not None:
            scale = np.minimum(1.0, (config.depth_error_scale / np.maximum(err, 1e-12)) ** 2)
            p = replace(p, certainty=(p.certainty * scale).astype(np.float32))
        if config.max_depth_error is not None:
            keep = err <= config.max_depth_error
            dropped += int((~keep).sum())
            p = p.subset(keep)
        out.append(p)
    return out, dropped


def view_points_world(priors: ViewPriors, K: np.ndarray, c2w: np.ndarray) -> np.ndarray:
    """``(N, 3)`` world points of a view's priors (pixel lifted by its z-depth), metres."""
    return pixel_points_world(priors.view, priors.pixel, priors.depth, K, c2w)


def pixel_points_world(
    view: int, pixel: np.ndarray, depth: np.ndarray, K: np.ndarray, c2w: np.ndarray
) -> np.ndarray:
    """``(N, 3)`` world points (metres) of ``view``'s pixels ``(N, 2)`` lifted by their z-depths ``(N,)``;
    K ``(V, 3, 3)``, c2w ``(V, 4, 4)`` of all views."""
    return backproject(_t(K[view]), _t(c2w[view]), _t(pixel), _t(depth)).numpy()
