"""The FastAPI application factory: ``create_app(settings)``."""

from __future__ import annotations

import contextlib
import gc
import logging
import tempfile
import threading
import time
from collections.abc import AsyncIterator

from fastapi import FastAPI

from service import __version__, errors
from service.routes import jobs, system, viewer, web
from service.schemas import CreateRequest, Problem
from service.settings import Settings
from service.storage import StorageError
from service.store import JobStore

log = logging.getLogger("sparis.service")


def make_executor(settings: Settings, store: JobStore):
    if settings.executor == "celery":
        from service.distributed import CeleryExecutor

        return CeleryExecutor(settings, store)
    from service.executor import EmbeddedExecutor

    return EmbeddedExecutor(settings, store)


def clean_expired(settings: Settings, store: JobStore, now: float | None = None) -> list[str]:
    """Delete finished jobs past retention and uploads never committed past their time to live."""
    now = time.time() if now is None else now
    gone = store.expired(now - settings.retention_s, now - settings.upload_ttl_s)
    files = settings.job_files()
    for job_id in list(gone):
        try:
            files.delete(job_id)
        except StorageError as err:  # kept in the table: the next round tries again
            log.warning("retention could not delete job %s: %s", job_id, err)
            gone.remove(job_id)
            continue
        store.delete(job_id)
    if gone:
        log.info("retention removed %d jobs", len(gone))
    return gone


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or Settings()
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    store = JobStore(settings.resolved_database_url())
    store.migrate()
    stop = threading.Event()

    def janitor() -> None:
        while not stop.wait(settings.janitor_every_s):
            with contextlib.suppress(Exception):
                clean_expired(settings, store)

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        # multipart parts past 1 MiB spool to temporary files: inside the data folder, whose free space
        # the upload limits protect, not the system's /tmp (tempfile's one setting, while serving)
        spool = settings.data_dir / "spool"
        spool.mkdir(exist_ok=True)
        system_tmp, tempfile.tempdir = tempfile.tempdir, str(spool)
        executor = app.state.executor
        executor.start()
        thread = threading.Thread(target=janitor, name="sparis-janitor", daemon=True)
        thread.start()
        clean_expired(settings, store)
        # The app's many long-lived objects leave the collector's view: full collections, which
        # otherwise stall requests for tens of milliseconds, stay short.
        gc.collect()
        gc.freeze()
        try:
            yield
        finally:
            stop.set()
            executor.stop()
            tempfile.tempdir = system_tmp

    app = FastAPI(
        title="Sparis",
        version=__version__,
        summary="Sparse-view indoor surface reconstruction as a job service",
        lifespan=lifespan,
        # operationId = the route function's name: short, stable, and what the links refer to
        generate_unique_id_function=lambda route: route.name,
    )
    app.state.settings = settings
    app.state.store = store
    app.state.files = settings.job_files()
    app.state.executor = make_executor(settings, store)
    errors.install(app)
    app.include_router(system.router)
    app.include_router(jobs.router)
    app.include_router(jobs.feed)
    app.include_router(viewer.router)
    app.state.api_routes = [
        *system.router.routes,
        *jobs.router.routes,
        *jobs.feed.routes,
        *viewer.router.routes,
    ]
    web.install(app)
    document = app.openapi

    def openapi() -> dict:  # the error bodies' schema, which the routes' responses refer to
        schema = document()
        from sparis.pipeline.options import json_schema

        components = schema["components"]["schemas"]
        components["Problem"] = Problem.model_json_schema()
        # the create route parses its body itself (JSON or multipart), so FastAPI omits these
        components["JobOptions"] = json_schema()
        components["CreateRequest"] = CreateRequest.model_json_schema()
        components["CreateRequest"]["properties"]["options"] = {"$ref": "#/components/schemas/JobOptions"}
        return schema

    app.openapi = openapi  # type: ignore[method-assign]
    return app
