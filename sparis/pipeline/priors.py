"""Stages ``matches`` and ``priors``: match view pairs, then build the per-view priors of every kind
(triangulated depths, stereo depths, estimated normals, plane depths); ``sparis.priors.codec`` stores
them."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch

from sparis.data.bundle import Bundle
from sparis.geometry.camera import backproject
from sparis.geometry.photo_align import photometric_align, smooth_depth, textured_patches
from sparis.geometry.pose_refine import Tracks, refine_poses
from sparis.metrics.depth import sample_accuracy
from sparis.priors.build import (
    PriorConfig,
    ViewPriors,
    build_view_priors,
    match_gate_px,
    match_pairs,
    pixel_points_world,
    select_pairs,
    verify_matches,
    view_points_world,
    weigh_by_depth_error,
)
from sparis.priors.codec import KINDS, PriorSet, read_matches, read_priors, write_matches, write_priors
from sparis.priors.export import write_points_ply
from sparis.priors.floor_surface import FloorSurface
from sparis.priors.geonormals import scene_directions, scene_geometry_normals
from sparis.priors.matching import make_matcher
from sparis.priors.multiview import multiview_priors, triangulate_tracks
from sparis.priors.mvs import StereoPriors, full_pixels, stereo_depths
from sparis.priors.normals import OnnxNormalEstimator
from sparis.priors.planes import PlaneConfig, PlanePriors, view_plane_priors
from sparis.priors.scene_planes import add_scene_planes
from sparis.priors.tracks import star_tracks


def run_matches(
    bundle: Bundle, config: PriorConfig, progress: Callable[[int, int], None] | None = None
) -> None:
    """Stage ``matches``: match the selected views' pairs and store them (``sparis.priors.codec``)."""
    sampling = bundle.sampling()
    pairs = select_pairs(sampling.selected.tolist(), sampling.overlap, config)
    matcher = make_matcher(config.matcher)
    start = time.perf_counter()
    gate = match_gate_px(config, bundle.image_size[0])
    result = match_pairs(bundle.image, pairs, bundle.K, bundle.c2w, matcher, config, progress, gate)
    seconds = round(time.perf_counter() - start, 3)
    info = {"backend": config.matcher.backend, "config": asdict(config), "seconds": seconds, "gate_px": gate}
    write_matches(bundle, result, info)


def run_poses(bundle: Bundle, config: PriorConfig) -> dict[str, Any]:
    """Stage ``poses``: the selected views' poses refined from their matches (``config.poses``; None:
    the input's kept), stored for every later stage (:attr:`Bundle.c2w`)."""
    if config.photometric is not None and (config.poses is None or config.stereo is None):
        # configtree.apply refuses such a job; a PriorConfig built by hand gets the same word here
        raise ValueError("priors.photometric needs priors.poses and priors.stereo")
    c2w = bundle.input_c2w
    if config.poses is None:
        bundle.write_poses(c2w, {"refined": False, "config": None})
        return {"refined": False}
    start = time.perf_counter()
    views = bundle.sampling().selected.tolist()
    K = bundle.K
    pc = config.poses
    tracks = star_tracks(
        read_matches(bundle), views, K, c2w, pc.max_tracks, config.min_angle_deg, pc.min_views
    )
    refined, info = refine_poses(torch.as_tensor(K[views]), torch.as_tensor(c2w[views]), tracks, config.poses)
    out = c2w.copy()
    out[views] = refined.numpy()
    if config.photometric is not None:
        out[views], info["photometric"] = _align_photometric(bundle, views, out, tracks, config)
    info = {"refined": True, **info, "seconds": round(time.perf_counter() - start, 3), "config": asdict(pc)}
    bundle.write_poses(out, info)
    return info


def _align_photometric(
    bundle: Bundle, views: list[int], c2w: np.ndarray, tracks: Tracks, config: PriorConfig
) -> tuple[np.ndarray, dict[str, Any]]:
    """The views' poses ``c2w`` (every bundle view's) aligned photometrically at their stereo depths
    (``config.photometric``; sparis.geometry.photo_align), and its statistics."""
    assert config.stereo is not None and config.photometric is not None
    K = bundle.K
    images = {v: bundle.image(v).astype(np.float32) / 255.0 for v in views}
    world = backproject(
        torch.as_tensor(K[views])[tracks.centre],
        torch.as_tensor(c2w[views])[tracks.centre],
        tracks.pixel.double()[:, None],
        tracks.depth.double()[:, None],
    )[:, 0].numpy()
    centre = tracks.centre.numpy()
    seen = {v: (world[centre == i], tracks.depth.numpy()[centre == i]) for i, v in enumerate(views)}
    maps = stereo_depths(images, K, c2w, seen, config.stereo)
    index = {v: i for i, v in enumerate(views)}
    grey = [cv2.cvtColor(images[v], cv2.COLOR_RGB2GRAY) for v in views]
    pixels, depths = [], []
    pc = config.photometric
    for v in views:
        reach = (pc.window - 1) / 2 * max(1.0, *pc.blur) / maps[v].scale  # a patch's half-side there
        ys, xs = np.nonzero(smooth_depth(maps[v].depth, math.ceil(reach), pc.max_depth_step))
        pixels.append(full_pixels(np.stack([xs, ys], 1).astype(np.float64), maps[v].scale))
        depths.append(maps[v].depth[ys, xs].astype(np.float64))
    sources = [[index[s] for s in maps[v].sources] for v in views]
    patches = textured_patches(grey, pixels, depths, sources, config.photometric)
    aligned, info = photometric_align(
        torch.as_tensor(np.stack(grey)),
        torch.as_tensor(K[views]),
        torch.as_tensor(c2w[views]),
        patches,
        config.photometric,
    )
    return aligned.numpy(), info


def run_priors(bundle: Bundle, config: PriorConfig, normal_model: Path | None = None) -> dict[str, Any]:
    """Stage ``priors``: source views, triangulated depth priors and statistics (vs GT depth if present);
    normal priors from ``normal_model`` (ONNX) for the selected views when given; plane priors where
    ``config.planes`` asks for them, on the input's or the estimated normal maps, else on normal maps
    fitted to colour regions and priors (``config.geometry_normals``, normal source "geometry");
    plane-sweep stereo depths where ``config.stereo`` asks for them (``sparis.priors.mvs``)."""
    views = bundle.sampling().selected.tolist()
    start = time.perf_counter()
    K, c2w = bundle.K, bundle.c2w
    matches = verify_matches(read_matches(bundle), K, c2w, config)
    priors = build_view_priors(views, matches, K, c2w, bundle.world_from_normalised, config)
    multiview: dict[str, int] = {}
    if config.multiview is not None:
        mv = config.multiview
        tracks = star_tracks(matches, views, K, c2w, 1 << 30, config.min_angle_deg, mv.min_views)
        points = triangulate_tracks(tracks, views, K, c2w, mv)
        priors, multiview = multiview_priors(priors, points, K, c2w, mv)
        multiview["tracks"] = len(points.centre)
    priors, uncertain = weigh_by_depth_error(priors, K, c2w, config)
    images = {v: bundle.image(v).astype(np.float32) / np.float32(255.0) for v in views}
    stereo: dict[int, StereoPriors] = {}
    if config.stereo is not None:
        seen = {p.view: (view_points_world(p, K, c2w), p.depth) for p in priors}
        depth_maps = stereo_depths(images, K, c2w, seen, config.stereo)
        stereo = {v: StereoPriors.from_map(m) for v, m in depth_maps.items()}
    estimated: dict[int, np.ndarray] = {}
    if normal_model is not None:
        estimator = OnnxNormalEstimator(normal_model)
        estimated = {v: estimator.estimate(bundle.image(v)).astype(np.float16) for v in views}
    normal_source = "onnx" if estimated else ("input" if bundle.has_extra("normals") else "none")
    planes: dict[int, PlanePriors] = {}
    scene_planes: dict[str, Any] = {"planes": [], "floor": None, "floor_surface": None}
    stride = config.stereo.plane_stride if config.stereo is not None else 0
    fitted = with_stereo(priors, stereo, stride) if stride else priors
    if config.planes and normal_source == "none" and config.geometry_normals:
        normal_source = "geometry"
        geo = config.geometry_normals
        own = {p.view: (p.pixel, p.depth) for p in fitted}
        directions = scene_directions(images, K, c2w, own, config.planes, geo)
        maps = scene_geometry_normals(images, K, c2w, own, config.planes, geo, directions)
        by_colour = (geo.max_colour or config.planes.max_colour) if geo.propagate_by_colour else None
        plane_config = replace(config.planes, max_free_fraction=geo.max_free_fraction)
        planes = view_plane_priors(fitted, maps, images, K, c2w, plane_config, by_colour) if maps else {}
        if geo.scene_planes is not None:
            shape = next(iter(images.values())).shape[:2]
            planes, found, floor, surface = add_scene_planes(
                planes, fitted, K, c2w, directions, shape, plane_config, geo.scene_planes, images
            )
            scene_planes = _scene_plane_summary(found, floor, surface)
    elif config.planes:
        planes = bundle_plane_priors(bundle, fitted, views, estimated, config.planes)
    if fitted is not priors:
        own_count = {p.view: len(p.depth) for p in priors}
        planes = {v: pl.off_plane_below(own_count.get(v, 0)) for v, pl in planes.items()}
    seconds = time.perf_counter() - start
    stats, pooled = _view_stats(bundle, priors, planes)
    summary = _prior_summary(stats, pooled)
    summary["normal_source"] = normal_source
    summary["multiview"] = multiview
    summary["uncertain_dropped"] = uncertain
    summary["plane_prior_pixels"] = int(sum(len(p.depth) for p in planes.values()))
    summary["stereo"] = _stereo_summary(bundle, stereo)
    summary["scene_planes"] = scene_planes
    prior_set = PriorSet({p.view: p for p in priors}, planes, estimated, stereo=stereo)
    info = {"config": asdict(config), "seconds": round(seconds, 3), "view_stats": stats, "summary": summary}
    write_priors(bundle, prior_set, info)
    return summary


def _scene_plane_summary(
    found: np.ndarray, floor: np.ndarray | None, surface: FloorSurface | None
) -> dict[str, Any]:
    """The scene planes ``(P, 5)`` rows ``(n, d, inliers)``, the floor ``(4,)`` ``(n, d)`` (n up,
    world frame, metres) and its height field as JSON: what a benchmark holds against a GT floor."""
    rows = [[*np.round(r[:4], 6).tolist(), int(r[4])] for r in found]
    return {
        "planes": rows,
        "floor": None if floor is None else np.round(floor, 6).tolist(),
        "floor_surface": None if surface is None else surface.to_json(),
    }


def with_stereo(priors: list[ViewPriors], stereo: dict[int, StereoPriors], stride: int) -> list[ViewPriors]:
    """Each view's priors with every ``stride``-th of its stereo depths appended (pixel, depth and
    certainty; the source-side arrays padded), for the plane fits: the appended rows come after the
    view's own, so off-plane indices below its own count still name triangulated priors."""
    out = []
    for p in priors:
        st = stereo.get(p.view)
        if st is None or not len(st.depth):
            out.append(p)
            continue
        pixel, depth, cert = st.pixel[::stride], st.depth[::stride], st.certainty[::stride]
        pad = np.zeros(len(depth), np.float32)
        out.append(
            replace(
                p,
                pixel=np.concatenate([p.pixel, pixel]),
                pixel_src=np.concatenate([p.pixel_src, pixel]),
                depth=np.concatenate([p.depth, depth]),
                depth_src=np.concatenate([p.depth_src, depth]),
                certainty=np.concatenate([p.certainty, cert]),
                weight=np.concatenate([p.weight, pad + 1]),
                angle_deg=np.concatenate([p.angle_deg, pad]),
            )
        )
    return out


def bundle_plane_priors(
    bundle: Bundle,
    priors: list[ViewPriors],
    views: list[int],
    estimated: dict[int, np.ndarray],
    config: PlaneConfig,
) -> dict[int, PlanePriors]:
    """Plane priors of the views with a normal map: the input's, else the estimated ones."""
    if bundle.has_extra("normals"):
        maps = {v: bundle.extra("normals", v) for v in views}
    else:
        maps = {v: n.astype(np.float32) for v, n in estimated.items()}
    if not maps:
        return {}
    images = {v: bundle.image(v).astype(np.float32) / np.float32(255.0) for v in views if v in maps}
    return view_plane_priors(priors, maps, images, bundle.K, bundle.c2w, config)  # type: ignore[arg-type]


def _view_stats(
    bundle: Bundle, priors: list[ViewPriors], planes: dict[int, PlanePriors]
) -> tuple[list[dict[str, Any]], dict[str, Any] | None]:
    """One row per view, and the pooled accuracy against GT depth (None without GT depth)."""
    depth = bundle.extra("depth")
    stats: list[dict[str, Any]] = []
    for p in priors:
        stats.append(
            {
                "view": p.view,
                "source": p.source,
                "angular_filter_passed": p.passed,
                "score": round(p.score, 6),
                "prior_pixels": len(p.depth),
                "plane_pixels": len(planes[p.view].depth) if p.view in planes else 0,
                "median_angle_deg": round(float(np.median(p.angle_deg)), 3) if len(p.depth) else None,
                "candidates": {
                    str(k): {"score": round(s, 6), "matches": h} for k, (s, h) in p.candidates.items()
                },
            }
        )
    if depth is None:
        return stats, None
    per_view, pooled = sample_accuracy(
        {p.view: (p.pixel, p.depth) for p in priors if len(p.depth)}, {p.view: depth[p.view] for p in priors}
    )
    for row in stats:
        if row["view"] in per_view:
            row["gt"] = per_view[row["view"]]
    return stats, pooled


def _stereo_summary(bundle: Bundle, stereo: dict[int, StereoPriors]) -> dict[str, Any]:
    """Stereo priors: how many (all, and the fewest of a view) and, with GT depth, how accurate."""
    counts = [len(s.depth) for s in stereo.values()]
    out: dict[str, Any] = {"pixels": int(sum(counts)), "min_view_pixels": int(min(counts)) if counts else 0}
    depth = bundle.extra("depth")
    if depth is not None and stereo:
        _, pooled = sample_accuracy(
            {v: (s.pixel, s.depth) for v, s in stereo.items()}, {v: depth[v] for v in stereo}
        )
        out["gt"] = pooled
    return out


def _prior_summary(stats: list[dict[str, Any]], pooled: dict[str, Any] | None) -> dict[str, Any]:
    pixels = [s["prior_pixels"] for s in stats]
    out: dict[str, Any] = {
        "views": len(stats),
        "min_prior_pixels": int(min(pixels)) if pixels else 0,
        "median_prior_pixels": float(np.median(pixels)) if pixels else 0.0,
        "angular_filter_fallbacks": sum(1 for s in stats if not s["angular_filter_passed"]),
    }
    if pooled is not None and pooled["count"]:
        out["gt"] = pooled
        out["gt_rel_error_median"] = pooled["median_rel"]
        out["gt_rel_error_p90"] = pooled["p90_rel"]
        per_view = [s["gt"] for s in stats if s.get("gt", {}).get("count")]
        out["gt_rel_error_median_worst_view"] = max(g["median_rel"] for g in per_view)
        out["gt_rel_error_p90_worst_view"] = max(g["p90_rel"] for g in per_view)
    return out


def export_prior_points(bundle: Bundle, path: Path) -> Path:
    """Write every prior of a bundle as a PLY of world points (metres) with certainty, weight, view and
    ``kind`` (the index into ``sparis.priors.codec.KINDS``: 0 triangulated, 1 plane, 2 stereo)."""
    prior_set = read_priors(bundle)
    K, c2w = bundle.K, bundle.c2w
    rows: list[tuple[int, int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    for p in prior_set.triangulated.values():
        rows.append((KINDS.index("triangulated"), p.view, p.pixel, p.depth, p.certainty, p.weight))
    for v, pl in prior_set.plane.items():
        rows.append((KINDS.index("plane"), v, pl.pixel, pl.depth, pl.certainty, np.ones_like(pl.certainty)))
    for v, st in prior_set.stereo.items():
        rows.append((KINDS.index("stereo"), v, st.pixel, st.depth, st.certainty, np.ones_like(st.certainty)))
    points, colours = [], []
    for _, view, pixel, depth, _, _ in rows:
        points.append(pixel_points_world(view, pixel, depth, K, c2w))
        img = bundle.image(view)
        cols = np.clip(np.round(pixel[:, 0]).astype(int), 0, img.shape[1] - 1)
        r = np.clip(np.round(pixel[:, 1]).astype(int), 0, img.shape[0] - 1)
        colours.append(img[r, cols])

    def cat(parts: list[np.ndarray], empty: tuple[int, ...], dtype: type = np.float32) -> np.ndarray:
        return np.concatenate(parts) if parts else np.zeros(empty, dtype)

    return write_points_ply(
        path,
        cat(points, (0, 3)),
        cat([r[4] for r in rows], (0,)),
        cat([r[5] for r in rows], (0,)),
        cat([np.full(len(r[3]), r[1]) for r in rows], (0,)),
        cat(colours, (0, 3), np.uint8),
        cat([np.full(len(r[3]), r[0], np.uint8) for r in rows], (0,), np.uint8),
    )
