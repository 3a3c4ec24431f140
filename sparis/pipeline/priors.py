"""Stages ``matches`` and ``priors``: match view pairs, then build the per-view depth (and normal) priors."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from sparis.data.bundle import Bundle, read_array, read_attr, write_array
from sparis.priors.build import (
    PairMatches,
    PriorConfig,
    ViewPriors,
    build_view_priors,
    match_pairs,
    prior_errors,
    select_pairs,
    view_points_world,
)
from sparis.priors.export import write_points_ply
from sparis.priors.matching import make_matcher
from sparis.priors.normals import OnnxNormalEstimator


def run_matches(
    bundle: Bundle, config: PriorConfig, progress: Callable[[int, int], None] | None = None
) -> None:
    """Stage ``matches``: match the selected views' pairs and store them ragged (flat arrays + offsets)."""
    sampling = bundle.sampling()
    pairs = select_pairs(sampling.selected.tolist(), sampling.overlap, config)
    matcher = make_matcher(config.matcher)
    start = time.perf_counter()
    result = match_pairs(bundle.image, pairs, bundle.K, bundle.c2w, matcher, config, progress)
    seconds = time.perf_counter() - start
    with bundle.stage("matches", backend=config.matcher.backend) as g:
        counts = np.array([len(p.certainty) for p in result], dtype=np.int64)
        write_array(g, "pairs", np.array([(p.a, p.b) for p in result], dtype=np.int32).reshape(-1, 2))
        write_array(g, "offsets", np.concatenate([[0], np.cumsum(counts)]).astype(np.int64))
        write_array(g, "xy_a", _cat([p.xy_a for p in result], (0, 2)))
        write_array(g, "xy_b", _cat([p.xy_b for p in result], (0, 2)))
        write_array(g, "certainty", _cat([p.certainty for p in result], (0,)))
        write_array(g, "weight", _cat([p.weight for p in result], (0,)))
        g.attrs.update(
            {
                "config": asdict(config),
                "seconds": round(seconds, 3),
                "pair_stats": [
                    {"pair": [p.a, p.b], "raw": p.raw, "inliers": len(p.certainty)} for p in result
                ],
            }
        )


def _cat(arrays: list[np.ndarray], empty_shape: tuple[int, ...]) -> np.ndarray:
    return np.concatenate(arrays).astype(np.float32) if arrays else np.zeros(empty_shape, np.float32)


def read_matches(bundle: Bundle) -> list[PairMatches]:
    g = bundle.require("matches")
    pairs, offsets = read_array(g, "pairs"), read_array(g, "offsets")
    xy_a, xy_b = read_array(g, "xy_a"), read_array(g, "xy_b")
    cert, weight = read_array(g, "certainty"), read_array(g, "weight")
    raw = [s["raw"] for s in read_attr(g, "pair_stats")]
    out = []
    for n, (a, b) in enumerate(pairs):
        s = slice(offsets[n], offsets[n + 1])
        out.append(PairMatches(int(a), int(b), xy_a[s], xy_b[s], cert[s], weight[s], int(raw[n])))
    return out


def run_priors(bundle: Bundle, config: PriorConfig, normal_model: Path | None = None) -> dict[str, Any]:
    """Stage ``priors``: source views, triangulated depth priors and statistics (vs GT depth if present);
    normal priors from ``normal_model`` (ONNX) for the selected views when given."""
    views = bundle.sampling().selected.tolist()
    start = time.perf_counter()
    priors = build_view_priors(
        views, read_matches(bundle), bundle.K, bundle.c2w, bundle.world_from_normalised, config
    )
    seconds = time.perf_counter() - start
    depth = bundle.extra("depth")
    stats = []
    pooled: list[np.ndarray] = []
    for p in priors:
        row: dict[str, Any] = {
            "view": p.view,
            "source": p.source,
            "angular_filter_passed": p.passed,
            "score": round(p.score, 6),
            "prior_pixels": len(p.depth),
            "median_angle_deg": round(float(np.median(p.angle_deg)), 3) if len(p.depth) else None,
            "candidates": {
                str(k): {"score": round(s, 6), "matches": h} for k, (s, h) in p.candidates.items()
            },
        }
        if depth is not None and len(p.depth):
            err = prior_errors(p, depth[p.view])
            err = err[np.isfinite(err)]
            pooled.append(err)
            row["gt_rel_error_median"] = float(np.median(err)) if len(err) else None
            row["gt_rel_error_p90"] = float(np.quantile(err, 0.9)) if len(err) else None
        stats.append(row)
    with bundle.stage("priors") as g:
        counts = np.array([len(p.depth) for p in priors], dtype=np.int64)
        write_array(g, "views", np.array([p.view for p in priors], dtype=np.int64))
        write_array(g, "source", np.array([p.source for p in priors], dtype=np.int64))
        write_array(g, "offsets", np.concatenate([[0], np.cumsum(counts)]).astype(np.int64))
        for name, shape in (
            ("pixel", (0, 2)),
            ("pixel_src", (0, 2)),
            ("depth", (0,)),
            ("depth_src", (0,)),
            ("certainty", (0,)),
            ("weight", (0,)),
            ("angle_deg", (0,)),
        ):
            write_array(g, name, _cat([getattr(p, name) for p in priors], shape))
        summary = _prior_summary(stats, np.concatenate(pooled) if pooled else None)
        if normal_model is not None:
            estimator = OnnxNormalEstimator(normal_model)
            normals = np.stack([estimator.estimate(bundle.image(v)) for v in views])
            write_array(g, "normals", normals.astype(np.float16), per_view=True)
            g.attrs["normal_views"] = views
        normal_source = (
            "onnx" if normal_model is not None else ("input" if bundle.has_extra("normals") else "none")
        )
        summary["normal_source"] = normal_source
        g.attrs.update(
            {"config": asdict(config), "seconds": round(seconds, 3), "view_stats": stats, "summary": summary}
        )
    return summary


def _prior_summary(stats: list[dict[str, Any]], errors: np.ndarray | None) -> dict[str, Any]:
    pixels = [s["prior_pixels"] for s in stats]
    out: dict[str, Any] = {
        "views": len(stats),
        "min_prior_pixels": int(min(pixels)) if pixels else 0,
        "median_prior_pixels": float(np.median(pixels)) if pixels else 0.0,
        "angular_filter_fallbacks": sum(1 for s in stats if not s["angular_filter_passed"]),
    }
    if errors is not None and len(errors):
        out["gt_rel_error_median"] = float(np.median(errors))
        out["gt_rel_error_p90"] = float(np.quantile(errors, 0.9))
        per_view = [s for s in stats if s.get("gt_rel_error_median") is not None]
        out["gt_rel_error_median_worst_view"] = float(max(s["gt_rel_error_median"] for s in per_view))
        out["gt_rel_error_p90_worst_view"] = float(max(s["gt_rel_error_p90"] for s in per_view))
    return out


def read_priors(bundle: Bundle) -> list[ViewPriors]:
    """The per-view priors stored by :func:`run_priors` (candidates are not kept)."""
    g = bundle.require("priors")
    names = ("pixel", "pixel_src", "depth", "depth_src", "certainty", "weight", "angle_deg")
    arrays = {name: read_array(g, name) for name in names}
    offsets = read_array(g, "offsets")
    stats = read_attr(g, "view_stats")
    out = []
    for n, (view, source) in enumerate(zip(read_array(g, "views"), read_array(g, "source"), strict=True)):
        s = slice(offsets[n], offsets[n + 1])
        part = {k: v[s] for k, v in arrays.items()}
        out.append(
            ViewPriors(
                view=int(view),
                source=int(source),
                passed=bool(stats[n]["angular_filter_passed"]),
                score=float(stats[n]["score"]),
                pixel=part["pixel"],
                pixel_src=part["pixel_src"],
                depth=part["depth"],
                depth_src=part["depth_src"],
                certainty=part["certainty"],
                weight=part["weight"],
                angle_deg=part["angle_deg"],
            )
        )
    return out


def export_prior_points(bundle: Bundle, path: Path) -> Path:
    """Write the priors of a bundle as a PLY of world points (metres) with certainty and weight."""
    priors = read_priors(bundle)
    K, c2w = bundle.K, bundle.c2w
    points = [view_points_world(p, K, c2w) for p in priors]
    colours = []
    for p in priors:
        img = bundle.image(p.view)
        cols = np.clip(np.round(p.pixel[:, 0]).astype(int), 0, img.shape[1] - 1)
        rows = np.clip(np.round(p.pixel[:, 1]).astype(int), 0, img.shape[0] - 1)
        colours.append(img[rows, cols])
    return write_points_ply(
        path,
        np.concatenate(points) if points else np.zeros((0, 3)),
        np.concatenate([p.certainty for p in priors]) if priors else np.zeros(0),
        np.concatenate([p.weight for p in priors]) if priors else np.zeros(0),
        np.concatenate([np.full(len(p.depth), p.view) for p in priors]) if priors else np.zeros(0),
        np.concatenate(colours) if colours else np.zeros((0, 3), np.uint8),
    )
