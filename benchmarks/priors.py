"""Benchmark: matching and prior building.

- Default: the exact toy rooms (20 views at 624 x 468): every view gets a source and >= 500 prior
  pixels; relative depth error vs GT median <= 1%, p90 <= 3%; matching + priors under 60 s (median).
- ``--captured``: the scenes as users capture them (realistic toy rooms 7, 8, 9 and the TUM cabinet,
  20 views each), through the job's own stages (input, sampling, matches, priors with the default
  options); each view's priors against its true depth (the toys' exact depth, the cabinet's sensor):
  median and p90 error (metres, relative), within 5 cm and within 5 %; targets of issue #22: median
  under 2 cm, >= 85 % within 5 cm, >= 500 priors per view; the triangulated priors' accuracy split by
  their triangulation angle (``accuracy_by_angle_deg``) and by their depth (``accuracy_by_depth_m``: at a
  given angle the error grows with depth, so a room's far walls hold the 5 cm target back); and each
  kind's points against the GT mesh (``surface_accuracy``: distance to the GT surface, the issue's
  measure, at most 20,000 points a kind; ``surface_targets_met`` for the triangulated ones); and the
  depth priors of all kinds each view gets (``all_kinds`` per view, ``all_kinds_targets_met``: every
  kind meets the accuracy targets and each view has 500 of them together); and the floor the priors
  stage found against the GT mesh's floor (``floor``, benchmarks.floor: its angle, the GT floor's
  height over it, by distance from the cameras; ``floor.sensor``: whether the depth maps the GT was
  fused from read one floor spot lower from farther away, benchmarks.floor ``sensor_depth_bias``).
  ``--captured --windows``: the cabinet's two halves of
  19 views (benchmarks.reconstruct ``--windows``) instead. ``--slam-poses SEED``: the cabinet's rows only,
  its input poses moved as a SLAM system's are (the realistic toys' 1 cm and 0.5 degree RMS, drawn with
  SEED; benchmarks.scenes ``cabinet_scene``), the motion capture's kept for the pose errors.
  ``--cabinet-width PIXELS``: the cabinet's rows only, its images scaled to that width (540: the held-out
  captures'), its sensor depth read at the scaled pixels. ``--config JSON``: method config fields over
  the defaults (a priors variant side by side in minutes, without training).

Usage: ``python -m benchmarks.priors [--seeds 7 8 9] [--runs 3] [--matcher xfeat] [--xfeat-matcher guided]``
or ``python -m benchmarks.priors --captured [--only cabinet | --windows] [--slam-poses SEED]
[--cabinet-width 540] [--config '{"priors.geometry_normals.world_up_deg": null}']``. Prints one JSON document.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.common import machine, toy_bundle
from sparis.pipeline.priors import run_matches, run_poses, run_priors
from sparis.priors.build import PriorConfig
from sparis.priors.codec import match_info, prior_info
from sparis.priors.matching import MatcherConfig

CAPTURED = [("realistic", 7), ("realistic", 8), ("realistic", 9), ("cabinet", 0)]
CAPTURED_TARGETS = {"median_m": 0.02, "within_5cm": 0.85, "min_prior_pixels": 500}
#: triangulation angles (degrees) the triangulated priors' accuracy is split by: a pixel of match
#: noise is a depth error of about 1 / (focal x sin(angle))
ANGLE_EDGES = (0.0, 2.0, 4.0, 8.0, 15.0, 180.0)
#: depths (metres, the prior's own) the triangulated priors' accuracy is split by
DEPTH_EDGES = (0.0, 1.5, 3.0, 4.5, 100.0)
#: at most this many points of each prior kind are measured against the GT mesh (a seeded draw)
SURFACE_SAMPLES = 20000


def surface_accuracy(points: np.ndarray, mesh, samples: int = SURFACE_SAMPLES) -> dict:
    """How far prior points ``(N, 3)`` (world frame, metres) lie from the GT mesh's surface: the issue's
    "distance to GT". A depth error along a ray that grazes a floor is several times that distance,
    so this is the gentler of the two measures; both are reported."""
    from sparis.metrics.mesh import surface_distance

    if len(points) > samples:
        points = points[np.random.default_rng(0).choice(len(points), samples, replace=False)]
    if not len(points):
        return {"count": 0, "median_m": None, "p90_m": None, "within_5cm": None}
    d = surface_distance(points, mesh)
    return {
        "count": len(d),
        "median_m": round(float(np.median(d)), 4),
        "p90_m": round(float(np.percentile(d, 90)), 4),
        "within_5cm": round(float((d < 0.05).mean()), 4),
    }


def captured_row(
    kind: str,
    seed: int,
    views: int,
    folder: Path,
    window: tuple[int, int] | None = None,
    slam_seed: int | None = None,
    width: int | None = None,
    config: dict | None = None,
) -> dict:
    """One captured scene through the job's stages up to the priors; their accuracy per view (the
    cabinet: only frames ``window`` (first, stop) when given, its poses moved as SLAM's with
    ``slam_seed``, its images scaled to ``width`` pixels across); ``config``: method config fields
    (dotted names) over the defaults."""
    import trimesh

    from benchmarks.scenes import cabinet_scene, pose_errors, toy_scene, true_depth
    from sparis.data.bundle import Bundle
    from sparis.metrics.depth import accuracy_by, sample_accuracy
    from sparis.pipeline.options import parse_options
    from sparis.pipeline.run import configs
    from sparis.pipeline.stages import NAMES, STAGES, StageContext
    from sparis.priors.build import pixel_points_world
    from sparis.priors.codec import read_priors

    if kind == "cabinet":
        scene = cabinet_scene(folder / "data", views=views, window=window, slam_seed=slam_seed, width=width)
    else:
        scene = toy_scene(folder / "data", seed, views, realistic=True)
    options = {"views": scene.views} if scene.views else {}
    sampling, priors, recon = configs(parse_options({**options, **({"config": config} if config else {})}))
    bundle = Bundle.create(folder / "scene.zarr", stages=NAMES)
    ctx = StageContext(bundle, scene.dataset, None, sampling, priors, recon)
    seconds = {}
    for stage in STAGES[: NAMES.index("priors") + 1]:
        start = time.perf_counter()
        stage.run(ctx)
        seconds[stage.name] = round(time.perf_counter() - start, 2)
    truth = true_depth(scene)
    names = bundle.names
    stored = read_priors(bundle)
    views_priors = stored.triangulated
    samples = {v: (p.pixel, p.depth) for v, p in views_priors.items()}
    view_truth = {v: truth[names[v]] for v in views_priors if names[v] in truth}
    per_view, pooled = sample_accuracy(samples, view_truth)
    angles = {v: p.angle_deg for v, p in views_priors.items()}
    by_angle = accuracy_by(samples, view_truth, angles, ANGLE_EDGES)
    by_depth = accuracy_by(samples, view_truth, {v: z for v, (_, z) in samples.items()}, DEPTH_EDGES)
    # plane priors (from normal maps fitted to the priors where the input has none): one per grid cell
    _, plane_pooled = sample_accuracy(
        {v: (p.pixel, p.depth) for v, p in stored.plane.items()},
        {v: truth[names[v]] for v in stored.plane if names[v] in truth},
    )
    # stereo priors (dense plane-sweep depths at the working resolution, sparis.priors.mvs)
    stereo_view, stereo_pooled = sample_accuracy(
        {v: (p.pixel, p.depth) for v, p in stored.stereo.items()},
        {v: truth[names[v]] for v in stored.stereo if names[v] in truth},
    )
    gt_mesh = trimesh.load(scene.gt_mesh, force="mesh", process=False)
    surface = {}
    for kind, store in (("triangulated", views_priors), ("plane", stored.plane), ("stereo", stored.stereo)):
        # the GT mesh ends at the GT's depth range (the cabinet's where its sensor did): nothing to meet
        near = {v: p.depth <= scene.far for v, p in store.items()}
        pts = [
            pixel_points_world(v, p.pixel[near[v]], p.depth[near[v]], bundle.K, bundle.c2w)
            for v, p in store.items()
        ]
        surface[kind] = surface_accuracy(np.concatenate(pts) if pts else np.zeros((0, 3)), gt_mesh)
        surface[kind]["beyond_range"] = int(sum((~m).sum() for m in near.values()))
    plane_truth = {v: truth[names[v]] for v in stored.plane if names[v] in truth}
    floor = _floor(bundle, gt_mesh, scene.far, stored.plane, plane_truth)
    if floor is not None:  # the depth the GT was fused from, read at several depths: does it agree?
        from benchmarks.floor import sensor_depth_bias

        have = [i for i, n in enumerate(scene.names) if n in truth]
        maps = [truth[scene.names[i]] for i in have]
        floor["sensor"] = sensor_depth_bias(maps, scene.K[have], scene.c2w[have], np.asarray(floor["found"]))
    counts = [len(p.depth) for p in views_priors.values()]
    stereo_counts = [len(p.depth) for p in stored.stereo.values()]
    every_kind = depth_priors_per_view(stored)
    pose_error = pose_errors(bundle, scene)
    rows = [
        {
            "view": v,
            "name": names[v],
            "source": p.source,
            "priors": len(p.depth),
            "all_kinds": every_kind.get(v, 0),
            **per_view.get(v, {}),
            "stereo": stereo_view.get(v, {}),
        }
        for v, p in sorted(views_priors.items())
    ]
    return {
        "scene": scene.name,
        "seconds": seconds,
        "min_prior_pixels": min(counts) if counts else 0,
        "median_prior_pixels": float(statistics.median(counts)) if counts else 0.0,
        "accuracy": pooled,
        "accuracy_by_angle_deg": by_angle,
        "accuracy_by_depth_m": by_depth,
        "plane_accuracy": plane_pooled,
        "plane_views": len(stored.plane),
        "stereo_accuracy": stereo_pooled,
        "min_stereo_pixels": min(stereo_counts) if stereo_counts else 0,
        "median_stereo_pixels": float(statistics.median(stereo_counts)) if stereo_counts else 0.0,
        "stereo_density": _stereo_density(bundle, stereo_counts, priors.stereo),
        "stereo_targets_met": _meets_targets(stereo_pooled, stereo_counts),
        "surface_accuracy": surface,
        "surface_targets_met": _meets_targets(surface["triangulated"], counts),
        "min_all_kinds_per_view": min(every_kind.values(), default=0),
        "median_all_kinds_per_view": float(statistics.median(every_kind.values())) if every_kind else 0.0,
        "all_kinds_targets_met": all_kinds_met(surface, every_kind),
        "floor": floor,
        "poses": {**bundle.pose_info(), **pose_error},
        "targets_met": _meets_targets(pooled, counts),
        "views": rows,
    }


def _floor(bundle, gt_mesh, far: float, planes: dict, truth: dict[int, np.ndarray]) -> dict | None:
    """The priors stage's floor against the GT mesh's floor (benchmarks.floor), and the true depth over
    the depth of the plane priors on it (``planes``: view -> PlanePriors, ``truth``: view -> true depth
    map); None: no floor found."""
    from benchmarks.floor import ON_FLOOR_M, floor_report, gt_floor, ratio_by_depth, seen_by
    from sparis.metrics.depth import depth_at
    from sparis.priors.build import pixel_points_world
    from sparis.priors.floor_surface import FloorSurface

    scene_planes = prior_info(bundle)["summary"].get("scene_planes", {})
    found, fitted = scene_planes.get("floor"), scene_planes.get("floor_surface")
    if found is None:
        return None
    floor = np.asarray(found, float)
    surface = FloorSurface.from_json(fitted) if fitted else None
    points = gt_floor(gt_mesh, floor)
    views = bundle.sampling().selected
    distance = seen_by(points, bundle.K[views], bundle.c2w[views], bundle.image_size, far)
    prior, true = [np.zeros(0)], [np.zeros(0)]
    for v, pl in planes.items():
        if v in truth and len(pl.depth):
            world = pixel_points_world(v, pl.pixel, pl.depth, bundle.K, bundle.c2w)
            over = surface.residual(world) if surface else world @ floor[:3] - floor[3]
            on = np.abs(over) < ON_FLOOR_M
            prior.append(pl.depth[on].astype(float))
            true.append(depth_at(pl.pixel[on], truth[v]))
    ratio = ratio_by_depth(np.concatenate(prior), np.concatenate(true))
    report = floor_report(floor, points, distance, surface)
    return {"found": found, **report, "truth_over_floor_priors_by_depth_m": ratio}


def depth_priors_per_view(stored) -> dict[int, int]:
    """How many depth priors of every kind (triangulated, plane, stereo) each view's rays are trained
    on, by view: the depth supervision a view gets, wherever it comes from."""
    out: dict[int, int] = {}
    for store in (stored.triangulated, stored.plane, stored.stereo):
        for v, p in store.items():
            out[v] = out.get(v, 0) + len(p.depth)
    return out


def all_kinds_met(surface: dict[str, dict], every_kind: dict[int, int]) -> bool:
    """Issue #22's targets for the priors taken together: every kind that has points meets the median
    and the share within 5 cm against the GT mesh, and each view has at least the target's count of
    depth priors of all kinds (a view facing plain paint has few keypoints, but stereo and plane
    depths)."""
    kinds = [a for a in surface.values() if a["count"]]
    return bool(
        kinds
        and every_kind
        and all(
            a["median_m"] < CAPTURED_TARGETS["median_m"] and a["within_5cm"] >= CAPTURED_TARGETS["within_5cm"]
            for a in kinds
        )
        and min(every_kind.values()) >= CAPTURED_TARGETS["min_prior_pixels"]
    )


def _meets_targets(accuracy: dict, counts: list[int]) -> bool:
    """Issue #22's targets for priors: ``accuracy``'s median and share within 5 cm, ``counts`` per view."""
    return bool(
        accuracy["count"]
        and counts
        and accuracy["median_m"] < CAPTURED_TARGETS["median_m"]
        and accuracy["within_5cm"] >= CAPTURED_TARGETS["within_5cm"]
        and min(counts) >= CAPTURED_TARGETS["min_prior_pixels"]
    )


def _stereo_density(bundle, counts: list[int], config) -> float | None:
    """The fraction of the working-resolution pixels (sparis.priors.mvs) with a stereo depth."""
    if config is None or not counts:
        return None
    width, height = bundle.image_size
    scale = max(1, math.ceil(width / config.max_width))
    return round(sum(counts) / (len(counts) * (width // scale) * (height // scale)), 4)


def captured(
    only: str | None,
    views: int,
    windows: bool = False,
    slam_seed: int | None = None,
    width: int | None = None,
    config: dict | None = None,
) -> None:
    from benchmarks.reconstruct import WINDOW_VIEWS, WINDOWS

    if windows:  # (kind, seed, views, window, folder name)
        jobs = [("cabinet", 0, WINDOW_VIEWS, (a, b), f"cabinet-{a}-{b}") for a, b in WINDOWS]
    else:
        jobs = [(k, s, views, None, f"{k}-{s}") for k, s in CAPTURED if not only or only in (k, f"{k}-{s}")]
    if slam_seed is not None or width is not None:  # the cabinet's poses or size: the toys' have theirs
        jobs = [j for j in jobs if j[0] == "cabinet"]
    with tempfile.TemporaryDirectory() as tmp:
        rows = [
            captured_row(k, s, n, Path(tmp) / name, window, slam_seed, width, config)
            for k, s, n, window, name in jobs
        ]
    print(
        json.dumps(
            {
                "benchmark": "priors --captured",
                "config": {
                    "views": WINDOW_VIEWS if windows else views,
                    "windows": WINDOWS if windows else None,
                    "slam_poses": slam_seed,
                    "cabinet_width": width,
                    "options": config or "defaults (xfeat, angular filter)",
                },
                "targets": CAPTURED_TARGETS,
                "scenes": rows,
                "all_targets_met": all(r["targets_met"] for r in rows),
                "machine": machine(),
            },
            indent=1,
        )
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--captured", action="store_true", help="realistic toys and the cabinet")
    parser.add_argument("--only", help="with --captured: realistic, realistic-8, cabinet, ...")
    parser.add_argument(
        "--windows", action="store_true", help="with --captured: the cabinet's two halves (19 views each)"
    )
    parser.add_argument(
        "--slam-poses",
        type=int,
        default=None,
        metavar="SEED",
        help="with --captured: the cabinet only, its poses moved as SLAM's (1 cm, 0.5 deg RMS, this seed)",
    )
    parser.add_argument(
        "--cabinet-width",
        type=int,
        default=None,
        metavar="PIXELS",
        help="with --captured: the cabinet only, its images scaled to this width (540: the held-out size)",
    )
    parser.add_argument(
        "--config", default=None, help='with --captured: method config fields as JSON, {"priors.seed": 1}'
    )
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8, 9])
    parser.add_argument("--views", type=int, default=20)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--matcher", default="xfeat")
    parser.add_argument("--xfeat-matcher", default="guided")
    parser.add_argument("--max-keypoints", type=int, default=4096)
    args = parser.parse_args()
    if args.captured:
        config = None
        if args.config:
            try:
                config = json.loads(args.config)
            except json.JSONDecodeError as err:
                parser.error(f"--config: not JSON ({err})")
            from sparis.pipeline.options import OptionError, parse_options
            from sparis.pipeline.run import configs

            try:  # a bad field fails here, not after the first scene's stages
                configs(parse_options({"config": config}))
            except OptionError as err:
                parser.error(f"--config: {err}")
        if args.cabinet_width is not None and not 64 <= args.cabinet_width <= 640:
            parser.error("--cabinet-width: from 64 to the capture's 640 pixels")
        captured(args.only, args.views, args.windows, args.slam_poses, args.cabinet_width, config)
        return
    config = PriorConfig(
        matcher=MatcherConfig(
            backend=args.matcher, xfeat_matcher=args.xfeat_matcher, max_keypoints=args.max_keypoints
        )
    )
    scenes = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            bundle = toy_bundle(Path(tmp) / str(seed), seed, args.views)
            times = []
            for _ in range(args.runs):
                start = time.perf_counter()
                run_matches(bundle, config)
                run_poses(bundle, config)
                summary = run_priors(bundle, config)
                times.append(time.perf_counter() - start)
            stats = prior_info(bundle)["view_stats"]
            scenes.append(
                {
                    "seed": seed,
                    "seconds_median": round(statistics.median(times), 2),
                    "seconds_runs": [round(t, 2) for t in times],
                    "pairs_matched": len(match_info(bundle)["pair_stats"]),
                    **{k: (round(v, 5) if isinstance(v, float) else v) for k, v in summary.items()},
                    "sources": {str(r["view"]): r["source"] for r in stats},
                }
            )
    ok = all(
        s["min_prior_pixels"] >= 500
        and s["gt_rel_error_median"] <= 0.01
        and s["gt_rel_error_p90"] <= 0.03
        and s["seconds_median"] < 60
        and s["views"] == args.views
        for s in scenes
    )
    print(
        json.dumps(
            {
                "benchmark": "priors",
                "config": {
                    "matcher": args.matcher,
                    "xfeat_matcher": args.xfeat_matcher,
                    "max_keypoints": args.max_keypoints,
                    "views": args.views,
                    "resolution": [624, 468],
                },
                "targets": {
                    "min_prior_pixels": 500,
                    "gt_rel_error_median": 0.01,
                    "gt_rel_error_p90": 0.03,
                    "seconds": 60,
                },
                "scenes": scenes,
                "all_targets_met": ok,
                "machine": machine(),
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
