"""The job store on each backend: SQLite (always) and PostgreSQL (where one runs on 127.0.0.1:5432)."""

from __future__ import annotations

import os
import time
import uuid

import pytest

from service.store import JobError, JobStore, Status

PG_ADMIN = os.environ.get("SPARIS_TEST_POSTGRES", "postgresql://postgres@127.0.0.1:5432/postgres")


@pytest.fixture(params=["sqlite", "postgres"])
def store(request, tmp_path):
    if request.param == "sqlite":
        yield JobStore(f"sqlite:///{tmp_path / 'jobs.db'}")
        return
    psycopg = pytest.importorskip("psycopg", reason="pip install 'psycopg[binary]' for the PostgreSQL tests")
    name = f"sparis_test_{uuid.uuid4().hex[:10]}"
    try:
        admin = psycopg.connect(PG_ADMIN, autocommit=True, connect_timeout=3)
    except psycopg.OperationalError as err:
        pytest.skip(f"no PostgreSQL at {PG_ADMIN} (start one or set SPARIS_TEST_POSTGRES): {err}")
    admin.execute(f"CREATE DATABASE {name}")
    store = JobStore(PG_ADMIN.rsplit("/", 1)[0] + f"/{name}")
    try:
        yield store
    finally:
        store.db.close()
        admin.execute(f"DROP DATABASE {name} WITH (FORCE)")
        admin.close()


def test_lifecycle(store):
    assert store.migrate() == store.migrate()
    job = store.create({"profile": "smoke"}, owner="abc")
    assert abs(job.created - time.time()) < 1.0  # times keep sub-second precision (not float4)
    assert job.status == "uploading" and job.options == {"profile": "smoke"}
    store.put_file(job.id, "images/0.png", 10, "f" * 64)
    store.put_file(job.id, "images/0.png", 12, "e" * 64)  # replaced, not added
    assert store.files(job.id) == [{"name": "images/0.png", "size": 12, "sha256": "e" * 64}]
    assert store.upload_bytes(job.id) == 12
    assert store.queue(job.id, {"views": 4})
    other = store.create({}, owner="xyz")
    store.queue(other.id, {"views": 1})
    first = store.claim("w1")
    assert first.id == job.id and first.attempts == 1 and first.worker == "w1"
    assert store.claim("w2").id == other.id
    assert store.claim("w3") is None
    assert store.progress(job.id, "training", 0.5) is False
    store.stage_done(job.id, "input", 1.234)
    store.log(job.id, "hello")
    store.log(job.id, "world")
    lines = store.logs(job.id)
    assert [x["line"] for x in lines] == ["hello", "world"]
    assert store.logs(job.id, since=lines[0]["id"]) == lines[1:]
    assert store.request_cancel(job.id) == "running"
    assert store.beat(job.id) is True
    assert store.beat(job.id, "w1") is True
    assert store.beat(job.id, "w2") is None  # not w2's job: its process must stop
    store.finish(job.id, Status.CANCELED)
    store.requeue(other.id)
    assert store.get(other.id).status == "queued"
    jobs, total = store.list_jobs(owner="abc")
    assert total == 1 and jobs[0].status == "canceled" and jobs[0].timings == {"input": 1.23}
    assert store.count("queued", "running") == 1
    store.finish(other.id, Status.FAILED, JobError("bad_pose", "not a rotation", "poses", "cameras.json"))
    failed = store.get(other.id)
    assert failed.status is Status.FAILED and failed.terminal and not failed.cancel_requested
    assert failed.error == JobError("bad_pose", "not a rotation", "poses", "cameras.json")
    assert sorted(store.expired(finished_before=failed.finished + 1, uploading_before=0)) == sorted(
        [job.id, other.id]
    )
    store.delete(job.id)
    assert store.get(job.id) is None and store.logs(job.id) == []


def test_reserve_file_keeps_the_budget(store):
    store.migrate()
    job = store.create({}, None)
    assert store.reserve_file(job.id, "a.png", 600, "aa", limit=1000)
    assert not store.reserve_file(job.id, "b.png", 500, "bb", limit=1000)  # 600 + 500 > 1000
    assert store.reserve_file(job.id, "a.png", 900, "cc", limit=1000)  # replacing a.png: 900 alone
    assert store.files(job.id) == [{"name": "a.png", "size": 900, "sha256": "cc"}]
    assert store.upload_bytes(job.id) == 900
