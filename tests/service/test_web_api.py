"""What the web page needs of the API, in-process with the fake runner: the page and its files, the
feed of job changes, a job's result, the viewer routes' refusals, the store's new queries."""

from __future__ import annotations

import json
import time

from service.auth import hash_token
from service.store import JobStore
from tests.service.conftest import wait_for
from tests.service.test_api import problem, submit


def test_the_page_and_its_files_are_served_with_a_policy_that_keeps_it_on_this_server(client):
    page = client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    policy = page.headers["content-security-policy"]
    assert "default-src 'self'" in policy and "connect-src 'self'" in policy and "script-src 'self'" in policy
    for asset in ("/web/app.js", "/web/api.js", "/web/style.css", "/web/vendor/three.bundle.js"):
        r = client.get(asset)
        assert r.status_code == 200 and r.headers["content-security-policy"] == policy, asset
    assert "MIT" in client.get("/web/vendor/three.LICENSE").text
    # every script the page loads is one of ours: no address of another host anywhere in them
    for script in ("app.js", "api.js", "upload.js", "viewer3d.js", "charts.js", "index.html"):
        text = client.get(f"/web/{script}" if script != "index.html" else "/").text
        assert "http://" not in text and "https://" not in text, script
    assert client.get("/web/nothing.js").status_code == 404
    assert "/" not in client.get("/openapi.json").json()["paths"]  # the page is not part of the API


def test_a_finished_job_keeps_its_result_and_the_feed_announces_changes(client, tiny_files):
    since = time.time()
    jid = submit(client, tiny_files, {"profile": "smoke"}).json()["id"]
    job = wait_for(client, jid)
    assert job["result"] == {"fscore": 0.5, "faces": 1}  # the fake runner's metrics.json
    listed = client.get("/v1/jobs").json()["jobs"][0]
    assert listed["id"] == jid and listed["result"]["fscore"] == 0.5
    events, data = [], []
    with client.stream("GET", "/v1/events", params={"since": since}) as stream:
        assert stream.headers["content-type"].startswith("text/event-stream")
        for line in stream.iter_lines():
            if line.startswith("event:"):
                events.append(line.split(":", 1)[1].strip())
            elif line.startswith("data:"):
                data.append(json.loads(line[5:]))
            if events.count("job") >= 1 and len(data) == len(events):
                break
    assert events[0] == "ready" and data[0]["since"] == since
    assert data[1]["id"] == jid and data[1]["status"] == "succeeded"  # the last change only
    # a restart drops the result until the metrics run again
    client.post(f"/v1/jobs/{jid}/restart", json={"from_stage": "mesh"})
    assert wait_for(client, jid)["result"] == {"fscore": 0.5, "faces": 1}


def test_viewer_routes_say_what_is_missing_and_why(client, tiny_files):
    paths = ("cameras", "priors", "priors/points", "views/0/priors", "views/0/image", "losses")
    empty = client.post("/v1/jobs", json={"options": {}}).json()["id"]  # no stage has run
    for path in paths:
        body = problem(client.get(f"/v1/jobs/{empty}/{path}"), 409, "not_ready")
        assert "once stage" in body["detail"] and "job at uploading" in body["detail"], path
    jid = submit(client, tiny_files).json()["id"]
    wait_for(client, jid)  # the fake runner's stages write no viewer files
    for path in paths:
        body = problem(client.get(f"/v1/jobs/{jid}/{path}"), 404, "result_missing")
        assert "finished without writing" in body["detail"], path
    assert "no GT mesh" in problem(client.get(f"/v1/jobs/{jid}/mesh/error"), 404, "result_missing")["detail"]
    problem(client.get(f"/v1/jobs/{jid}/views/-1/image"), 422, "invalid_request")
    problem(client.get("/v1/jobs/nope/cameras"), 404, "job_not_found")


def test_the_feed_shows_each_token_only_its_own_jobs(make_client, tiny_files):
    client = make_client(token_hashes=[hash_token("alice"), hash_token("bob")])
    alice, bob = ({"Authorization": f"Bearer {t}"} for t in ("alice", "bob"))
    problem(client.get("/v1/events"), 401, "missing_token")
    since = time.time()
    jid = submit(client, tiny_files, headers=alice).json()["id"]
    store: JobStore = client.app.state.store
    owner = store.get(jid).owner
    assert [j.id for j in store.updated_since(since, owner=owner)] == [jid]
    assert store.updated_since(since, owner="someone else") == []
    assert store.updated_since(time.time() + 60) == []
    with client.stream("GET", "/v1/events", params={"since": since}, headers=bob) as stream:
        first = [line for _, line in zip(range(2), stream.iter_lines(), strict=False)]
    assert first[0] == "event: ready"  # and nothing of alice's job came first


def test_a_refusal_names_the_dataset_file_not_the_servers_folder(client, tiny_files):
    broken = [(n, b"not a png" if n == "images/0001.png" else d) for n, d in tiny_files]
    body = problem(submit(client, broken), 422, "unreadable_image")
    assert body["file"] == "images/0001.png"
    data_dir = str(client.app.state.settings.data_dir)
    assert data_dir not in body["detail"] and "/jobs/" not in body["detail"]
