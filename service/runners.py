"""Runners: what a job process does with a job. :class:`PipelineRunner` is the real one; :class:`FakeRunner`
walks the stages with a delay (and an optional failure) for fast API tests."""

from __future__ import annotations

import dataclasses
import json
import time
from pathlib import Path

from service.job_process import JobCanceled, JobContext, JobFailed
from service.store import STAGES
from service.uploads import dataset_path, model_path, scrub

MESH_FORMATS = ("ply", "obj", "glb")


class PipelineRunner:
    """Runs :func:`sparis.pipeline.run.reconstruct` on the job's input, resuming from its bundle."""

    def __init__(self, threads: int | None = None):
        self.threads = threads

    def run(self, ctx: JobContext) -> None:
        import torch

        from sparis.data.bundle import Bundle
        from sparis.engine.trainer import Cancelled, Progress
        from sparis.errors import SparisError
        from sparis.mesh.codec import export_mesh, read_mesh
        from sparis.pipeline.options import parse_options
        from sparis.pipeline.run import reconstruct

        threads = self.threads or ctx.threads
        if threads:
            torch.set_num_threads(threads)
        scene = ctx.output_dir / "scene.zarr"

        def progress(p: Progress) -> None:
            if p.phase == "warm_start":  # the stage's fraction counts rendering iterations only
                if p.iteration == p.total:
                    ctx.log(f"warm start: {p.total} fitting steps, loss {p.losses.get('total', 0):.4f}")
                return
            ctx.progress(p.stage, p.iteration / max(p.total, 1), p.eta_s)
            if p.stage == "training" and p.total >= 10 and p.iteration % max(p.total // 10, 1) == 0:
                ctx.log(f"training {p.iteration}/{p.total} loss {p.losses.get('total', 0):.4f}")

        try:
            options = parse_options(ctx.options)
            if options.onnx_model is not None:  # checked at commit; the file may have gone since
                path = model_path(options.onnx_model, ctx.input_dir, ctx.model_dir)
                if path is None:
                    raise JobFailed(
                        "model_not_found", f"onnx_model {options.onnx_model!r} is gone", "onnx_model"
                    )
                options = dataclasses.replace(options, onnx_model=str(path))
            if ctx.from_stage and (scene / "zarr.json").exists():
                Bundle.open(scene, mode="a").reset(ctx.from_stage)
                ctx.log(f"restart from stage {ctx.from_stage}: it and later stages are redone")
                ctx.store.clear_from_stage(ctx.job_id)
            metrics = reconstruct(
                ctx.input_dir,
                ctx.output_dir,
                options,
                gt_mesh=ctx.gt_mesh,
                report=lambda stage, seconds, info: ctx.done(stage, seconds),
                progress=progress,
                started=ctx.started,
                should_stop=ctx.cancelled,
            )
            mesh = read_mesh(Bundle.open(scene))
            for fmt in MESH_FORMATS[1:]:
                export_mesh(mesh, ctx.output_dir / f"mesh.{fmt}")
            ctx.result(metrics)
        except Cancelled:
            raise JobCanceled("canceled") from None
        except SparisError as err:  # every failure a user can act on has its own code
            file = dataset_path(err.file, ctx.input_dir) if err.file else None
            message = scrub(err.message, ctx.input_dir)
            raise JobFailed(err.code, message, field=err.field, file=file) from None


class FakeRunner:
    """Walks the stages, ``delay`` seconds each in ``steps`` progress steps; fails at ``fail_at``.

    Writes what the real runner writes (a one-triangle mesh in each format, metrics.json) so the API's
    download paths are exercised; honours cancel between steps; resumes after finished stages.
    """

    def __init__(
        self, delay: float = 0.05, steps: int = 4, fail_at: str | None = None, crash_at: str | None = None
    ):
        self.delay, self.steps, self.fail_at, self.crash_at = delay, steps, fail_at, crash_at

    def run(self, ctx: JobContext) -> None:
        import os

        ctx.output_dir.mkdir(parents=True, exist_ok=True)
        marker = ctx.output_dir / "fake_stages.json"
        finished = json.loads(marker.read_text()) if marker.exists() else []
        if ctx.from_stage in STAGES:
            finished = [s for s in finished if STAGES.index(s) < STAGES.index(ctx.from_stage)]
            ctx.store.clear_from_stage(ctx.job_id)
        for stage in STAGES:
            if stage in finished:
                continue
            ctx.started(stage)
            start = time.perf_counter()
            for step in range(self.steps):
                ctx.check()
                if stage == self.crash_at:
                    os._exit(9)  # a process that dies without a word (OOM-killed, segfault)
                if stage == self.fail_at:
                    raise JobFailed("fake_failure", f"the fake runner fails at stage {stage}")
                time.sleep(self.delay)
                ctx.progress(stage, (step + 1) / self.steps, eta_s=self.delay * (self.steps - step - 1))
            ctx.done(stage, time.perf_counter() - start)
            finished.append(stage)
            marker.write_text(json.dumps(finished))
        _write_fake_outputs(ctx.output_dir)
        ctx.result(json.loads((ctx.output_dir / "metrics.json").read_text()))


def _write_fake_outputs(out: Path) -> None:
    (out / "mesh.ply").write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    )
    (out / "mesh.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (out / "mesh.glb").write_bytes(b"glTF\x02\x00\x00\x00\x0c\x00\x00\x00")
    scene = out / "scene.zarr"
    scene.mkdir(exist_ok=True)
    (scene / "zarr.json").write_text('{"zarr_format": 3, "node_type": "group", "attributes": {}}')
    (out / "metrics.json").write_text(json.dumps({"fscore": 0.5, "faces": 1}))
