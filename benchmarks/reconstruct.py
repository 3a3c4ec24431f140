"""The reconstruction benchmark: ``sparis reconstruct`` on scenes as users capture them, with the
F-score family, wall time per stage and peak memory per scene, the medians, and two baselines beside
every row: the scene's own triangulated priors fused directly (TSDF, no training) and COLMAP (SIFT,
triangulation with the known poses, Open3D's Poisson; ``benchmarks/colmap_baseline.py``). Prints one
JSON document.

    python -m benchmarks.reconstruct              # headline: realistic 7 8 9 (20 views), 7 (10), cabinet
    python -m benchmarks.reconstruct --exact      # those toy rooms with exact normals and poses (no headline)
    python -m benchmarks.reconstruct --quick      # one scene: realistic seed 7, 20 views
    python -m benchmarks.reconstruct --tiny       # the tiny scene, smoke profile (CI sanity check)
    python -m benchmarks.reconstruct --seed 8 --views 20 --only realistic   # one headline row
    python -m benchmarks.reconstruct --quick --config '{"priors.stereo.plane_stride": 0}'   # a variant
    python -m benchmarks.reconstruct --only cabinet --train-seeds 3   # one scene, three training seeds
    python -m benchmarks.reconstruct --ablation   # the paper's Table 3 rows on realistic seed 7
    python -m benchmarks.reconstruct --scaling    # cost against views (cabinet 10/20/40) and resolution
    python -m benchmarks.reconstruct --windows    # the cabinet's walk in two halves, 19 views each
    python -m benchmarks.reconstruct --windows --slam-poses 0   # the same with SLAM-like poses (seed 0)
    python -m benchmarks.reconstruct --windows --slam-poses 0 --cabinet-width 540   # at 540 x 405 pixels

Every row is evaluated the same way (``benchmarks/scenes.py``): NeuRIS culling by the selected views'
true cameras within the scene's depth range. Each scene runs in a spawned process, so its peak memory
is its own. With ``--train-seeds N`` every row runs N times (``train.seed`` 0 to N - 1: the rays drawn
and the fields' initialisation) and ``spread`` gives each row's F-scores, median, min and max: on the
cabinet one seed's F is not a measurement of a change (0.445 and 0.371 at seeds 0 and 1).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import resource
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

from sparis.pipeline.options import ABLATION_NAMES

#: (kind, seed, views): the scenes of each mode.
HEADLINE = [
    ("realistic", 7, 20),
    ("realistic", 8, 20),
    ("realistic", 9, 20),
    ("realistic", 7, 10),
    ("cabinet", 0, 20),
]
EXACT = [("exact", 7, 20), ("exact", 8, 20), ("exact", 9, 20), ("exact", 7, 10)]
#: (kind, seed, views, width, height)
SCALING = [
    ("cabinet", 0, 10, 640, 480),
    ("cabinet", 0, 20, 640, 480),
    ("cabinet", 0, 40, 640, 480),
    ("realistic", 7, 20, 320, 240),
    ("realistic", 7, 20, 640, 480),
    ("realistic", 7, 20, 1280, 960),
]
#: (first frame, stop) of the cabinet's windows: its 58 frames in two halves of the walk, 19 views of
#: each, as the held-out captures' windows are (19 views each).
WINDOWS = [(0, 29), (29, 58)]
WINDOW_VIEWS = 19
#: The loss ablations, then the priors-stage one.
ABLATION_ROWS = [*ABLATION_NAMES, "no_angular_filter"]
KEYS = ("fscore", "precision", "recall", "accuracy", "completeness", "chamfer_l1")
#: Targets of the issues (fast profile, 2 CPU cores), on the exact toy rooms where they were set.
TARGETS = {"fscore_20_views": 0.85, "fscore_10_views": 0.75, "minutes_per_scene": 15}


def _prepare(job: dict, folder: Path):
    from benchmarks.scenes import cabinet_scene, toy_scene

    if job["kind"] == "cabinet":
        window = tuple(job["window"]) if job.get("window") else None
        slam, width = job.get("slam_seed"), job.get("cabinet_width")
        return cabinet_scene(folder, views=job["views"], window=window, slam_seed=slam, width=width)  # type: ignore[arg-type]
    return toy_scene(
        folder,
        job["seed"],
        job["views"],
        realistic=job["kind"] == "realistic",
        width=job.get("width", 624),
        height=job.get("height", 468),
        tiny=job["kind"] == "tiny",
    )


def _keep_dir(job: dict) -> Path:
    size = f"-{job['width']}x{job['height']}" if "width" in job else ""
    return Path(job["keep"]) / f"{job['kind']}-{job['seed']}-{job['views']}{size}-{job['row']}"


def _keep(job: dict, name: str, mesh) -> None:
    """Save a row's mesh under ``--keep DIR`` so it can be evaluated again without training again."""
    if job.get("keep"):
        _keep_dir(job).mkdir(parents=True, exist_ok=True)
        mesh.export(_keep_dir(job) / f"{name}.ply")


def _tsdf_baseline(job: dict, bundle, scene, names: list[str]) -> dict:
    """TSDF fusion of the bundle's prior depths, evaluated like the trained mesh."""
    import numpy as np

    from sparis.mesh.fusion import prior_tsdf, tsdf_mesh
    from sparis.priors.build import view_points_world
    from sparis.priors.codec import read_priors

    w, h = bundle.image_size
    priors = [p for p in read_priors(bundle).triangulated.values() if len(p.depth)]
    if not priors:
        return {"error": "no priors"}
    views = [p.view for p in priors]
    start = time.perf_counter()
    pts = np.concatenate([view_points_world(p, bundle.K, bundle.c2w) for p in priors])
    tsdf, weight, lo = prior_tsdf(
        [p.pixel for p in priors], [p.depth for p in priors], pts, bundle.K[views], bundle.c2w[views], w, h
    )
    mesh = tsdf_mesh(tsdf, weight, lo, 0.03)
    seconds = round(time.perf_counter() - start, 1)
    _keep(job, "baseline_tsdf", mesh)
    return {**scene.evaluate(mesh, names), "faces": len(mesh.faces), "seconds": seconds}


def _colmap_baseline(job: dict, bundle, scene, names: list[str]) -> dict:
    """COLMAP on the same views, with the poses the method got (noisy where the capture's are)."""
    try:
        from benchmarks.colmap_baseline import colmap_baseline
    except ImportError as err:  # pragma: no cover - the bench extra is missing
        return {"error": f"{err} (pip install -e '.[bench]')"}
    sel = bundle.sampling().selected
    files = bundle.files
    images = [scene.dataset / files[v] for v in sel]
    w, h = bundle.image_size
    try:
        mesh, info = colmap_baseline(images, bundle.K[sel], bundle.c2w[sel], w, h)
    except ImportError as err:  # pragma: no cover - pycolmap or open3d fails to load
        return {"error": f"{err} (pip install -e '.[bench]')"}
    _keep(job, "baseline_colmap", mesh)
    return {**scene.evaluate(mesh, names), **info}


def _scene(job: dict, queue) -> None:
    """One scene in its own process: prepare -> reconstruct -> evaluate, timings, peak memory, baselines."""
    import trimesh

    from benchmarks.scenes import pose_errors
    from sparis.data.bundle import Bundle
    from sparis.engine.checkpoint import trained_poses
    from sparis.pipeline.options import JobOptions
    from sparis.pipeline.run import configs, reconstruct

    root = Path(job["dir"])
    scene = _prepare(job, root / "data")
    options = JobOptions(**{**job["options"], **({"views": scene.views} if scene.views else {})})
    start = time.perf_counter()
    metrics = reconstruct(scene.dataset, root / "out", options, gt_mesh=scene.gt_mesh)
    total = round(time.perf_counter() - start, 1)
    peak = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
    bundle = Bundle.open(root / "out" / "scene.zarr")
    names = [bundle.names[v] for v in bundle.sampling().selected]
    poses = pose_errors(bundle, scene, trained_poses(bundle))
    mesh = trimesh.load(root / "out" / "mesh.ply", force="mesh", process=False)
    _keep(job, "sparis", mesh)
    if job.get("keep"):
        (_keep_dir(job) / "views.json").write_text(json.dumps({"names": names, "scene": scene.name}))
        # the whole output, bundle and checkpoint included: later stages can be rerun without training
        shutil.copytree(root / "out", _keep_dir(job) / "out", dirs_exist_ok=True)
    row = {
        "scene": scene.name,
        "kind": job["kind"],
        "seed": job["seed"],
        "views": len(names),
        "resolution": list(bundle.image_size),
        "row": job["row"],
        "train_seed": configs(options)[2].train.seed,
        **scene.evaluate(mesh, names),
        "pipeline_fscore": round(float(metrics.get("fscore", float("nan"))), 4),
        "poses": poses,
        "seconds": metrics["seconds"],
        "total_s": total,
        "peak_rss_mb": peak,
    }
    if job["baselines"]:
        row["baseline_tsdf"] = _tsdf_baseline(job, bundle, scene, names)
        row["baseline_colmap"] = _colmap_baseline(job, bundle, scene, names)
    queue.put(row)


def run_scene(job: dict) -> dict:
    ctx = multiprocessing.get_context("spawn")
    queue = ctx.Queue()
    with tempfile.TemporaryDirectory() as tmp:
        proc = ctx.Process(target=_scene, args=({**job, "dir": tmp}, queue))
        proc.start()
        proc.join()
        if proc.exitcode != 0:
            keep = ("kind", "seed", "views", "row")
            return {**{k: job[k] for k in keep}, "error": f"exit code {proc.exitcode}"}
        return queue.get()


def _medians(rows: list[dict]) -> dict:
    ok = [r for r in rows if "error" not in r]
    if not ok:
        return {}
    out = {k: round(statistics.median(r[k] for r in ok), 4) for k in (*KEYS, "total_s", "peak_rss_mb")}
    for name in ("baseline_tsdf", "baseline_colmap"):
        scores = [r[name]["fscore"] for r in ok if "fscore" in r.get(name, {})]
        if scores:
            out[f"{name}_fscore"] = round(statistics.median(scores), 4)
    return out


def _spread(rows: list[dict]) -> list[dict]:
    """Each row run under several training seeds: its F-scores by seed, their median, min and max."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:  # rows that failed carry no F
        if "fscore" in r:
            groups.setdefault((r["scene"], r["row"]), []).append(r)
    out = []
    for (scene, row), runs in groups.items():
        if len(runs) < 2:
            continue
        runs = sorted(runs, key=lambda r: r["train_seed"])
        f = [r["fscore"] for r in runs]
        out.append(
            {"scene": scene, "row": row, "train_seeds": [r["train_seed"] for r in runs], "fscores": f,
             "median": round(statistics.median(f), 4), "min": min(f), "max": max(f)}
        )  # fmt: skip
    return out


def _seeded(jobs: list[dict], seeds: int) -> list[dict]:
    """Every job once per training seed ``0 .. seeds - 1`` (``train.seed`` over its config)."""
    if seeds <= 1:
        return jobs
    out = []
    for job in jobs:
        for s in range(seeds):
            options = {**job["options"], "config": {**job["options"].get("config", {}), "train.seed": s}}
            out.append({**job, "options": options})
    return out


def _jobs(args: argparse.Namespace, base: dict, rows_wanted: list[str]) -> list[dict]:
    baselines = not args.no_baseline

    def job(kind: str, seed: int, views: int, row: str = "all", options: dict | None = None, **extra) -> dict:
        return {
            "kind": kind,
            "seed": seed,
            "views": views,
            "row": row,
            "options": options or base,
            "baselines": baselines,
            **extra,
        }

    if args.tiny:
        return [job("tiny", 0, 4)]
    if args.ablation:
        out = []
        for name in rows_wanted:
            extra = {"angular_filter": False} if name == "no_angular_filter" else {"ablation": name}
            out.append({**job("realistic", 7, 20, name, {**base, **extra}), "baselines": False})
        return out
    if args.scaling:
        return [
            {**job(kind, seed, views, width=w, height=h), "baselines": False}
            for kind, seed, views, w, h in SCALING
        ]
    if args.windows:
        return [job("cabinet", 0, WINDOW_VIEWS, f"frames-{a}-{b - 1}", window=[a, b]) for a, b in WINDOWS]
    scenes = EXACT if args.exact else HEADLINE[:1] if args.quick else HEADLINE
    if args.only:
        scenes = [s for s in scenes if s[0] == args.only]
    if args.views:
        scenes = [s for s in scenes if s[2] == args.views]
    if args.seed is not None:
        scenes = [s for s in scenes if s[1] == args.seed]
    return [job(kind, seed, views) for kind, seed, views in scenes]


def _with_slam_poses(jobs: list[dict], seed: int) -> list[dict]:
    """The cabinet's jobs only, their poses moved as SLAM's with ``seed`` (``--slam-poses``)."""
    return [{**j, "row": f"{j['row']}-slam{seed}", "slam_seed": seed} for j in jobs if j["kind"] == "cabinet"]


def _at_width(jobs: list[dict], width: int) -> list[dict]:
    """The cabinet's jobs only, its images scaled to ``width`` pixels across (``--cabinet-width``)."""
    cabinet = [j for j in jobs if j["kind"] == "cabinet"]
    return [{**j, "row": f"{j['row']}-w{width}", "cabinet_width": width} for j in cabinet]


def main(argv: list[str] | None = None) -> int:
    from benchmarks.common import machine

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true", help="one scene: realistic seed 7, 20 views")
    mode.add_argument(
        "--exact", action="store_true", help="the toy rooms with exact normals (not a headline)"
    )
    mode.add_argument("--tiny", action="store_true", help="the tiny scene with the smoke profile")
    mode.add_argument("--ablation", action="store_true", help="the paper's ablation rows on realistic seed 7")
    mode.add_argument("--scaling", action="store_true", help="cost against views and image size")
    mode.add_argument("--windows", action="store_true", help="the cabinet's walk in two halves (19 views)")
    p.add_argument("--profile", default="fast")
    p.add_argument("--iterations", type=int, default=None, help="override the profile's iterations")
    p.add_argument("--no-baseline", action="store_true", help="skip the TSDF and COLMAP baselines")
    p.add_argument("--only", default=None, help="headline: only the scenes of this kind (realistic, cabinet)")
    p.add_argument("--views", type=int, default=None, help="headline: only the scenes with this many views")
    p.add_argument("--seed", type=int, default=None, help="headline: only the scenes of this toy seed")
    p.add_argument(
        "--config", default=None, help='method config fields as JSON over every row: {"loss.depth": 0.02}'
    )
    p.add_argument(
        "--slam-poses",
        type=int,
        default=None,
        metavar="SEED",
        help="cabinet rows only, their poses moved as a SLAM system's are (1 cm, 0.5 deg RMS, this seed)",
    )
    p.add_argument(
        "--cabinet-width",
        type=int,
        default=None,
        metavar="PIXELS",
        help="cabinet rows only, its images scaled to this width (540: the held-out captures' 540 x 360)",
    )
    p.add_argument("--keep", default=None, help="save every row's meshes, views and output under this folder")
    p.add_argument(
        "--train-seeds", type=int, default=1, help="run every row under training seeds 0 .. N - 1 (spread)"
    )
    p.add_argument(
        "--rows", default=",".join(ABLATION_ROWS), help="ablation rows to run, comma-separated (default: all)"
    )
    args = p.parse_args(argv)
    rows_wanted = [r for r in args.rows.split(",") if r]
    unknown = sorted(set(rows_wanted) - set(ABLATION_ROWS))
    if unknown:
        p.error(f"--rows: unknown {unknown}; rows are {ABLATION_ROWS}")
    if args.train_seeds < 1:
        p.error("--train-seeds: at least 1")
    base = {"profile": "smoke" if args.tiny else args.profile}
    if args.iterations:
        base["iterations"] = args.iterations
    if args.config:
        try:
            base["config"] = json.loads(args.config)
        except json.JSONDecodeError as err:
            p.error(f"--config: not JSON ({err})")
        if not isinstance(base["config"], dict):
            p.error('--config: a JSON object of dotted field names, such as {"loss.depth": 0.02}')
        from sparis.pipeline.options import JobOptions, OptionError
        from sparis.pipeline.run import configs

        try:  # a bad field fails here, not in every row's process
            configs(JobOptions(**base))
        except OptionError as err:
            p.error(f"--config: {err}")
        if args.train_seeds > 1 and "train.seed" in base["config"]:
            p.error("--config: train.seed is set by --train-seeds")
    start = time.perf_counter()
    rows = []
    jobs = _jobs(args, base, rows_wanted)
    if args.slam_poses is not None:
        jobs = _with_slam_poses(jobs, args.slam_poses)
    if args.cabinet_width is not None:
        if not 64 <= args.cabinet_width <= 640:
            p.error("--cabinet-width: from 64 to the capture's 640 pixels")
        jobs = _at_width(jobs, args.cabinet_width)
    for job in _seeded(jobs, args.train_seeds):
        rows.append(run_scene({**job, "keep": str(Path(args.keep).resolve()) if args.keep else None}))
        print(json.dumps(rows[-1]), file=sys.stderr, flush=True)  # progress, and what a crash would lose
    modes = ("tiny", "ablation", "scaling", "windows", "exact", "quick")
    mode_name = next((m for m in modes if getattr(args, m)), "headline")
    doc = {
        "benchmark": "reconstruct",
        "mode": mode_name,
        "options": base,
        "machine": machine(),
        "scenes": rows,
        "medians": _medians(rows),
        "by_kind": {
            k: _medians([r for r in rows if r.get("kind") == k]) for k in sorted({r["kind"] for r in rows})
        },
        "by_views": {
            v: _medians([r for r in rows if r.get("views") == v]) for v in sorted({r["views"] for r in rows})
        },
        "spread": _spread(rows),
        "targets": TARGETS,
        "wall_s": round(time.perf_counter() - start, 1),
    }
    if args.ablation:
        doc["table"] = {r["row"]: r.get("fscore") for r in rows}
    if args.scaling:
        doc["table"] = [
            {k: r.get(k) for k in ("kind", "views", "resolution", "total_s", "peak_rss_mb", "seconds")}
            for r in rows
        ]
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
