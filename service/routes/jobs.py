"""``/v1/jobs``: submit (one-shot multipart or resumable per-file), inspect, control, fetch results."""

from __future__ import annotations

import asyncio
import json
import os
import time
import zipfile
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Header, Query, Request
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from starlette.concurrency import run_in_threadpool

from service.auth import Principal, principal
from service.errors import ApiError, responses
from service.jobs import Jobs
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
from service.store import STATUSES, TERMINAL
from service.store import Job as StoredJob

# every job route may answer these; each route adds its own below
router = APIRouter(prefix="/v1/jobs", tags=["jobs"], responses=responses(401, 403, 404, 422, 500))
#: the caller's jobs as they change, in one stream (a job list follows it instead of polling)
feed = APIRouter(prefix="/v1", tags=["jobs"], responses=responses(401, 422, 500))
#: the largest offset or id a query may name: beyond SQL's 64-bit integers a query fails in the database
MAX_INT = 2**53
Caller = Annotated[Principal, Depends(principal)]
MEDIA = {"ply": "application/x-ply", "obj": "model/obj", "glb": "model/gltf-binary"}

_MULTIPART_DOC: dict[str, Any] = {
    "requestBody": {
        "content": {
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "additionalProperties": False,  # any other part is 422 unknown_part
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
                            "$ref": "#/components/schemas/JobOptions",
                            "description": "JSON object of job options (GET /v1/options)",
                        },
                        "gt_mesh": {
                            "type": "string",
                            "format": "binary",
                            "description": "PLY/OBJ, input world frame",
                        },
                    },
                },
                "encoding": {"options": {"contentType": "application/json"}},
            },
            "application/json": {"schema": {"$ref": "#/components/schemas/CreateRequest"}},
        },
        "required": True,  # with no body (no content type) the answer is 415
    }
}


#: where a created job's id goes next (OpenAPI links: clients and schemathesis's stateful run follow them)
_NEXT = ["get_job", "list_files", "put_file", "commit", "cancel", "restart", "delete", "mesh", "metrics"]
_NEXT += ["bundle", "logs", "events", "cameras", "priors", "prior_points", "losses", "mesh_error"]
_CREATED_DOC: dict[int | str, dict[str, Any]] = {
    201: {
        "description": "the job (queued, or uploading when no files came)",
        "links": {
            name: {"operationId": name, "parameters": {"job_id": "$response.body#/id"}} for name in _NEXT
        },
    }
}


def _jobs(request: Request) -> Jobs:
    state = request.app.state
    return Jobs(state.store, state.settings, state.files, state.executor)


JobsDep = Annotated[Jobs, Depends(_jobs)]


def _owned(jobs: JobsDep, caller: Caller, job_id: str) -> StoredJob:
    return jobs.owned(caller, job_id)


#: The job of the path's ``job_id``, if the caller may see it (404 / 403 otherwise).
OwnedJob = Annotated[StoredJob, Depends(_owned)]


def _created(job: StoredJob) -> JSONResponse:
    body = job_view(job).model_dump(mode="json")
    return JSONResponse(body, status_code=201, headers={"Location": f"/v1/jobs/{job.id}"})


def _counting(receive: Any, limit: int) -> Any:
    """An ASGI ``receive`` that stops a request body at ``limit`` bytes (413), however it is sent."""
    seen = 0

    async def wrapped() -> Any:
        nonlocal seen
        message = await receive()
        if message["type"] == "http.request":
            seen += len(message.get("body", b""))
            if seen > limit:
                raise ApiError(413, "upload_too_large", f"the body exceeds the limit of {limit} bytes")
        return message

    return wrapped


def _boundary(content_type: str) -> bytes:
    for param in content_type.split(";")[1:]:
        key, _, value = param.strip().partition("=")
        if key.lower() == "boundary":
            return value.strip('"').encode("latin-1", "replace")
    return b""


class _Closed:
    """Wraps an ASGI ``receive`` and notes whether a multipart body's closing delimiter went by
    (``--BOUNDARY--``; the boundary never occurs inside a part, so seeing it means the body is whole)."""

    def __init__(self, receive: Any, boundary: bytes):
        self._receive, self._marker, self._tail = receive, b"--" + boundary + b"--", b""
        self.seen = False

    async def receive(self) -> Any:
        message = await self._receive()
        if not self.seen and message["type"] == "http.request":
            window = self._tail + message.get("body", b"")
            self.seen = self._marker in window
            self._tail = window[-len(self._marker) :]
        return message


@router.post(
    "",
    status_code=201,
    response_model=Job,
    openapi_extra=_MULTIPART_DOC,
    responses={**_CREATED_DOC, **responses(400, 413, 415, 429, 503, 507)},
)
async def create_job(request: Request, caller: Caller, jobs: JobsDep) -> JSONResponse:
    """Submit a job. Multipart with ``files`` or ``archive``: validated and queued at once (201, queued).
    Without files (multipart or JSON ``{"options": ...}``): an empty job for the resumable path
    (201, uploading): ``PUT /v1/jobs/{id}/files/{name}`` then ``POST /v1/jobs/{id}/commit``."""
    settings = jobs.settings
    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    limit = settings.max_json_bytes if kind == "application/json" else settings.max_upload_bytes
    try:
        length = int(request.headers.get("content-length") or 0)
    except ValueError:
        raise ApiError(400, "invalid_request", "Content-Length is not a number") from None
    if length > limit:
        raise ApiError(413, "upload_too_large", f"the body exceeds the limit of {limit} bytes")
    # the header may be absent (chunked) or lie: the bytes are counted as they arrive
    request = Request(request.scope, _counting(request.receive, limit))
    if kind == "application/json":
        try:
            body = CreateRequest.model_validate(json.loads(await request.body() or b"{}"))
        except RecursionError:  # nesting deeper than the parser's stack
            raise ApiError(422, "invalid_request", "the JSON body is nested too deeply") from None
        except (ValueError, TypeError) as err:
            raise ApiError(422, "invalid_request", f'body must be {{"options": {{...}}}} ({err})') from None
        return _created(jobs.create_empty(body.options, caller))
    if kind != "multipart/form-data":
        raise ApiError(
            415, "unsupported_media_type", "send multipart/form-data (files/archive/options) or JSON"
        )
    jobs.check_disk()
    boundary = _boundary(request.headers.get("content-type", ""))
    closed = _Closed(request.receive, boundary)
    request = Request(request.scope, closed.receive)
    try:
        form = await request.form(max_files=20 * settings.max_images + 10, max_fields=100)
    except ApiError:
        raise
    except Exception as err:  # malformed multipart
        raise ApiError(400, "invalid_multipart", f"cannot parse the multipart body ({err})") from None
    try:
        if not closed.seen:  # the parser takes a body cut short (a dropped upload) as a complete one
            raise ApiError(400, "invalid_multipart", "the multipart body ends before its closing boundary")
        return _created(await jobs.submit(form, caller))
    finally:
        await form.close()


@router.get("", response_model=JobList)
def list_jobs(
    jobs: JobsDep,
    caller: Caller,
    status: Annotated[
        str | None, Query(description="only jobs in this status", json_schema_extra={"enum": list(STATUSES)})
    ] = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0, le=MAX_INT)] = 0,
) -> JobList:
    if status is not None and status not in STATUSES:
        raise ApiError(422, "invalid_request", f"status must be one of {', '.join(STATUSES)}", field="status")
    owner = None if caller.admin else caller.owner
    rows, total = jobs.store.list_jobs(owner=owner, status=status, limit=limit, offset=offset)
    return JobList(jobs=[job_view(j) for j in rows], total=total, limit=limit, offset=offset)


@router.get("/{job_id}", response_model=Job)
async def get_job(jobs: JobsDep, job: OwnedJob) -> Response:
    # Every client polls this: answered on the event loop (a WAL read takes well under a millisecond)
    # with the body built directly, no thread hop and no second validation.
    body = json.dumps({**job_dict(job), "waiting": jobs.waiting(job)})
    return Response(body, media_type="application/json")


@router.put("/{job_id}/files/{name:path}", response_model=FileInfo, responses=responses(400, 409, 413, 507))
async def put_file(
    request: Request,
    jobs: JobsDep,
    job: OwnedJob,
    name: str,
    content_sha256: Annotated[
        str | None, Header(description="sha256 hex of the body; checked", pattern="^[0-9a-fA-F]{64}$")
    ] = None,
) -> FileInfo:
    """Upload one dataset file (or ``gt_mesh.ply``/``.obj`` under the name ``_gt_mesh.ply``); idempotent:
    the same name again replaces it."""
    stored, size, sha = await jobs.put_file(job, name, request.stream(), content_sha256)
    return FileInfo(name=stored, size=size, sha256=sha)


@router.get("/{job_id}/files", response_model=FileList)
def list_files(jobs: JobsDep, job: OwnedJob) -> FileList:
    files = [FileInfo(**f) for f in jobs.store.files(job.id)]
    return FileList(files=files, bytes=sum(f.size for f in files))


@router.post("/{job_id}/commit", response_model=Job, responses=responses(409, 413, 429, 503))
async def commit(jobs: JobsDep, job: OwnedJob) -> Job:
    """Validate the uploaded dataset and queue the job (409 unless it is uploading)."""
    return job_view(await jobs.commit(job))


@router.post("/{job_id}/cancel", response_model=Job, responses=responses(409))
def cancel(jobs: JobsDep, job: OwnedJob) -> Job:
    """Cancel: a queued job ends now; a running one stops at its next check (then is terminated)."""
    return job_view(jobs.cancel(job))


@router.post("/{job_id}/restart", response_model=Job, responses=responses(400, 409, 429))
def restart(jobs: JobsDep, job: OwnedJob, body: RestartRequest | None = None) -> Job:
    """Queue a finished job again: it resumes from its last finished stage, or redoes ``from_stage`` on."""
    return job_view(jobs.restart(job, body.from_stage if body else None))


@router.delete("/{job_id}", status_code=204, responses=responses(409, 503))
def delete(jobs: JobsDep, job: OwnedJob) -> Response:
    """Delete a job and its files (409 while it runs: cancel it first)."""
    jobs.delete(job)
    return Response(status_code=204)


@router.get(
    "/{job_id}/mesh",
    responses={
        200: {"content": {m: {} for m in MEDIA.values()}, "description": "the mesh (world frame, metres)"},
        **responses(409, 503),
    },
)
def mesh(
    jobs: JobsDep,
    job: OwnedJob,
    format: Annotated[str, Query(pattern="^(ply|obj|glb)$")] = "ply",
) -> FileResponse:
    path = jobs.ready(job).output / f"mesh.{format}"
    if not path.exists():
        raise ApiError(404, "result_missing", f"mesh.{format} was not produced")
    return FileResponse(path, media_type=MEDIA[format], filename=f"{job.id}.{format}")


@router.get("/{job_id}/metrics", responses=responses(409, 503))
def metrics(jobs: JobsDep, job: OwnedJob) -> JSONResponse:
    """The job's metrics.json: the F-score family with a GT mesh, GT-free statistics always, timings."""
    path = jobs.ready(job).output / "metrics.json"
    if not path.exists():
        raise ApiError(404, "result_missing", "metrics.json was not produced")
    return JSONResponse(json.loads(path.read_text()))


@router.get("/{job_id}/bundle", responses={200: {"content": {"application/zip": {}}}, **responses(409, 503)})
async def bundle(jobs: JobsDep, job: OwnedJob) -> FileResponse:
    """The zarr scene bundle as one zip (made on first request, then kept)."""
    paths = await run_in_threadpool(jobs.ready, job)
    target = paths.root / "bundle.zip"
    if not target.exists():
        await run_in_threadpool(_zip_tree, paths.output / "scene.zarr", target)
    return FileResponse(target, media_type="application/zip", filename=f"{job.id}.zarr.zip")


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
    jobs: JobsDep,
    job: OwnedJob,
    since: Annotated[int, Query(ge=0, le=MAX_INT, description="only lines after this id")] = 0,
    limit: Annotated[int, Query(ge=1, le=10000)] = 1000,
) -> LogList:
    lines = jobs.store.logs(job.id, since, limit)
    return LogList(lines=lines, next=lines[-1]["id"] if lines else since)


@router.get("/{job_id}/events", responses={200: {"content": {"text/event-stream": {}}}})
async def events(
    request: Request,
    jobs: JobsDep,
    job: OwnedJob,
    since: Annotated[int, Query(ge=0, le=MAX_INT, description="log lines after this id")] = 0,
    last_event_id: Annotated[
        str | None, Header(description="a reconnecting client's last event id: go on after it")
    ] = None,
) -> StreamingResponse:
    """Server-sent events: ``job`` (the job, on every change) and ``log`` (each new line, its id the
    line's); the stream ends after the job reaches a final status. A reconnect with ``Last-Event-ID``
    goes on after that line instead of replaying the log."""
    store, job_id = jobs.store, job.id
    if last_event_id is not None and last_event_id.isdigit() and len(last_event_id) <= 16:
        since = max(since, int(last_event_id))  # any other id is not one this server sent: ignored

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
            if job.status in TERMINAL:
                return
            if await request.is_disconnected():
                return
            await asyncio.sleep(0.5)

    return StreamingResponse(stream(), media_type="text/event-stream", headers={"Cache-Control": "no-cache"})


@feed.get("/events", responses={200: {"content": {"text/event-stream": {}}}})
async def job_feed(
    request: Request,
    jobs: JobsDep,
    caller: Caller,
    since: Annotated[
        float, Query(ge=0, le=MAX_INT, description="unix time: only changes after it (default: now)")
    ] = 0,
) -> StreamingResponse:
    """Server-sent events of every job the caller may see, as it changes: ``job`` (the job, as
    ``GET /v1/jobs/{id}`` minus ``waiting``), its event id the job's ``updated`` time, so a reconnect
    with ``Last-Event-ID`` (or ``since``) goes on from there. A ``ping`` comment every 15 s keeps
    proxies from closing an idle stream. The first event, ``ready``, says from when (``since``).
    Deleted jobs are not announced."""
    store = jobs.store
    owner = None if caller.admin else caller.owner
    header = request.headers.get("last-event-id", "")
    try:
        cursor = max(since, float(header)) if header else since
    except ValueError:  # not an id this server sent
        cursor = since
    cursor = cursor or time.time()

    async def stream():
        nonlocal cursor
        quiet = time.monotonic()
        yield f"event: ready\ndata: {json.dumps({'since': cursor})}\n\n"
        while not await request.is_disconnected():
            for job in await run_in_threadpool(store.updated_since, cursor, owner):
                cursor = max(cursor, job.updated)
                yield f"id: {job.updated!r}\nevent: job\ndata: {json.dumps(job_dict(job))}\n\n"
                quiet = time.monotonic()
            if time.monotonic() - quiet > 15:
                quiet = time.monotonic()
                yield ": ping\n\n"
            await asyncio.sleep(0.5)

    return StreamingResponse(stream(), media_type="text/event-stream", headers={"Cache-Control": "no-cache"})
