"""Job files on an object store: push and pull mirror ``DATA_DIR/jobs/<id>`` (memory:// and S3 via moto),
and the service moves uploads and results through it."""

from __future__ import annotations

import time
import uuid

import fsspec
import numpy as np
import pytest

from service.storage import JobFiles, StorageError
from sparis.data.bundle import Bundle, read_array, write_array
from sparis.pipeline.stages import NAMES


def _tree(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _job(files: JobFiles, job_id: str = "j1"):
    out = files.local(job_id) / "output"
    (out / "scene.zarr" / "priors").mkdir(parents=True)
    (out / "scene.zarr" / "zarr.json").write_text("root")
    (out / "scene.zarr" / "priors" / "zarr.json").write_text("group")
    (out / "scene.zarr" / "priors" / "c0").write_bytes(b"chunk")
    (out / "mesh.ply").write_bytes(b"ply")
    return out


def test_push_uploads_metadata_last_and_only_what_changed(tmp_path):
    url = f"memory://sparis-{uuid.uuid4().hex}"
    files = JobFiles(tmp_path / "a", url)
    out = _job(files)
    order: list[str] = []
    put = files._fs.put_file
    files._fs.put_file = lambda src, dst, **kw: (order.append(dst.rsplit("/output/", 1)[1]), put(src, dst))
    assert files.push("j1", "output") == 4
    # arrays first; zarr.json deepest first, the root's (which marks stages complete) last
    assert order[-2:] == ["scene.zarr/priors/zarr.json", "scene.zarr/zarr.json"]
    assert set(order[:2]) == {"mesh.ply", "scene.zarr/priors/c0"}
    order.clear()
    time.sleep(0.01)
    (out / "scene.zarr" / "priors" / "c0").write_bytes(b"chunk2")
    (out / "mesh.ply").unlink()
    assert files.push("j1", "output") == 1 and order == ["scene.zarr/priors/c0"]
    other = JobFiles(tmp_path / "b", url)
    assert other.pull("j1", "output")
    assert _tree(other.local("j1") / "output") == _tree(out)  # mesh.ply deleted remotely too
    assert other.parts("j1") == {"output"}


def test_pull_of_a_part_the_store_lacks_drops_the_local_copy(tmp_path):
    files = JobFiles(tmp_path, f"memory://sparis-{uuid.uuid4().hex}")
    out = _job(files)
    assert not files.pull("j1", "output") and not out.exists()
    local = JobFiles(tmp_path / "local")  # no store: nothing moves, the local tree is the truth
    assert local.push("j1", "output") == 0 and not local.remote


def test_results_are_fetched_once_per_finish(tmp_path):
    url = f"memory://sparis-{uuid.uuid4().hex}"
    worker = JobFiles(tmp_path / "w", url)
    out = _job(worker)
    worker.push("j1", "output")
    api = JobFiles(tmp_path / "api", url)
    gets: list[str] = []
    get = api._fs.get_file
    api._fs.get_file = lambda src, dst, **kw: (gets.append(src), get(src, dst))
    api.results("j1", "100.0")
    assert len(gets) == 4
    (api.local("j1") / "bundle.zip").write_bytes(b"zip of this copy")
    api.results("j1", "100.0")  # cached
    assert len(gets) == 4 and (api.local("j1") / "bundle.zip").exists()
    (out / "mesh.ply").write_bytes(b"ply again")  # the job ran again and finished later
    worker.push("j1", "output")
    api.results("j1", "200.0")
    assert len(gets) == 8 and not (api.local("j1") / "bundle.zip").exists()
    assert (api.local("j1") / "output" / "mesh.ply").read_bytes() == b"ply again"


def test_unreachable_store_is_a_storage_error(tmp_path):
    options = {"endpoint_url": "http://127.0.0.1:9", "key": "k", "secret": "s"}
    pytest.importorskip("s3fs")
    files = JobFiles(
        tmp_path, "s3://nowhere/x", {**options, "config_kwargs": {"retries": {"max_attempts": 1}}}
    )
    _job(files)
    with pytest.raises(StorageError, match="object store s3://nowhere/x"):
        files.push("j1", "output")


def test_bundle_round_trip_through_s3(tmp_path, s3_bucket):
    url, options = s3_bucket
    files = JobFiles(tmp_path / "worker", url, options)
    scene = files.local("j2") / "output" / "scene.zarr"
    scene.parent.mkdir(parents=True)
    bundle = Bundle.create(scene, stages=NAMES)
    with bundle.stage("training") as group:
        write_array(group, "checkpoint", np.arange(10, dtype=np.uint8))
    assert files.push("j2", "output") > 0
    # zarr opens the pushed bundle straight from the store
    remote = Bundle.open(f"{url}/jobs/j2/output/scene.zarr", storage_options=options)
    assert remote.is_complete("training")
    assert (read_array(remote.require("training"), "checkpoint") == np.arange(10)).all()
    api = JobFiles(tmp_path / "api", url, options)
    assert api.pull("j2", "output")
    assert _tree(api.local("j2") / "output") == _tree(files.local("j2") / "output")
    api.delete("j2")
    assert not files.parts("j2") and not api.local("j2").exists()
    assert not fsspec.filesystem("s3", **options).exists(f"{url}/jobs/j2")


def test_uploads_and_results_move_through_the_object_store(tmp_path, s3_bucket, tiny_files):
    from fastapi.testclient import TestClient

    from service.app import create_app
    from tests.service.conftest import make_settings, multipart, wait_for

    url, options = s3_bucket
    shared = {"database_url": f"sqlite:///{tmp_path / 'jobs.db'}", "storage_url": url}
    shared.update(storage_options=options, storage_sync_s=0.05)
    with TestClient(create_app(make_settings(tmp_path / "a", **shared))) as a:
        r = a.post("/v1/jobs", files=multipart(tiny_files), data={"options": "{}"})
        assert r.status_code == 201, r.text
        jid = r.json()["id"]
        assert wait_for(a, jid)["status"] == "succeeded"
    store = JobFiles(tmp_path / "probe", url, options)
    assert store.parts(jid) == {"input", "output"}
    # another API process with its own disk serves the results from the store
    b_settings = make_settings(tmp_path / "b", **shared)
    with TestClient(create_app(b_settings)) as b:
        assert b.get("/v1/info").json()["storage"] == "s3"
        assert b.get(f"/v1/jobs/{jid}/mesh").content.startswith(b"ply")
        assert b.get(f"/v1/jobs/{jid}/metrics").json()["fscore"] == 0.5
        assert b.get(f"/v1/jobs/{jid}/bundle").status_code == 200
        # a worker with an empty disk runs a restarted job from the store's input and output
        assert not (tmp_path / "b" / "jobs" / jid / "input").exists()
        assert b.post(f"/v1/jobs/{jid}/restart", json={"from_stage": "mesh"}).status_code == 200
        job = wait_for(b, jid)
        assert job["status"] == "succeeded", job
        logs = [line["line"] for line in b.get(f"/v1/jobs/{jid}/logs").json()["lines"]]
        assert logs.count("stage input started") == 1 and logs.count("stage mesh started") == 2
        assert (tmp_path / "b" / "jobs" / jid / "input").is_dir()
        assert b.delete(f"/v1/jobs/{jid}").status_code == 204
    assert store.parts(jid) == set()


def test_commit_with_the_store_down_is_503_and_keeps_the_upload(tmp_path, tiny_files):
    pytest.importorskip("s3fs")
    from fastapi.testclient import TestClient

    from service.app import create_app
    from tests.service.conftest import make_settings, multipart

    down = {"endpoint_url": "http://127.0.0.1:9", "key": "k", "secret": "s"}
    down["config_kwargs"] = {"retries": {"max_attempts": 1}}
    settings = make_settings(tmp_path / "data", storage_url="s3://nowhere/x", storage_options=down)
    with TestClient(create_app(settings), raise_server_exceptions=False) as client:
        # one-shot: nothing was accepted (no job id came back), so nothing is left behind
        r = client.post("/v1/jobs", files=multipart(tiny_files), data={"options": "{}"})
        assert r.status_code == 503 and r.json()["code"] == "storage_unavailable", r.text
        assert "Traceback" not in r.text and client.get("/v1/jobs").json()["jobs"] == []
        # resumable upload: the files already accepted stay, and the commit can be sent again
        jid = client.post("/v1/jobs", json={"options": {}}).json()["id"]
        for name, data in tiny_files:
            assert client.put(f"/v1/jobs/{jid}/files/{name}", content=data).status_code == 200
        r = client.post(f"/v1/jobs/{jid}/commit")
        assert r.status_code == 503 and r.json()["code"] == "storage_unavailable", r.text
        assert client.get(f"/v1/jobs/{jid}").json()["status"] == "uploading"
        assert len(client.get(f"/v1/jobs/{jid}/files").json()["files"]) == len(tiny_files)
