"""What a viewer reads of a run (sparis.pipeline.viewer): hand-worked values, then the files of a real
smoke run on the tiny scene."""

from __future__ import annotations

import json

import numpy as np
import pytest

from sparis.metrics.mesh import CURVE_M, SurfacePoints, point_metrics, pr_curve
from sparis.pipeline import viewer
from sparis.pipeline.stages import NAMES


def test_error_colours_follow_the_ramp():
    colours = viewer.error_colours(np.array([0.0, 0.025, 0.05, 0.2, 0.0125, np.nan]))
    green, yellow, red = (np.array(c) for c in viewer.ERROR_RAMP)
    assert (colours[0] == green).all() and (colours[1] == yellow).all()
    assert (colours[2] == red).all() and (colours[3] == red).all()  # past the scale: red
    assert (colours[4] == np.round((green + yellow) / 2)).all()  # a quarter: halfway to yellow
    assert (colours[5] == 160).all()  # no value: grey


def test_lift_puts_pixels_at_their_z_depth():
    K = np.array([[100.0, 0, 50], [0, 100, 40], [0, 0, 1]])
    c2w = np.eye(4)
    c2w[:3, 3] = [1, 2, 3]
    # the principal point at z 2 is 2 m straight ahead; 100 px right at z 2 is 2 m to the right
    out = viewer.lift(K, c2w, np.array([[50.0, 40.0], [150.0, 40.0]]), np.array([2.0, 2.0]))
    assert np.allclose(out, [[1, 2, 5], [3, 2, 5]])
    turned = np.eye(4)
    turned[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]  # the camera looks along world +x
    assert np.allclose(viewer.lift(K, turned, np.array([[50.0, 40.0]]), np.array([3.0])), [[3, 0, 0]])


def test_the_curve_counts_distances_below_each_threshold_and_meets_the_metric():
    d_pred = np.array([0.001, 0.004, 0.012, 0.3])
    d_gt = np.array([0.006, 0.02])
    curve = pr_curve(d_pred, d_gt)
    assert curve["threshold_m"] == list(CURVE_M) and CURVE_M[0] == 0.005 and CURVE_M[-1] == 0.2
    assert curve["precision"][:3] == [0.5, 0.5, 0.75]  # < 0.5 cm: 2 of 4; < 1.5 cm: 3 of 4
    assert curve["recall"][:4] == [0.0, 0.5, 0.5, 0.5] and curve["recall"][4] == 1.0
    rng = np.random.default_rng(0)
    a = SurfacePoints(rng.uniform(0, 1, (300, 3)), np.tile([0, 0, 1.0], (300, 1)))
    b = SurfacePoints(a.points + rng.normal(0, 0.03, (300, 3)), a.normals)
    m = point_metrics(a, b, threshold=0.05)
    at = m["curve"]["threshold_m"].index(0.05)
    assert m["curve"]["precision"][at] == round(m["precision"], 4)
    assert m["curve"]["recall"][at] == round(m["recall"], 4)


def test_a_redone_stage_forgets_its_files_and_later_ones(tmp_path):
    out = tmp_path / "viewer"
    out.mkdir()
    names = ["cameras.json", "priors.json", "points.json", "view-0.json", "view-0.jpg"]
    names += ["losses.json", "losses.jsonl", "mesh_error.ply"]
    for name in names:
        (out / name).write_text("x")
    viewer.forget_from(tmp_path, "training", NAMES, resumed=True)  # a resumed training keeps its log
    assert sorted(p.name for p in out.iterdir()) == sorted([*names[:5], "losses.jsonl"])
    viewer.forget_from(tmp_path, "priors", NAMES)
    assert sorted(p.name for p in out.iterdir()) == ["cameras.json"]  # the input's cameras stay


def test_the_loss_log_writes_about_once_a_second_and_the_last_step(tmp_path):
    log = viewer.LossLog(tmp_path, every_s=1.0)
    for i in range(1, 11):
        log(i, 10, {"total": 1.0 / i}, now=i * 0.25)  # 4 steps a second
    log(11, 11, {}, now=9.0)  # nothing to log
    lines = [json.loads(x) for x in (tmp_path / "viewer" / "losses.jsonl").read_text().splitlines()]
    assert [x["iteration"] for x in lines] == [1, 5, 9, 10]
    assert lines[-1]["total"] == pytest.approx(0.1)
