"""Client of the Sparis job service."""

from sparis_client.client import Client, Job
from sparis_client.errors import ApiError, ClientError, JobFailed, TransportError

__all__ = ["ApiError", "Client", "ClientError", "Job", "JobFailed", "TransportError"]
__version__ = "0.1.0"
