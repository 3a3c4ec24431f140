"""The capture model of ``sparis toy --realistic``: each effect by hand, its switch, and the eval folder."""

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from sparis.cli import main
from sparis.data.evaluation import is_eval_folder, read_eval
from sparis.data.importers import load_dataset
from sparis.data.toy.capture import (
    CaptureEffects,
    apply_capture,
    draw_views,
    image_motion,
    motion_kernel,
    perturb_poses,
    vignette,
)
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_tiny


def test_motion_kernel_by_hand():
    k = motion_kernel(4.0, 0.0)
    assert k.shape == (5, 5) and k.sum() == pytest.approx(1.0)
    assert np.count_nonzero(k.sum(1)) == 1  # one row: a horizontal streak
    assert np.allclose(k, k[:, ::-1])  # symmetric about the centre
    vertical = motion_kernel(0.0, 6.0)
    assert np.count_nonzero(vertical.sum(0)) == 1
    assert motion_kernel(0.3, 0.4) is None  # under a pixel: no blur


def test_image_motion_by_hand():
    K = np.array([[500.0, 0, 100], [0, 500, 80], [0, 0, 1]])
    c2w = np.eye(4)
    moved = np.eye(4)
    moved[0, 3] = 0.1  # 10 cm to the right: a point 2 m ahead moves 500 * 0.1 / 2 = 25 px left
    dx, dy = image_motion(K, c2w, moved, depth=2.0)
    assert dx == pytest.approx(-25.0) and dy == pytest.approx(0.0)


def test_vignette_centre_and_corners():
    v = vignette(5, 3, 0.3)
    assert v[1, 2] == pytest.approx(1.0)
    assert v[0, 0] == pytest.approx(0.7) and v[2, 4] == pytest.approx(0.7)


def test_pose_errors_have_the_asked_size_and_stay_rigid():
    c2w = np.tile(np.eye(4), (2000, 1, 1))
    effects = CaptureEffects(pose_translation_m=0.01, pose_rotation_deg=0.5, seed=3)
    noisy = perturb_poses(effects, c2w)
    shift = np.linalg.norm(noisy[:, :3, 3] - c2w[:, :3, 3], axis=1)
    assert np.sqrt((shift**2).mean()) == pytest.approx(0.01, rel=0.05)
    angles = np.degrees(np.linalg.norm(Rotation.from_matrix(noisy[:, :3, :3]).as_rotvec(), axis=1))
    assert np.sqrt((angles**2).mean()) == pytest.approx(0.5, rel=0.05)
    assert np.allclose(np.linalg.det(noisy[:, :3, :3]), 1.0)
    assert np.array_equal(perturb_poses(effects, c2w), noisy)  # seeded
    assert np.array_equal(perturb_poses(CaptureEffects(), c2w), c2w)


def test_each_switch_turns_off_only_its_effect():
    scene = make_tiny(views=4)
    depths = np.full(4, 2.0)
    full = CaptureEffects.realistic(seed=1)
    a = draw_views(full, scene.K, scene.c2w, scene.width, depths)
    b = draw_views(full.without("white-balance"), scene.K, scene.c2w, scene.width, depths)
    # exposure alone: one gain for all three channels, the same draw as with white balance on
    assert all(np.allclose(v.gain, v.gain[0]) for v in b)
    assert not all(np.allclose(v.gain, v.gain[0]) for v in a)
    exposure_only = draw_views(
        CaptureEffects(exposure=full.exposure, seed=1), scene.K, scene.c2w, scene.width, depths
    )
    assert all(np.allclose(x.gain, y.gain) for x, y in zip(b, exposure_only, strict=True))
    off = full.without("exposure", "white-balance", "blur", "vignetting", "noise", "jpeg", "pose-noise")
    assert not off.any
    with pytest.raises(ValueError, match="unknown capture effects"):
        full.without("fog")


def test_apply_capture_gain_and_noise():
    rgb = np.full((8, 8, 3), 100, np.uint8)
    view = draw_views(CaptureEffects(), np.eye(3), np.tile(np.eye(4), (1, 1, 1)), 8, np.ones(1))[0]
    rng = np.random.default_rng(0)
    assert np.array_equal(apply_capture(rgb, view, CaptureEffects(), rng), rgb)
    brighter = type(view)(np.array([1.5, 1.5, 1.5]), None)
    assert apply_capture(rgb, brighter, CaptureEffects(), rng)[0, 0, 0] == 150
    noisy = apply_capture(np.full((64, 64, 3), 128, np.uint8), view, CaptureEffects(noise=0.02), rng)
    sigma = 0.02 * np.sqrt(0.2 + 0.8 * 128 / 255) * 255
    assert noisy.astype(float).std() == pytest.approx(sigma, rel=0.1)


def test_realistic_room_keeps_evaluation_data_out_of_the_inputs(tmp_path):
    scene = make_tiny(views=4)
    effects = CaptureEffects.realistic(seed=2)
    write_toy_dataset(scene, tmp_path, effects)
    ds = load_dataset(tmp_path)
    assert all(f.depth is None and f.normal is None for f in ds.frames)
    assert all(f.image.endswith(".jpg") for f in ds.frames)
    assert is_eval_folder(tmp_path / "eval")
    ev = read_eval(tmp_path / "eval")
    assert np.allclose(ev.c2w, scene.c2w)  # the true poses
    inputs = np.stack([f.c2w for f in ds.frames])
    shift = np.linalg.norm(inputs[:, :3, 3] - scene.c2w[:, :3, 3], axis=1)
    assert 0 < shift.max() < 0.05  # the input poses are a SLAM system's
    depth = ev.depth_maps()
    assert depth is not None and depth[0].shape == (32, 32) and (depth[0] > 0).all()
    assert json.loads((tmp_path / "sparis.json").read_text())["source"]["capture"]["jpeg_quality"] == 85


def test_cli_toy_realistic_switches(tmp_path, capsys):
    out = tmp_path / "room"
    assert main(["toy", str(out), "--tiny", "--realistic", "--no-jpeg", "--no-pose-noise"]) == 0
    assert json.loads(capsys.readouterr().out)["realistic"] is True
    ds = load_dataset(out)
    assert all(f.image.endswith(".png") for f in ds.frames)
    assert np.allclose(np.stack([f.c2w for f in ds.frames]), read_eval(out / "eval").c2w)
    assert main(["toy", str(tmp_path / "x"), "--tiny", "--no-blur"]) == 2
    assert "--realistic" in capsys.readouterr().err


def test_eval_folder_errors_name_the_file_and_field(tmp_path):
    from sparis.data.errors import DatasetError

    (tmp_path / "cameras.json").write_text(json.dumps({"format": "other", "frames": []}))
    assert not is_eval_folder(tmp_path)
    with pytest.raises(DatasetError) as err:
        read_eval(tmp_path)
    assert err.value.field == "format" and "cameras.json" in str(err.value)
    doc = {"format": "sparis-evaluation", "frames": [{"name": "a", "width": 4, "height": 4, "K": [[1]]}]}
    (tmp_path / "cameras.json").write_text(json.dumps(doc))
    with pytest.raises(DatasetError) as err:
        read_eval(tmp_path)
    assert err.value.field == "frames[0].K"
