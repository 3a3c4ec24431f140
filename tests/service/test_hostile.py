"""Hostile uploads that answered 500 or were accepted (issue 19): each must be a 4xx (or 507) problem with
a code, and a refused one-shot submission must leave no job and no file behind."""

from __future__ import annotations

import errno
import io
import json
import struct
import tarfile
import tempfile
import time
import zipfile
from pathlib import Path

import pytest

from service import uploads
from tests.service.conftest import multipart

PROBLEM = "application/problem+json"


def _zip(files, prefix="room/", method=zipfile.ZIP_DEFLATED) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=method) as zf:
        for name, data in files:
            zf.writestr(prefix + name, data)
    return buf.getvalue()


def _tgz(files) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tf:
        for name, data in files:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tf.addfile(info, io.BytesIO(data))
    return buf.getvalue()


def _corrupt_member(files) -> bytes:
    """A zip whose last member's deflate stream is garbage (zlib error or bad CRC on read)."""
    data = bytearray(_zip([*files, ("notes.txt", b"n" * 5000 + bytes(range(256)) * 40)]))
    start = data.rfind(b"PK\x03\x04")
    name_len, extra_len = struct.unpack("<HH", data[start + 26 : start + 30])
    body = start + 30 + name_len + extra_len
    data[body + 2 : body + 40] = b"\xff" * 38
    return bytes(data)


def _lying_sizes(files) -> bytes:
    """A zip whose member declares 1,000 bytes but holds 10 MB (sizes patched in both headers)."""
    data = bytearray(_zip([*files, ("pad.bin", b"\0" * 10_000_000)]))
    local = data.rfind(b"PK\x03\x04")
    data[local + 22 : local + 26] = struct.pack("<I", 1000)
    central = data.rfind(b"PK\x01\x02")
    data[central + 24 : central + 28] = struct.pack("<I", 1000)
    return bytes(data)


def _archive(name, data):
    return {"files": [("archive", (name, data, "application/octet-stream"))]}


def _files(files):
    return {"files": multipart(files)}


CASES = [
    "zip member corrupt",
    "zip sizes lie (CRC)",
    "tar.gz truncated",
    "tar.gz cut in half",
    "component of 250 chars",
    "component of 200 x é",
    "archive component too long",
    "file and folder (files)",
    "file and folder (archive)",
    "zip bomb",
    "deep JSON options",
    "deep JSON body",
]


def cases(tiny):
    """id -> (request keyword arguments, status, code) of every hostile one-shot submission."""
    deep = "[" * 100_000 + "]" * 100_000
    rows = [
        ("zip member corrupt", _archive("room.zip", _corrupt_member(tiny)), 400, "invalid_archive"),
        ("zip sizes lie (CRC)", _archive("room.zip", _lying_sizes(tiny)), 400, "invalid_archive"),
        ("tar.gz truncated", _archive("room.tar.gz", _tgz(tiny)[:-200]), 400, "invalid_archive"),
        (
            "tar.gz cut in half",
            _archive("room.tgz", _tgz(tiny)[: len(_tgz(tiny)) // 2]),
            400,
            "invalid_archive",
        ),
        (
            "component of 250 chars",
            _files([*tiny, ("images/" + "a" * 250 + ".png", b"x")]),
            400,
            "invalid_path",
        ),
        ("component of 200 x é", _files([*tiny, ("images/" + "é" * 200, b"x")]), 400, "invalid_path"),
        (
            "archive component too long",
            _archive("r.zip", _zip([*tiny, ("b" * 240, b"x")])),
            400,
            "invalid_path",
        ),
        ("file and folder (files)", _files([*tiny, ("images", b"x")]), 400, "path_conflict"),
        (
            "file and folder (archive)",
            _archive("r.zip", _zip([*tiny, ("images", b"x")])),
            400,
            "path_conflict",
        ),
        ("zip bomb", _archive("r.zip", _zip([*tiny, ("pad.bin", b"\0" * 20_000_000)])), 413, "archive_bomb"),
        ("deep JSON options", {**_files(tiny), "data": {"options": deep}}, 422, "invalid_options"),
        (
            "deep JSON body",
            {"content": deep.encode(), "headers": {"content-type": "application/json"}},
            422,
            "invalid_request",
        ),
    ]
    return {name: rest for name, *rest in rows}


@pytest.fixture(scope="module")
def corpus(tiny_files):
    return cases(tiny_files)


def _problem(response, status, code):
    assert response.status_code == status, response.text[:500]
    assert response.headers["content-type"].startswith(PROBLEM)
    assert response.json()["code"] == code, response.json()
    assert "Traceback" not in response.text


def _nothing_kept(client, data_dir):
    assert client.get("/v1/jobs").json()["total"] == 0
    jobs = data_dir / "jobs"
    assert not jobs.exists() or not any(jobs.iterdir()), sorted(p.name for p in jobs.rglob("*"))[:10]


@pytest.mark.parametrize("name", CASES)
def test_hostile_submission_is_refused_and_leaves_nothing(make_client, corpus, tmp_path, name):
    assert set(corpus) == set(CASES)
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
