"""Training speed: seconds per iteration of a profile's trainer on a toy room, and the SDF field's
training-step cost alone (forward, input gradient and the backward of an eikonal-style loss), with
the explicit input gradient the field uses and, side by side, autograd's double backward.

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


def field_step_seconds(config, points: int, runs: int, autograd: bool = False) -> float:
    """Median seconds of one SDF training step on ``points`` random points (the field alone, all grid
    levels on; ``autograd``: the reference gradient by double backward)."""
    torch.manual_seed(0)
    field = SDFField(config.field, config.render.bound)
    x = (torch.rand(points, 3) * 2 - 1) * 0.9 * config.render.bound
    gradient = field.with_gradient_autograd if autograd else field.with_gradient

    def step() -> None:
        sdf, feats, grad = gradient(x.clone(), create_graph=True)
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
    explicit = field_step_seconds(config, points, args.runs)
    reference = field_step_seconds(config, points, args.runs, autograd=True)
    out["field"] = {
        "points": points,
        "step_s": round(explicit, 4),
        "autograd_step_s": round(reference, 4),
        "speedup": round(reference / explicit, 2),
    }
    if args.steps > 0:
        with tempfile.TemporaryDirectory() as tmp:
            bundle = toy_bundle(Path(tmp), args.seed, args.views)
            run_matches(bundle, PriorConfig())
            run_poses(bundle, PriorConfig())
            run_priors(bundle, PriorConfig())
            trainer = Trainer(bundle, config)
            # Each step runs the schedules of its iteration: timing steps at the first and at the last
            # iteration shows the cost with the coarse-to-fine start's few grid levels and with all.
            phases = {}
            for name, at in (("first", 0), ("last", config.train.iterations - 1)):
                times = []
                for i in range(3 + args.steps):
                    trainer.iteration = at
                    start = time.perf_counter()
                    trainer.step()
                    if i >= 3:
                        times.append(time.perf_counter() - start)
                phases[name] = {
                    "iteration": at,
                    "grid_levels": trainer.model.sdf.grid.active_levels if trainer.model.sdf.grid else None,
                    "step_s_median": round(statistics.median(times), 4),
                }
        out["trainer"] = {"seed": args.seed, "views": args.views, "steps": args.steps, **phases}
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
