"""Errors as ``application/problem+json`` (RFC 9457) with a stable machine-readable ``code``."""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

log = logging.getLogger("sparis.service")
PROBLEM = "application/problem+json"


class ApiError(Exception):
    """An error a client caused or must handle; never a traceback in the response."""

    def __init__(
        self, status: int, code: str, message: str, *, field: str | None = None, file: str | None = None
    ):
        super().__init__(message)
        self.status, self.code, self.message, self.field, self.file = status, code, message, field, file

    def body(self) -> dict:
        body = {"type": f"urn:sparis:error:{self.code}", "title": self.code, "status": self.status}
        body.update(code=self.code, detail=self.message)
        if self.field is not None:
            body["field"] = self.field
        if self.file is not None:
            body["file"] = self.file
        return body


def not_found(what: str = "job") -> ApiError:
    return ApiError(404, f"{what}_not_found", f"no such {what}")


#: seconds a client should wait before sending a refused request again: a full queue, an object store
#: that did not answer
RETRY_AFTER_S = {429: 30, 503: 10}


def _response(err: ApiError) -> JSONResponse:
    response = JSONResponse(err.body(), status_code=err.status, media_type=PROBLEM)
    if err.status in RETRY_AFTER_S:  # nothing was done: a client may send it again, after this long
        response.headers["Retry-After"] = str(RETRY_AFTER_S[err.status])
    if err.status == 413:
        # the rest of the body is not wanted: without this the server would keep reading (and
        # discarding) it to reuse the connection, up to all of a 300 MiB body it has refused
        response.headers["Connection"] = "close"
    return response


def install(app: FastAPI) -> None:
    """Map every error to problem+json: ours, FastAPI's validation, Starlette's routing, the unexpected."""

    @app.exception_handler(ApiError)
    async def _api(request: Request, err: ApiError) -> JSONResponse:
        return _response(err)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, err: RequestValidationError) -> JSONResponse:
        first = err.errors()[0] if err.errors() else {}
        where = ".".join(str(p) for p in first.get("loc", ()))
        return _response(ApiError(422, "invalid_request", first.get("msg", "invalid request"), field=where))

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, err: StarletteHTTPException) -> JSONResponse:
        codes = {404: "not_found", 405: "method_not_allowed", 401: "unauthorized"}
        code = codes.get(err.status_code, "http_error")
        response = _response(ApiError(err.status_code, code, str(err.detail)))
        response.headers.update(err.headers or {})
        if err.status_code == 405:  # Allow lists every route of the path, not the first one's (RFC 9110)
            response.headers["Allow"] = ", ".join(_methods(request))
        return response

    @app.exception_handler(Exception)
    async def _unexpected(request: Request, err: Exception) -> JSONResponse:
        log.exception("unexpected error on %s %s", request.method, request.url.path)
        return _response(ApiError(500, "internal_error", "internal error; the server log has the details"))


def _methods(request: Request) -> list[str]:
    methods: set[str] = set()
    for route in request.app.state.api_routes:  # the routers' own routes (the app nests them)
        if route.matches(request.scope)[0] != Match.NONE:
            methods.update(getattr(route, "methods", None) or ())
    return sorted(methods)


#: The codes each error status carries (docs/service.md has the meanings), for the OpenAPI document.
CODES: dict[int, list[str]] = {
    400: ["invalid_path", "invalid_archive", "path_conflict", "checksum_mismatch", "invalid_multipart"],
    401: ["missing_token", "invalid_token"],
    403: ["forbidden"],
    404: ["job_not_found", "not_found", "result_missing"],
    405: ["method_not_allowed"],
    409: ["not_ready", "wrong_state", "no_files", "path_conflict"],
    413: ["upload_too_large", "too_many_images", "image_too_large", "too_many_files", "archive_bomb"],
    415: ["unsupported_media_type"],
    422: [
        "invalid_request",
        "unknown_option",
        "invalid_option",
        "invalid_options",
        "unknown_part",
        "invalid_part",
        "invalid_stage",
        "invalid_gt_mesh",
        "too_few_views",
        "model_not_found",
        "(the dataset codes of docs/formats.md)",
    ],
    429: ["queue_full"],
    500: ["internal_error"],
    503: ["storage_unavailable"],
    507: ["insufficient_storage"],
}


def responses(*statuses: int) -> dict[int | str, dict[str, Any]]:
    """OpenAPI ``responses`` for these error statuses: problem+json bodies and their codes."""
    schema = {"$ref": "#/components/schemas/Problem"}  # added to the document by the app
    out: dict[int | str, dict[str, Any]] = {}
    for status in statuses:
        out[status] = {
            "description": "codes: " + ", ".join(CODES[status]),
            "content": {PROBLEM: {"schema": schema}},
        }
    return out
