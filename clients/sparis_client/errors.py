"""Typed errors: every server error carries its stable ``code`` (``problem+json``)."""

from __future__ import annotations


class ClientError(Exception):
    """Base of everything this client raises."""


class TransportError(ClientError):
    """The server could not be reached (after retries)."""


class ApiError(ClientError):
    """The server answered with an error: HTTP ``status``, stable ``code``, ``message``, ``field``,
    ``file``."""

    def __init__(
        self, status: int, code: str, message: str, field: str | None = None, file: str | None = None
    ):
        where = " ".join(x for x in (f"file {file}" if file else "", f"field {field}" if field else "") if x)
        super().__init__(f"{status} {code}: {message}" + (f" ({where})" if where else ""))
        self.status, self.code, self.message, self.field, self.file = status, code, message, field, file


class NotFound(ApiError):
    pass


class Conflict(ApiError):
    """409: not ready or wrong state."""


class InvalidInput(ApiError):
    """400/413/415/422: the submission was refused; ``file``/``field`` say where."""


class Unauthorized(ApiError):
    pass


class Busy(ApiError):
    """429/507: the server is full; try again later."""


class WaitTimeout(ClientError):
    """``job.wait()`` gave up: the job is still running (it is not canceled)."""


class UploadInterrupted(TransportError):
    """The network failed during ``submit``: the job is kept; ``submit(..., resume=job_id)`` (or
    ``sparis-client submit --resume JOB_ID``) sends what did not arrive."""

    def __init__(self, job_id: str, cause: Exception):
        super().__init__(f"upload of job {job_id} interrupted ({cause}); resume with --resume {job_id}")
        self.job_id = job_id


class JobFailed(ClientError):
    """``job.wait()`` saw the job end failed or canceled."""

    def __init__(self, job: dict):
        error = job.get("error") or {}
        super().__init__(
            f"job {job['id']} {job['status']}: {error.get('code', '')} {error.get('message', '')}".strip()
        )
        self.job = job
        self.code = error.get("code")


def from_response(status: int, body: dict) -> ApiError:
    kind = {404: NotFound, 409: Conflict, 401: Unauthorized, 403: Unauthorized, 429: Busy, 507: Busy}.get(
        status
    )
    if kind is None:
        kind = InvalidInput if status in (400, 413, 415, 422) else ApiError
    return kind(
        status,
        str(body.get("code", "http_error")),
        str(body.get("detail", body.get("title", ""))),
        body.get("field"),
        body.get("file"),
    )
