"""Distributed mode against real services: PostgreSQL job store, Redis or RabbitMQ broker, an API
process and two ``sparis worker`` processes. Skips, saying what to start, where the services are absent.
Each test uses a database, queue names and key prefix of its own, and removes them."""

from __future__ import annotations

import contextlib
import os
import re
import signal
import socket
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest

from sparis_client import Client
from tests.service.conftest import Server

PG_ADMIN = os.environ.get("SPARIS_TEST_POSTGRES", "postgresql://postgres@127.0.0.1:5432/postgres")
BROKERS = {
    "redis": os.environ.get("SPARIS_TEST_REDIS", "redis://127.0.0.1:6379/0"),
    "rabbitmq": os.environ.get("SPARIS_TEST_AMQP", "amqp://guest:guest@127.0.0.1:5672//"),
}
FAKE = {"SPARIS_RUNNER": "service.runners:FakeRunner", "SPARIS_RUNNER_ARGS": '{"delay": 0.4, "steps": 2}'}


def _reachable(url: str, port: int) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=2):
            return True
    except OSError:
        return False


@contextlib.contextmanager
def make_cluster(kind: str, tmp_path: Path, **extra: str) -> Iterator[Cluster]:
    """An API and workers on broker ``kind``, with a PostgreSQL database, queues and prefix of their own."""
    psycopg = pytest.importorskip("psycopg", reason="pip install '.[distributed]'")
    pytest.importorskip("celery", reason="pip install '.[distributed]'")
    broker = BROKERS[kind]
    port = 6379 if kind == "redis" else 5672
    if not _reachable(broker, port):
        pytest.skip(f"no {kind} on 127.0.0.1:{port}: start it to run the distributed tests")
    try:
        admin = psycopg.connect(PG_ADMIN, autocommit=True, connect_timeout=3)
    except psycopg.OperationalError:
        pytest.skip(f"no PostgreSQL at {PG_ADMIN}: start it (or set SPARIS_TEST_POSTGRES)")
    uid = uuid.uuid4().hex[:10]
    db = f"sparis_test_{uid}"
    admin.execute(f"CREATE DATABASE {db}")
    env = {
        "SPARIS_EXECUTOR": "celery",
        "SPARIS_DATABASE_URL": PG_ADMIN.rsplit("/", 1)[0] + f"/{db}",
        "SPARIS_BROKER_URL": broker,
        "SPARIS_BROKER_PREFIX": f"sparis-test-{uid}:",
        "SPARIS_CELERY_QUEUE": f"cpu-{uid}",
        "SPARIS_GPU_QUEUE": f"gpu-{uid}",
        # 7 missed heartbeats (2 s each): a worker starved of the 2 cores by other load is not lost
        "SPARIS_LEASE_S": "15",
        "SPARIS_REDISPATCH_S": "20",
        "SPARIS_JOB_THREADS": "1",
        **extra,
    }
    c = Cluster(tmp_path, env, own_disks="SPARIS_STORAGE_URL" in extra)
    try:
        yield c
    finally:
        c.stop()
        admin.execute(f"DROP DATABASE {db} WITH (FORCE)")
        admin.close()
        _clean_broker(kind, broker, env)


@pytest.fixture(params=sorted(BROKERS))
def cluster(request, tmp_path):
    with make_cluster(request.param, tmp_path) as c:
        yield c


def _clean_broker(kind: str, url: str, env: dict) -> None:
    if kind == "redis":
        import redis

        client = redis.Redis.from_url(url)
        for key in client.scan_iter(f"{env['SPARIS_BROKER_PREFIX']}*"):
            client.delete(key)
        return
    from kombu import Connection

    with Connection(url) as conn:
        channel = conn.channel()
        for queue in (env["SPARIS_CELERY_QUEUE"], env["SPARIS_GPU_QUEUE"]):
            try:
                channel.queue_delete(queue)
            except Exception:
                channel = conn.channel()


class Cluster:
    """Processes of one deployment; with ``own_disks`` each has its own DATA_DIR (an object store joins
    them), else all share one (the shared-path deployment)."""

    def __init__(self, tmp: Path, env: dict, own_disks: bool = False):
        self.tmp, self.env, self.own_disks = tmp, env, own_disks
        self.data = tmp / "data"
        self.servers: list[Server] = []
        self.workers: list[subprocess.Popen] = []

    def data_dir(self, name: str) -> Path:
        return self.tmp / f"data-{name}" if self.own_disks else self.data

    def api(self, **env: str) -> Server:
        server = Server(self.data_dir("api"), **self.env, **env).start()
        self.servers.append(server)
        return server

    def worker(self, name: str, **env: str) -> subprocess.Popen:
        log = self.tmp / f"worker-{name}.log"
        cmd = [
            sys.executable,
            "-m",
            "sparis.cli",
            "worker",
            "--data",
            str(self.data_dir(name)),
            "--hostname",
            f"{name}@%h",
        ]
        with open(log, "ab") as fh:
            proc = subprocess.Popen(
                cmd, env={**os.environ, **self.env, **env}, stdout=fh, stderr=subprocess.STDOUT
            )
        deadline = time.monotonic() + 60
        while b"ready." not in log.read_bytes():
            assert proc.poll() is None, f"worker {name} exited at start:\n{log.read_text()[-3000:]}"
            assert time.monotonic() < deadline, "worker did not start"
            time.sleep(0.2)
        self.workers.append(proc)
        return proc

    def stop(self) -> None:
        for server in self.servers:
            server.stop()
        for proc in self.workers:
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        for proc in self.workers:
            try:
                proc.wait(20)
            except subprocess.TimeoutExpired:
                proc.kill()


def _workers_of(job) -> set[str]:
    return {m.group(1) for line in job.logs() if (m := re.match(r"started on celery:(\S+?):", line))}


def wait_for_training(job, fraction: float, timeout_s: float = 180) -> None:
    """Poll until the job's training stage has reached ``fraction``."""
    deadline = time.monotonic() + timeout_s
    while not (job.data["stage"] == "training" and job.data["stage_progress"] >= fraction):
        assert time.monotonic() < deadline and job.status in ("queued", "running"), job.data
        time.sleep(0.2)
        job.refresh()


def test_jobs_spread_over_two_workers(cluster, tiny_dataset):
    server = cluster.api(**FAKE)
    cluster.worker("w1", **FAKE)
    cluster.worker("w2", **FAKE)
    with Client(server.url) as client:
        jobs = [client.submit(tiny_dataset.root, options={"profile": "smoke"}) for _ in range(3)]
        for job in jobs:
            assert job.wait(timeout_s=120, check=False)["status"] == "succeeded", job.logs()
            assert job.logs().count("job succeeded") == 1
        used = set().union(*(_workers_of(j) for j in jobs))
        assert used == {"w1@" + socket.gethostname(), "w2@" + socket.gethostname()}, used
        assert client.info()["executor"] == "celery"


def test_kill_9_a_worker_mid_training_resumes_on_the_other(cluster, tiny_dataset):
    server = cluster.api()
    first = cluster.worker("w1")
    with Client(server.url) as client:
        job = client.submit(tiny_dataset.root, options={"profile": "smoke"})
        wait_for_training(job, 0.4)
        cluster.worker("w2")
        first.send_signal(signal.SIGKILL)  # the job's process sees its parent die and exits too
        done = job.wait(timeout_s=240, check=False)
        lines = job.logs()
        used = _workers_of(job)
    assert done["status"] == "succeeded" and done["attempts"] == 2, "\n".join(lines)
    assert used == {f"w1@{socket.gethostname()}", f"w2@{socket.gethostname()}"}
    assert lines.count("job succeeded") == 1 and lines.count("stage input started") == 1
    lost = next(i for i, line in enumerate(lines) if "lost (no heartbeat" in line)
    resumed = [int(m.group(1)) for line in lines[lost:] if (m := re.match(r"training (\d+)/", line))]
    assert resumed and resumed[0] > 50, resumed  # from the checkpoint at iteration 50


def test_restarting_the_api_loses_nothing(cluster, tiny_dataset):
    slow = {**FAKE, "SPARIS_RUNNER_ARGS": '{"delay": 1.0, "steps": 2}'}
    server = cluster.api(**slow)
    cluster.worker("w1", **slow)
    with Client(server.url) as client:
        ids = [client.submit(tiny_dataset.root).id for _ in range(2)]
        while client.job(ids[0]).status != "running":
            time.sleep(0.2)
    server.kill()
    server = cluster.api(**slow)
    with Client(server.url) as client:
        for job_id in ids:
            job = client.job(job_id)
            assert job.wait(timeout_s=120)["status"] == "succeeded"
            assert job.data["attempts"] == 1  # the workers never noticed
