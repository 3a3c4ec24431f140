"""The whole job: input -> sampling -> matches -> priors -> training -> mesh -> metrics, resuming from the
last finished stage of a partial run. Used by ``sparis reconstruct`` (and later by the job service)."""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from sparis.data.bundle import Bundle, read_attr
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.engine.config import ReconstructionConfig, profile
from sparis.engine.trainer import Progress
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_priors
from sparis.pipeline.reconstruct import bundle_mesh, export_mesh, run_mesh, run_metrics, run_training
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig
from sparis.priors.matching import MatcherConfig


@dataclass(frozen=True)
class JobOptions:
    """What a user chooses for a reconstruction (the CLI flags and, later, the job options)."""

    profile: str = "fast"  #: smoke | fast | paper
    views: int | None = None  #: number of views to use (None: all)
    sampling: str | None = None  #: all | uniform | coverage (default: coverage with views, else all)
    matcher: str = "xfeat"  #: xfeat | sift | onnx
    onnx_model: str | None = None  #: dense matcher model for matcher onnx
    iterations: int | None = None  #: override the profile's training iterations
    ablation: str | None = None  #: a loss ablation (sparis.engine.config.ABLATIONS)
    angular_filter: bool = True  #: False: the "without angular filter" ablation
    device: str = "auto"  #: torch device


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
) -> dict:
    """Run (or resume) a job writing ``output/scene.zarr``, ``output/mesh.ply`` and ``output/metrics.json``.

    ``report(stage, seconds, info)`` is called as each stage finishes; ``progress`` during training.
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
        start = time.perf_counter()
        run_input(bundle, load_dataset(Path(input_path)), gt_mesh=gt_mesh)
        done("input", start)
    steps: list[tuple[str, Callable[[], object]]] = [
        ("sampling", lambda: run_sampling(bundle, sampling)),
        ("matches", lambda: run_matches(bundle, priors)),
        ("priors", lambda: run_priors(bundle, priors)),
        ("training", lambda: run_training(bundle, recon, progress)),
        ("mesh", lambda: run_mesh(bundle, recon)),
        ("metrics", lambda: run_metrics(bundle)),
    ]
    for stage, fn in steps:
        if bundle.is_complete(stage):
            continue
        start = time.perf_counter()
        result = fn()
        done(stage, start, result if isinstance(result, dict) else {})
    export_mesh(bundle_mesh(bundle), output / "mesh.ply")
    values: dict = read_attr(bundle.require("metrics"), "values", {})
    metrics = {**values, "seconds": timings, "profile": options.profile}
    (output / "metrics.json").write_text(json.dumps(metrics, indent=1))
    return metrics
