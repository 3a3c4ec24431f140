"""Response and request bodies of the API (the OpenAPI schema is generated from them)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from service.store import Job as StoredJob
from service.store import Status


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
    cancel_requested: bool
    options: dict[str, Any]
    input: dict[str, Any] | None = Field(None, description="summary of the validated input")
    timings: dict[str, float] = Field(description="seconds per finished stage")
    error: JobError | None = None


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
    type: Literal["string", "integer", "boolean"]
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
    from_stage: str | None = Field(None, description="redo this stage and the later ones (default: resume)")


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


_JOB_FIELDS = [k for k in Job.model_fields if k != "error"]
