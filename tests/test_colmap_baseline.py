"""The benchmark's COLMAP baseline: with the true poses its points lie on the surfaces, its mesh scores."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

pytest.importorskip("pycolmap", reason="pip install -e '.[bench]'")
pytest.importorskip("open3d", reason="pip install -e '.[bench]' (open3d needs libusb-1.0-0 from apt)")

from benchmarks.colmap_baseline import colmap_points, poisson_mesh
from sparis.data.importers import load_dataset
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room


def test_triangulation_with_known_poses_lies_on_the_gt(tmp_path):
    write_toy_dataset(make_room(seed=7, views=20, width=320, height=240), tmp_path / "room")
    ds = load_dataset(tmp_path / "room")
    K = np.stack([f.K for f in ds.frames])
    c2w = np.stack([f.c2w for f in ds.frames])
    points, towards = colmap_points(
        [ds.root / f.image for f in ds.frames], K, c2w, 320, 240, tmp_path / "colmap"
    )
    assert len(points) > 200
    gt = trimesh.load(ds.root / "gt_mesh.ply", force="mesh")
    _, dist, _ = trimesh.proximity.closest_point(gt, points)
    # a convention slip (pixel centres, axes, world vs camera) would put them decimetres off
    assert np.median(dist) < 0.02, np.median(dist)
    # the direction towards the cameras that saw a point is a unit-ish mean pointing at them
    centre = c2w[:, :3, 3].mean(0)
    assert (np.einsum("ij,ij->i", towards, centre - points) > 0).mean() > 0.9
    mesh = poisson_mesh(points, towards)
    assert len(mesh.faces) > 1000
    assert len(poisson_mesh(points[:3], towards[:3]).faces) == 0  # too few points: no surface
