"""The whole job: input -> sampling -> matches -> priors -> training -> mesh -> metrics, resuming from the
last finished stage of a partial run. Used by ``sparis reconstruct`` (and later by the job service)."""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable
from pathlib import Path

from sparis.data.bundle import Bundle, read_attr
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.engine.config import ReconstructionConfig, profile
from sparis.engine.trainer import Cancelled, Progress
from sparis.pipeline.ingest import run_input
from sparis.pipeline.options import JobOptions
from sparis.pipeline.priors import run_matches, run_priors
from sparis.pipeline.reconstruct import bundle_mesh, export_mesh, run_mesh, run_metrics, run_training
from sparis.pipeline.views import run_sampling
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
    )
    recon = profile(options.profile, options.ablation)
    train = dataclasses.replace(
        recon.train,
        device=options.device,
        **({"iterations": options.iterations} if options.iterations else {}),
    )
    return SamplingConfig(method=method, views=options.views), priors, dataclasses.replace(recon, train=train)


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
        bundle = Bundle.create(url)
    if not bundle.is_complete("input"):
        if started:
            started("input")
        start = time.perf_counter()
        run_input(bundle, load_dataset(Path(input_path)), gt_mesh=gt_mesh)
        done("input", start)
    steps: list[tuple[str, Callable[[], object]]] = [
        ("sampling", lambda: run_sampling(bundle, sampling)),
        ("matches", lambda: run_matches(bundle, priors, _pair_progress(progress))),
        ("priors", lambda: run_priors(bundle, priors)),
        ("training", lambda: run_training(bundle, recon, progress, should_stop)),
        ("mesh", lambda: run_mesh(bundle, recon)),
        ("metrics", lambda: run_metrics(bundle, recon=recon)),
    ]
    for stage, fn in steps:
        if bundle.is_complete(stage):
            continue
        if should_stop and should_stop():
            raise Cancelled(f"cancelled before stage {stage}")
        if started:
            started(stage)
        start = time.perf_counter()
        result = fn()
        done(stage, start, result if isinstance(result, dict) else {})
    export_mesh(bundle_mesh(bundle), output / "mesh.ply")
    values: dict = read_attr(bundle.require("metrics"), "values", {})
    metrics = {**values, "seconds": timings, "profile": options.profile}
    (output / "metrics.json").write_text(json.dumps(metrics, indent=1))
    return metrics


def _pair_progress(progress: Callable[[Progress], None] | None) -> Callable[[int, int], None] | None:
    """Matching reports pairs done as :class:`Progress` of stage ``matches``."""
    if progress is None:
        return None
    begin = time.perf_counter()

    def report(done: int, total: int) -> None:
        spent = time.perf_counter() - begin
        eta = spent / done * (total - done) if done else 0.0
        progress(Progress("matches", done, total, {}, eta))

    return report
