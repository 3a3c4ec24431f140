"""The reconstruction benchmark: ``sparis reconstruct`` on fixed toy rooms, with the F-score family,
wall time per stage and peak memory per scene, the medians, and a baseline row: the scene's own
triangulated priors fused directly (TSDF), without training. Prints one JSON document.

    python -m benchmarks.reconstruct                 # headline: seeds 7 8 9 at 20 views, seed 7 at 10 views
    python -m benchmarks.reconstruct --quick         # one scene (seed 7, 20 views)
    python -m benchmarks.reconstruct --tiny          # the tiny scene, smoke profile (CI sanity check)
    python -m benchmarks.reconstruct --ablation      # the paper's Table 3 rows on seed 7

Each scene runs in a spawned process, so its peak memory is its own.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

from sparis.pipeline.options import ABLATION_NAMES

HEADLINE = [(7, 20), (8, 20), (9, 20), (7, 10)]
#: The loss ablations, then the priors-stage one.
ABLATION_ROWS = [*ABLATION_NAMES, "no_angular_filter"]
KEYS = ("fscore", "precision", "recall", "accuracy", "completeness", "chamfer_l1")
#: Targets of the issues (fast profile, 2 CPU cores).
TARGETS = {"fscore_20_views": 0.85, "fscore_10_views": 0.75, "minutes_per_scene": 15}


def _baseline(bundle_path: Path) -> dict:
    """TSDF fusion of the bundle's prior depths, evaluated like the trained mesh."""
    import numpy as np
    import trimesh

    from sparis.data.bundle import Bundle
    from sparis.mesh.fusion import prior_tsdf, tsdf_mesh
    from sparis.metrics.evaluate import Cameras, EvalConfig, evaluate_meshes
    from sparis.pipeline.priors import read_priors
    from sparis.priors.build import view_points_world

    bundle = Bundle.open(bundle_path)
    w, h = bundle.image_size
    priors = [p for p in read_priors(bundle) if len(p.depth)]
    views = [p.view for p in priors]
    start = time.perf_counter()
    pts = np.concatenate([view_points_world(p, bundle.K, bundle.c2w) for p in priors])
    tsdf, weight, lo = prior_tsdf(
        [p.pixel for p in priors], [p.depth for p in priors], pts, bundle.K[views], bundle.c2w[views], w, h
    )
    mesh = tsdf_mesh(tsdf, weight, lo, 0.03)
    seconds = round(time.perf_counter() - start, 1)
    gt = bundle.gt_mesh()
    assert gt is not None
    sel = bundle.sampling().selected
    cams = Cameras(bundle.K[sel], bundle.c2w[sel], w, h)
    values = evaluate_meshes(mesh, trimesh.Trimesh(*gt, process=False), cams, EvalConfig())
    return {**{k: round(float(values[k]), 4) for k in KEYS}, "faces": len(mesh.faces), "seconds": seconds}


def _scene(job: dict, queue) -> None:
    """One scene in its own process: toy room -> reconstruct -> metrics, timings, peak memory."""
    from sparis.data.toy.export import write_toy_dataset
    from sparis.data.toy.scene import make_room, make_tiny
    from sparis.pipeline.options import JobOptions
    from sparis.pipeline.run import reconstruct

    root = Path(job["dir"])
    if job["tiny"]:
        write_toy_dataset(make_tiny(), root / "data")
    else:
        write_toy_dataset(make_room(seed=job["seed"], views=job["views"]), root / "data")
    options = JobOptions(**job["options"])
    start = time.perf_counter()
    metrics = reconstruct(root / "data", root / "out", options)
    row = {
        "seed": job["seed"],
        "views": job["views"],
        "row": job["row"],
        **{k: round(float(metrics[k]), 4) for k in KEYS},
        "seconds": metrics["seconds"],
        "total_s": round(time.perf_counter() - start, 1),
        "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
    }
    if job["baseline"]:
        row["baseline_tsdf"] = _baseline(root / "out" / "scene.zarr")
    queue.put(row)


def run_scene(seed: int, views: int, options: dict, row: str, baseline: bool, tiny: bool = False) -> dict:
    ctx = multiprocessing.get_context("spawn")
    queue = ctx.Queue()
    with tempfile.TemporaryDirectory() as tmp:
        job = {"dir": tmp, "seed": seed, "views": views, "options": options, "row": row}
        job.update(baseline=baseline, tiny=tiny)
        proc = ctx.Process(target=_scene, args=(job, queue))
        proc.start()
        proc.join()
        if proc.exitcode != 0:
            return {"seed": seed, "views": views, "row": row, "error": f"exit code {proc.exitcode}"}
        return queue.get()


def _medians(rows: list[dict]) -> dict:
    ok = [r for r in rows if "error" not in r]
    if not ok:
        return {}
    out = {k: round(statistics.median(r[k] for r in ok), 4) for k in (*KEYS, "total_s", "peak_rss_mb")}
    if all("baseline_tsdf" in r for r in ok):
        out["baseline_tsdf_fscore"] = round(statistics.median(r["baseline_tsdf"]["fscore"] for r in ok), 4)
    return out


def main(argv: list[str] | None = None) -> int:
    from benchmarks.common import machine

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true", help="one scene: seed 7, 20 views")
    mode.add_argument("--tiny", action="store_true", help="the tiny scene with the smoke profile")
    mode.add_argument("--ablation", action="store_true", help="the paper's ablation rows on seed 7")
    p.add_argument("--profile", default="fast")
    p.add_argument("--iterations", type=int, default=None, help="override the profile's iterations")
    p.add_argument("--no-baseline", action="store_true", help="skip the TSDF baseline")
    p.add_argument(
        "--rows", default=",".join(ABLATION_ROWS), help="ablation rows to run, comma-separated (default: all)"
    )
    args = p.parse_args(argv)
    rows_wanted = [r for r in args.rows.split(",") if r]
    unknown = sorted(set(rows_wanted) - set(ABLATION_ROWS))
    if unknown:
        p.error(f"--rows: unknown {unknown}; rows are {ABLATION_ROWS}")
    base = {"profile": "smoke" if args.tiny else args.profile}
    if args.iterations:
        base["iterations"] = args.iterations
    rows = []
    start = time.perf_counter()
    if args.tiny:
        rows.append(run_scene(0, 4, base, "all", baseline=not args.no_baseline, tiny=True))
    elif args.ablation:
        for name in rows_wanted:
            extra = {"angular_filter": False} if name == "no_angular_filter" else {"ablation": name}
            rows.append(run_scene(7, 20, {**base, **extra}, name, baseline=False))
    else:
        for seed, views in HEADLINE[:1] if args.quick else HEADLINE:
            rows.append(run_scene(seed, views, base, "all", baseline=not args.no_baseline))
    mode_name = (
        "tiny" if args.tiny else "ablation" if args.ablation else "quick" if args.quick else "headline"
    )
    doc = {
        "benchmark": "reconstruct",
        "mode": mode_name,
        "options": base,
        "machine": machine(),
        "scenes": rows,
        "medians": _medians(rows),
        "by_views": {
            v: _medians([r for r in rows if r.get("views") == v]) for v in sorted({r["views"] for r in rows})
        },
        "targets": TARGETS,
        "wall_s": round(time.perf_counter() - start, 1),
    }
    if args.ablation:
        doc["table"] = {r["row"]: r.get("fscore") for r in rows}
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
