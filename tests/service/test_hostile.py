"""Hostile uploads that answered 500 or were accepted (issue 19): each must be a 4xx (or 507) problem with
a code, and a refused one-shot submission must leave no job and no file behind."""

from __future__ import annotations

import errno
import io
import json
import socket
import tempfile
import time
from pathlib import Path

import pytest

from service import uploads
from tests.service.bad_inputs import CORPUS
from tests.service.conftest import multipart

PROBLEM = "application/problem+json"


@pytest.fixture(scope="module")
def corpus(tiny_files):
    return {name: (build(tiny_files), status, code) for name, build, status, code in CORPUS}


def _problem(response, status, code):
    assert response.status_code == status, response.text[:500]
    assert response.headers["content-type"].startswith(PROBLEM)
    assert response.json()["code"] == code, response.json()
    assert "Traceback" not in response.text


def _nothing_kept(client, data_dir):
    assert client.get("/v1/jobs").json()["total"] == 0
    jobs = data_dir / "jobs"
    assert not jobs.exists() or not any(jobs.iterdir()), sorted(p.name for p in jobs.rglob("*"))[:10]


@pytest.mark.parametrize("name", [row[0] for row in CORPUS])
def test_hostile_submission_is_refused_and_leaves_nothing(make_client, corpus, tmp_path, name):
    request, status, code = corpus[name]
    client = make_client()
    _problem(client.post("/v1/jobs", **request), status, code)
    _nothing_kept(client, tmp_path / "data")
    assert client.get("/v1/health").json() == {"status": "ok"}


def test_integer_queries_are_bounded(client, tiny_files):
    job = client.post("/v1/jobs", json={"options": {}}).json()["id"]
    for url in ("/v1/jobs?offset=", f"/v1/jobs/{job}/logs?since=", f"/v1/jobs/{job}/events?since="):
        r = client.get(url + str(10**20))
        _problem(r, 422, "invalid_request")
    assert client.get(f"/v1/jobs?offset={2**53}").json()["jobs"] == []


def test_a_full_disk_is_507_and_keeps_nothing(make_client, tiny_files, tmp_path, monkeypatch):
    client = make_client()

    class Full(io.RawIOBase):
        def writable(self):
            return True

        def write(self, b):
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(uploads, "open_part", lambda path: Full())
    _problem(client.post("/v1/jobs", files=multipart(tiny_files)), 507, "insufficient_storage")
    _nothing_kept(client, tmp_path / "data")
    job = client.post("/v1/jobs", json={"options": {}}).json()["id"]
    _problem(client.put(f"/v1/jobs/{job}/files/sparis.json", content=b"{}"), 507, "insufficient_storage")
    assert client.get(f"/v1/jobs/{job}/files").json()["files"] == []


def test_per_file_upload_of_a_file_over_a_folder_is_a_conflict(client):
    job = client.post("/v1/jobs", json={"options": {}}).json()["id"]
    assert client.put(f"/v1/jobs/{job}/files/images/0.png", content=b"x").status_code == 200
    _problem(client.put(f"/v1/jobs/{job}/files/images", content=b"x"), 409, "path_conflict")
    job = client.post("/v1/jobs", json={"options": {}}).json()["id"]
    assert client.put(f"/v1/jobs/{job}/files/images", content=b"x").status_code == 200
    _problem(client.put(f"/v1/jobs/{job}/files/images/0.png", content=b"x"), 409, "path_conflict")


def test_an_unexpected_failure_of_a_submission_leaves_nothing(make_client, tiny_files, tmp_path, monkeypatch):
    client = make_client()

    def boom(*args, **kwargs):
        raise RuntimeError("boom")

    monkeypatch.setattr(uploads, "validate_dataset", boom)
    r = client.post("/v1/jobs", files=multipart(tiny_files))
    assert r.status_code == 500 and r.json()["code"] == "internal_error"
    _nothing_kept(client, tmp_path / "data")


def _one_view(files):
    doc = json.loads(dict(files)["sparis.json"])
    gone = {v for f in doc["frames"][1:] for v in f.values() if isinstance(v, str)}  # their images, maps
    doc["frames"] = doc["frames"][:1]
    rest = [(n, d) for n, d in files if n not in gone and n != "sparis.json"]
    return [("sparis.json", json.dumps(doc).encode()), *rest]


def test_options_the_dataset_cannot_satisfy_are_refused_at_commit(client, tiny_files):
    views = len(json.loads(dict(tiny_files)["sparis.json"])["frames"])
    r = client.post(
        "/v1/jobs", files=multipart(tiny_files), data={"options": json.dumps({"views": views + 1})}
    )
    body = r.json()
    _problem(r, 422, "invalid_option")
    assert body["field"] == "options.views" and str(views) in body["detail"]
    _problem(client.post("/v1/jobs", files=multipart(_one_view(tiny_files))), 422, "too_few_views")
    assert client.get("/v1/jobs").json()["total"] == 0


def test_onnx_model_is_never_a_server_path(make_client, tiny_files, tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    (models / "shared.onnx").write_bytes(b"onnx")
    client = make_client(model_dir=models)

    def sub(files, model):
        options = {"matcher": "onnx", "onnx_model": model, "profile": "smoke"}
        return client.post("/v1/jobs", files=multipart(files), data={"options": json.dumps(options)})

    # an existing and a missing server path get the same answer: nothing about the server leaks
    there, missing = sub(tiny_files, "/etc/passwd"), sub(tiny_files, "/no/such/file.onnx")
    _problem(there, 422, "invalid_option")
    _problem(missing, 422, "invalid_option")
    assert there.json()["detail"] == missing.json()["detail"]
    _problem(sub(tiny_files, "../../../etc/passwd"), 422, "invalid_option")
    _problem(sub(tiny_files, "models/mine.onnx"), 422, "model_not_found")
    assert sub([*tiny_files, ("models/mine.onnx", b"onnx")], "models/mine.onnx").status_code == 201
    assert sub(tiny_files, "shared.onnx").status_code == 201  # the operator's model folder


def test_a_job_never_committed_cannot_be_restarted(client):
    job = client.post("/v1/jobs", json={"options": {}}).json()["id"]
    assert client.post(f"/v1/jobs/{job}/cancel").json()["status"] == "canceled"
    _problem(client.post(f"/v1/jobs/{job}/restart"), 409, "wrong_state")


def _chunks(total: int, piece: bytes = b" " * 65536):
    for _ in range(total // len(piece)):
        yield piece


def test_bodies_are_limited_by_the_bytes_that_arrive(make_client, tiny_files, tmp_path):
    client = make_client(max_upload_bytes=2_000_000, max_json_bytes=100_000)
    json_headers = {"content-type": "application/json"}
    # chunked (no Content-Length): stopped at the limit, not read whole
    _problem(
        client.post("/v1/jobs", content=_chunks(5_000_000), headers=json_headers), 413, "upload_too_large"
    )
    lying = {**json_headers, "content-length": "10"}
    _problem(
        client.post("/v1/jobs", content=b"{" + b" " * 200_000 + b"}", headers=lying), 413, "upload_too_large"
    )

    boundary = "sparisboundary"

    def multipart_stream():
        head = 'Content-Disposition: form-data; name="files"; filename="a.png"\r\n\r\n'
        yield f"--{boundary}\r\n{head}".encode()
        yield from _chunks(5_000_000)
        yield f"\r\n--{boundary}--\r\n".encode()

    r = client.post(
        "/v1/jobs",
        content=multipart_stream(),
        headers={"content-type": f"multipart/form-data; boundary={boundary}"},
    )
    _problem(r, 413, "upload_too_large")
    _nothing_kept(client, tmp_path / "data")
    assert client.post("/v1/jobs", files=multipart(tiny_files)).status_code == 201  # still serving
    # what the multipart parser spools lies in the data folder, not the system's /tmp
    assert Path(tempfile.gettempdir()) == tmp_path / "data" / "spool"


def test_a_refused_body_is_not_read_to_its_end(server_factory):
    # a 413 closes the connection: otherwise the server reads (and drops) the rest of the body to keep
    # the connection, all 300 MiB of it, and every other client waits behind that work
    server = server_factory(SPARIS_MAX_JSON_BYTES="100000")
    with socket.create_connection(("127.0.0.1", server.port), timeout=10) as sock:
        head = b"POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
        sock.sendall(head + b"Transfer-Encoding: chunked\r\n\r\n")
        piece = b"%x\r\n%s\r\n" % (1 << 16, b" " * (1 << 16))
        sock.sendall(piece * 4)  # 256 KiB: past the limit
        reply = sock.recv(4096)
        assert reply.startswith(b"HTTP/1.1 413") and b"connection: close" in reply.lower()
        sock.settimeout(5)
        closed = False
        for _ in range(200):  # 12.5 MiB more at most
            try:
                sock.sendall(piece)
                closed = sock.recv(4096, socket.MSG_DONTWAIT) == b""  # EOF
            except BlockingIOError:  # open, nothing to read
                continue
            except OSError:  # reset by the server
                closed = True
            if closed:
                break
        assert closed


def test_parallel_file_uploads_cannot_overrun_the_budget(server_factory):
    """Against a real server: four slow 3 MB uploads at once, a 5 MB budget."""
    import concurrent.futures

    import httpx

    server = server_factory(SPARIS_MAX_UPLOAD_BYTES="5000000")
    with httpx.Client(base_url=server.url, timeout=60) as http:
        job = http.post("/v1/jobs", json={"options": {}}).json()["id"]

        def put(i):
            def slow():  # every upload is under way before any of them ends
                for _ in range(6):
                    time.sleep(0.15)
                    yield b"x" * 500_000

            return http.put(f"/v1/jobs/{job}/files/part{i}.bin", content=slow()).status_code

        with concurrent.futures.ThreadPoolExecutor(4) as pool:
            codes = sorted(pool.map(put, range(4)))
        files = http.get(f"/v1/jobs/{job}/files").json()["files"]
    assert codes == [200, 413, 413, 413]
    assert len(files) == 1 and files[0]["size"] == 3_000_000
    names = {p.name for p in (server.data / "jobs" / job / "input").iterdir()}
    assert names == {files[0]["name"]}  # the refused ones left no file
