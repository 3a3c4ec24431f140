"""Service settings: ``sparis serve`` flags, ``SPARIS_*`` environment variables or a ``.env`` file."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from service.storage import JobFiles

GIB = 1 << 30


class Settings(BaseSettings):
    """Every setting of the service; each one is also ``SPARIS_<NAME>`` in the environment."""

    model_config = SettingsConfigDict(env_prefix="SPARIS_", env_file=".env", extra="ignore")

    data_dir: Path = Field(Path("sparis-data"), description="jobs database, uploads and bundles")
    storage_url: str | None = Field(
        None,
        description="fsspec URL the API and every worker reach (s3://bucket/prefix): uploads, bundles and"
        " results move through it; default none: DATA_DIR is local or a shared path",
    )
    storage_options: dict = Field(
        default_factory=dict, description="fsspec options of storage_url (s3: endpoint_url, key, secret...)"
    )
    storage_sync_s: float = Field(60.0, gt=0, description="a running job pushes its bundle this often")
    host: str = Field("127.0.0.1", description="address to listen on")
    port: int = Field(8000, description="port to listen on")
    access_log: bool = Field(False, description="log every request (uvicorn's access log)")
    slots: int = Field(1, ge=1, description="jobs that run at once (embedded executor)")
    executor: Literal["embedded", "celery"] = Field("embedded", description="where jobs run")
    database_url: str | None = Field(None, description="job store; default sqlite:///DATA_DIR/jobs.db")
    runner: str = Field(
        "service.runners:PipelineRunner", description="module:Class that runs a job (tests inject a fake)"
    )
    runner_args: dict = Field(default_factory=dict, description="keyword arguments of the runner")
    job_nice: int = Field(10, ge=0, le=19, description="niceness of job processes: the API stays responsive")
    job_sched_idle: bool = Field(
        True, description="Linux: run job processes under SCHED_IDLE (they yield to everything else)"
    )
    job_threads: int | None = Field(None, ge=1, description="torch threads per job (default: torch's)")

    max_upload_bytes: int = Field(4 * GIB, description="largest total upload of one job")
    max_json_bytes: int = Field(1 << 20, ge=1024, description="largest JSON request body (a job's options)")
    model_dir: Path | None = Field(
        None,
        description="folder of ONNX models a job may name in onnx_model (else: only its own uploads)",
    )
    max_archive_ratio: float = Field(
        100.0, gt=1, description="an archive may expand to at most this many times its size (zip bombs)"
    )
    max_images: int = Field(1000, ge=1, description="most views in one job")
    max_pixels: int = Field(50_000_000, ge=1, description="most pixels in one image")
    max_queued: int = Field(100, ge=1, description="most jobs waiting; beyond it submissions get 429")
    max_runtime_s: float = Field(24 * 3600, gt=0, description="a running job is stopped after this")
    min_free_bytes: int = Field(1 * GIB, ge=0, description="uploads are refused (507) below this free disk")
    retention_s: float = Field(7 * 24 * 3600, gt=0, description="finished jobs are deleted after this")
    upload_ttl_s: float = Field(24 * 3600, gt=0, description="uploads never committed are deleted after this")
    cancel_grace_s: float = Field(10.0, ge=0, description="wait for a cooperative cancel before terminating")
    janitor_every_s: float = Field(600.0, gt=0, description="how often retention runs")

    token_hashes: list[str] = Field(
        default_factory=list, description="sha256 hex of accepted bearer tokens (empty: no auth)"
    )
    admin_token_hashes: list[str] = Field(default_factory=list, description="sha256 hex of admin tokens")

    broker_url: str = Field("redis://127.0.0.1:6379/0", description="Celery broker: redis:// or amqp://")
    celery_queue: str = Field("cpu", description="queue of jobs on the CPU (executor celery)")
    gpu_queue: str = Field("gpu", description="queue of jobs whose device option asks for CUDA")
    broker_prefix: str = Field("", description="prefix of every Redis key the broker uses (sharing a Redis)")
    redispatch_s: float = Field(
        300.0,
        gt=0,
        description="a job still queued this long after it was sent is sent again (lost messages)",
    )
    lease_s: float = Field(60.0, gt=0, description="a running job with no heartbeat this long is re-queued")

    @property
    def auth_enabled(self) -> bool:
        return bool(self.token_hashes or self.admin_token_hashes)

    def job_files(self) -> JobFiles:
        return JobFiles(self.data_dir, self.storage_url, self.storage_options)

    def resolved_database_url(self) -> str:
        return self.database_url or f"sqlite:///{(self.data_dir / 'jobs.db').resolve()}"


def describe_settings() -> str:
    """Every setting as ``SPARIS_NAME (default): description`` lines (``sparis serve --help``)."""
    lines = []
    for name, field in Settings.model_fields.items():
        default = field.get_default(call_default_factory=True)
        shown = (
            "unset"
            if default in (None, [], {})
            else str(default)
            if isinstance(default, Path)
            else repr(default)
        )
        lines.append(f"  SPARIS_{name.upper():<24} {field.description} (default: {shown})")
    return "\n".join(lines)
