"""The reconstruction benchmark's tiny mode runs end to end and prints its document (the CI sanity check)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

from benchmarks.reconstruct import _seeded, _spread, main
from benchmarks.scenes import ROOM_PARTS, room_parts
from sparis.pipeline.stages import NAMES


def test_reconstruct_benchmark_tiny_mode(capsys):
    assert main(["--tiny"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["mode"] == "tiny" and doc["machine"]["cpus"] >= 1
    (row,) = doc["scenes"]
    assert "error" not in row, row
    assert 0 <= row["fscore"] <= 1 and row["peak_rss_mb"] > 0
    assert set(row["seconds"]) == set(NAMES)  # every stage of the registry
    assert "fscore" in row["baseline_tsdf"] and doc["medians"]["fscore"] == row["fscore"]
    # COLMAP runs (or says why not); 32 x 32 images give SIFT too little to triangulate, so F is 0
    assert "fscore" in row["baseline_colmap"] or "bench" in row["baseline_colmap"]["error"]
    assert row["range_m"][1] > 2.0 and row["kind"] == "tiny" and doc["by_kind"]["tiny"]
    # the tiny room is a toy room: its metrics are split by part too (its ball and box are objects)
    assert {"walls", "objects"} <= set(row["by_part"]) <= set(ROOM_PARTS)
    # the poses' errors against the true ones: exact here; no trained ones with camera_opt off
    assert row["poses"]["rot_err_deg_input"] == 0 and row["poses"]["pos_err_cm_input"] == 0
    assert row["poses"]["rot_err_deg_used"] < 1 and "rot_err_deg_trained" not in row["poses"]


@pytest.mark.parametrize(
    ("config", "says"),
    [
        ('{"loss.no_such_term": 1}', "config.loss.no_such_term"),
        ("{not json", "not JSON"),
        ("5", "JSON object"),
    ],
)
def test_reconstruct_benchmark_config_is_checked_before_any_row(capsys, config, says):
    with pytest.raises(SystemExit):
        main(["--tiny", "--config", config])
    assert says in capsys.readouterr().err


def test_room_parts_by_the_room_box():
    box = np.array([[0.0, 0, 0], [4.0, 3, 2.5]])
    points = np.array([[2, 1, 0.01], [2, 1, 2.49], [0.02, 1, 1], [2, 2.99, 1], [2, 1, 1], [0, 0, 0]])
    # floor, ceiling, wall x = 0, wall y = 3, an object in the middle; a corner counts as the floor
    assert room_parts(points, box).tolist() == [0, 1, 2, 2, 3, 0]


def test_training_seeds_repeat_every_row_and_give_its_spread(capsys):
    jobs = [{"kind": "cabinet", "row": "all", "options": {"profile": "fast", "config": {"loss.depth": 0.02}}}]
    runs = _seeded(jobs, 3)
    assert [r["options"]["config"] for r in runs] == [{"loss.depth": 0.02, "train.seed": s} for s in range(3)]
    assert _seeded(jobs, 1) == jobs
    rows = [
        {"scene": "cab", "row": "all", "train_seed": 1, "fscore": 0.37},
        {"scene": "cab", "row": "all", "train_seed": 0, "fscore": 0.45},
        {"scene": "cab", "row": "all", "train_seed": 2, "fscore": 0.40},
        {"scene": "room", "row": "all", "train_seed": 0, "fscore": 0.9},  # one seed: no spread
        {"scene": "cab", "row": "all", "train_seed": 3, "error": "exit code 1"},
    ]
    (spread,) = _spread(rows)
    assert spread == {
        "scene": "cab", "row": "all", "train_seeds": [0, 1, 2], "fscores": [0.45, 0.37, 0.40],
        "median": 0.40, "min": 0.37, "max": 0.45,
    }  # fmt: skip
    with pytest.raises(SystemExit):
        main(["--tiny", "--train-seeds", "2", "--config", '{"train.seed": 4}'])
    assert "set by --train-seeds" in capsys.readouterr().err


def test_priors_surface_accuracy_by_hand():
    from benchmarks.priors import surface_accuracy

    # the floor z = 0 of a 10 m square; points 1, 3, 4, 6 and 10 cm above it, and one 1 m below
    floor = trimesh.Trimesh([[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0]], [[0, 1, 2], [0, 2, 3]])
    heights = np.array([0.01, 0.03, 0.04, 0.06, 0.10, -1.0])
    points = np.c_[np.full((6, 2), 5.0), heights]
    out = surface_accuracy(points, floor)
    assert out["count"] == 6 and out["median_m"] == 0.05 and out["within_5cm"] == 0.5
    assert surface_accuracy(points, floor, samples=3)["count"] == 3  # a seeded draw of three
    assert surface_accuracy(np.zeros((0, 3)), floor)["median_m"] is None


def test_priors_of_all_kinds_per_view_and_their_targets():
    from types import SimpleNamespace

    from benchmarks.priors import all_kinds_met, depth_priors_per_view

    def kind(**counts):
        return {v: SimpleNamespace(depth=np.zeros(n)) for v, n in counts.items()}

    # view 1 faces plain paint: 12 keypoint priors, but 300 plane and 250 stereo depths
    stored = SimpleNamespace(
        triangulated={0: kind(a=900)["a"], 1: kind(a=12)["a"]},
        plane={1: kind(a=300)["a"]},
        stereo={0: kind(a=40)["a"], 1: kind(a=250)["a"]},
    )
    every = depth_priors_per_view(stored)
    assert every == {0: 940, 1: 562}
    good = {"count": 10, "median_m": 0.012, "within_5cm": 0.9}
    empty = {"count": 0, "median_m": None, "within_5cm": None}  # a kind with no points is not judged
    assert all_kinds_met({"triangulated": good, "plane": good, "stereo": empty}, every)
    assert not all_kinds_met({"triangulated": {**good, "within_5cm": 0.84}, "plane": good}, every)
    assert not all_kinds_met({"triangulated": good}, {**every, 2: 499})
    assert not all_kinds_met({"stereo": empty}, every) and not all_kinds_met({"plane": good}, {})


def test_cabinet_window_keeps_its_frames_in_capture_order(tmp_path):
    from benchmarks.reconstruct import WINDOWS
    from benchmarks.scenes import cabinet_scene

    first, stop = WINDOWS[1]
    scene = cabinet_scene(tmp_path, views=19, window=(first, stop))
    assert len(scene.names) == stop - first and scene.views == 19
    assert scene.name == f"tum-fr3-cabinet frames {first}-{stop - 1}, 19 views"
    everything = cabinet_scene(tmp_path / "all", views=19)
    assert scene.names == everything.names[first:stop]
    np.testing.assert_array_equal(scene.c2w, everything.c2w[first:stop])


def test_cabinet_slam_poses_move_the_inputs_and_keep_the_true_poses_for_evaluation(tmp_path):
    from benchmarks.reconstruct import WINDOWS
    from benchmarks.scenes import cabinet_scene
    from sparis.data.importers import load_dataset

    window = WINDOWS[0]
    clean = cabinet_scene(tmp_path / "clean", views=19, window=window)
    slam = cabinet_scene(tmp_path / "slam", views=19, window=window, slam_seed=3)
    assert slam.name == "tum-fr3-cabinet frames 0-28, 19 views, SLAM poses (seed 3)"
    np.testing.assert_allclose(slam.c2w, clean.c2w, atol=1e-12)  # the evaluation's poses: the true ones
    given = np.stack([f.c2w for f in load_dataset(slam.dataset).frames])  # what the method reads
    moved = np.linalg.norm(given[:, :3, 3] - clean.c2w[:, :3, 3], axis=1)
    rel = np.einsum("vji,vjk->vik", given[:, :3, :3], clean.c2w[:, :3, :3])
    turned = np.degrees(np.arccos(np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1, 1)))
    # RMS 1 cm and 0.5 degree over 29 frames: each frame moved, the RMS near its target
    assert moved.min() > 0 and 0.006 < np.sqrt(np.mean(moved**2)) < 0.014
    assert turned.min() > 0 and 0.3 < np.sqrt(np.mean(turned**2)) < 0.7
    again = cabinet_scene(tmp_path / "again", views=19, window=window, slam_seed=3)
    np.testing.assert_array_equal(np.stack([f.c2w for f in load_dataset(again.dataset).frames]), given)


def test_cabinet_at_another_width_scales_its_images_and_intrinsics(tmp_path):
    from PIL import Image

    from benchmarks.reconstruct import WINDOWS, _at_width, main
    from benchmarks.scenes import cabinet_scene
    from sparis.data.importers import load_dataset

    window = WINDOWS[0]
    full = cabinet_scene(tmp_path / "full", views=19, window=window)
    half = cabinet_scene(tmp_path / "half", views=19, window=window, slam_seed=3, width=320)
    assert (half.width, half.height) == (320, 240) and half.names == full.names
    # fx 535.4 / 2; the file's cx 320.1 counts from the first pixel's corner: ours 320.1 / 2 - 0.5
    np.testing.assert_allclose(full.K[0, :2, 2], [319.6, 247.1])
    np.testing.assert_allclose(half.K[0], [[267.7, 0, 159.55], [0, 269.6, 123.3], [0, 0, 1]])
    np.testing.assert_array_equal(half.c2w, full.c2w)  # the evaluation's true poses
    frames = load_dataset(half.dataset).frames
    with Image.open(half.dataset / frames[0].image) as im:
        assert im.size == (320, 240)
    # the SLAM poses come with the scaled images, as at full size
    slam = cabinet_scene(tmp_path / "slam", views=19, window=window, slam_seed=3)
    np.testing.assert_array_equal(
        np.stack([f.c2w for f in frames]), np.stack([f.c2w for f in load_dataset(slam.dataset).frames])
    )
    jobs = _at_width([{"kind": "cabinet", "row": "frames-0-28"}, {"kind": "realistic", "row": "all"}], 540)
    assert jobs == [{"kind": "cabinet", "row": "frames-0-28-w540", "cabinet_width": 540}]
    with pytest.raises(SystemExit):
        main(["--windows", "--cabinet-width", "700"])


def _down_camera(x: float, y: float, height: float) -> np.ndarray:
    """A camera at ``(x, y, height)`` looking straight down (OpenCV axes: z forward is world -z)."""
    c2w = np.eye(4)
    c2w[:3, :3] = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]]).T  # columns: x, y, z axes
    c2w[:3, 3] = [x, y, height]
    return c2w


def test_floor_measure_by_hand():
    from benchmarks.floor import floor_report, gt_floor, robust_plane, seen_by
    from sparis.priors.floor_surface import fit_floor_surface

    # the GT floor z = 0, a 4 x 4 m square; a found floor tilted 1 degree about the x axis
    corners = np.array([[-2.0, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]])
    square = trimesh.Trimesh(corners, [[0, 1, 2], [0, 2, 3]], process=False)
    tilt = np.deg2rad(1.0)
    found = np.array([0.0, -np.sin(tilt), np.cos(tilt), 0.0])
    # a 1 m high wall standing across the floor: its faces in the 15 cm band are vertical, no floor
    with_wall = trimesh.util.concatenate([square, trimesh.creation.box(extents=[4, 0.01, 1])])
    points = gt_floor(with_wall, found, samples=40_000)
    assert len(points) > 10_000 and np.abs(points[:, 2]).max() < 1e-9
    K = np.array([[[100.0, 0, 100], [0, 100, 100], [0, 0, 1]]])
    dist = seen_by(points, K, _down_camera(0, 0, 3.0)[None], (200, 200), far=10.0)
    # 3 m down sees |x|, |y| < 3: the whole square, each point sqrt(9 + x^2 + y^2) away
    np.testing.assert_allclose(dist, np.sqrt(9 + (points[:, :2] ** 2).sum(1)), rtol=1e-9)
    assert np.isinf(seen_by(points, K, _down_camera(0, 0, 3.0)[None], (200, 200), far=2.0)).all()
    report = floor_report(found, points, dist)
    assert report["angle_deg"] == pytest.approx(1.0, abs=1e-3)
    # the GT floor lies |y| sin(1 deg) off the found one; |y| is uniform on [0, 2]: median 1 m -> 1.75 cm
    assert report["median_abs_m"] == pytest.approx(np.sin(tilt), abs=1e-3)
    assert report["within_2cm"] == pytest.approx(0.02 / np.sin(tilt) / 2, abs=0.02)
    assert report["within_5cm"] == 1.0 and report["gt_plane_median_abs_m"] < 1e-4
    # the profile: every point 3.0-3.5 m from the camera (sqrt(9 + 8) = 4.12 m at the corners)
    assert set(report["height_by_camera_distance_m"]) == {"3-3.5", "3.5-4", "4-100"}
    assert "surface_within_5cm" not in report
    # a height field over the tilted floor, fitted to the GT floor, takes the tilt out
    surface = fit_floor_surface(points, found, band_m=0.12, scale_m=0.02, above_m=0.01)
    assert surface is not None
    with_surface = floor_report(found, points, dist, surface)
    assert with_surface["surface_median_abs_m"] < 1e-3 and with_surface["surface_within_2cm"] == 1.0
    assert with_surface["within_2cm"] == report["within_2cm"]  # the plane's own figures stay
    # robust_plane ignores a few points 30 cm up (a box on the floor)
    clutter = np.concatenate([points, points[:100] + np.array([0, 0, 0.3])])
    plane = robust_plane(clutter)
    np.testing.assert_allclose(np.abs(plane[:3]), [0, 0, 1], atol=1e-3)
    assert abs(plane[3]) < 1e-3


def test_true_depth_over_prior_depth_by_depth_by_hand():
    from benchmarks.floor import ratio_by_depth

    prior = np.array([1.2] * 20 + [3.2] * 20 + [3.3])
    truth = np.concatenate([np.full(20, 1.2), np.full(10, 3.2 * 1.02), np.full(10, 3.2 * 1.03), [0.0]])
    out = ratio_by_depth(prior, truth)
    # the sensor hole (0) is left out; 3.0-3.5 m: ten at 1.02 and ten at 1.03, median 1.025
    assert out == {"1-1.5": {"points": 20, "median": 1.0}, "3-3.5": {"points": 20, "median": 1.025}}
    assert ratio_by_depth(prior[:5], truth[:5]) == {}  # under 20 a bin is not reported


def test_depth_at_size_reads_the_nearest_pixel_centre():
    from benchmarks.scenes import depth_at_size

    depth = np.arange(24, dtype=float).reshape(4, 6)
    np.testing.assert_array_equal(depth_at_size(depth, 6, 4), depth)
    # 6 -> 3 across: centres 0.5, 1.5, 2.5 read source columns 1, 3, 5; 4 -> 2 down: rows 1, 3
    np.testing.assert_array_equal(depth_at_size(depth, 3, 2), [[7.0, 9.0, 11.0], [19.0, 21.0, 23.0]])
    # 4 -> 3 across (as 640 -> 480): centres 0.5, 1.5, 2.5 at 0.667, 2.0, 3.333 read columns 0, 2, 3
    np.testing.assert_array_equal(depth_at_size(depth[:1, :4], 3, 1), [[0.0, 2.0, 3.0]])


def _floor_depths(k_per_m: float) -> tuple[list[np.ndarray], np.ndarray, np.ndarray]:
    """Three cameras 1.2 m over the floor z = 0, pitched 30 degrees down and 1 m apart along +y (so one
    floor spot is read at z-depths about 0.9 m apart), their depth maps read ``z (1 + k z)``."""
    K = np.array([[150.0, 0, 80], [0, 150, 60], [0, 0, 1]])
    s, c = np.sin(np.deg2rad(30)), np.cos(np.deg2rad(30))
    R = np.stack([[1.0, 0, 0], [0, -s, -c], [0, c, -s]], 1)  # columns: camera x, y (down), z (forward)
    v, u = np.mgrid[0:120, 0:160]
    rays = np.linalg.solve(K, np.stack([u.ravel(), v.ravel(), np.ones(u.size)]))
    dz = (R @ rays)[2]
    z = np.where(dz < 0, 1.2 / np.maximum(-dz, 1e-9), 0.0)  # camera z 1: t is the z-depth
    z = np.where(z < 6.0, z * (1 + k_per_m * z), 0.0).reshape(120, 160)
    c2w = np.stack([np.eye(4)] * 3)
    for i in range(3):
        c2w[i, :3, :3], c2w[i, :3, 3] = R, [0.0, -1.0 * i, 1.2]
    return [z] * 3, np.stack([K] * 3), c2w


def test_sensor_depth_bias_by_hand():
    from benchmarks.floor import sensor_depth_bias

    floor = np.array([0, 0, 1.0, 0])
    exact = sensor_depth_bias(*_floor_depths(0.0), floor, stride=1)
    assert exact["cells"] > 100 and abs(exact["k_per_m"]) < 1e-4
    assert all(abs(b["median_m"]) < 1e-3 for b in exact["height_by_depth_m"].values())
    # read z (1 + 0.01 z) from 1.2 m up, a floor point lies 1.2 * 0.01 * z under the floor: read at
    # 3.25 m (the 3-3.5 m bin's middle) it is at z = (sqrt(1 + 0.04 * 3.25) - 1) / 0.02 = 3.151 m, 3.78 cm
    # under; k is first order (the reading's depth stands for the true one): 3-5 % low at 3-5 m
    biased = sensor_depth_bias(*_floor_depths(0.01), floor, stride=1)
    assert 0.009 < biased["k_per_m"] < 0.0101
    assert biased["height_by_depth_m"]["3-3.5"]["median_m"] == pytest.approx(-0.0378, abs=2e-3)
    assert sensor_depth_bias([np.zeros((120, 160))] * 3, *_floor_depths(0.0)[1:], floor)["cells"] == 0
