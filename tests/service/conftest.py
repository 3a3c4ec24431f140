"""Service fixtures: an app in-process with the fake runner, and the tiny scene as upload parts."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings
from sparis_client import Client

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
    client: TestClient, job_id: str, statuses=("succeeded", "failed", "canceled"), timeout=180.0
) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in statuses:
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not reach {statuses}: {job}")


# --- a real `sparis serve` process on a free port ---------------------------------------------------


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, data: Path, **env: str):
        self.data, self.port = data, _free_port()
        self.env = {**os.environ, "SPARIS_JOB_THREADS": "2", **env}
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc: subprocess.Popen | None = None

    def start(self) -> Server:
        cmd = [
            sys.executable,
            "-m",
            "sparis.cli",
            "serve",
            "--port",
            str(self.port),
            "--data",
            str(self.data),
        ]
        self.log = open(self.data.parent / f"server-{self.port}.log", "ab")
        self.proc = subprocess.Popen(cmd, env=self.env, stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 60
        with Client(self.url, retries=0) as client:
            while True:
                try:
                    client.health()
                    return self
                except Exception:
                    assert self.proc.poll() is None, "server exited at start"
                    assert time.monotonic() < deadline, "server did not start"
                    time.sleep(0.2)

    def kill(self) -> None:
        assert self.proc is not None
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(10)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        self.log.close()


@pytest.fixture
def server_factory(tmp_path):
    servers: list[Server] = []

    def make(**env: str) -> Server:
        server = Server(tmp_path / "data", **env).start()
        servers.append(server)
        return server

    yield make
    for server in servers:
        server.stop()
