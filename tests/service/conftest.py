"""Service fixtures: an app in-process with the fake runner, and the tiny scene as upload parts."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings

FAKE = "service.runners:FakeRunner"


def make_settings(data_dir: Path, **overrides) -> Settings:
    values = dict(
        data_dir=data_dir, runner=FAKE, runner_args={"delay": 0.02, "steps": 2}, janitor_every_s=3600
    )
    values.update(overrides)
    return Settings(**values)


@pytest.fixture
def make_client(tmp_path):
    """``make_client(**settings)`` -> a TestClient whose app runs the fake runner in spawned processes."""
    clients = []

    def make(**overrides) -> TestClient:
        client = TestClient(
            create_app(make_settings(tmp_path / "data", **overrides)), raise_server_exceptions=False
        )
        client.__enter__()
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.__exit__(None, None, None)


@pytest.fixture
def client(make_client):
    return make_client()


@pytest.fixture(scope="session")
def tiny_files(tiny_dataset) -> list[tuple[str, bytes]]:
    """The tiny scene's dataset files as (path inside the dataset, bytes)."""
    root = Path(tiny_dataset.root)
    return [(p.relative_to(root).as_posix(), p.read_bytes()) for p in sorted(root.rglob("*")) if p.is_file()]


def multipart(files: list[tuple[str, bytes]]) -> list[tuple[str, tuple[str, bytes, str]]]:
    return [("files", (name, data, "application/octet-stream")) for name, data in files]


def wait_for(
    client: TestClient, job_id: str, statuses=("succeeded", "failed", "canceled"), timeout=60.0
) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in statuses:
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not reach {statuses}: {job}")
