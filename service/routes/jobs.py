"""``/v1/jobs``: submit (one-shot multipart or resumable per-file), inspect, control, fetch results."""

from __future__ import annotations

import asyncio
import json
import os
import shutil
import zipfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Header, Query, Request
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile

from service import uploads
from service.auth import Principal, principal
from service.errors import ApiError, not_found
from service.schemas import (
    CreateRequest,
    FileInfo,
    FileList,
    Job,
    JobList,
    LogList,
    RestartRequest,
    job_dict,
    job_view,
)
from service.storage import StorageError, job_paths
from service.store import STAGES, STATUSES, TERMINAL, JobStore, Status

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])
Caller = Annotated[Principal, Depends(principal)]
MEDIA = {"ply": "application/x-ply", "obj": "model/obj", "glb": "model/gltf-binary"}

_MULTIPART_DOC: dict[str, Any] = {
    "requestBody": {
        "content": {
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "properties": {
                        "files": {
                            "type": "array",
                            "items": {"type": "string", "format": "binary"},
                            "description": "dataset files; each filename is its path inside the dataset",
                        },
                        "archive": {
                            "type": "string",
                            "format": "binary",
                            "description": ".zip or .tar of a dataset",
                        },
                        "options": {
                            "type": "string",
                            "description": "JSON object of job options (GET /v1/options)",
                        },
                        "gt_mesh": {
                            "type": "string",
                            "format": "binary",
                            "description": "PLY/OBJ, input world frame",
                        },
                    },
                }
            },
            "application/json": {"schema": {"$ref": "#/components/schemas/CreateRequest"}},
        }
    }
}


def _store(request: Request) -> JobStore:
    return request.app.state.store


def _job(request: Request, caller: Principal, job_id: str) -> dict:
    job = _store(request).get(job_id)
    if job is None:
        raise not_found()
    if not caller.may_see(job):
        raise ApiError(403, "forbidden", "this job belongs to another token")
    return job


def _paths(request: Request, job_id: str) -> dict[str, Path]:
    return job_paths(request.app.state.settings.data_dir, job_id)


def _check_disk(request: Request) -> None:
    settings = request.app.state.settings
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    if shutil.disk_usage(settings.data_dir).free < settings.min_free_bytes:
        raise ApiError(507, "insufficient_storage", "the server's disk is nearly full; try again later")


def _check_queue(request: Request) -> None:
    settings = request.app.state.settings
    if _store(request).count(Status.QUEUED) >= settings.max_queued:
        raise ApiError(429, "queue_full", f"{settings.max_queued} jobs are waiting; try again later")


def _options(values: Any) -> dict:
    from sparis.pipeline.options import OptionError, parse_options

    try:
        parse_options(values)
    except OptionError as err:
        raise ApiError(422, err.code, err.message, field=f"options.{err.field}") from None
    return dict(values)


def _created(job: dict) -> JSONResponse:
    body = job_view(job).model_dump(mode="json")
    return JSONResponse(body, status_code=201, headers={"Location": f"/v1/jobs/{job['id']}"})


async def _commit(request: Request, job: dict) -> dict:
    """Validate what was uploaded and queue the job; a failed validation leaves the upload in place."""
    settings = request.app.state.settings
    paths = _paths(request, job["id"])
    _check_queue(request)
    if not paths["input"].is_dir():
        raise ApiError(409, "no_files", "no dataset files were uploaded")
    summary = await run_in_threadpool(uploads.validate_dataset, paths["input"], settings)
    gt = sorted(paths["root"].glob("gt_mesh.*"))
    if gt:
        summary["gt_mesh"] = await run_in_threadpool(uploads.validate_mesh, gt[0])
    summary["bytes"] = _store(request).upload_bytes(job["id"])
    files = request.app.state.files
    if files.remote:  # workers read the input from the object store
        try:
            for part in ["input", *(g.name for g in gt)]:
                await run_in_threadpool(files.push, job["id"], part)
        except StorageError as err:
            raise ApiError(503, "storage_unavailable", f"{err}; nothing was queued, try again") from None
    if not _store(request).queue(job["id"], summary):
        raise ApiError(409, "wrong_state", "job is no longer uploading")
    _store(request).log(job["id"], f"queued: {summary['views']} views ({summary['format']})")
    request.app.state.executor.notify()
    queued = _store(request).get(job["id"])
    assert queued is not None
    return queued


@router.post("", status_code=201, response_model=Job, openapi_extra=_MULTIPART_DOC)
async def create_job(request: Request, caller: Caller) -> JSONResponse:
    """Submit a job. Multipart with ``files`` or ``archive``: validated and queued at once (201, queued).
    Without files (multipart or JSON ``{"options": ...}``): an empty job for the resumable path
    (201, uploading): ``PUT /v1/jobs/{id}/files/{name}`` then ``POST /v1/jobs/{id}/commit``."""
    settings = request.app.state.settings
    store = _store(request)
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    length = int(request.headers.get("content-length") or 0)
    if length > settings.max_upload_bytes:
        raise ApiError(
            413, "upload_too_large", f"upload exceeds the limit of {settings.max_upload_bytes} bytes"
        )
    if kind == "application/json":
        try:
            body = CreateRequest.model_validate(json.loads(await request.body() or b"{}"))
        except (ValueError, TypeError) as err:
            raise ApiError(422, "invalid_request", f'body must be {{"options": {{...}}}} ({err})') from None
        job = store.create(_options(body.options), caller.owner)
        return _created(job)
    if kind != "multipart/form-data":
        raise ApiError(
            415, "unsupported_media_type", "send multipart/form-data (files/archive/options) or JSON"
        )
    _check_disk(request)
    try:
        form = await request.form(max_files=20 * settings.max_images + 10, max_fields=100)
    except Exception as err:  # malformed multipart
        raise ApiError(400, "invalid_multipart", f"cannot parse the multipart body ({err})") from None
    try:
        unknown = sorted(set(form.keys()) - {"files", "archive", "options", "gt_mesh"})
        if unknown:
            raise ApiError(422, "unknown_part", f"unknown form part {unknown[0]!r}", field=unknown[0])
        raw = form.get("options") or "{}"
        if isinstance(raw, UploadFile):
            raw = (await raw.read()).decode("utf-8", "replace")
        try:
            values = json.loads(raw)
        except ValueError:
            raise ApiError(422, "invalid_options", "options must be a JSON object", field="options") from None
        options = _options(values)
        files = [f for f in form.getlist("files") if isinstance(f, UploadFile)]
        archives = [f for f in form.getlist("archive") if isinstance(f, UploadFile)]
        if len(form.getlist("files")) != len(files):
            raise ApiError(422, "invalid_part", "files parts must be files with a filename", field="files")
        if (files and archives) or len(archives) > 1:
            raise ApiError(
                422, "invalid_part", "send either files parts or one archive part", field="archive"
            )
        names = [uploads.safe_name(f.filename or "") for f in files]
        mesh = form.get("gt_mesh")
        if mesh is not None and not isinstance(mesh, UploadFile):
            raise ApiError(422, "invalid_part", "gt_mesh must be a file", field="gt_mesh")
        if isinstance(mesh, UploadFile):
            suffix = Path(mesh.filename or "").suffix.lower()
            if suffix not in uploads.MESH_SUFFIXES:
                raise ApiError(422, "invalid_gt_mesh", "gt_mesh must be a .ply or .obj file", field="gt_mesh")
        if files or archives:
            _check_queue(request)
        job = store.create(options, caller.owner)
        paths = _paths(request, job["id"])
        try:
            budget = settings.max_upload_bytes
            for name, part in zip(names, files, strict=True):
                size, sha = await run_in_threadpool(
                    uploads.write_file, part.file, paths["input"] / name, budget, name
                )
                budget -= size
                store.put_file(job["id"], name, size, sha)
            if archives:
                name = uploads.safe_name(archives[0].filename or "archive.zip", field="archive")
                dest = paths["upload"] / Path(name).name
                size, sha = await run_in_threadpool(uploads.write_file, archives[0].file, dest, budget, name)
                store.put_file(job["id"], f"archive:{Path(name).name}", size, sha)
                await run_in_threadpool(_extract, store, job["id"], dest, paths["input"], settings)
            if isinstance(mesh, UploadFile):
                dest = paths["root"] / f"gt_mesh{Path(mesh.filename or '').suffix.lower()}"
                await run_in_threadpool(uploads.write_file, mesh.file, dest, budget, "gt_mesh")
            if files or archives:
                job = await _commit(request, job)
        except ApiError:
            # a one-shot submission that fails validation leaves nothing behind
            store.delete(job["id"])
            uploads.remove_tree(paths["root"])
            raise
    finally:
        await form.close()
    return _created(job)


def _extract(store: JobStore, job_id: str, archive: Path, dest: Path, settings) -> None:
    for name, size, sha in uploads.extract_archive(archive, dest, settings):
        store.put_file(job_id, name, size, sha)


@router.get("", response_model=JobList)
def list_jobs(
    request: Request,
    caller: Caller,
    status: Annotated[str | None, Query(description="only jobs in this status")] = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0)] = 0,
) -> JobList:
    if status is not None and status not in STATUSES:
        raise ApiError(422, "invalid_request", f"status must be one of {', '.join(STATUSES)}", field="status")
    owner = None if caller.admin else caller.owner
    jobs, total = _store(request).list_jobs(owner=owner, status=status, limit=limit, offset=offset)
    return JobList(jobs=[job_view(j) for j in jobs], total=total, limit=limit, offset=offset)


@router.get("/{job_id}", response_model=Job)
async def get_job(request: Request, caller: Caller, job_id: str) -> Response:
    # Every client polls this: answered on the event loop (a WAL read takes well under a millisecond)
    # with the body built directly, no thread hop and no second validation.
    body = json.dumps(job_dict(_job(request, caller, job_id)))
    return Response(body, media_type="application/json")


@router.put("/{job_id}/files/{name:path}", response_model=FileInfo)
async def put_file(
    request: Request,
    caller: Caller,
    job_id: str,
    name: str,
    content_sha256: Annotated[str | None, Header(description="sha256 hex of the body; checked")] = None,
) -> FileInfo:
    """Upload one dataset file (or ``gt_mesh.ply``/``.obj`` under the name ``_gt_mesh.ply``); idempotent:
    the same name again replaces it."""
    job = _job(request, caller, job_id)
    if job["status"] != Status.UPLOADING:
        raise ApiError(409, "wrong_state", f"job is {job['status']}; files can only be added before commit")
    settings = request.app.state.settings
    _check_disk(request)
    name = uploads.safe_name(name)
    paths = _paths(request, job_id)
    if name in ("_gt_mesh.ply", "_gt_mesh.obj"):
        dest = paths["root"] / f"gt_mesh{Path(name).suffix}"
    else:
        dest = paths["input"] / name
    store = _store(request)
    existing = {f["name"]: f["size"] for f in store.files(job_id)}
    budget = settings.max_upload_bytes - (store.upload_bytes(job_id) - existing.get(name, 0))
    size, sha = await uploads.write_stream(request.stream(), dest, budget, name, content_sha256)
    store.put_file(job_id, name, size, sha)
    return FileInfo(name=name, size=size, sha256=sha)


@router.get("/{job_id}/files", response_model=FileList)
def list_files(request: Request, caller: Caller, job_id: str) -> FileList:
    _job(request, caller, job_id)
    files = [FileInfo(**f) for f in _store(request).files(job_id)]
    return FileList(files=files, bytes=sum(f.size for f in files))


@router.post("/{job_id}/commit", response_model=Job)
async def commit(request: Request, caller: Caller, job_id: str) -> Job:
    """Validate the uploaded dataset and queue the job (409 unless it is uploading)."""
    job = _job(request, caller, job_id)
    if job["status"] != Status.UPLOADING:
        raise ApiError(409, "wrong_state", f"job is {job['status']}, not uploading")
    return job_view(await _commit(request, job))


@router.post("/{job_id}/cancel", response_model=Job)
def cancel(request: Request, caller: Caller, job_id: str) -> Job:
    """Cancel: a queued job ends now; a running one stops at its next check (then is terminated)."""
    job = _job(request, caller, job_id)
    if job["status"] in TERMINAL:
        raise ApiError(409, "wrong_state", f"job already {job['status']}")
    _store(request).request_cancel(job_id)
    _store(request).log(job_id, "cancel requested")
    request.app.state.executor.notify()
    return job_view(_job(request, caller, job_id))


@router.post("/{job_id}/restart", response_model=Job)
def restart(request: Request, caller: Caller, job_id: str, body: RestartRequest | None = None) -> Job:
    """Queue a finished job again: it resumes from its last finished stage, or redoes ``from_stage`` on."""
    job = _job(request, caller, job_id)
    from_stage = body.from_stage if body else None
    if from_stage is not None and from_stage not in STAGES:
        raise ApiError(
            422, "invalid_stage", f"from_stage must be one of {', '.join(STAGES)}", field="from_stage"
        )
    if job["status"] not in TERMINAL:
        raise ApiError(409, "wrong_state", f"job is {job['status']}; only a finished job can be restarted")
    _check_queue(request)
    if not _store(request).queue(job_id, from_stage=from_stage):
        raise ApiError(409, "wrong_state", "job changed state; try again")
    _store(request).log(job_id, f"restarted{f' from stage {from_stage}' if from_stage else ''}")
    (_paths(request, job_id)["root"] / "bundle.zip").unlink(missing_ok=True)
    request.app.state.executor.notify()
    return job_view(_job(request, caller, job_id))


@router.delete("/{job_id}", status_code=204)
def delete(request: Request, caller: Caller, job_id: str) -> Response:
    """Delete a job and its files (409 while it runs: cancel it first)."""
    job = _job(request, caller, job_id)
    if job["status"] in (Status.RUNNING, Status.QUEUED):
        raise ApiError(409, "wrong_state", f"job is {job['status']}; cancel it first")
    try:
        request.app.state.files.delete(job_id)
    except StorageError as err:
        raise ApiError(503, "storage_unavailable", f"{err}; the job is kept, delete again") from None
    _store(request).delete(job_id)
    return Response(status_code=204)


def _ready(request: Request, caller: Principal, job_id: str) -> dict[str, Path]:
    job = _job(request, caller, job_id)
    if job["status"] != Status.SUCCEEDED:
        raise ApiError(409, "not_ready", f"job is {job['status']}; results exist once it has succeeded")
    try:  # with an object store: the worker's results, fetched on the first request since it finished
        request.app.state.files.results(job_id, f"{job['finished']}")
    except StorageError as err:
        raise ApiError(503, "storage_unavailable", str(err)) from None
    return _paths(request, job_id)


@router.get(
    "/{job_id}/mesh",
    responses={
        200: {"content": {m: {} for m in MEDIA.values()}, "description": "the mesh (world frame, metres)"}
    },
)
def mesh(
    request: Request,
    caller: Caller,
    job_id: str,
    format: Annotated[str, Query(pattern="^(ply|obj|glb)$")] = "ply",
) -> FileResponse:
    path = _ready(request, caller, job_id)["output"] / f"mesh.{format}"
    if not path.exists():
        raise ApiError(404, "result_missing", f"mesh.{format} was not produced")
    return FileResponse(path, media_type=MEDIA[format], filename=f"{job_id}.{format}")


@router.get("/{job_id}/metrics")
def metrics(request: Request, caller: Caller, job_id: str) -> JSONResponse:
    """The job's metrics.json: the F-score family with a GT mesh, GT-free statistics always, timings."""
    path = _ready(request, caller, job_id)["output"] / "metrics.json"
    if not path.exists():
        raise ApiError(404, "result_missing", "metrics.json was not produced")
    return JSONResponse(json.loads(path.read_text()))


@router.get("/{job_id}/bundle", responses={200: {"content": {"application/zip": {}}}})
async def bundle(request: Request, caller: Caller, job_id: str) -> FileResponse:
    """The zarr scene bundle as one zip (made on first request, then kept)."""
    paths = await run_in_threadpool(_ready, request, caller, job_id)
    target = paths["root"] / "bundle.zip"
    if not target.exists():
        await run_in_threadpool(_zip_tree, paths["output"] / "scene.zarr", target)
    return FileResponse(target, media_type="application/zip", filename=f"{job_id}.zarr.zip")


def _zip_tree(src: Path, target: Path) -> None:
    if not src.is_dir():
        raise ApiError(404, "result_missing", "the job has no bundle")
    tmp = target.with_suffix(f".{os.getpid()}.part")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_STORED) as zf:  # zarr chunks are compressed already
        for path in sorted(src.rglob("*")):
            if path.is_file():
                zf.write(path, path.relative_to(src).as_posix())
    os.replace(tmp, target)


@router.get("/{job_id}/logs", response_model=LogList)
def logs(
    request: Request,
    caller: Caller,
    job_id: str,
    since: Annotated[int, Query(ge=0, description="only lines after this id")] = 0,
    limit: Annotated[int, Query(ge=1, le=10000)] = 1000,
) -> LogList:
    _job(request, caller, job_id)
    lines = _store(request).logs(job_id, since, limit)
    return LogList(lines=lines, next=lines[-1]["id"] if lines else since)


@router.get("/{job_id}/events", responses={200: {"content": {"text/event-stream": {}}}})
async def events(
    request: Request,
    caller: Caller,
    job_id: str,
    since: Annotated[int, Query(ge=0, description="log lines after this id")] = 0,
) -> StreamingResponse:
    """Server-sent events: ``job`` (the job, on every change) and ``log`` (each new line); the stream
    ends after the job reaches a final status."""
    _job(request, caller, job_id)
    store = _store(request)

    async def stream():
        last, cursor = None, since
        while True:
            job = await run_in_threadpool(store.get, job_id)
            if job is None:
                yield "event: deleted\ndata: {}\n\n"
                return
            for line in await run_in_threadpool(store.logs, job_id, cursor):
                cursor = line["id"]
                yield f"id: {cursor}\nevent: log\ndata: {json.dumps(line)}\n\n"
            view = job_view(job).model_dump(mode="json")
            key = (view["status"], view["stage"], view["progress"], view["stage_progress"])
            if key != last:
                last = key
                yield f"event: job\ndata: {json.dumps(view)}\n\n"
            if job["status"] in TERMINAL:
                return
            if await request.is_disconnected():
                return
            await asyncio.sleep(0.5)

    return StreamingResponse(stream(), media_type="text/event-stream", headers={"Cache-Control": "no-cache"})
