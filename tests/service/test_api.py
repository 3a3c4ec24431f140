"""The API in-process with the fake runner (spawned job processes, as in production)."""

from __future__ import annotations

import io
import json
import time
import zipfile

import numpy as np
from PIL import Image

from service.auth import hash_token
from sparis.pipeline.stages import NAMES
from tests.service.bad_inputs import tgz_of, zip_of
from tests.service.conftest import make_settings, multipart, wait_for

PROBLEM = "application/problem+json"


def problem(response, status: int, code: str) -> dict:
    assert response.status_code == status, response.text
    assert response.headers["content-type"].startswith(PROBLEM)
    body = response.json()
    assert body["code"] == code, body
    assert "Traceback" not in response.text
    return body


def submit(client, files, options=None, **extra):
    data = {"options": json.dumps(options or {})}
    return client.post("/v1/jobs", files=multipart(files), data=data, **extra)


def replace(files, name, data):
    return [(n, data if n == name else d) for n, d in files]


def test_submit_runs_to_success_with_results(client, tiny_files):
    r = submit(client, tiny_files, {"profile": "smoke"})
    assert r.status_code == 201, r.text
    job = r.json()
    assert r.headers["location"] == f"/v1/jobs/{job['id']}"
    assert job["status"] in ("queued", "running")
    assert job["input"]["views"] == 4 and job["input"]["format"] == "native"
    seen = []
    while job["status"] not in ("succeeded", "failed"):
        job = client.get(f"/v1/jobs/{job['id']}").json()
        seen.append(job["progress"])
        time.sleep(0.02)
    assert job["status"] == "succeeded", job
    assert seen == sorted(seen) and job["progress"] == 1.0
    assert set(job["timings"]) == set(NAMES)  # every stage of the registry
    jid = job["id"]
    ply = client.get(f"/v1/jobs/{jid}/mesh")
    assert ply.status_code == 200 and ply.content.startswith(b"ply")
    assert client.get(f"/v1/jobs/{jid}/mesh", params={"format": "obj"}).content.startswith(b"v ")
    assert client.get(f"/v1/jobs/{jid}/mesh", params={"format": "glb"}).content.startswith(b"glTF")
    problem(client.get(f"/v1/jobs/{jid}/mesh", params={"format": "stl"}), 422, "invalid_request")
    assert client.get(f"/v1/jobs/{jid}/metrics").json()["fscore"] == 0.5
    bundle = client.get(f"/v1/jobs/{jid}/bundle")
    assert zipfile.ZipFile(io.BytesIO(bundle.content)).namelist() == ["zarr.json"]
    logs = client.get(f"/v1/jobs/{jid}/logs").json()
    assert any("stage training started" in line["line"] for line in logs["lines"])
    later = client.get(f"/v1/jobs/{jid}/logs", params={"since": logs["lines"][2]["id"]}).json()
    assert later["lines"] == logs["lines"][3:] and later["next"] == logs["next"]


def test_events_stream_ends_with_the_job(client, tiny_files):
    jid = submit(client, tiny_files).json()["id"]
    events = []
    with client.stream("GET", f"/v1/jobs/{jid}/events") as stream:
        assert stream.headers["content-type"].startswith("text/event-stream")
        for line in stream.iter_lines():
            if line.startswith("event:"):
                events.append(line.split(":", 1)[1].strip())
            elif line.startswith("data:") and events[-1] == "job":
                last = json.loads(line[5:])
    assert "log" in events and "job" in events
    assert last["status"] == "succeeded"


def test_resumable_upload_is_idempotent_and_checksummed(client, tiny_files):
    r = client.post("/v1/jobs", json={"options": {"profile": "smoke"}})
    assert r.status_code == 201 and r.json()["status"] == "uploading"
    jid = r.json()["id"]
    problem(client.post(f"/v1/jobs/{jid}/commit"), 409, "no_files")
    import hashlib

    for name, data in tiny_files:
        sha = hashlib.sha256(data).hexdigest()
        put = client.put(f"/v1/jobs/{jid}/files/{name}", content=data, headers={"content-sha256": sha})
        assert put.status_code == 200 and put.json() == {"name": name, "size": len(data), "sha256": sha}
    again = client.put(f"/v1/jobs/{jid}/files/{tiny_files[0][0]}", content=tiny_files[0][1])
    assert again.status_code == 200
    bad = client.put(
        f"/v1/jobs/{jid}/files/images/0000.png", content=b"xx", headers={"content-sha256": "0" * 64}
    )
    problem(bad, 400, "checksum_mismatch")
    listed = client.get(f"/v1/jobs/{jid}/files").json()
    assert [f["name"] for f in listed["files"]] == sorted(n for n, _ in tiny_files)
    assert listed["bytes"] == sum(len(d) for _, d in tiny_files)  # the bad PUT changed nothing
    problem(client.put(f"/v1/jobs/{jid}/files/..%2Fescape.txt", content=b"x"), 400, "invalid_path")
    assert client.post(f"/v1/jobs/{jid}/commit").json()["status"] in ("queued", "running")
    problem(client.post(f"/v1/jobs/{jid}/commit"), 409, "wrong_state")
    problem(client.put(f"/v1/jobs/{jid}/files/late.txt", content=b"x"), 409, "wrong_state")
    assert wait_for(client, jid)["status"] == "succeeded"


def test_archive_submission(client, tiny_files):
    for archive, name in ((zip_of(tiny_files), "room.zip"), (tgz_of(tiny_files), "room.tar.gz")):
        r = client.post("/v1/jobs", files=[("archive", (name, archive, "application/zip"))])
        assert r.status_code == 201, r.text
        assert wait_for(client, r.json()["id"])["status"] == "succeeded"


def test_archive_escapes_are_refused(client, tiny_files):
    evil = zip_of([*tiny_files, ("../../escape.txt", b"x")], prefix="")
    r = client.post("/v1/jobs", files=[("archive", ("evil.zip", evil, "application/zip"))])
    assert problem(r, 400, "invalid_path")["file"] == "../../escape.txt"
    r = client.post(
        "/v1/jobs", files=[("archive", ("evil.tar.gz", tgz_of(tiny_files, link=True), "application/gzip"))]
    )
    problem(r, 400, "invalid_archive")
    r = client.post("/v1/jobs", files=[("archive", ("x.zip", b"not an archive", "application/zip"))])
    problem(r, 400, "invalid_archive")
    assert client.get("/v1/jobs").json()["total"] == 0  # refused submissions leave nothing behind


def _png(width: int, height: int) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(np.zeros((height, width, 3), np.uint8)).save(buf, format="PNG")
    return buf.getvalue()


def test_bad_inputs_are_4xx_with_file_and_field(make_client, tiny_files):
    client = make_client(max_pixels=32 * 32)
    body = problem(
        submit(client, replace(tiny_files, "images/0001.png", b"\x89PNG\r\n\x1a\ngarbage")),
        422,
        "unreadable_image",
    )
    assert body["file"] == "images/0001.png"
    doc = json.loads(dict(tiny_files)["sparis.json"])
    doc["frames"][2]["c2w"][0][3] = float("nan")
    bad = json.dumps(doc).replace("NaN", "NaN").encode()
    body = problem(submit(client, replace(tiny_files, "sparis.json", bad)), 422, "non_finite_pose")
    assert "frames[2]" in body["field"]
    big = replace(tiny_files, "images/0000.png", _png(64, 64))
    body = problem(submit(client, big), 413, "image_too_large")
    assert body["file"] == "images/0000.png"
    problem(
        client.post("/v1/jobs", content=b"hello", headers={"content-type": "text/plain"}),
        415,
        "unsupported_media_type",
    )
    problem(
        client.post("/v1/jobs", content=b"{not json", headers={"content-type": "application/json"}),
        422,
        "invalid_request",
    )
    body = problem(submit(client, tiny_files, {"profil": "smoke"}), 422, "unknown_option")
    assert body["field"] == "options.profil"
    problem(submit(client, tiny_files, {"views": "ten"}), 422, "invalid_option")
    problem(submit(client, tiny_files, {"profile": "turbo"}), 422, "invalid_option")
    r = client.post("/v1/jobs", files=[*multipart(tiny_files), ("extra", ("x", b"x", "text/plain"))])
    problem(r, 422, "unknown_part")
    problem(submit(client, [("sparis.json", b"{}")]), 422, "invalid_field")
    problem(submit(client, [("notes.txt", b"hi")]), 422, "unknown_format")
    r = client.post(
        "/v1/jobs", files=[*multipart(tiny_files), ("gt_mesh", ("gt.stl", b"solid", "model/stl"))]
    )
    problem(r, 422, "invalid_gt_mesh")
    r = client.post("/v1/jobs", files=[*multipart(tiny_files), ("gt_mesh", ("gt.ply", b"ply\nbroken", "x"))])
    problem(r, 422, "invalid_gt_mesh")
    assert client.get("/v1/health").json() == {"status": "ok"}  # and the server keeps serving
    assert client.get("/v1/jobs").json()["total"] == 0


def test_gt_mesh_part_is_kept_with_the_job(client, tiny_files):
    files = dict(tiny_files)
    r = client.post(
        "/v1/jobs", files=[*multipart(tiny_files), ("gt_mesh", ("gt.ply", files["gt_mesh.ply"], "x"))]
    )
    assert r.status_code == 201
    assert r.json()["input"]["gt_mesh"]["faces"] > 0


def test_limits_upload_queue_disk(make_client, tiny_files, tmp_path):
    total = sum(len(d) for _, d in tiny_files)
    client = make_client(max_upload_bytes=total // 2)
    problem(submit(client, tiny_files), 413, "upload_too_large")
    jid = client.post("/v1/jobs", json={}).json()["id"]
    problem(
        client.put(f"/v1/jobs/{jid}/files/big.bin", content=b"x" * (total // 2 + 1)), 413, "upload_too_large"
    )
    client.__exit__(None, None, None)
    client = make_client(max_queued=1, slots=1, runner_args={"delay": 1.0, "steps": 1})
    first = submit(client, tiny_files).json()["id"]
    wait_for(client, first, statuses=("running",))
    assert submit(client, tiny_files).status_code == 201  # queued
    problem(submit(client, tiny_files), 429, "queue_full")
    for job in client.get("/v1/jobs").json()["jobs"]:
        client.post(f"/v1/jobs/{job['id']}/cancel")
    client.__exit__(None, None, None)
    client = make_client(min_free_bytes=1 << 62)
    problem(submit(client, tiny_files), 507, "insufficient_storage")


def test_auth_tokens_and_ownership(make_client, tiny_files):
    client = make_client(
        token_hashes=[hash_token("alice"), hash_token("bob")], admin_token_hashes=[hash_token("root")]
    )
    problem(client.get("/v1/jobs"), 401, "missing_token")
    problem(client.get("/v1/jobs", headers={"Authorization": "Bearer mallory"}), 401, "invalid_token")
    alice, bob, root = ({"Authorization": f"Bearer {t}"} for t in ("alice", "bob", "root"))
    jid = submit(client, tiny_files, headers=alice).json()["id"]
    assert client.get(f"/v1/jobs/{jid}", headers=alice).status_code == 200
    problem(client.get(f"/v1/jobs/{jid}", headers=bob), 403, "forbidden")
    problem(client.post(f"/v1/jobs/{jid}/cancel", headers=bob), 403, "forbidden")
    assert client.get("/v1/jobs", headers=bob).json()["total"] == 0
    assert client.get("/v1/jobs", headers=root).json()["total"] == 1
    # what the service accepts is open; what it is doing (every token's job counts) is not
    for open_path in ("/v1/health", "/v1/options", "/openapi.json", "/docs"):
        assert client.get(open_path).status_code == 200, open_path
    problem(client.get("/v1/info"), 401, "missing_token")
    assert client.get("/v1/info", headers=bob).json()["auth"] is True


def test_cancel_running_frees_the_slot_for_the_next_job(make_client, tiny_files):
    client = make_client(slots=1, runner_args={"delay": 0.5, "steps": 20}, cancel_grace_s=5)
    first = submit(client, tiny_files).json()["id"]
    second = submit(client, tiny_files).json()["id"]
    wait_for(client, first, statuses=("running",))
    assert client.get(f"/v1/jobs/{second}").json()["status"] == "queued"
    assert client.post(f"/v1/jobs/{first}/cancel").json()["cancel_requested"] is True
    assert wait_for(client, first, timeout=10)["status"] == "canceled"
    assert wait_for(client, second, statuses=("running",), timeout=10)["status"] == "running"
    problem(client.post(f"/v1/jobs/{first}/cancel"), 409, "wrong_state")
    queued = client.post(f"/v1/jobs/{second}/cancel").json()
    assert wait_for(client, queued["id"], timeout=10)["status"] == "canceled"


def test_cancel_queued_is_immediate(make_client, tiny_files):
    client = make_client(slots=1, runner_args={"delay": 0.5, "steps": 20})
    first = submit(client, tiny_files).json()["id"]
    second = submit(client, tiny_files).json()["id"]
    assert client.post(f"/v1/jobs/{second}/cancel").json()["status"] == "canceled"
    client.post(f"/v1/jobs/{first}/cancel")
    wait_for(client, first)


def test_failure_carries_its_code_and_restart_from_stage(make_client, tiny_files):
    client = make_client(runner_args={"delay": 0.01, "steps": 1, "fail_at": "mesh"})
    jid = submit(client, tiny_files).json()["id"]
    job = wait_for(client, jid)
    assert job["status"] == "failed" and job["error"]["code"] == "fake_failure"
    problem(client.get(f"/v1/jobs/{jid}/mesh"), 409, "not_ready")
    assert set(job["timings"]) == {"input", "sampling", "matches", "poses", "priors", "training"}
    problem(client.post(f"/v1/jobs/{jid}/restart", json={"from_stage": "nope"}), 422, "invalid_stage")
    problem(client.post(f"/v1/jobs/{jid}/restart", json={"from": "x"}), 422, "invalid_request")
    client.__exit__(None, None, None)
    client = make_client(runner_args={"delay": 0.01, "steps": 1})  # the bug is fixed: same data folder
    assert client.post(f"/v1/jobs/{jid}/restart").json()["status"] in ("queued", "running")
    job = wait_for(client, jid)
    assert job["status"] == "succeeded" and job["error"] is None and job["attempts"] == 2
    logs = [line["line"] for line in client.get(f"/v1/jobs/{jid}/logs").json()["lines"]]
    assert logs.count("stage training started") == 1  # resumed after the finished stages
    assert client.post(f"/v1/jobs/{jid}/restart", json={"from_stage": "priors"}).status_code == 200
    wait_for(client, jid)
    logs = [line["line"] for line in client.get(f"/v1/jobs/{jid}/logs").json()["lines"]]
    assert logs.count("stage training started") == 2 and logs.count("stage matches started") == 1


def test_a_crashing_process_is_retried_then_failed(make_client, tiny_files):
    client = make_client(runner_args={"delay": 0.01, "steps": 1, "crash_at": "priors"})
    job = wait_for(client, submit(client, tiny_files).json()["id"])
    assert job["status"] == "failed" and job["error"]["code"] == "worker_crashed" and job["attempts"] == 3
    assert job["crashes"] == 3


def test_runtime_limit(make_client, tiny_files):
    client = make_client(max_runtime_s=1.0, runner_args={"delay": 1.0, "steps": 10})
    job = wait_for(client, submit(client, tiny_files).json()["id"], timeout=30)
    assert job["status"] == "failed" and job["error"]["code"] == "runtime_exceeded"


def test_server_restart_resumes_a_running_job(make_client, tiny_files):
    client = make_client(runner_args={"delay": 0.3, "steps": 2})
    jid = submit(client, tiny_files).json()["id"]
    deadline = time.monotonic() + 30
    while client.get(f"/v1/jobs/{jid}").json()["stage"] not in ("priors", "training"):
        assert time.monotonic() < deadline
        time.sleep(0.05)
    client.__exit__(None, None, None)  # the server stops; its job process is terminated
    client = make_client(runner_args={"delay": 0.01, "steps": 1})
    job = wait_for(client, jid)
    assert job["status"] == "succeeded" and job["attempts"] == 2
    logs = [line["line"] for line in client.get(f"/v1/jobs/{jid}/logs").json()["lines"]]
    assert logs.count("stage input started") == 1  # finished stages were not redone


def test_server_restarts_do_not_use_up_a_jobs_retries(make_client, tiny_files):
    client = make_client(runner_args={"delay": 0.3, "steps": 2})
    jid = submit(client, tiny_files).json()["id"]
    for _ in range(2):  # two restarts while the job runs: two of its starts, none of its crashes
        deadline = time.monotonic() + 30
        while client.get(f"/v1/jobs/{jid}").json()["status"] != "running":
            assert time.monotonic() < deadline
            time.sleep(0.05)
        time.sleep(0.2)
        client.__exit__(None, None, None)
        client = make_client(runner_args={"delay": 0.3, "steps": 2})
    client.__exit__(None, None, None)
    # three starts cut short by the server; then its process really crashes, every time: it still
    # has its 3 tries
    client = make_client(runner_args={"delay": 0.01, "steps": 1, "crash_at": "training"})
    job = wait_for(client, jid)
    assert job["status"] == "failed" and job["error"]["code"] == "worker_crashed"
    assert job["crashes"] == 3 and job["attempts"] == 6


def test_delete(make_client, tiny_files, tmp_path):
    client = make_client(runner_args={"delay": 0.3, "steps": 10})
    jid = submit(client, tiny_files).json()["id"]
    problem(client.delete(f"/v1/jobs/{jid}"), 409, "wrong_state")
    client.post(f"/v1/jobs/{jid}/cancel")
    wait_for(client, jid)
    assert client.delete(f"/v1/jobs/{jid}").status_code == 204
    problem(client.get(f"/v1/jobs/{jid}"), 404, "job_not_found")
    assert not (tmp_path / "data" / "jobs" / jid).exists()


def test_listing_filters_and_pages(client, tiny_files):
    ids = [submit(client, tiny_files).json()["id"] for _ in range(3)]
    for jid in ids:
        wait_for(client, jid)
    page = client.get("/v1/jobs", params={"limit": 2}).json()
    assert page["total"] == 3 and len(page["jobs"]) == 2
    rest = client.get("/v1/jobs", params={"limit": 2, "offset": 2}).json()
    assert {j["id"] for j in page["jobs"] + rest["jobs"]} == set(ids)
    assert client.get("/v1/jobs", params={"status": "failed"}).json()["total"] == 0
    problem(client.get("/v1/jobs", params={"status": "done"}), 422, "invalid_request")


def test_system_endpoints(client):
    info = client.get("/v1/info").json()
    assert info["executor"] == "embedded" and info["slots"] == 1 and info["limits"]["max_images"] > 0
    options = client.get("/v1/options").json()
    names = [o["name"] for o in options["options"]]
    assert names[:2] == ["profile", "views"]
    profile = options["options"][0]
    assert profile["default"] == "fast" and profile["choices"] == ["smoke", "fast", "paper"]
    assert options["stages"][0] == "input" and options["stages"][-1] == "metrics"
    problem(client.get("/v1/nothing"), 404, "not_found")
    problem(client.get("/v1/jobs/unknown"), 404, "job_not_found")
    # a 405 lists every method of the path (its routes are one per method), as RFC 9110 asks
    for path, allow in [("/v1/jobs/unknown", "DELETE, GET"), ("/v1/jobs", "GET, POST")]:
        wrong = client.request("TRACE", path)
        problem(wrong, 405, "method_not_allowed")
        assert wrong.headers["allow"] == allow


def test_retention_removes_old_jobs_and_abandoned_uploads(client, tiny_files):
    from service.app import clean_expired

    app = client.app
    done = submit(client, tiny_files).json()["id"]
    wait_for(client, done)
    abandoned = client.post("/v1/jobs", json={}).json()["id"]
    settings, store = app.state.settings, app.state.store
    assert clean_expired(settings, store) == []
    gone = clean_expired(settings, store, now=time.time() + settings.retention_s + 1)
    assert set(gone) == {done, abandoned}
    assert client.get("/v1/jobs").json()["total"] == 0


def test_a_job_says_why_it_waits(tmp_path, make_client, tiny_files):
    from service.jobs import Jobs
    from service.store import JobStore, Status

    store = JobStore(f"sqlite:///{tmp_path / 'jobs.db'}")
    store.migrate()
    settings = make_settings(tmp_path / "data", slots=1, job_sched_idle=True)
    jobs = Jobs(store, settings, settings.job_files(), None)
    first, second = store.create({}, None), store.create({}, None)
    for job in (first, second):
        store.queue(job.id, {})
    assert jobs.waiting(store.get(second.id)) == "waiting for a slot: 0 of 1 running, 1 queued ahead"
    running = store.claim("w", first.id)
    assert running is not None and jobs.waiting(running, now=running.updated + 1) is None
    text = jobs.waiting(running, now=running.updated + 30)
    assert text is not None and "no stage yet" in text and "SCHED_IDLE" in text
    store.progress(first.id, "training", 0.5)
    moving = store.get(first.id)
    assert jobs.waiting(moving, now=moving.updated + 30) is None
    assert "no progress reported for 90 s" in jobs.waiting(moving, now=moving.updated + 90)
    store.finish(first.id, Status.SUCCEEDED)
    assert jobs.waiting(store.get(first.id)) is None
    # through the API: the field is there, None while a job moves or is done
    client = make_client()
    job = client.post("/v1/jobs", files=multipart(tiny_files)).json()
    assert "waiting" in client.get(f"/v1/jobs/{job['id']}").json()
