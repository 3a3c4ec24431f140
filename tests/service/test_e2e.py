"""End to end: a real ``sparis serve`` process on a free port, the real client, the tiny toy scene."""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import numpy as np
import trimesh

from sparis_client import Client
from sparis_client.cli import main as client_main


def test_real_pipeline_through_the_client(server_factory, tiny_dataset, tiny_scene, tmp_path):
    server = server_factory()
    with Client(server.url) as client:
        job = client.submit(tiny_dataset.root, options={"profile": "smoke"})
        stages = []
        for event, data in job.events():
            if event == "job" and data["stage"] and data["stage"] not in stages:
                stages.append(data["stage"])
        order = ["input", "sampling", "matches", "poses", "priors", "training", "mesh", "metrics"]
        assert "training" in stages and stages[-1] == "metrics"  # events sample every 0.5 s
        assert stages == sorted(stages, key=order.index)
        job.wait()
        mesh_path = job.download_mesh(tmp_path / "mesh.ply")
        metrics = job.metrics()
        bundle = job.download_bundle(tmp_path / "scene.zip")
        cameras, priors = job.viewer("cameras"), job.viewer("priors")
        points, losses = job.viewer("priors/points"), job.viewer("losses")
        first = priors["views"][0]["view"]
        pixels = job.viewer(f"views/{first}/priors")
        image = job.download_view_image(first, tmp_path / "view.jpg")
        error_mesh = job.download_error_mesh(tmp_path / "error.ply")
        result = job.refresh()["result"]
    mesh = trimesh.load(mesh_path, process=False)
    assert len(mesh.faces) > 0
    gt = trimesh.load(Path(tiny_dataset.root) / "gt_mesh.ply", process=False)
    _, dist, _ = trimesh.proximity.closest_point(gt, np.asarray(mesh.vertices))
    # The smoke profile (150 iterations on four 32x32 views) only roughs the room in: "near" is within
    # a tenth of the room's size, and inside the room's box.
    extent = float(np.max(gt.bounds[1] - gt.bounds[0]))
    assert np.median(dist) < 0.1 * extent, np.median(dist)
    assert (mesh.bounds[0] >= gt.bounds[0] - 0.05 * extent).all()
    assert (mesh.bounds[1] <= gt.bounds[1] + 0.05 * extent).all()
    assert {"fscore", "precision", "recall", "accuracy", "completeness"} <= set(metrics)
    assert metrics["mesh"]["faces"] == len(mesh.faces)
    assert bundle.stat().st_size > 0
    # what a viewer reads: the cameras (poses in use), the priors per view and as points, the losses
    assert len(cameras["views"]) == 4 and all(v["selected"] for v in cameras["views"])
    assert np.asarray(cameras["views"][0]["c2w"]).shape == (4, 4)
    assert len(priors["views"]) == 4 and priors["has_gt_depth"]
    assert sum(v["triangulated"] + v["plane"] for v in priors["views"]) == points["total"]
    assert len(points["xyz"]) == 3 * len(points["view"]) == 3 * min(points["total"], 20000)
    assert len(pixels["u"]) == priors["views"][0]["triangulated"] + priors["views"][0]["plane"]
    assert losses["final"] and losses["history"][-1]["iteration"] == 150
    assert image.read_bytes()[:2] == b"\xff\xd8"  # JPEG
    coloured = trimesh.load(error_mesh, process=False)
    assert len(coloured.faces) == len(mesh.faces) and coloured.visual.vertex_colors.shape[0] > 0
    assert result["fscore"] == round(metrics["fscore"], 5) and result["faces"] == len(mesh.faces)
    # the precision/recall curve passes through the F-score's threshold
    curve = metrics["curve"]
    at = curve["threshold_m"].index(metrics["threshold"])
    assert abs(curve["precision"][at] - metrics["precision"]) < 1e-3


def test_kill_9_mid_training_then_restart_completes_the_job(server_factory, tiny_dataset):
    server = server_factory()
    with Client(server.url) as client:
        job = client.submit(tiny_dataset.root, options={"profile": "smoke"})
        files = job.files()
        deadline = time.monotonic() + 180
        while not (job.data["stage"] == "training" and job.data["stage_progress"] >= 0.4):
            assert time.monotonic() < deadline and job.status in ("queued", "running"), job.data
            time.sleep(0.2)
            job.refresh()
    server.kill()  # no shutdown: the job process notices its parent is gone and exits
    server = server_factory()
    with Client(server.url) as client:
        job = client.job(job.id)
        done = job.wait(timeout_s=240)
        assert done["attempts"] == 2 and job.files() == files
        lines = job.logs()
    assert lines.count("stage input started") == 1 and lines.count("stage training started") == 2
    restart = next(i for i, line in enumerate(lines) if line.startswith("server restarted"))
    resumed = [int(m.group(1)) for line in lines[restart:] if (m := re.match(r"training (\d+)/", line))]
    assert resumed and resumed[0] > 50, resumed  # continued from the checkpoint at iteration 50


def test_client_command_line_with_the_fake_runner(server_factory, tiny_dataset, tmp_path, capsys):
    server = server_factory(SPARIS_RUNNER="service.runners:FakeRunner", SPARIS_RUNNER_ARGS='{"delay": 0.01}')
    out = tmp_path / "mesh.obj"
    code = client_main(
        [
            "--url",
            server.url,
            "submit",
            str(tiny_dataset.root),
            "--option",
            "profile=smoke",
            "--option",
            "views=3",
            "--wait",
            "--quiet",
            "--mesh",
            str(out),
        ]
    )
    assert code == 0
    printed = capsys.readouterr().out.splitlines()
    job_id = printed[0]
    assert json.loads("\n".join(printed[1:]))["fscore"] == 0.5
    assert out.read_text().startswith("v ")
    with Client(server.url) as client:
        assert client.job(job_id).data["options"] == {"profile": "smoke", "views": 3}
    code = client_main(["--url", server.url, "submit", str(tiny_dataset.root), "--option", "profil=smoke"])
    err = capsys.readouterr().err
    assert code == 2 and "unknown_option" in err and "options.profil" in err
