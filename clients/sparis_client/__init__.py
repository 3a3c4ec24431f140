"""Client of the Sparis job service."""

from sparis_client.aio import AsyncClient, AsyncJob
from sparis_client.client import Client, Job
from sparis_client.errors import (
    ApiError,
    Busy,
    ClientError,
    Conflict,
    InvalidInput,
    JobFailed,
    NotFound,
    TransportError,
    Unauthorized,
    UploadInterrupted,
    WaitTimeout,
)

__all__ = [
    "ApiError",
    "AsyncClient",
    "AsyncJob",
    "Busy",
    "Client",
    "ClientError",
    "Conflict",
    "InvalidInput",
    "Job",
    "JobFailed",
    "NotFound",
    "TransportError",
    "Unauthorized",
    "UploadInterrupted",
    "WaitTimeout",
]
__version__ = "0.1.0"
