"""Every importer reads a dataset the test writes in that format from the tiny toy scene, and gives back
the same cameras: the same 3D point projects to the same pixel whichever format it came in."""

import json
import shutil

import cv2
import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from sparis.data.dataset import Dataset
from sparis.data.errors import DatasetError
from sparis.data.formats import colmap
from sparis.data.formats.monosdf import write_monosdf
from sparis.data.formats.nerfstudio import write_transforms
from sparis.data.formats.sdfstudio import write_sdfstudio
from sparis.data.importers import detect_format, load_dataset
from sparis.geometry.camera import project

POINTS = torch.tensor([[1.2, 1.9, 0.6], [1.7, 1.8, 0.35], [0.8, 2.3, 1.4]], dtype=torch.float64)


def projections(dataset: Dataset) -> np.ndarray:
    K = torch.from_numpy(np.stack([f.K for f in dataset.frames]))
    c2w = torch.from_numpy(np.stack([f.c2w for f in dataset.frames]))
    uv, _ = project(K, c2w, POINTS.expand(len(c2w), -1, -1))
    return uv.numpy()


def assert_same_cameras(a: Dataset, b: Dataset, tol: float = 1e-9) -> None:
    assert len(a.frames) == len(b.frames)
    for fa, fb in zip(a.frames, b.frames, strict=True):
        assert np.allclose(fa.K, fb.K, atol=tol), (fa.K, fb.K)
        assert np.allclose(fa.c2w, fb.c2w, atol=tol)
        assert (fa.width, fa.height) == (fb.width, fb.height)
    assert np.allclose(projections(a), projections(b), atol=1e-6)


def copy_images(src: Dataset, dst, folder="images", suffix=".png", names=None):
    (dst / folder).mkdir(parents=True, exist_ok=True)
    for k, f in enumerate(src.frames):
        name = names[k] if names else f.name
        img = cv2.imread(str(src.root / f.image))
        cv2.imwrite(str(dst / folder / f"{name}{suffix}"), img)


def test_native(tiny_dataset):
    assert detect_format(tiny_dataset.root) == "native"
    assert_same_cameras(tiny_dataset, load_dataset(tiny_dataset.root))


def nerfstudio_copy(tiny_dataset, dst):
    shutil.copytree(tiny_dataset.root, dst, dirs_exist_ok=True)
    (dst / "sparis.json").unlink()


def test_nerfstudio(tiny_dataset, tmp_path):
    nerfstudio_copy(tiny_dataset, tmp_path)
    assert detect_format(tmp_path) == "nerfstudio"
    ds = load_dataset(tmp_path)
    assert_same_cameras(tiny_dataset, ds)
    assert "camera axes OpenGL -> OpenCV" in ds.source["conversions"]


def test_nerfstudio_applied_transform_is_undone(tiny_dataset, tmp_path):
    nerfstudio_copy(tiny_dataset, tmp_path)
    doc = json.loads((tiny_dataset.root / "transforms.json").read_text())
    applied = np.eye(4)
    applied[:3, :3] = Rotation.from_euler("xyz", [10, -20, 35], degrees=True).as_matrix()
    applied[:3, 3] = [0.3, -1.0, 2.0]
    for frame in doc["frames"]:
        frame["transform_matrix"] = (applied @ np.asarray(frame["transform_matrix"])).tolist()
        frame["file_path"] = "./" + frame["file_path"]
    doc["applied_transform"] = applied[:3].tolist()
    (tmp_path / "transforms.json").write_text(json.dumps(doc))
    assert_same_cameras(tiny_dataset, load_dataset(tmp_path))


@pytest.mark.parametrize("binary", [False, True])
def test_colmap_text_and_binary_pick_the_largest_model(tiny_dataset, tmp_path, binary):
    copy_images(tiny_dataset, tmp_path)
    colmap.write_colmap(tiny_dataset, tmp_path / "sparse" / "0", binary=binary)
    partial = Dataset(tiny_dataset.root, tiny_dataset.frames[:2])
    colmap.write_colmap(partial, tmp_path / "sparse" / "1", binary=binary)
    assert detect_format(tmp_path) == "colmap"
    ds = load_dataset(tmp_path)
    assert ds.source["model"] == "sparse/0"
    assert ds.source["models_found"] == {"sparse/0": 4, "sparse/1": 2}
    assert_same_cameras(tiny_dataset, ds, tol=1e-9)
    assert len(load_dataset(tmp_path, model=1).frames) == 2


def test_colmap_refuses_fisheye(tiny_dataset, tmp_path):
    copy_images(tiny_dataset, tmp_path)
    colmap.write_colmap(tiny_dataset, tmp_path / "sparse" / "0")
    text = (tmp_path / "sparse/0/cameras.txt").read_text().replace("PINHOLE", "OPENCV_FISHEYE")
    text = "\n".join(line + (" 0 0 0 0" if "FISHEYE" in line else "") for line in text.splitlines())
    (tmp_path / "sparse/0/cameras.txt").write_text(text)
    with pytest.raises(DatasetError) as err:
        load_dataset(tmp_path)
    assert err.value.code == "unsupported_camera_model" and "OPENCV_FISHEYE" in str(err.value)


def test_scannet_numeric_order_and_skipped_poses(tiny_dataset, tmp_path):
    names = ["0", "2", "10", "11"]  # numeric order differs from lexicographic ("10" < "2")
    copy_images(tiny_dataset, tmp_path, folder="color", suffix=".jpg", names=names)
    (tmp_path / "pose").mkdir()
    (tmp_path / "intrinsic").mkdir()
    K4 = np.eye(4)
    K4[:3, :3] = tiny_dataset.frames[0].K
    np.savetxt(tmp_path / "intrinsic" / "intrinsic_color.txt", K4)
    for name, f in zip(names, tiny_dataset.frames, strict=True):
        np.savetxt(tmp_path / "pose" / f"{name}.txt", f.c2w)
    cv2.imwrite(str(tmp_path / "color" / "12.jpg"), cv2.imread(str(tmp_path / "color" / "0.jpg")))
    np.savetxt(tmp_path / "pose" / "12.txt", np.full((4, 4), -np.inf))
    assert detect_format(tmp_path) == "scannet"
    ds = load_dataset(tmp_path)
    assert [f.name for f in ds.frames] == names
    assert ds.source["skipped"] == ["12"]
    assert np.allclose(projections(ds), projections(tiny_dataset))


def test_replica_with_given_intrinsics(tiny_dataset, tmp_path):
    names = [f"frame{k:06d}" for k in range(4)]
    copy_images(tiny_dataset, tmp_path, folder="results", suffix=".jpg", names=names)
    np.savetxt(tmp_path / "traj.txt", np.stack([f.c2w.reshape(-1) for f in tiny_dataset.frames]))
    for k, f in enumerate(tiny_dataset.frames):
        depth = np.load(tiny_dataset.root / f.depth)
        cv2.imwrite(
            str(tmp_path / "results" / f"depth{k:06d}.png"), np.round(depth * 6553.5).astype(np.uint16)
        )
    K = tiny_dataset.frames[0].K
    camera = (32, 32, K[0, 0], K[1, 1], K[0, 2], K[1, 2])
    assert detect_format(tmp_path) == "replica"
    ds = load_dataset(tmp_path, camera=camera)
    assert_same_cameras(tiny_dataset, ds)
    assert ds.depth_scale == 6553.5 and ds.frames[0].depth == "results/depth000000.png"
    (tmp_path / "results" / "frame000003.jpg").unlink()
    with pytest.raises(DatasetError) as err:
        load_dataset(tmp_path, camera=camera)
    assert err.value.code == "count_mismatch"


def test_monosdf_cameras_npz(tiny_dataset, tmp_path):
    copy_images(tiny_dataset, tmp_path, folder="image", names=[f"{k:06d}" for k in range(4)])
    write_monosdf(tiny_dataset, tmp_path)
    assert detect_format(tmp_path) == "monosdf"
    ds = load_dataset(tmp_path)
    for fa, fb in zip(tiny_dataset.frames, ds.frames, strict=True):
        assert np.allclose(fa.K, fb.K, atol=1e-7) and np.allclose(fa.c2w, fb.c2w, atol=1e-7)
    assert np.allclose(projections(ds), projections(tiny_dataset), atol=1e-6)


def test_sdfstudio_worldtogt(tiny_dataset, tmp_path):
    nerfstudio_copy(tiny_dataset, tmp_path)
    path = write_sdfstudio(Dataset(tmp_path, tiny_dataset.frames), tmp_path / "meta_data.json")
    doc = json.loads(path.read_text())
    # Express the poses in a normalised frame, as sdfstudio's own exports do.
    world_to_gt = np.diag([2.5, 2.5, 2.5, 1.0])
    world_to_gt[:3, 3] = [1.0, 1.0, 1.0]
    gt_to_world = np.linalg.inv(world_to_gt)
    for frame in doc["frames"]:
        c2w = gt_to_world @ np.asarray(frame["camtoworld"])
        c2w[:3, :3] *= 2.5
        frame["camtoworld"] = c2w.tolist()
    doc["worldtogt"] = world_to_gt.tolist()
    path.write_text(json.dumps(doc))
    assert detect_format(tmp_path) == "sdfstudio"
    assert_same_cameras(tiny_dataset, load_dataset(tmp_path))


def test_exporters_round_trip(tiny_dataset, tmp_path):
    nerfstudio_copy(tiny_dataset, tmp_path)
    write_transforms(Dataset(tmp_path, tiny_dataset.frames))
    assert_same_cameras(tiny_dataset, load_dataset(tmp_path, format="nerfstudio"))
    write_sdfstudio(Dataset(tmp_path, tiny_dataset.frames))
    assert_same_cameras(tiny_dataset, load_dataset(tmp_path, format="sdfstudio"))


@settings(max_examples=100, deadline=None)
@given(
    st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(
        lambda q: np.linalg.norm(q) > 0.1
    )
)
def test_quaternion_round_trip(q):
    R = colmap.qvec_to_rotation(np.asarray(q))
    assert np.allclose(R @ R.T, np.eye(3), atol=1e-12) and np.linalg.det(R) == pytest.approx(1.0)
    assert np.allclose(colmap.qvec_to_rotation(colmap.rotation_to_qvec(R)), R, atol=1e-10)


@settings(max_examples=30, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(10, 2000),
            st.floats(-5, 5),
            st.floats(-5, 5),
            st.floats(-5, 5),
            st.integers(8, 4000),
            st.text("abcdefgh0123456789_", min_size=1, max_size=12),
        ),
        min_size=1,
        max_size=6,
        unique_by=lambda t: t[5],
    ),
    st.booleans(),
)
def test_colmap_parser_round_trip(tmp_path_factory, cams, binary):
    folder = tmp_path_factory.mktemp("colmap")
    cameras, images = {}, {}
    for k, (f, tx, ty, tz, size, name) in enumerate(cams, start=1):
        cameras[k] = colmap.Camera(
            k, "SIMPLE_RADIAL", size, size + 1, np.array([f, size / 2, size / 3, 0.01])
        )
        q = Rotation.from_rotvec([tx / 5, ty / 5, tz / 5]).as_quat()[[3, 0, 1, 2]]
        images[k] = colmap.Image(k, q, np.array([tx, ty, tz]), k, f"{name}.png")
    (colmap.write_binary_model if binary else colmap.write_text_model)(folder, cameras, images)
    cams2, imgs2 = colmap.read_model(folder)
    for k in cameras:
        assert cams2[k].model == cameras[k].model and np.allclose(cams2[k].params, cameras[k].params)
        assert imgs2[k].name == images[k].name and np.allclose(imgs2[k].tvec, images[k].tvec)
        assert np.allclose(colmap.qvec_to_rotation(imgs2[k].qvec), colmap.qvec_to_rotation(images[k].qvec))


@settings(max_examples=60, deadline=None)
@given(
    st.recursive(
        st.none() | st.booleans() | st.floats() | st.text(max_size=5) | st.integers(),
        lambda c: st.lists(c, max_size=4) | st.dictionaries(st.text(max_size=8), c, max_size=4),
        max_leaves=20,
    )
)
def test_nerfstudio_parser_only_raises_dataset_errors(tmp_path_factory, doc):
    folder = tmp_path_factory.mktemp("ns")
    (folder / "transforms.json").write_text(json.dumps({"frames": doc} if not isinstance(doc, dict) else doc))
    try:
        load_dataset(folder)
    except DatasetError as err:
        assert err.code and err.message
