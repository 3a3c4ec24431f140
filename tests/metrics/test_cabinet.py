"""The evaluator's self-checks on real data (tests/fixtures/tum-fr3-cabinet, TUM RGB-D, CC BY 4.0).

The mesh fused from the benchmark's 20 input views' own sensor depth is the best a method could hope
for from those views; against the GT fused from all 58 frames it must score high, and two known
defects must cost what they should.
"""

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from sparis.cli import main
from sparis.data.importers import load_dataset
from sparis.data.readers import read_depth
from sparis.data.sampling import SamplingConfig, sample_views
from sparis.mesh.fusion import fuse_depth_maps
from sparis.mesh.topology import submesh
from sparis.metrics.evaluate import Cameras, EvalConfig, evaluate_meshes

CABINET = Path(__file__).resolve().parents[1] / "fixtures" / "tum-fr3-cabinet"
#: The GT's fusion range (``sparis fuse`` defaults: readings 0.3-4 m).
FAR = 4.0


@pytest.fixture(scope="module")
def cabinet():
    ds = load_dataset(CABINET)
    K = np.stack([f.K for f in ds.frames])
    c2w = np.stack([f.c2w for f in ds.frames])
    w, h = ds.frames[0].width, ds.frames[0].height
    # the benchmark's views: coverage sampling from the cameras alone (its input is RGB only)
    selected = sample_views(K, c2w, w, h, SamplingConfig(method="coverage", views=20))[0]
    depth = np.stack([read_depth(CABINET / str(ds.frames[v].depth), ds.depth_scale) for v in selected])
    fused = fuse_depth_maps(depth, K[selected], c2w[selected], min_observations=1)
    gt = trimesh.load(CABINET / "gt_mesh.ply", force="mesh", process=False)
    cams = Cameras(K[selected], c2w[selected], w, h)
    return fused, gt, cams, score(fused, gt, cams)


def score(pred, gt, cams) -> dict:
    return evaluate_meshes(pred, gt, cams, EvalConfig(far=FAR, range_source="GT fusion range"))


def test_sensor_depth_of_the_input_views_scores_high(cabinet):
    m = cabinet[3]
    assert m["fscore"] >= 0.9, m
    assert m["gt_points_counted"] > 50_000  # the floor and the cabinet, not a corner of them


def test_a_mesh_shifted_10_cm_scores_near_zero(cabinet):
    fused, gt, cams, _ = cabinet
    shifted = fused.copy().apply_translation([0.1, 0.1, 0.1])
    assert score(shifted, gt, cams)["fscore"] < 0.1


def test_half_the_surface_removed_loses_half_the_recall(cabinet):
    fused, gt, cams, full = cabinet
    centres = fused.triangles_center
    # cut at the area-weighted median x: half of the surface on each side
    order = np.argsort(centres[:, 0])
    cut = centres[order[np.searchsorted(np.cumsum(fused.area_faces[order]), fused.area / 2)], 0]
    half = score(submesh(fused, centres[:, 0] >= cut), gt, cams)
    assert 0.35 < half["recall"] / full["recall"] < 0.65, (half["recall"], full["recall"])
    assert half["precision"] > 0.9 * full["precision"]  # what is left is still right


def test_nerfstudio_depth_scale_is_read():
    ds = load_dataset(CABINET)
    assert ds.depth_scale == pytest.approx(1000.0)  # depth_unit_scale_factor 0.001: millimetres
    z = read_depth(CABINET / str(ds.frames[0].depth), ds.depth_scale)
    assert 0.8 < float(np.median(z[z > 0])) < 3.0  # metres, as the capture's README says


def test_cli_fuse_and_evaluate_with_range(tmp_path, capsys, tiny_dataset):
    out = tmp_path / "fused.ply"
    assert main(["fuse", str(tiny_dataset.root), "--output", str(out), "--voxel", "0.03", "--far", "5"]) == 0
    capsys.readouterr()
    assert (
        main(
            [
                "evaluate",
                str(out),
                str(tiny_dataset.root / "gt_mesh.ply"),
                "--cameras",
                str(tiny_dataset.root),
            ]
        )
        == 0
    )
    m = json.loads(capsys.readouterr().out)
    # 4 views of 32 x 32 pixels make a coarse fusion; what matters is that the range came from the input
    assert m["fscore"] > 0.6 and m["range_source"].startswith("input depth maps")
    assert main(["fuse", str(tmp_path), "--output", str(out)]) == 2  # not a dataset
