"""Benchmark: toy-room generation speed (target: 20 views at 624 x 468 in under 30 s on 2 cores).

Prints one JSON document: the median and every run's seconds, per seed, and the machine.
Usage: ``python -m benchmarks.toy_scenes [--runs 3] [--views 20] [--seeds 7 8 9]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from benchmarks.common import machine
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--views", type=int, default=20)
    parser.add_argument("--width", type=int, default=624)
    parser.add_argument("--height", type=int, default=468)
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8, 9])
    args = parser.parse_args()
    rows = []
    for seed in args.seeds:
        times = []
        for _ in range(args.runs):
            with tempfile.TemporaryDirectory() as tmp:
                start = time.perf_counter()
                write_toy_dataset(make_room(seed, args.views, args.width, args.height), Path(tmp))
                times.append(time.perf_counter() - start)
        rows.append(
            {
                "seed": seed,
                "median_s": round(statistics.median(times), 2),
                "runs_s": [round(t, 2) for t in times],
            }
        )
    print(
        json.dumps(
            {
                "benchmark": "toy_generation",
                "views": args.views,
                "resolution": [args.width, args.height],
                "target_s": 30.0,
                "scenes": rows,
                "median_s": statistics.median(r["median_s"] for r in rows),
                "machine": machine(),
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
