"""``/v1/health``, ``/v1/info``, ``/v1/options``."""

from __future__ import annotations

import os
import shutil

from fastapi import APIRouter, Depends, Request

from service import __version__
from service.auth import principal
from service.errors import responses
from service.schemas import Health, Info, OptionInfo, OptionList
from service.store import STAGES, Status

router = APIRouter(prefix="/v1", tags=["system"], responses=responses(500))


@router.get("/health", response_model=Health)
def health(request: Request) -> Health:
    request.app.state.store.count(Status.RUNNING)  # the job store answers
    return Health(status="ok")


# Open without a token: /v1/health (load balancers), /v1/options and the API description (/openapi.json,
# /docs): what the service accepts, nothing about anyone's jobs. /v1/info counts every token's running
# and queued jobs and states the server's limits, so it takes a token when tokens are on.
@router.get("/info", response_model=Info, dependencies=[Depends(principal)], responses=responses(401))
def info(request: Request) -> Info:
    settings, store = request.app.state.settings, request.app.state.store
    limits = {
        "max_upload_bytes": settings.max_upload_bytes,
        "max_images": settings.max_images,
        "max_pixels": settings.max_pixels,
        "max_queued": settings.max_queued,
        "max_runtime_s": settings.max_runtime_s,
    }
    # what the workers will see, without importing torch here
    device = {
        "default": "auto",
        "nvidia_smi": shutil.which("nvidia-smi") is not None,
        "cuda_visible_devices": os.environ.get("CUDA_VISIBLE_DEVICES"),
    }
    return Info(
        version=__version__,
        executor=settings.executor,
        slots=settings.slots,
        running=store.count(Status.RUNNING),
        queued=store.count(Status.QUEUED),
        limits=limits,
        device=device,
        auth=settings.auth_enabled,
        storage=settings.storage_url.split("://", 1)[0] if settings.storage_url else "local",
    )


@router.get("/options", response_model=OptionList)
def options() -> OptionList:
    """Every job option with its type, default and help: the pipeline's own definition."""
    from sparis.pipeline.options import describe

    return OptionList(options=[OptionInfo(**row) for row in describe()], stages=list(STAGES))
