"""Response and request bodies of the API (the OpenAPI schema is generated from them)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from service.store import STAGES, Status
from service.store import Job as StoredJob


class JobError(BaseModel):
    code: str = Field(description="stable machine-readable code")
    message: str
    field: str | None = None
    file: str | None = Field(None, description="path inside the dataset")


class Job(BaseModel):
    id: str
    status: Status
    stage: str | None = Field(None, description="the stage running or last run")
    stage_progress: float = Field(description="0..1 within the stage")
    progress: float = Field(description="0..1 over the whole job; never goes down")
    eta_s: float | None = Field(None, description="estimated seconds left")
    created: float = Field(description="unix time")
    updated: float
    started: float | None = None
    finished: float | None = None
    attempts: int = Field(description="times a process started this job (resumes count)")
    crashes: int = Field(
        0, description="times its process died; it fails after 3 (server restarts do not count)"
    )
    cancel_requested: bool
    options: dict[str, Any]
    input: dict[str, Any] | None = Field(None, description="summary of the validated input")
    timings: dict[str, float] = Field(description="seconds per finished stage")
    error: JobError | None = None
    result: dict[str, Any] | None = Field(
        None,
        description="headline metrics once the job has them: mesh faces, and with a GT mesh fscore, "
        "precision, recall, accuracy, completeness (metres), threshold",
    )
    waiting: str | None = Field(
        None,
        description="GET /v1/jobs/{id} only: why a job shows no progress (waiting for a slot, or its "
        "process getting no CPU on a busy machine)",
    )


class JobList(BaseModel):
    jobs: list[Job]
    total: int
    limit: int
    offset: int


class FileInfo(BaseModel):
    name: str
    size: int
    sha256: str


class FileList(BaseModel):
    files: list[FileInfo]
    bytes: int


class LogLine(BaseModel):
    id: int
    time: float
    line: str


class LogList(BaseModel):
    lines: list[LogLine]
    next: int = Field(description="pass as since= to get only newer lines")


class OptionInfo(BaseModel):
    name: str
    type: Literal["string", "integer", "boolean", "object"]
    nullable: bool
    default: Any
    choices: list[str] | None = None
    minimum: int | None = None
    maximum: int | None = None
    pattern: str | None = Field(None, description="a string option's values match this regex")
    help: str


class OptionList(BaseModel):
    options: list[OptionInfo]
    stages: list[str]


class Health(BaseModel):
    status: Literal["ok"]


class Info(BaseModel):
    version: str
    executor: str
    slots: int
    running: int
    queued: int
    limits: dict[str, float | int]
    device: dict[str, Any]
    auth: bool
    storage: str = Field(description="where job files live: 'local' (DATA_DIR) or the object store's scheme")


class RestartRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    # an enum in the document; checked by the use case, so a wrong one is 422 invalid_stage
    from_stage: str | None = Field(
        None,
        description="redo this stage and the later ones (default: resume)",
        json_schema_extra={"enum": [*STAGES, None]},
    )


class Problem(BaseModel):
    """Every error (RFC 9457 problem details, ``application/problem+json``)."""

    type: str = Field(description="urn:sparis:error:CODE")
    title: str
    status: int
    code: str = Field(description="stable, machine-readable (docs/service.md lists them)")
    detail: str = Field(description="for people")
    field: str | None = Field(None, description="the option, form part or dataset field at fault")
    file: str | None = Field(None, description="the uploaded file at fault, as a path in the dataset")


class CreateRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    options: dict[str, Any] = Field(default_factory=dict)


def job_dict(job: StoredJob) -> dict[str, Any]:
    """A stored job as the :class:`Job` body, built without pydantic (the hot polling path)."""
    body = {k: getattr(job, k) for k in _JOB_FIELDS}
    error = job.error
    body["error"] = (
        {"code": error.code, "message": error.message, "field": error.field, "file": error.file}
        if error
        else None
    )
    return body


def job_view(job: StoredJob) -> Job:
    return Job(**job_dict(job))


_JOB_FIELDS = [k for k in Job.model_fields if k not in ("error", "waiting")]
