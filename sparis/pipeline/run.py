"""The whole job: the registry's stages (``sparis.pipeline.stages``) in order, resuming from the last
finished stage of a partial run. Used by ``sparis reconstruct`` and the job service."""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable
from pathlib import Path

from sparis.data.bundle import Bundle
from sparis.data.sampling import SamplingConfig
from sparis.engine.config import ReconstructionConfig, profile
from sparis.engine.trainer import Cancelled, Progress, resolve_device
from sparis.geometry.pose_refine import PoseRefineConfig
from sparis.mesh.codec import export_mesh, read_mesh
from sparis.metrics.codec import read_metrics
from sparis.pipeline import viewer
from sparis.pipeline.configtree import ConfigError, JobConfig, apply
from sparis.pipeline.options import JobOptions, OptionError
from sparis.pipeline.stages import NAMES, STAGES, StageContext
from sparis.priors.build import PriorConfig
from sparis.priors.matching import MatcherConfig


def configs(options: JobOptions) -> tuple[SamplingConfig, PriorConfig, ReconstructionConfig]:
    method = options.sampling or ("coverage" if options.views else "all")
    priors = PriorConfig(
        matcher=MatcherConfig(
            backend=options.matcher,
            onnx_model=options.onnx_model,
            device="cpu" if options.device == "auto" else options.device,
        ),
        use_angular_filter=options.angular_filter,
        poses=PoseRefineConfig() if options.refine_poses else None,
    )
    recon = profile(options.profile, options.ablation)
    train = dataclasses.replace(
        recon.train,
        device=options.device,
        **({"iterations": options.iterations} if options.iterations else {}),
    )
    resolved = JobConfig(
        SamplingConfig(method=method, views=options.views), priors, dataclasses.replace(recon, train=train)
    )
    if options.config:  # any field, by its dotted name, over what the options chose
        try:
            resolved = apply(resolved, options.config)
        except ConfigError as err:
            raise OptionError("invalid_option", f"config.{err.field}", err.message) from None
    return resolved.sampling, resolved.priors, resolved.recon


def reconstruct(
    input_path: Path,
    output: Path,
    options: JobOptions,
    gt_mesh: Path | None = None,
    report: Callable[[str, float, dict], None] | None = None,
    progress: Callable[[Progress], None] | None = None,
    started: Callable[[str], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
) -> dict:
    """Run (or resume) a job writing ``output/scene.zarr``, ``output/mesh.ply`` and ``output/metrics.json``.

    ``started(stage)`` and ``report(stage, seconds, info)`` are called as each stage starts and finishes;
    ``progress`` during matching and training. ``should_stop`` is polled between stages and during
    training; when it says stop, :class:`~sparis.engine.trainer.Cancelled` is raised (finished stages and
    the last checkpoint stay in the bundle).
    """
    output = Path(output)
    output.mkdir(parents=True, exist_ok=True)
    url = output / "scene.zarr"
    sampling, priors, recon = configs(options)
    resolve_device(recon.train.device)  # a device this machine lacks fails now, not after matching
    timings: dict[str, float] = {}

    def done(stage: str, start: float, info: dict | None = None) -> None:
        timings[stage] = round(time.perf_counter() - start, 2)
        if report:
            report(stage, timings[stage], info or {})

    if Path(input_path).suffix == ".zarr":
        bundle = Bundle.open(input_path, mode="a")
    elif (url / "zarr.json").exists():
        bundle = Bundle.open(url, mode="a")
    else:
        bundle = Bundle.create(url, stages=NAMES)
    losses = viewer.LossLog(output)

    def watched(p: Progress) -> None:
        if p.stage == "training" and p.phase != "warm_start":
            losses(p.iteration, p.total, p.losses, time.monotonic())
        if progress:
            progress(p)

    ctx = StageContext(bundle, Path(input_path), gt_mesh, sampling, priors, recon, watched, should_stop)
    for stage in STAGES:
        if bundle.is_complete(stage.name):
            continue
        if should_stop and should_stop():
            raise Cancelled(f"cancelled before stage {stage.name}")
        if started:
            started(stage.name)
        viewer.forget_from(output, stage.name, NAMES, resumed=bundle.status(stage.name) == "running")
        start = time.perf_counter()
        result = stage.run(ctx)
        viewer.write_after(bundle, output, stage.name)
        done(stage.name, start, result if isinstance(result, dict) else {})
    viewer.write_missing(bundle, output)
    export_mesh(read_mesh(bundle), output / "mesh.ply")
    values = read_metrics(bundle)
    metrics = {**values, "seconds": timings, "profile": options.profile}
    (output / "metrics.json").write_text(json.dumps(metrics, indent=1))
    from sparis.metrics.figures import FIGURES, write_figures  # matplotlib: only once a run has finished

    if timings or not all((output / name).exists() for name in FIGURES):  # a stage ran, or one is missing
        write_figures(bundle, output)
    return metrics


def pair_progress(progress: Callable[[Progress], None] | None) -> Callable[[int, int], None] | None:
    """Matching reports pairs done as :class:`Progress` of stage ``matches``."""
    if progress is None:
        return None
    begin = time.perf_counter()

    def report(done: int, total: int) -> None:
        spent = time.perf_counter() - begin
        eta = spent / done * (total - done) if done else 0.0
        progress(Progress("matches", done, total, {}, eta))

    return report
