"""The stage registry: one record per stage of a job, in run order. ``run.py`` runs them, the bundle
keeps their order (``Bundle.create(url, stages=NAMES)``) and the service weighs progress by them.

Torch-free at import (the service's API process reads it): each stage's work is imported when it runs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sparis.data.bundle import Bundle
    from sparis.data.sampling import SamplingConfig
    from sparis.engine.config import ReconstructionConfig
    from sparis.engine.trainer import Progress
    from sparis.priors.build import PriorConfig


@dataclass
class StageContext:
    """What a stage's run function gets: the bundle, the resolved configs and the job's callbacks."""

    bundle: Bundle
    input_path: Path
    gt_mesh: Path | None
    sampling: SamplingConfig
    priors: PriorConfig
    recon: ReconstructionConfig
    progress: Callable[[Progress], None] | None = None
    should_stop: Callable[[], bool] | None = None


@dataclass(frozen=True)
class Stage:
    """One stage: its bundle group (``name``), what it reads, what it writes and how it runs."""

    name: str
    weight: float  #: fraction of a whole job it takes (``fast`` profile on CPU, measured): drives progress
    inputs: tuple[str, ...]  #: stages whose groups it reads
    artifact: str  #: what its group holds, and the module that reads and writes it
    run: Callable[[StageContext], Any]  #: does the work; a dict it returns is the stage's report


def _input(ctx: StageContext) -> None:
    from sparis.data.importers import load_dataset
    from sparis.pipeline.ingest import run_input

    run_input(ctx.bundle, load_dataset(Path(ctx.input_path)), gt_mesh=ctx.gt_mesh)


def _sampling(ctx: StageContext) -> None:
    from sparis.pipeline.views import run_sampling

    run_sampling(ctx.bundle, ctx.sampling)


def _matches(ctx: StageContext) -> None:
    from sparis.pipeline.priors import run_matches
    from sparis.pipeline.run import pair_progress

    run_matches(ctx.bundle, ctx.priors, pair_progress(ctx.progress))


def _poses(ctx: StageContext) -> dict:
    from sparis.pipeline.priors import run_poses

    return run_poses(ctx.bundle, ctx.priors)


def _priors(ctx: StageContext) -> dict:
    from sparis.pipeline.priors import run_priors

    return run_priors(ctx.bundle, ctx.priors)


def _training(ctx: StageContext) -> dict:
    from sparis.pipeline.reconstruct import run_training

    return run_training(ctx.bundle, ctx.recon, ctx.progress, ctx.should_stop)


def _mesh(ctx: StageContext) -> None:
    from sparis.engine.checkpoint import stored_config
    from sparis.pipeline.reconstruct import run_mesh

    run_mesh(ctx.bundle, stored_config(ctx.bundle, ctx.recon.train.device))


def _metrics(ctx: StageContext) -> dict:
    from sparis.engine.checkpoint import stored_config
    from sparis.pipeline.reconstruct import run_metrics

    return run_metrics(ctx.bundle, recon=stored_config(ctx.bundle, ctx.recon.train.device))


STAGES: tuple[Stage, ...] = (
    Stage("input", 0.02, (), "images, cameras, extras, GT mesh (sparis.data.bundle)", _input),
    Stage("sampling", 0.01, ("input",), "selected views, normalisation (sparis.data.bundle)", _sampling),
    Stage("matches", 0.06, ("input", "sampling"), "matches of view pairs (sparis.priors.codec)", _matches),
    Stage("poses", 0.01, ("input", "sampling", "matches"), "the poses in use (sparis.data.bundle)", _poses),
    Stage(
        "priors",
        0.02,
        ("input", "sampling", "matches", "poses"),
        "the prior set (sparis.priors.codec)",
        _priors,
    ),
    Stage(
        "training",
        0.79,
        ("input", "sampling", "poses", "priors"),
        "checkpoint and its config (sparis.engine.checkpoint)",
        _training,
    ),
    Stage(
        "mesh", 0.06, ("input", "sampling", "poses", "priors", "training"), "mesh (sparis.mesh.codec)", _mesh
    ),
    Stage(
        "metrics",
        0.03,
        ("input", "sampling", "poses", "priors", "training", "mesh"),
        "values (sparis.metrics.codec)",
        _metrics,
    ),
)
#: Stage names in run order.
NAMES: tuple[str, ...] = tuple(s.name for s in STAGES)
#: Fraction of a whole job each stage takes.
WEIGHTS: dict[str, float] = {s.name: s.weight for s in STAGES}


def stage(name: str) -> Stage:
    for s in STAGES:
        if s.name == name:
            return s
    raise ValueError(f"unknown stage {name!r}; stages are {', '.join(NAMES)}")
