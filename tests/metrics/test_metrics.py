import json

import numpy as np
import pytest
import trimesh

from sparis.cli import main
from sparis.metrics.evaluate import Cameras, EvalConfig, evaluate_meshes
from sparis.metrics.mesh import (
    SurfacePoints,
    nearest,
    nearest_brute_force,
    point_metrics,
    split_metrics,
    surface_distance,
    surface_points,
    voxel_downsample,
)
from sparis.metrics.visibility import frustum_faces, visible_faces, visible_points


def square(side=1.0, subdivisions=4) -> trimesh.Trimesh:
    mesh = trimesh.Trimesh(
        vertices=[[0, 0, 0], [side, 0, 0], [side, side, 0], [0, side, 0]], faces=[[0, 1, 2], [0, 2, 3]]
    )
    for _ in range(subdivisions):
        mesh = mesh.subdivide()
    return mesh


def metrics(pred, gt, threshold=0.05, spacing=0.005):
    return evaluate_meshes(pred, gt, None, EvalConfig(protocol="none", threshold=threshold, spacing=spacing))


def test_identical_meshes_score_one_and_zero():
    m = metrics(square(), square())
    assert m["fscore"] == 1.0 and m["precision"] == 1.0 and m["recall"] == 1.0
    assert m["accuracy"] == pytest.approx(0.0, abs=1e-12) and m["chamfer_l1"] == pytest.approx(0.0, abs=1e-12)
    assert m["normal_consistency"] == pytest.approx(1.0)


def test_shift_along_the_normal_hand_worked():
    shifted = square().apply_translation([0, 0, 0.03])
    m = metrics(shifted, square())
    assert m["accuracy"] == pytest.approx(0.03, abs=1e-6) and m["completeness"] == pytest.approx(
        0.03, abs=1e-6
    )
    assert m["precision"] == 1.0 and m["fscore"] == 1.0  # every point 3 cm away, under 5 cm
    assert metrics(shifted, square(), threshold=0.02)["fscore"] == 0.0


def test_shift_in_plane_gives_the_hand_computed_precision():
    # A 1 m square moved 3 cm along x: predicted points with x in (1, 1.03] lie x - 1 from the GT, so
    # at threshold 1 cm the fraction beyond it is (0.03 - 0.01) / 1 and precision is 0.98.
    m = metrics(square().apply_translation([0.03, 0, 0]), square(), threshold=0.01, spacing=0.002)
    assert m["precision"] == pytest.approx(0.98, abs=0.004)
    assert m["recall"] == pytest.approx(0.98, abs=0.004)


def test_concentric_spheres_give_the_radius_difference():
    inner = trimesh.creation.icosphere(subdivisions=5, radius=1.0)
    outer = trimesh.creation.icosphere(subdivisions=5, radius=1.1)
    m = metrics(outer, inner, spacing=0.02)
    assert m["accuracy"] == pytest.approx(0.1, abs=0.002) and m["completeness"] == pytest.approx(
        0.1, abs=0.002
    )
    assert m["fscore"] == 0.0


def test_kd_tree_matches_brute_force():
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(300, 3)), rng.normal(size=(200, 3))
    assert np.allclose(nearest(a, b)[0], nearest_brute_force(a, b))


def test_sampling_is_even():
    pts = surface_points(square(2.0), spacing=0.05)
    assert abs(len(pts.points) - (2.0 / 0.05) ** 2) / (2.0 / 0.05) ** 2 < 0.1
    assert len(voxel_downsample(pts.points, 0.05)) == len(pts.points)


def test_empty_prediction_scores_zero():
    empty = SurfacePoints(np.zeros((0, 3)), np.zeros((0, 3)))
    assert point_metrics(empty, surface_points(square()))["fscore"] == 0.0


def camera_looking_down_x():
    K = np.array([[[50.0, 0, 31.5], [0, 50.0, 23.5], [0, 0, 1]]])
    c2w = np.eye(4)
    c2w[:3, :3] = np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]], dtype=float)  # +z of the camera = world +x
    return Cameras(K, c2w[None], 64, 48)


def test_culling_drops_what_no_camera_sees():
    cams = camera_looking_down_x()
    front = trimesh.creation.box(extents=[0.2, 1, 1]).apply_translation([3, 0, 0])
    behind = trimesh.creation.box(extents=[0.2, 1, 1]).apply_translation([-3, 0, 0])
    hidden = trimesh.creation.box(extents=[0.1, 0.2, 0.2]).apply_translation([4, 0, 0])  # behind `front`
    scene = trimesh.util.concatenate([front, behind, hidden])
    seen = visible_faces(scene, cams.K, cams.c2w, cams.width, cams.height, stride=1)
    n_front, n_behind = len(front.faces), len(behind.faces)
    assert seen[:n_front].any() and not seen[n_front : n_front + n_behind].any()
    assert not seen[n_front + n_behind :].any()
    in_frustum = frustum_faces(scene, cams.K, cams.c2w, cams.width, cams.height)
    assert not in_frustum[n_front : n_front + n_behind].any() and in_frustum[n_front + n_behind :].any()
    # A prediction with an extra, unseen wall behind the camera scores as if it were not there.
    gt = front
    pred = trimesh.util.concatenate([front, behind])
    m = evaluate_meshes(pred, gt, cams, EvalConfig(protocol="neuris", pixel_stride=1))
    assert m["precision"] == 1.0


def _wall_and_occluder():
    """A wall at x = 3 of two triangles (y in [-3, 3], z in [-1, 1]) and a 0.5 m box at x = 2 in front.

    Seen from the origin down +x (``camera_looking_down_x``: |y| < 1.92 and |z| < 1.44 at x = 3), the
    box hides the wall's square |y|, |z| < 0.25 * 3 / 1.75 = 0.43 (the box's front face is at x = 1.75).
    """
    wall = trimesh.Trimesh(
        vertices=[[3, -3, -1], [3, 3, -1], [3, 3, 1], [3, -3, 1]], faces=[[0, 1, 2], [0, 2, 3]]
    )
    box = trimesh.creation.box(extents=[0.5, 0.5, 0.5]).apply_translation([2, 0, 0])
    return wall, box


def test_visible_points_by_hand_on_large_triangles():
    cams = camera_looking_down_x()
    wall, box = _wall_and_occluder()
    scene = trimesh.util.concatenate([wall, box])
    points = np.array(
        [
            [3, 0, 0],  # behind the box
            [3, 0.35, 0],  # behind the box, 1.3 pixels inside its shadow (edge at 0.43)
            [3, 0.5, 0],  # beside the shadow
            [3, 0.8, 0.8],
            [3, 2.5, 0],  # outside the frustum
            [1.75, 0, 0],  # the box's front face
        ]
    )
    seen = visible_points(points, scene, cams.K, cams.c2w, cams.width, cams.height, stride=1)
    assert seen.tolist() == [False, False, True, True, False, True]
    # the triangle test keeps both wall triangles whole
    faces = visible_faces(scene, cams.K, cams.c2w, cams.width, cams.height, stride=1)
    assert faces[:2].all()


def test_neuris_counts_only_the_seen_part_of_large_gt_triangles():
    cams = camera_looking_down_x()
    wall, box = _wall_and_occluder()
    gt = trimesh.util.concatenate([wall, box])
    # a prediction that has only what the camera can see of the wall: the hidden square and the parts
    # outside the frustum are missing, which must not cost recall
    fine = wall.copy()
    for _ in range(6):
        fine = fine.subdivide()
    c = fine.triangles_center
    hidden = (np.abs(c[:, 1]) < 0.4) & (np.abs(c[:, 2]) < 0.4)
    outside = (np.abs(c[:, 1]) > 2.0) | (np.abs(c[:, 2]) > 1.5)
    pred = trimesh.util.concatenate([fine.submesh([~hidden & ~outside], append=True), box])
    m = evaluate_meshes(pred, gt, cams, EvalConfig(protocol="neuris", pixel_stride=1))
    assert m["recall"] > 0.99 and m["precision"] > 0.99
    # the seen wall area: the frustum's 3.84 x 2 (z is cut by the wall) minus the 0.86 x 0.86 shadow,
    # plus the box's front face, at one point per 2 cm voxel (about 4 % fewer: the voxel thinning)
    expected = (3.84 * 2.0 - 0.857**2 + 0.25) / 0.02**2
    assert abs(m["gt_points_counted"] - expected) / expected < 0.08


def test_cli_evaluate(tmp_path, capsys, tiny_dataset):
    gt = tiny_dataset.root / "gt_mesh.ply"
    assert main(["evaluate", str(gt), str(gt), "--cameras", str(tiny_dataset.root)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["fscore"] == 1.0 and out["protocol"] == "neuris"
    assert main(["evaluate", str(gt), str(tmp_path / "missing.ply")]) == 2
    assert "missing.ply" in capsys.readouterr().err


def test_split_metrics_give_each_part_its_own_recall_and_its_nearest_predictions():
    # GT: two points of part 0 at x = 0, 1 and one of part 1 at x = 10; prediction: one point 1 cm
    # from x = 0, one 20 cm from x = 1 (part 0, imprecise) and one at x = 7 (nearest part 1, imprecise)
    gt = np.array([[0.0, 0, 0], [1.0, 0, 0], [10.0, 0, 0]])
    pred = np.array([[0.01, 0, 0], [1.2, 0, 0], [7.0, 0, 0]])
    out = split_metrics(pred, gt, np.array([0, 0, 1]), ("wall", "object", "floor"), threshold=0.05)
    assert out["wall"] == {"precision": 0.5, "recall": 0.5, "pred_points": 2, "gt_points": 2}
    assert out["object"] == {"precision": 0.0, "recall": 0.0, "pred_points": 1, "gt_points": 1}
    assert "floor" not in out  # no GT points: no entry
    assert split_metrics(pred[:0], gt, np.array([0, 0, 1]), ("wall", "object"))["wall"]["precision"] == 0.0


def test_surface_distance_to_a_unit_square_by_hand():
    # the square z = 0, 0 <= x, y <= 1 (two triangles)
    square = trimesh.Trimesh(
        [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]], process=False
    )
    points = np.array(
        [[0.5, 0.5, 0.2], [0.25, 0.75, -0.1], [2.0, 0.5, 0.0], [2.0, 2.0, 1.0], [0.3, 0.3, 0.0]]
    )
    # above the square: its height; beside it: to the nearest edge or corner
    expect = [0.2, 0.1, 1.0, np.sqrt(3.0), 0.0]
    np.testing.assert_allclose(surface_distance(points, square, chunk=2), expect, atol=1e-9)
