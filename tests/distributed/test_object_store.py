"""Distributed mode without a shared disk: the API and two workers each have their own DATA_DIR and
meet in an S3-compatible object store (moto, in this process). Uploads reach the workers, checkpoints
reach the worker a job is re-delivered to, and results reach the API, all through the store."""

from __future__ import annotations

import json
import re
import signal
import socket

import fsspec

from sparis_client import Client
from tests.distributed.test_celery import _workers_of, make_cluster, wait_for_training


def test_kill_9_mid_training_resumes_from_the_store_on_a_worker_with_an_empty_disk(
    tmp_path, s3_bucket, tiny_dataset
):
    url, options = s3_bucket
    env = {"SPARIS_STORAGE_URL": url, "SPARIS_STORAGE_OPTIONS": json.dumps(options)}
    env["SPARIS_STORAGE_SYNC_S"] = "0.5"
    with make_cluster("redis", tmp_path, **env) as cluster:
        server = cluster.api()
        first = cluster.worker("w1")
        with Client(server.url) as client:
            job = client.submit(tiny_dataset.root, options={"profile": "smoke"})
            wait_for_training(job, 0.5)
            cluster.worker("w2")
            first.send_signal(signal.SIGKILL)
            done = job.wait(timeout_s=240, check=False)
            lines = job.logs()
            api_output = cluster.data_dir("api") / "jobs" / job.id / "output"
            assert not api_output.exists()  # the API's disk never saw the training...
            mesh = job.download_mesh(tmp_path / "mesh.ply")  # ...and serves the mesh from the store
            used = _workers_of(job)
        host = socket.gethostname()
        assert done["status"] == "succeeded" and done["attempts"] == 2, "\n".join(lines)
        assert used == {f"w1@{host}", f"w2@{host}"}
        lost = next(i for i, line in enumerate(lines) if "lost (no heartbeat" in line)
        resumed = [int(m.group(1)) for line in lines[lost:] if (m := re.match(r"training (\d+)/", line))]
        assert resumed and resumed[0] > 50, resumed  # from the checkpoint at 50, pulled from the store
        assert lines.count("stage input started") == 1
        assert mesh.stat().st_size > 1000 and (api_output / "scene.zarr" / "zarr.json").exists()
        fs = fsspec.filesystem("s3", **options)
        assert fs.exists(f"{url}/jobs/{job.id}/output/scene.zarr/training/checkpoint/zarr.json")
