"""``sparis export``: each target written from a bundle reads back, in our importers and in COLMAP's own
reader (pycolmap), as the bundle's cameras."""

from __future__ import annotations

import json

import numpy as np
import pycolmap
import pytest
import trimesh

from sparis.cli import main
from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.pipeline.ingest import run_input
from sparis.pipeline.priors import run_matches, run_priors
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling
from sparis.priors.build import PriorConfig
from sparis.priors.codec import read_priors
from sparis.priors.matching import MatcherConfig


@pytest.fixture(scope="module")
def bundle(tiny_dataset, tmp_path_factory):
    bundle = Bundle.create(tmp_path_factory.mktemp("export") / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig(method="uniform", views=3))
    config = PriorConfig(matcher=MatcherConfig(backend="sift"))
    run_matches(bundle, config)
    run_priors(bundle, config)
    return bundle


@pytest.mark.parametrize("target", ["nerfstudio", "sdfstudio", "colmap"])
def test_exported_datasets_read_back_as_the_bundles_cameras(bundle, tmp_path, target, capsys):
    dest = tmp_path / target
    assert main(["export", str(bundle.url), "--to", target, "--dest", str(dest)]) == 0
    assert json.loads(capsys.readouterr().out)["dest"] == str(dest)
    back = load_dataset(dest)
    selected = bundle.sampling().selected.tolist()
    assert [f.name for f in back.frames] == [bundle.names[v] for v in selected]
    for frame, v in zip(back.frames, selected, strict=True):
        assert np.allclose(frame.K, bundle.K[v], atol=1e-6) and np.allclose(
            frame.c2w, bundle.c2w[v], atol=1e-6
        )
        assert (dest / frame.image).exists()
    # an existing export is not written over unless asked
    assert main(["export", str(bundle.url), "--to", target, "--dest", str(dest)]) == 2
    assert "--overwrite" in capsys.readouterr().err


def test_colmap_export_loads_in_pycolmap(bundle, tmp_path):
    dest = tmp_path / "colmap"
    assert main(["export", str(bundle.url), "--to", "colmap", "--dest", str(dest), "--all-views"]) == 0
    model = pycolmap.Reconstruction(str(dest / "sparse" / "0"))
    assert model.num_images() == bundle.num_views
    for image in model.images.values():
        v = bundle.names.index(image.name.removeprefix("images/").removesuffix(".png"))
        w2c = np.eye(4)
        w2c[:3] = image.cam_from_world().matrix()
        assert np.allclose(np.linalg.inv(w2c), bundle.c2w[v], atol=1e-6)
        fx, fy, cx, cy = model.cameras[image.camera_id].params[:4]
        K = bundle.K[v]
        assert np.allclose([fx, fy, cx - 0.5, cy - 0.5], [K[0, 0], K[1, 1], K[0, 2], K[1, 2]], atol=1e-6)


def test_points_and_cameras(bundle, tmp_path):
    assert main(["export", str(bundle.url), "--to", "pointcloud", "--dest", str(tmp_path / "p")]) == 0
    cloud = trimesh.load(tmp_path / "p" / "priors.ply")
    priors = read_priors(bundle)
    kinds = (priors.triangulated, priors.plane, priors.stereo)
    total = sum(len(p.depth) for kind in kinds for p in kind.values())
    assert len(cloud.vertices) == total > 0
    assert sum(len(p.depth) for p in priors.stereo.values()) > 0  # the stereo depths are exported too
    assert main(["export", str(bundle.url), "--to", "cameras", "--dest", str(tmp_path / "c")]) == 0
    doc = json.loads((tmp_path / "c" / "cameras.json").read_text())
    assert "OpenCV" in doc["convention"] and len(doc["frames"]) == 3
    first = doc["frames"][0]
    v = bundle.names.index(first["name"])
    assert np.allclose(first["c2w"], bundle.c2w[v]) and np.allclose(first["K"], bundle.K[v])
