"""Training speed: seconds per iteration of a profile's trainer on a toy room, and the SDF field's
training-step cost alone (forward, gradient and the double backward the eikonal term needs).

    python -m benchmarks.training [--profile fast] [--seed 7] [--views 20] [--steps 30] [--runs 9]

Prints one JSON document: medians over the timed steps, after a few untimed ones.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

import torch

from benchmarks.common import machine, toy_bundle
from sparis.engine.config import profile
from sparis.engine.trainer import Trainer
from sparis.fields.sdf import SDFField
from sparis.pipeline.priors import run_matches, run_poses, run_priors
from sparis.priors.build import PriorConfig


def field_step_seconds(config, points: int, runs: int) -> float:
    """Median seconds of one SDF training step on ``points`` random points (the field alone)."""
    torch.manual_seed(0)
    field = SDFField(config.field, config.render.bound)
    x = (torch.rand(points, 3) * 2 - 1) * 0.9 * config.render.bound

    def step() -> None:
        sdf, feats, grad = field.with_gradient(x.clone(), create_graph=True)
        loss = sdf.abs().mean() + feats.square().mean() + (grad.norm(dim=-1) - 1).square().mean()
        loss.backward()

    step()
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        step()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--profile", default="fast")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--views", type=int, default=20)
    p.add_argument("--steps", type=int, default=30, help="timed trainer iterations (0: field only)")
    p.add_argument("--runs", type=int, default=9, help="timed field steps")
    args = p.parse_args(argv)
    config = profile(args.profile)
    samples = config.render.coarse_samples + config.render.fine_samples
    rays = config.train.rays + 2 * config.train.prior_rays
    out: dict = {"command": "python -m benchmarks.training", "machine": machine(), "profile": args.profile}
    points = rays * samples
    out["field"] = {"points": points, "step_s": round(field_step_seconds(config, points, args.runs), 4)}
    if args.steps > 0:
        with tempfile.TemporaryDirectory() as tmp:
            bundle = toy_bundle(Path(tmp), args.seed, args.views)
            run_matches(bundle, PriorConfig())
            run_poses(bundle, PriorConfig())
            run_priors(bundle, PriorConfig())
            trainer = Trainer(bundle, config)
            for _ in range(3):
                trainer.step()
            times = []
            for _ in range(args.steps):
                start = time.perf_counter()
                trainer.step()
                times.append(time.perf_counter() - start)
        out["trainer"] = {
            "seed": args.seed,
            "views": args.views,
            "steps": args.steps,
            "step_s_median": round(statistics.median(times), 4),
            "iterations_per_s": round(1 / statistics.median(times), 3),
        }
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
