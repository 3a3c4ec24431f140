"""What a viewer needs of a job (the web page, or a script): cameras, priors, losses, the error-coloured
mesh. The job's process writes them beside the bundle as stages finish (``sparis.pipeline.viewer``);
these routes serve the files as they are, so a running job's cameras and priors show before its mesh."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter
from fastapi import Path as PathParam
from fastapi.responses import FileResponse, JSONResponse, Response

from service.errors import ApiError, responses
from service.routes.jobs import JobsDep, OwnedJob
from service.store import Job, Status

router = APIRouter(prefix="/v1/jobs", tags=["viewer"], responses=responses(401, 403, 404, 409, 422, 500, 503))
View = Annotated[int, PathParam(ge=0, le=100000, description="the view's index in the input")]


def _file(jobs: JobsDep, job: Job, name: str, after: str) -> Path:
    """``output/viewer/NAME`` of the job: local as soon as stage ``after`` has written it; for a finished
    job whose files live in an object store, fetched with its results. 409 ``not_ready`` before that
    stage has finished; 404 ``result_missing`` when it finished without writing it."""
    path = jobs.paths(job.id).output / "viewer" / name
    if not path.exists() and job.status == Status.SUCCEEDED and jobs.files.remote:
        path = jobs.ready(job).output / "viewer" / name
    if path.exists():
        return path
    if after not in job.timings:
        at = job.stage or job.status
        raise ApiError(409, "not_ready", f"{name} is written once stage {after} has finished (job at {at})")
    raise ApiError(404, "result_missing", f"stage {after} finished without writing {name}")


def _json(path: Path) -> Response:
    return Response(path.read_bytes(), media_type="application/json")


@router.get("/{job_id}/cameras")
def cameras(jobs: JobsDep, job: OwnedJob) -> Response:
    """Every input view: ``name``, ``selected``, ``K`` (3x3, pixels), ``c2w`` (4x4, the poses in use;
    input world frame, metres, OpenCV axes), and the image ``width``/``height``."""
    return _json(_file(jobs, job, "cameras.json", "sampling"))


@router.get("/{job_id}/priors")
def priors(jobs: JobsDep, job: OwnedJob) -> Response:
    """Per selected view: its ``source`` view, ``triangulated`` and ``plane`` prior counts,
    ``mean_certainty``, and ``median_error_m`` against the input's depth maps where it has them."""
    return _json(_file(jobs, job, "priors.json", "priors"))


@router.get("/{job_id}/priors/points")
def prior_points(jobs: JobsDep, job: OwnedJob) -> Response:
    """At most 20,000 prior points lifted to the world frame: ``xyz`` (flat x, y, z...), ``certainty``,
    ``error`` (metres, null entries without GT depth; null without depth maps), ``view``; ``total``
    says how many there were before thinning."""
    return _json(_file(jobs, job, "points.json", "priors"))


@router.get("/{job_id}/views/{view}/priors")
def view_priors(jobs: JobsDep, job: OwnedJob, view: View) -> Response:
    """One selected view's prior pixels: ``u``, ``v`` (OpenCV pixels), ``certainty``, ``kind`` (0
    triangulated, 1 plane) and ``error`` (metres against the input's depth map, or null)."""
    return _json(_file(jobs, job, f"view-{view}.json", "priors"))


@router.get(
    "/{job_id}/views/{view}/image",
    responses={200: {"content": {"image/jpeg": {}}, "description": "the undistorted image"}},
)
def view_image(jobs: JobsDep, job: OwnedJob, view: View) -> FileResponse:
    """One selected view's image as training saw it (undistorted), JPEG."""
    return FileResponse(_file(jobs, job, f"view-{view}.jpg", "priors"), media_type="image/jpeg")


@router.get("/{job_id}/losses")
def losses(jobs: JobsDep, job: OwnedJob) -> JSONResponse:
    """The training's losses over iterations: ``history`` (one object per logged iteration, a key per
    loss term) and ``final`` (false while training runs: the live log, about one entry a second)."""
    out = jobs.paths(job.id).output / "viewer"
    if (out / "losses.json").exists() or (job.status == Status.SUCCEEDED and jobs.files.remote):
        body: dict[str, Any] = json.loads(_file(jobs, job, "losses.json", "training").read_text())
        return JSONResponse({**body, "final": True})
    live = out / "losses.jsonl"
    if not live.exists():
        if job.status == Status.RUNNING and job.stage == "training":  # before its first logged step
            return JSONResponse({"history": [], "final": False})
        _file(jobs, job, "losses.json", "training")  # says why there are none
    history = []
    for line in live.read_text().splitlines():
        try:
            history.append(json.loads(line))
        except ValueError:  # the line being written
            break
    return JSONResponse({"history": history, "final": False})


@router.get(
    "/{job_id}/mesh/error",
    responses={200: {"content": {"application/x-ply": {}}, "description": "the error-coloured mesh"}},
)
def mesh_error(jobs: JobsDep, job: OwnedJob) -> FileResponse:
    """With a GT mesh: the mesh with each vertex coloured by its distance to the GT surface, green (0)
    through yellow (2.5 cm) to red (5 cm and more): the F-score's threshold."""
    try:
        path = _file(jobs, job, "mesh_error.ply", "metrics")
    except ApiError as err:
        if err.status == 404:
            raise ApiError(404, "result_missing", "the job had no GT mesh: no error-coloured mesh") from None
        raise
    return FileResponse(path, media_type="application/x-ply", filename=f"{job.id}-error.ply")
