import json

import numpy as np
import pytest

from sparis.cli import main
from sparis.data.bundle import Bundle, BundleError, write_array
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.pipeline.ingest import run_input
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling


@pytest.fixture(scope="module")
def tiny_bundle(tiny_dataset, tmp_path_factory):
    bundle = Bundle.create(tmp_path_factory.mktemp("b") / "scene.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig())
    return bundle


def test_reader_api(tiny_bundle, tiny_scene, tiny_dataset):
    b = Bundle.open(tiny_bundle.url)
    assert b.num_views == 4 and b.image_size == (32, 32) and b.names == ["0000", "0001", "0002", "0003"]
    assert np.allclose(b.c2w, tiny_scene.c2w) and np.allclose(b.K[0], tiny_scene.K)
    img = b.image(2)
    assert img.shape == (32, 32, 3) and img.dtype == np.uint8
    assert b.extra("depth").shape == (4, 32, 32) and b.extra("normals", 1).shape == (32, 32, 3)
    vertices, faces = b.gt_mesh()
    assert len(vertices) > 100 and faces.shape[1] == 3
    assert b.source["format"] == "native"
    assert b.sampling().selected.tolist() == [0, 1, 2, 3]
    # Normalisation: the selected cameras land in the working cube.
    to_norm = np.linalg.inv(b.world_from_normalised)
    centres = (to_norm[:3, :3] @ b.c2w[:, :3, 3].T).T + to_norm[:3, 3]
    assert np.abs(centres).max() < 1.0
    # One view per chunk, so reading a view touches one chunk.
    assert b.group["input"]["rgb"].chunks == (1, 32, 32, 3)


def test_the_poses_stage_replaces_the_poses_every_later_stage_reads(tiny_dataset, tmp_path):
    bundle = Bundle.create(tmp_path / "p.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    given = bundle.c2w
    moved = given.copy()
    moved[:, 0, 3] += 0.01
    bundle.write_poses(moved, {"refined": True, "cameras": 4})
    again = Bundle.open(bundle.url, mode="a")
    assert np.array_equal(again.c2w, moved) and np.array_equal(again.input_c2w, given)
    assert again.pose_info() == {"refined": True, "cameras": 4}
    again.reset("poses")  # forgotten (a restart from it): the input's again
    assert np.array_equal(Bundle.open(bundle.url).c2w, given)


def test_stage_interrupted_then_resumed(tiny_dataset, tmp_path):
    bundle = Bundle.create(tmp_path / "s.zarr", stages=NAMES)
    run_input(bundle, load_dataset(tiny_dataset.root))
    run_sampling(bundle, SamplingConfig())
    selected = bundle.sampling().selected.copy()
    with pytest.raises(RuntimeError), bundle.stage("matches") as g:
        write_array(g, "partial", np.zeros(3))
        raise RuntimeError("killed mid-stage")
    again = Bundle.open(bundle.url, mode="a")
    assert again.status("matches") == "running"
    assert again.is_complete("input") and again.is_complete("sampling")
    assert np.array_equal(again.sampling().selected, selected)
    with again.stage("matches") as g:
        assert "partial" not in g  # the stage starts afresh
        write_array(g, "pairs", np.zeros((0, 2), dtype=np.int32))
    assert again.is_complete("matches")
    # Re-running an earlier stage invalidates the later ones.
    run_sampling(again, SamplingConfig(method="uniform", views=2))
    assert again.status("matches") == "missing" and again.sampling().selected.tolist() == [0, 3]


def test_zip_export_and_memory_url(tiny_bundle, tmp_path, tiny_dataset):
    path = tiny_bundle.export_zip(tmp_path / "scene.zip")
    z = Bundle.open(path)
    assert z.num_views == 4 and np.array_equal(z.image(1), tiny_bundle.image(1))
    mem = Bundle.create("memory://sparis-test/scene.zarr", stages=NAMES, overwrite=True)
    run_input(mem, load_dataset(tiny_dataset.root))
    assert Bundle.open("memory://sparis-test/scene.zarr").num_views == 4
    assert Bundle.open(mem.export_zip(tmp_path / "mem.zip")).image_size == (32, 32)


def test_refuses_overwrite_and_unknown_bundles(tiny_bundle, tmp_path):
    with pytest.raises(BundleError, match="already exists"):
        Bundle.create(tiny_bundle.url, stages=NAMES)
    with pytest.raises(BundleError, match="not a scene bundle"):
        Bundle.open(tmp_path / "nothing.zarr")
    with pytest.raises(BundleError, match="stage 'priors' is missing"):
        Bundle.open(tiny_bundle.url).require("priors")


def test_cli_bundle_from_nerfstudio_matches_toy_poses(tmp_path, capsys):
    scene = make_room(seed=7, views=8, width=96, height=72)
    root = tmp_path / "room"
    write_toy_dataset(scene, root)
    (root / "sparis.json").unlink()  # leave only transforms.json
    out = tmp_path / "scene.zarr"
    assert main(["bundle", str(root), "--output", str(out), "--gt-mesh", str(root / "gt_mesh.ply")]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["source_format"] == "nerfstudio" and summary["views"] == 8
    b = Bundle.open(out)
    assert np.abs(b.c2w[:, :3, 3] - scene.c2w[:, :3, 3]).max() < 1e-6
    assert np.abs(b.c2w - scene.c2w).max() < 1e-9
    assert main(["info", str(out)]) == 0
    text = capsys.readouterr().out
    assert "8 views, 96x72, from nerfstudio" in text and "GT mesh: yes" in text
    # Bad input: a clear one-line error naming the file, exit status 2.
    assert main(["bundle", str(tmp_path / "missing"), "--output", str(tmp_path / "x.zarr")]) == 2
    assert "missing: not a folder" in capsys.readouterr().err
    assert main(["bundle", str(root), "--output", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err
    # every error a user can act on is caught once, with its stable code
    assert main(["info", str(tmp_path / "nothing.zarr")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.endswith("[bundle_not_found]\n") and "Traceback" not in err
    assert main(["mesh", str(out)]) == 2  # sampled, never trained
    assert "stage 'training' is missing; run it first [stage_missing]" in capsys.readouterr().err
