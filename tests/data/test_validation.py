"""Bad input gets a DatasetError with a stable code that names the file and the field."""

import json
import shutil

import cv2
import numpy as np
import pytest

from sparis.data.bundle import Bundle
from sparis.data.errors import DatasetError
from sparis.data.importers import load_dataset
from sparis.pipeline.ingest import run_input
from sparis.pipeline.stages import NAMES


@pytest.fixture
def native(tiny_dataset, tmp_path):
    """A writable copy of the tiny dataset and a function to edit its sparis.json."""
    root = tmp_path / "ds"
    shutil.copytree(tiny_dataset.root, root)

    def edit(change):
        doc = json.loads((root / "sparis.json").read_text())
        change(doc)
        (root / "sparis.json").write_text(json.dumps(doc))

    return root, edit


def error_of(root, **kw) -> DatasetError:
    with pytest.raises(DatasetError) as err:
        load_dataset(root, **kw)
    return err.value


def test_nan_pose(native):
    root, edit = native
    edit(lambda d: d["frames"][1]["c2w"][0].__setitem__(3, float("nan")))
    err = error_of(root)
    assert err.code == "non_finite_pose" and err.field == "frames[1] (0001).c2w"


def test_non_rigid_pose(native):
    root, edit = native

    def scale(d):
        d["frames"][2]["c2w"][0][0] *= 1.1

    edit(scale)
    err = error_of(root)
    assert err.code == "non_rigid_pose" and "frames[2]" in err.field


def test_duplicate_names(native):
    root, edit = native
    edit(lambda d: d["frames"][3].__setitem__("name", "0000"))
    assert error_of(root).code == "duplicate_name"


def test_path_escaping_the_dataset(native):
    root, edit = native
    edit(lambda d: d["frames"][0].__setitem__("image", "../../etc/passwd"))
    err = error_of(root)
    assert err.code == "path_escapes_dataset" and err.field == "frames[0] (0000).image"


def test_image_size_differs_from_camera(native):
    root, edit = native
    edit(lambda d: d["frames"][0].__setitem__("width", 40))
    err = error_of(root)
    assert err.code == "image_size_mismatch" and err.file.endswith("images/0000.png")


def test_unreadable_and_truncated_images(native, tmp_path):
    root, _ = native
    (root / "images" / "0001.png").write_bytes(b"not a png at all")
    err = error_of(root)
    assert err.code == "unreadable_image" and err.file.endswith("0001.png")
    # A truncated file passes the header check but fails to decode when the bundle is written.
    shutil.copy(root / "images" / "0000.png", root / "images" / "0001.png")
    data = (root / "images" / "0002.png").read_bytes()
    (root / "images" / "0002.png").write_bytes(data[: len(data) // 2])
    dataset = load_dataset(root, check_images=False)
    bundle = Bundle.create(tmp_path / "b.zarr", stages=NAMES)
    with pytest.raises(DatasetError) as info:
        run_input(bundle, dataset)
    assert info.value.code == "unreadable_image" and info.value.file.endswith("0002.png")
    assert bundle.status("input") == "running"  # not marked complete


def test_missing_fields_and_bad_json(native):
    root, edit = native
    edit(lambda d: d["frames"][0].pop("K"))
    err = error_of(root)
    assert err.code == "invalid_field" and err.field == "frames[0].K"
    (root / "sparis.json").write_text("{ not json")
    assert error_of(root).code == "invalid_field"


def test_unsupported_nerfstudio_camera_model(tiny_dataset, tmp_path):
    shutil.copytree(tiny_dataset.root, tmp_path / "ds")
    (tmp_path / "ds" / "sparis.json").unlink()
    doc = json.loads((tmp_path / "ds" / "transforms.json").read_text())
    doc["camera_model"] = "OPENCV_FISHEYE"
    (tmp_path / "ds" / "transforms.json").write_text(json.dumps(doc))
    err = error_of(tmp_path / "ds")
    assert err.code == "unsupported_camera_model" and err.file.endswith("transforms.json")


def test_unknown_format(tmp_path):
    assert error_of(tmp_path).code == "unknown_format"


def test_distorted_images_are_undistorted(native, tmp_path):
    root, edit = native
    dist = [0.05, -0.01, 0.001, 0.0, 0.0]
    edit(lambda d: [f.__setitem__("distortion", dist) for f in d["frames"]])
    dataset = load_dataset(root)
    bundle = Bundle.create(tmp_path / "b.zarr", stages=NAMES)
    run_input(bundle, dataset)
    K = dataset.frames[0].K
    expected = cv2.undistort(cv2.imread(str(root / "images/0000.png"))[..., ::-1], K, np.asarray(dist))
    # Same maps as OpenCV's undistort; only its fixed-point interpolation differs by a few levels.
    diff = np.abs(bundle.image(0).astype(int) - expected.astype(int))
    assert diff.mean() < 1.0 and diff.max() <= 8
    assert bundle.group["input"].attrs["undistorted"] == [True] * 4
