"""The jobs API's use cases, between the routes (HTTP in, JSON out) and the job store: each takes a job
the caller may see and does one thing, or raises :class:`~service.errors.ApiError` with the answer."""

from __future__ import annotations

import json
import shutil
import time
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

from starlette.concurrency import run_in_threadpool
from starlette.datastructures import FormData, UploadFile

from service import uploads
from service.auth import Principal
from service.errors import ApiError, not_found
from service.settings import Settings
from service.storage import JobFiles, JobPaths, StorageError, job_paths
from service.store import STAGES, TERMINAL, Job, JobStore, Status

FORM_PARTS = {"files", "archive", "options", "gt_mesh"}


#: seconds a running job may show no stage, then no progress, before ``waiting`` says why
STARTING_S, STARVED_S = 10.0, 60.0


class Jobs:
    """One request's view of the service: its store, settings, job files and executor."""

    def __init__(self, store: JobStore, settings: Settings, files: JobFiles, executor: Any):
        self.store, self.settings, self.files, self.executor = store, settings, files, executor

    # --- lookups and checks ----------------------------------------------------------------------------

    def owned(self, caller: Principal, job_id: str) -> Job:
        """The job, if the caller may see it (404 when it does not exist, 403 when it is another's)."""
        job = self.store.get(job_id)
        if job is None:
            raise not_found()
        if not caller.may_see(job):
            raise ApiError(403, "forbidden", "this job belongs to another token")
        return job

    def reload(self, job: Job) -> Job:
        fresh = self.store.get(job.id)
        if fresh is None:
            raise not_found()
        return fresh

    def paths(self, job_id: str) -> JobPaths:
        return job_paths(self.settings.data_dir, job_id)

    def check_disk(self) -> None:
        self.settings.data_dir.mkdir(parents=True, exist_ok=True)
        if shutil.disk_usage(self.settings.data_dir).free < self.settings.min_free_bytes:
            raise ApiError(507, "insufficient_storage", "the server's disk is nearly full; try again later")

    def waiting(self, job: Job, now: float | None = None) -> str | None:
        """Why a job shows no progress, in words (None when it is moving or finished)."""
        now = time.time() if now is None else now
        if job.status == Status.QUEUED:
            ahead = self.store.ahead(job.id)
            if self.settings.executor == "embedded":
                running = self.store.count(Status.RUNNING)
                return f"waiting for a slot: {running} of {self.settings.slots} running, {ahead} queued ahead"
            return f"waiting for a worker: {ahead} queued ahead"
        if job.status != Status.RUNNING:
            return None
        quiet = now - job.updated
        busy = f"job processes run at nice {self.settings.job_nice}" + (
            " under SCHED_IDLE (CPU only when the machine is otherwise idle)"
            if self.settings.job_sched_idle
            else ""
        )
        if job.stage is None and quiet > STARTING_S:
            return f"started {quiet:.0f} s ago, no stage yet: the job process is waiting for CPU ({busy})"
        if quiet > STARVED_S:
            return (
                f"no progress reported for {quiet:.0f} s: a stage without steps, or a busy machine ({busy})"
            )
        return None

    def check_queue(self) -> None:
        if self.store.count(Status.QUEUED) >= self.settings.max_queued:
            limit = self.settings.max_queued
            raise ApiError(429, "queue_full", f"{limit} jobs are waiting; try again later")

    @staticmethod
    def options(values: Any) -> dict:
        """Job options checked before anything is stored (422 naming the option)."""
        from sparis.pipeline.options import OptionError, parse_options

        try:
            options = parse_options(values)
        except OptionError as err:
            raise ApiError(422, err.code, err.message, field=f"options.{err.field}") from None
        if options.onnx_model is not None:
            try:  # a server path is never taken: a model uploaded with the job or in the model folder
                uploads.safe_name(options.onnx_model, field="options.onnx_model")
            except ApiError:
                raise ApiError(
                    422,
                    "invalid_option",
                    "onnx_model names a model uploaded with the job (e.g. models/matcher.onnx) or one in "
                    "the server's model folder, not a path on the server",
                    field="options.onnx_model",
                ) from None
        return dict(values)

    # --- submission ------------------------------------------------------------------------------------

    def create_empty(self, options: Any, caller: Principal) -> Job:
        """A job with no files yet (the resumable path: files one by one, then commit)."""
        return self.store.create(self.options(options), caller.owner)

    async def submit(self, form: FormData, caller: Principal) -> Job:
        """A one-shot multipart submission: files or one archive, options, an optional GT mesh; validated
        and queued at once when it has files. A submission that fails leaves nothing behind."""
        unknown = sorted(set(form.keys()) - FORM_PARTS)
        if unknown:
            raise ApiError(422, "unknown_part", f"unknown form part {unknown[0]!r}", field=unknown[0])
        raw = form.get("options") or "{}"
        if isinstance(raw, UploadFile):
            raw = (await raw.read()).decode("utf-8", "replace")
        try:
            values = json.loads(raw)
        except (ValueError, RecursionError):  # RecursionError: nesting deeper than the parser's stack
            raise ApiError(422, "invalid_options", "options must be a JSON object", field="options") from None
        options = self.options(values)
        files = [f for f in form.getlist("files") if isinstance(f, UploadFile)]
        archives = [f for f in form.getlist("archive") if isinstance(f, UploadFile)]
        if len(form.getlist("files")) != len(files):
            raise ApiError(422, "invalid_part", "files parts must be files with a filename", field="files")
        if (files and archives) or len(archives) > 1:
            raise ApiError(
                422, "invalid_part", "send either files parts or one archive part", field="archive"
            )
        names = [uploads.safe_name(f.filename or "") for f in files]
        uploads.path_conflicts(names)
        mesh = form.get("gt_mesh")
        if mesh is not None and not isinstance(mesh, UploadFile):
            raise ApiError(422, "invalid_part", "gt_mesh must be a file", field="gt_mesh")
        if isinstance(mesh, UploadFile):
            suffix = Path(mesh.filename or "").suffix.lower()
            if suffix not in uploads.MESH_SUFFIXES:
                raise ApiError(422, "invalid_gt_mesh", "gt_mesh must be a .ply or .obj file", field="gt_mesh")
        if files or archives:
            self.check_queue()
        # store writes and big files go to a thread: an fsync behind a disk busy with an upload would
        # stall the event loop, and every client's status poll with it
        job = await run_in_threadpool(self.store.create, options, caller.owner)
        paths = self.paths(job.id)
        try:
            budget = self.settings.max_upload_bytes
            for name, part in zip(names, files, strict=True):
                size, sha = await run_in_threadpool(
                    uploads.write_file, part.file, paths.input / name, budget, name
                )
                budget -= size
                await run_in_threadpool(self.store.put_file, job.id, name, size, sha)
            if archives:
                name = uploads.safe_name(archives[0].filename or "archive.zip", field="archive")
                dest = paths.upload / Path(name).name
                size, sha = await run_in_threadpool(uploads.write_file, archives[0].file, dest, budget, name)
                await run_in_threadpool(self.store.put_file, job.id, f"archive:{Path(name).name}", size, sha)
                await run_in_threadpool(self._extract, job.id, dest, paths.input)
            if isinstance(mesh, UploadFile):
                dest = paths.root / f"gt_mesh{Path(mesh.filename or '').suffix.lower()}"
                await run_in_threadpool(uploads.write_file, mesh.file, dest, budget, "gt_mesh")
            if files or archives:
                job = await self.commit(job)
        except BaseException:
            # a one-shot submission that fails, whatever failed, leaves nothing behind
            await run_in_threadpool(self._forget, job.id, paths.root)
            raise
        return job

    def _forget(self, job_id: str, root: Path) -> None:
        self.store.delete(job_id)
        uploads.remove_tree(root)

    def _extract(self, job_id: str, archive: Path, dest: Path) -> None:
        for name, size, sha in uploads.extract_archive(archive, dest, self.settings):
            self.store.put_file(job_id, name, size, sha)

    async def put_file(
        self, job: Job, name: str, body: AsyncIterator[bytes], sha256: str | None
    ) -> tuple[str, int, str]:
        """One dataset file (or the GT mesh as ``_gt_mesh.ply``/``.obj``) of an uploading job; the same
        name again replaces it. Returns the stored name, size and sha256."""
        if job.status != Status.UPLOADING:
            raise ApiError(409, "wrong_state", f"job is {job.status}; files can only be added before commit")
        self.check_disk()
        name = uploads.safe_name(name)
        paths = self.paths(job.id)
        if name in ("_gt_mesh.ply", "_gt_mesh.obj"):
            dest = paths.root / f"gt_mesh{Path(name).suffix}"
        else:
            dest = paths.input / name
        limit = self.settings.max_upload_bytes
        existing = {f["name"]: f["size"] for f in self.store.files(job.id)}
        budget = limit - (self.store.upload_bytes(job.id) - existing.get(name, 0))

        def admit(size: int, sha: str) -> bool:  # parallel uploads may have used the budget meanwhile
            return self.store.reserve_file(job.id, name, size, sha, limit)

        size, sha = await uploads.write_stream(body, dest, budget, name, sha256, admit)
        return name, size, sha

    async def commit(self, job: Job) -> Job:
        """Validate what was uploaded and queue the job; a failed validation leaves the upload in place."""
        if job.status != Status.UPLOADING:
            raise ApiError(409, "wrong_state", f"job is {job.status}, not uploading")
        paths = self.paths(job.id)
        self.check_queue()
        if not paths.input.is_dir():
            raise ApiError(409, "no_files", "no dataset files were uploaded")
        summary = await run_in_threadpool(uploads.validate_dataset, paths.input, self.settings)
        self.check_views(job, summary["views"])
        model = job.options.get("onnx_model")
        if model is not None and uploads.model_path(model, paths.input, self.settings.model_dir) is None:
            raise ApiError(
                422,
                "model_not_found",
                f"onnx_model {model!r} is neither uploaded with this job nor in the server's model folder",
                field="options.onnx_model",
            )
        gt = sorted(paths.root.glob("gt_mesh.*"))
        if gt:
            summary["gt_mesh"] = await run_in_threadpool(uploads.validate_mesh, gt[0])
        summary["bytes"] = await run_in_threadpool(self.store.upload_bytes, job.id)
        if self.files.remote:  # workers read the input from the object store
            try:
                for part in ["input", *(g.name for g in gt)]:
                    await run_in_threadpool(self.files.push, job.id, part)
            except StorageError as err:
                raise ApiError(503, "storage_unavailable", f"{err}; nothing was queued, try again") from None
        if not await run_in_threadpool(self.store.queue, job.id, summary):
            raise ApiError(409, "wrong_state", "job is no longer uploading")
        await run_in_threadpool(
            self.store.log, job.id, f"queued: {summary['views']} views ({summary['format']})"
        )
        self.executor.notify()
        return self.reload(job)

    @staticmethod
    def check_views(job: Job, available: int) -> None:
        """What the method cannot do is refused before it is queued (422)."""
        if available < 2:
            raise ApiError(
                422,
                "too_few_views",
                f"the dataset has {available} view; reconstruction needs at least 2 overlapping views",
            )
        asked = job.options.get("views")
        if asked is not None and asked > available:
            raise ApiError(
                422,
                "invalid_option",
                f"views={asked}, but the dataset has {available} views",
                field="options.views",
            )

    # --- control ---------------------------------------------------------------------------------------

    def cancel(self, job: Job) -> Job:
        """A queued job ends now; a running one stops at its next check (then is terminated)."""
        if job.status in TERMINAL:
            raise ApiError(409, "wrong_state", f"job already {job.status}")
        self.store.request_cancel(job.id)
        self.store.log(job.id, "cancel requested")
        self.executor.notify()
        return self.reload(job)

    def restart(self, job: Job, from_stage: str | None) -> Job:
        """Queue a finished job again: it resumes from its last finished stage, or redoes ``from_stage``."""
        if from_stage is not None and from_stage not in STAGES:
            raise ApiError(
                422, "invalid_stage", f"from_stage must be one of {', '.join(STAGES)}", field="from_stage"
            )
        if job.status not in TERMINAL:
            raise ApiError(409, "wrong_state", f"job is {job.status}; only a finished job can be restarted")
        if job.input is None:
            raise ApiError(409, "wrong_state", "job was never committed: it has no dataset to run on")
        self.check_queue()
        if not self.store.queue(job.id, from_stage=from_stage):
            raise ApiError(409, "wrong_state", "job changed state; try again")
        self.store.log(job.id, f"restarted{f' from stage {from_stage}' if from_stage else ''}")
        (self.paths(job.id).root / "bundle.zip").unlink(missing_ok=True)
        self.executor.notify()
        return self.reload(job)

    def delete(self, job: Job) -> None:
        """A job and its files (409 while it runs: cancel it first)."""
        if job.status in (Status.RUNNING, Status.QUEUED):
            raise ApiError(409, "wrong_state", f"job is {job.status}; cancel it first")
        try:
            self.files.delete(job.id)
        except StorageError as err:
            raise ApiError(503, "storage_unavailable", f"{err}; the job is kept, delete again") from None
        self.store.delete(job.id)

    def ready(self, job: Job) -> JobPaths:
        """The folders of a succeeded job, its results local (fetched from the object store if needed)."""
        if job.status != Status.SUCCEEDED:
            raise ApiError(409, "not_ready", f"job is {job.status}; results exist once it has succeeded")
        try:
            self.files.results(job.id, f"{job.finished}")
        except StorageError as err:
            raise ApiError(503, "storage_unavailable", str(err)) from None
        return self.paths(job.id)
