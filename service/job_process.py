"""What runs one job, in a process of its own: the embedded executor's spawned child or a Celery
worker's. Reads the job from the store, runs the configured runner, writes status, progress and logs
back. Torch is imported here (by the runner), never in the API process."""

from __future__ import annotations

import contextlib
import fcntl
import importlib
import logging
import os
import threading
import time
import traceback
from collections.abc import Iterator
from pathlib import Path
from typing import Any, Protocol

from service.settings import Settings
from service.storage import JobFiles, StorageError, Syncer, job_paths
from service.store import Job, JobError, JobStore, Status

log = logging.getLogger("sparis.job")
#: Seconds between heartbeats (which also pick up a cancel request).
HEARTBEAT_S = 2.0
#: Least seconds between two progress writes of one stage.
PROGRESS_EVERY_S = 0.5


class JobFailed(Exception):
    """The job cannot succeed (bad input, unavailable matcher...): a stable code and a message."""

    def __init__(self, code: str, message: str, field: str | None = None, file: str | None = None):
        super().__init__(message)
        self.error = JobError(code, message, field, file)


class JobCanceled(Exception):
    """The job stopped because its cancel was requested."""


class JobContext:
    """What a runner sees of its job: paths, options, and the calls that report back."""

    def __init__(
        self,
        store: JobStore,
        job: Job,
        data_dir: Path,
        threads: int | None = None,
        sync: Syncer | None = None,
        model_dir: Path | None = None,
    ):
        self.store, self.job_id = store, job.id
        self.model_dir = model_dir  #: the operator's model folder (``onnx_model`` names resolve there too)
        self.sync = sync  #: pushes output/ to the object store (None: no object store)
        self.threads = threads  #: torch threads for the job (None: torch's default)
        self.options: dict[str, Any] = job.options
        self.from_stage: str | None = job.from_stage
        paths = job_paths(data_dir, self.job_id)
        self.input_dir, self.output_dir = paths.input, paths.output
        self._root = paths.root
        self._cancel = job.cancel_requested
        self.worker: str | None = job.worker
        self._last: dict[str, float] = {}
        self._stop = threading.Event()
        self._beat = threading.Thread(target=self._heartbeat, daemon=True)
        self._beat.start()

    @property
    def gt_mesh(self) -> Path | None:
        gt = sorted(self._root.glob("gt_mesh.*"))
        return gt[0] if gt else None

    def _heartbeat(self) -> None:
        while not self._stop.wait(HEARTBEAT_S):
            try:
                cancel = self.store.beat(self.job_id, self.worker)
            except Exception:  # a busy or briefly unreachable database must not kill the job
                continue
            if cancel is None:  # re-queued after a missed lease and maybe taken by another worker
                log.error("job %s is no longer ours (lease lost): stopping", self.job_id)
                os._exit(4)
            self._cancel = cancel

    def close(self) -> None:
        self._stop.set()

    def cancelled(self) -> bool:
        return self._cancel

    def check(self) -> None:
        if self._cancel:
            raise JobCanceled("canceled")

    def log(self, line: str) -> None:
        self.store.log(self.job_id, line)

    def started(self, stage: str) -> None:
        self.log(f"stage {stage} started")
        self.progress(stage, 0.0, force=True)

    def progress(self, stage: str, fraction: float, eta_s: float | None = None, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._last.get(stage, 0.0) < PROGRESS_EVERY_S and fraction < 1:
            return
        self._last[stage] = now
        self._cancel = bool(self.store.progress(self.job_id, stage, fraction, eta_s))
        if self.sync is not None:  # between two steps of the stage: the bundle on disk is consistent
            self.sync.maybe()

    def result(self, metrics: dict[str, Any]) -> None:
        """Keep the headline of a finished run's metrics with the job (the list shows them)."""
        self.store.set_result(self.job_id, headline(metrics))

    def done(self, stage: str, seconds: float) -> None:
        if self.sync is not None:  # the finished stage reaches the store before the job table says so
            self.sync.now()
        self.store.stage_done(self.job_id, stage, seconds)
        self.log(f"stage {stage} finished in {seconds:.1f} s")


#: the metrics a job's ``result`` keeps
HEADLINE = ("fscore", "precision", "recall", "accuracy", "completeness", "threshold")


def headline(metrics: dict[str, Any]) -> dict[str, Any]:
    """The few numbers of a run's metrics a job list shows (JSON-safe: an infinite distance is None)."""
    out: dict[str, Any] = {}
    for key in HEADLINE:
        value = metrics.get(key)
        if isinstance(value, (int, float)):
            out[key] = round(float(value), 5) if abs(value) != float("inf") else None
    faces = (metrics.get("mesh") or {}).get("faces", metrics.get("faces"))
    if isinstance(faces, int):
        out["faces"] = faces
    return out


def fetch_job(files: JobFiles, job_id: str) -> None:
    """Before a run, with an object store: the job's input and GT mesh (once; they never change after
    commit) and its output as the store has it (the bundle of earlier attempts, or nothing)."""
    if not files.remote:
        return
    local = files.local(job_id)
    for part in sorted(files.parts(job_id) | {"output"}):
        if part == "output" or not (local / part).exists():
            files.pull(job_id, part)  # output absent from the store: a stale local copy is dropped


class Runner(Protocol):
    def run(self, ctx: JobContext) -> None: ...


def load_runner(spec: str, kwargs: dict) -> Runner:
    module, _, name = spec.partition(":")
    return getattr(importlib.import_module(module), name)(**kwargs)


@contextlib.contextmanager
def job_lock(root: Path) -> Iterator[None]:
    """One process per job: a restarted server's new process waits for an orphan of the old one to die."""
    root.mkdir(parents=True, exist_ok=True)
    with open(root / ".lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        yield


def execute(store: JobStore, settings: Settings, job_id: str) -> str | None:
    """Run a claimed (``running``) job to its end; returns the final status (None: not ours to run)."""
    job = store.get(job_id)
    if job is None or job.status != Status.RUNNING:
        return None
    files = settings.job_files()
    sync = Syncer(files, job_id, settings.storage_sync_s) if files.remote else None
    ctx = JobContext(
        store, job, settings.data_dir, threads=settings.job_threads, sync=sync, model_dir=settings.model_dir
    )
    status, fetched = Status.FAILED, False
    error: JobError | None = None
    try:
        fetch_job(files, job_id)  # with the heartbeat running: a large download is not a lost worker
        fetched = True
        if job.attempts > 1:
            ctx.log(f"attempt {job.attempts}: resuming from the last finished stage")
        load_runner(settings.runner, settings.runner_args).run(ctx)
        status = Status.SUCCEEDED
    except JobCanceled:
        status = Status.CANCELED
    except JobFailed as err:
        error = err.error
        ctx.log(f"failed: {err.error.code}: {err.error.message}")
    except StorageError as err:
        error = JobError("storage_unavailable", str(err))
        ctx.log(f"failed: {err}")
    except Exception as err:
        log.error("job %s failed:\n%s", job_id, traceback.format_exc())
        error = JobError("internal_error", f"{type(err).__name__}: {err}")
        ctx.log(f"failed: internal error: {type(err).__name__}: {err}")
    if sync is not None and fetched:  # (a failed fetch must not overwrite the store with a stale copy)
        try:  # results reach the store before the job is marked finished, with the heartbeat running
            sync.now()
        except StorageError as err:
            status, error = Status.FAILED, JobError("storage_unavailable", str(err))
            ctx.log(f"failed: {err}")
    ctx.close()
    store.finish(job_id, status, error)
    ctx.log(f"job {status}")
    return status


#: A job whose process dies without finishing it is retried until it has died this many times (a
#: server restart or stop that terminates it does not count).
MAX_ATTEMPTS = 3


def settle(
    store: JobStore, settings: Settings, job_id: str, exitcode: int | None, overtime: bool
) -> str | None:
    """After a job's process exited: leave a job it finished alone; otherwise fail it for running
    too long, mark it canceled, queue it again, or fail it after :data:`MAX_ATTEMPTS` deaths."""
    job = store.get(job_id)
    if job is None or job.status != Status.RUNNING:
        return job.status if job else None
    if overtime:
        message = f"the job ran past the limit of {settings.max_runtime_s:.0f} s"
        store.finish(job_id, Status.FAILED, JobError("runtime_exceeded", message))
    elif job.cancel_requested:
        store.finish(job_id, Status.CANCELED)
        store.log(job_id, "job canceled (process terminated)")
    elif job.crashes + 1 < MAX_ATTEMPTS:
        store.requeue(job_id, crashed=True)
        store.log(job_id, f"job process died (exit code {exitcode}); queued again")
    else:
        store.crashed(job_id)
        message = f"the job process died {job.crashes + 1} times (last exit code {exitcode})"
        store.finish(job_id, Status.FAILED, JobError("worker_crashed", message))
    settled = store.get(job_id)
    return settled.status if settled else None


def _watch_parent() -> None:
    """Exit when the process that spawned us dies (kill -9 of the server): the restarted server resumes."""
    parent = os.getppid()

    def watch() -> None:
        while True:
            time.sleep(0.5)
            if os.getppid() != parent:
                os._exit(3)

    threading.Thread(target=watch, daemon=True).start()


def lower_priority(settings: Settings) -> None:
    """Training yields the CPU to the API process (and its threads, created later, inherit this)."""
    if settings.job_nice:
        os.nice(settings.job_nice)
    if settings.job_sched_idle and hasattr(os, "sched_setscheduler"):
        with contextlib.suppress(OSError):
            os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))


def child_main(settings_data: dict, job_id: str) -> None:
    """Entry point of the embedded executor's spawned process."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    _watch_parent()
    settings = Settings(**settings_data)
    lower_priority(settings)
    store = JobStore(settings.resolved_database_url())
    with job_lock(job_paths(settings.data_dir, job_id).root):
        execute(store, settings, job_id)
