"""The Python client and its CLI against a real ``sparis serve`` (the fake runner): retries that honour
``Retry-After``, pagination, upload progress and parallel uploads, what a failed submission leaves,
``wait``'s callback and timeout, events that resume, and the CLI in a pipe."""

from __future__ import annotations

import asyncio
import json
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from sparis_client import (
    AsyncClient,
    Busy,
    Client,
    ClientError,
    InvalidInput,
    UploadInterrupted,
    WaitTimeout,
)
from sparis_client.client import _parse_events
from tests.service.conftest import FAKE, multipart


@pytest.fixture
def server(server_factory):
    return server_factory(SPARIS_RUNNER=FAKE, SPARIS_RUNNER_ARGS=json.dumps({"delay": 0.05, "steps": 2}))


def test_a_full_queue_is_retried_after_the_servers_retry_after(server_factory, monkeypatch):
    server = server_factory(SPARIS_RUNNER=FAKE, SPARIS_MAX_QUEUED="1", SPARIS_SLOTS="1")
    raw = httpx.post(f"{server.url}/v1/jobs", json={})
    assert raw.status_code == 201
    slept: list[float] = []
    monkeypatch.setattr("sparis_client.client.time.sleep", slept.append)
    answers = iter([429, 429, 201])

    def handler(request: httpx.Request) -> httpx.Response:
        status = next(answers)
        if status == 429:  # what the server answers when its queue is full
            return httpx.Response(429, headers={"Retry-After": "7"}, json={"code": "queue_full"})
        return httpx.Response(201, json={"id": "j", "status": "uploading"})

    with Client("http://test", transport=httpx.MockTransport(handler), backoff_s=0.1) as client:
        assert client.json("POST", "/v1/jobs", json={}, idempotent=False)["id"] == "j"
    assert slept == [7.0, 7.0]  # the server's wait, not the client's backoff (0.1, 0.2)


def test_the_server_says_when_to_retry(server_factory, tiny_dataset):
    server = server_factory(SPARIS_RUNNER=FAKE, SPARIS_RUNNER_ARGS='{"delay": 5}', SPARIS_MAX_QUEUED="1")
    with Client(server.url, retries=0) as client:
        running = client.submit(tiny_dataset.root)
        while running.refresh()["status"] != "running":
            time.sleep(0.05)
        client.submit(tiny_dataset.root)  # waits: the queue is full now
        with pytest.raises(Busy) as err:
            client.submit(tiny_dataset.root)
    assert err.value.code == "queue_full"
    refused = httpx.post(f"{server.url}/v1/jobs", files=multipart(_files(tiny_dataset.root)))
    assert refused.status_code == 429 and refused.headers["retry-after"] == "30"


def _files(root) -> list[tuple[str, bytes]]:
    return [
        (p.relative_to(root).as_posix(), p.read_bytes()) for p in sorted(Path(root).rglob("*")) if p.is_file()
    ]


def test_iter_jobs_walks_every_page(server):
    with Client(server.url) as client:
        made = {client.json("POST", "/v1/jobs", json={}, idempotent=False)["id"] for _ in range(7)}
        assert {job.id for job in client.iter_jobs(page=3)} == made
        assert {job.id for job in client.iter_jobs(status="uploading", page=100)} == made
        assert list(client.iter_jobs(status="succeeded")) == []


def test_upload_progress_counts_every_byte_of_a_parallel_upload(server, tiny_dataset):
    total = sum(p.stat().st_size for p in Path(tiny_dataset.root).rglob("*") if p.is_file())
    calls: list[tuple[int, int]] = []
    with Client(server.url) as client:
        job = client.submit(tiny_dataset.root, progress=lambda s, t: calls.append((s, t)), parallel=3)
        assert job.wait(timeout_s=60)["status"] == "succeeded"
    assert calls[-1] == (total, total) and all(t == total for _, t in calls)
    assert [s for s, _ in calls] == sorted(s for s, _ in calls)


def test_a_refused_dataset_leaves_no_job_and_a_dropped_upload_can_be_resumed(server, tiny_dataset):
    root = Path(tiny_dataset.root)
    files = {p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*")) if p.is_file()}
    with Client(server.url) as client:
        only_images = {k: v for k, v in files.items() if k.endswith(".png") and "/" not in k.strip("/")}
        with pytest.raises(InvalidInput):
            client.submit(only_images or {"a.png": b"not an image"})
        assert list(client.iter_jobs()) == []  # deleted, not left uploading

    class Drops(httpx.HTTPTransport):
        """The network fails on the third file."""

        puts = 0

        def handle_request(self, request: httpx.Request) -> httpx.Response:
            if request.method == "PUT":
                Drops.puts += 1
                if Drops.puts == 3:
                    raise httpx.ReadError("connection reset", request=request)
            return super().handle_request(request)

    with Client(server.url, retries=0, transport=Drops()) as client:
        with pytest.raises(UploadInterrupted) as err:
            client.submit(root, parallel=1)
    job_id = err.value.job_id
    assert f"--resume {job_id}" in str(err.value)
    with Client(server.url) as client:
        assert client.job(job_id).status == "uploading"
        job = client.submit(root, resume=job_id)
        assert job.id == job_id and job.wait(timeout_s=60)["status"] == "succeeded"


def test_wait_reports_changes_and_times_out(server_factory, tiny_dataset):
    server = server_factory(SPARIS_RUNNER=FAKE, SPARIS_RUNNER_ARGS='{"delay": 0.1, "steps": 2}')
    with Client(server.url) as client:
        job = client.submit(tiny_dataset.root)
        with pytest.raises(WaitTimeout):
            job.wait(timeout_s=0.05, poll_s=0.01)
        seen: list[dict] = []
        job.wait(poll_s=0.02, on_status=seen.append)
    keys = [(s["status"], s["stage"], s["progress"]) for s in seen]
    assert len(keys) == len(set(keys)) > 3  # each change once
    assert keys[-1][0] == "succeeded"
    assert [k[2] for k in keys] == sorted(k[2] for k in keys)


def test_events_resume_after_the_last_event_id(server, tiny_dataset):
    with Client(server.url) as client:
        job = client.submit(tiny_dataset.root)
        job.wait(timeout_s=60)
        url = f"{server.url}/v1/jobs/{job.id}/events"
        every = list(_parse_events(httpx.get(url).text.splitlines()))
        logs = [ident for event, _, ident in every if event == "log"]
        assert len(logs) > 4
        later = list(_parse_events(httpx.get(url, headers={"Last-Event-ID": logs[2]}).text.splitlines()))
        assert [i for e, _, i in later if e == "log"] == logs[3:]
        with pytest.raises(ClientError, match="ply, obj, glb"):
            job.download_mesh("room.usdz")


def test_the_cli_list_in_a_pipe_that_closes_early(server):
    with Client(server.url) as client:
        for _ in range(250):
            client.json("POST", "/v1/jobs", json={}, idempotent=False)
    cmd = [sys.executable, "-m", "sparis_client.cli", "--url", server.url, "list"]
    lister = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    head = subprocess.run(["head", "-1"], stdin=lister.stdout, capture_output=True, check=True)
    assert lister.stdout is not None
    lister.stdout.close()
    _, err = lister.communicate(timeout=60)
    assert json.loads(head.stdout)["status"] == "uploading"
    assert lister.returncode == 0 and b"Traceback" not in err, err.decode()


def test_the_async_client_has_the_same_surface(server, tiny_dataset, tmp_path, monkeypatch):
    sync_names = {n for n in dir(Client) if not n.startswith("_")} - {"close"}
    assert sync_names - {n for n in dir(AsyncClient) if not n.startswith("_")} == set()

    async def scenario() -> None:
        seen: list[str] = []
        async with AsyncClient(server.url) as client:
            assert (await client.health())["status"] == "ok"
            sent: list[int] = []
            job = await client.submit(tiny_dataset.root, progress=lambda s, t: sent.append(s), parallel=2)
            done = await job.wait(poll_s=0.05, on_status=lambda j: seen.append(j["status"]))
            assert done["status"] == "succeeded" and seen[-1] == "succeeded"
            total = sum(p.stat().st_size for p in Path(tiny_dataset.root).rglob("*") if p.is_file())
            assert sent[-1] == total
            events = [e async for e, _ in job.events()]
            assert "log" in events and events[-1] == "job"
            assert (await job.metrics())["fscore"] == 0.5
            path = await job.download_mesh(tmp_path / "m.obj")
            assert path.read_text().startswith("v ")
            assert [j.id async for j in client.iter_jobs(page=1)] == [job.id]
            with pytest.raises(InvalidInput):
                await client.submit({"a.png": b"not an image"})
            assert [j.id async for j in client.iter_jobs()] == [job.id]  # the refused one is gone

    asyncio.run(scenario())

    answers = iter([429, 201])
    slept: list[float] = []

    async def handler(request: httpx.Request) -> httpx.Response:
        if next(answers) == 429:
            return httpx.Response(429, headers={"Retry-After": "3"}, json={"code": "queue_full"})
        return httpx.Response(201, json={"id": "j", "status": "uploading"})

    async def fake_sleep(s: float) -> None:
        slept.append(s)

    monkeypatch.setattr("sparis_client.aio.asyncio.sleep", fake_sleep)

    async def retried() -> dict:
        async with AsyncClient("http://test", transport=httpx.MockTransport(handler)) as client:
            return await client.json("POST", "/v1/jobs", json={}, idempotent=False)

    assert asyncio.run(retried())["id"] == "j" and slept == [3.0]
