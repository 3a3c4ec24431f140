"""Benchmark: matching and prior building on toy rooms (issue targets, 20 views at 624 x 468):
every view gets a source and >= 500 prior pixels; relative depth error vs GT median <= 1%, p90 <= 3%;
matching + priors under 60 s (median of the runs).

Usage: ``python -m benchmarks.priors [--seeds 7 8 9] [--runs 3] [--matcher xfeat] [--xfeat-matcher guided]``.
Prints one JSON document.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from benchmarks.common import machine, toy_bundle
from sparis.pipeline.priors import run_matches, run_priors
from sparis.priors.build import PriorConfig
from sparis.priors.codec import match_info, prior_info
from sparis.priors.matching import MatcherConfig


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8, 9])
    parser.add_argument("--views", type=int, default=20)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--matcher", default="xfeat")
    parser.add_argument("--xfeat-matcher", default="guided")
    parser.add_argument("--max-keypoints", type=int, default=4096)
    args = parser.parse_args()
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
