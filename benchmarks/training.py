"""Training speed: seconds per iteration of a profile's trainer on a toy room after its warm start,
with the profile's sample culling and, side by side, without (every sample through the gradient
pass); and the SDF field's training-step cost alone (forward, input gradient and the backward of an
eikonal-style loss), with the explicit input gradient the field uses and, side by side, autograd's
double backward.

    python -m benchmarks.training [--profile fast] [--seed 7] [--views 20] [--steps 30] [--runs 9]

Prints one JSON document: medians over the timed steps, after a few untimed ones.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import torch

from benchmarks.common import machine, toy_bundle
from sparis.engine.checkpoint import training_stage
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
            out["trainer"] = {"seed": args.seed, "views": args.views, "steps": args.steps}
            # the profile's sample culling, and side by side every sample through the gradient pass
            uncull = replace(config.render, cull_transmittance=0.0, cull_free_betas=0.0)
            for name, cfg in (("profile", config), ("no_culling", replace(config, render=uncull))):
                out["trainer"][name] = trainer_phases(bundle, cfg, args.steps)
    print(json.dumps(out, indent=1))
    return 0


def trainer_phases(bundle, config, steps: int) -> dict:
    """Median seconds of a trainer step after the warm start, at the first and at the last iteration
    (coarse-to-fine: few grid levels, then all), and the samples its gradient pass evaluated."""
    trainer = Trainer(bundle, config)
    with training_stage(bundle, config, "cpu") as record:
        if config.warm_start.iterations > 0:
            trainer.warm_start(record)
    evaluated: list[int] = []
    gradient = trainer.model.sdf.with_gradient

    def counting(x, *args, **kwargs):
        evaluated.append(len(x))
        return gradient(x, *args, **kwargs)

    trainer.model.sdf.with_gradient = counting  # type: ignore[method-assign]
    phases = {}
    state = trainer.state()
    for name, at in (("first", 0), ("last", config.train.iterations - 1)):
        trainer.load(state)  # both phases from the warm-started model
        times = []
        evaluated.clear()
        for i in range(3 + steps):
            trainer.iteration = at
            start = time.perf_counter()
            trainer.step()
            if i >= 3:
                times.append(time.perf_counter() - start)
        phases[name] = {
            "iteration": at,
            "grid_levels": trainer.model.sdf.grid.active_levels if trainer.model.sdf.grid else None,
            "step_s_median": round(statistics.median(times), 4),
            # the render's gradient pass (every other call: the eikonal points are the rest)
            "samples_median": int(statistics.median(evaluated[::2])),
        }
    return phases


if __name__ == "__main__":
    raise SystemExit(main())
