import json

import cv2
import numpy as np
import pytest
import torch
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from sparis.cli import main
from sparis.data.formats.native import read_native
from sparis.data.formats.normals import read_normal_png
from sparis.data.importers import load_dataset
from sparis.data.toy.primitives import Box, Cylinder, Room, Sphere
from sparis.data.toy.render import cast, render_view
from sparis.data.toy.scene import make_room
from sparis.geometry.camera import backproject, camera_rays, pixel_grid, project

D = torch.float64


def rays_of(scene, view, pixels):
    return camera_rays(torch.from_numpy(scene.K), torch.from_numpy(scene.c2w[view]), pixels)


def test_primitives_hand_worked():
    o = np.array([[0.0, 0.0, 0.0]])
    d = np.array([[1.0, 0.0, 0.0]])
    assert Sphere((3.0, 0.0, 0.0), 1.0).hit(o, d)[0] == pytest.approx(2.0)
    assert Box((3.0, 0.0, 0.0), (0.5, 0.5, 0.5)).hit(o, d)[0] == pytest.approx(2.5)
    assert Box((3.0, 0.0, 0.0), (0.5, 0.5, 0.5), yaw=np.pi / 4).hit(o, d)[0] == pytest.approx(
        3 - 0.5 * np.sqrt(2)
    )
    assert Cylinder((3.0, 0.0), -1.0, 1.0, 0.5).hit(o, d)[0] == pytest.approx(2.5)
    assert Cylinder((0.0, 0.0), 1.0, 2.0, 0.5).hit(o, np.array([[0.0, 0.0, 1.0]]))[0] == pytest.approx(1.0)
    assert np.isinf(Sphere((3.0, 2.0, 0.0), 1.0).hit(o, d)[0])
    room = Room((4.0, 4.0, 3.0))
    assert room.hit(np.array([[1.0, 2.0, 1.5]]), d)[0] == pytest.approx(3.0)
    normals, _, face = room.surface(np.array([[4.0, 2.0, 1.5]]))
    assert face[0] == 3 and normals[0].tolist() == [-1.0, 0.0, 0.0]  # wall x = W faces into the room


def test_same_seed_same_scene_and_images():
    a, b = make_room(seed=3, views=2, width=64, height=48), make_room(seed=3, views=2, width=64, height=48)
    assert np.array_equal(a.c2w, b.c2w)
    assert np.array_equal(render_view(a, 1).rgb, render_view(b, 1).rgb)
    assert not np.array_equal(a.c2w, make_room(seed=4, views=2, width=64, height=48).c2w)


@settings(max_examples=15, deadline=None)
@given(st.integers(0, 10_000))
def test_layout_properties(seed):
    scene = make_room(seed=seed, views=8, width=32, height=24)
    size = np.asarray(scene.room.size)
    assert 3.0 <= size[0] <= 6.0 and 3.0 <= size[1] <= 6.0 and 2.5 <= size[2] <= 3.0
    pieces = {s.label for s in scene.surfaces} - {"room"}
    assert len(pieces) >= 3
    heights = scene.c2w[:, 2, 3]
    assert heights.min() >= 1.2 and heights.max() <= 1.7
    # Every camera stands in free space: inside the room, outside every (watertight) piece of furniture.
    centres = scene.c2w[:, :3, 3]
    assert ((centres > 0) & (centres < size)).all()
    for surf in scene.surfaces[1:]:
        assert not surf.primitive.mesh().contains(centres).any(), surf.label


def test_furniture_count_in_range():
    for seed in range(5):
        scene = make_room(seed=seed, views=1, width=16, height=16)
        # A table is one piece made of a top, four legs and a ball; count pieces by footprint.
        pieces = (
            sum(1 for s in scene.surfaces if s.label not in ("room", "table", "picture"))
            + sum(1 for s in scene.surfaces if s.label == "table") // 6
        )
        assert 5 <= pieces <= 15


def test_depth_equals_gt_mesh_depth_along_pixel_rays(small_room):
    """The written depth is the z-depth of the first hit of each pixel ray on the GT mesh."""
    mesh = small_room.gt_mesh()
    intersector = trimesh.ray.ray_pyembree.RayMeshIntersector(mesh)
    pixels = pixel_grid(small_room.height, small_room.width, dtype=D)
    for view in range(0, len(small_room.c2w), 4):
        render = render_view(small_room, view)
        o, d = rays_of(small_room, view, pixels)
        locs, ray_idx, _ = intersector.intersects_location(o.numpy(), d.numpy(), multiple_hits=False)
        z_mesh = np.zeros(len(pixels))
        z_mesh[ray_idx] = (locs - o.numpy()[ray_idx]) @ small_room.c2w[view][:3, 2]
        err = np.abs(z_mesh - render.depth.reshape(-1))
        # Flat faces agree to float precision; curved ones to the mesh's chord error (< 1 mm).
        assert np.median(err) < 1e-5
        assert np.quantile(err, 0.999) < 1e-3, view


def test_correspondences_from_gt_depth_land_on_the_same_point(small_room):
    pixels = pixel_grid(small_room.height, small_room.width, dtype=D)
    K = torch.from_numpy(small_room.K)
    checked = 0
    for a, b in [(0, 1), (7, 8), (13, 14), (19, 0)]:
        depth = torch.from_numpy(render_view(small_room, a).depth.reshape(-1).astype(np.float64))
        c2w_a, c2w_b = torch.from_numpy(small_room.c2w[a]), torch.from_numpy(small_room.c2w[b])
        X = backproject(K, c2w_a, pixels, depth)
        uv, z = project(K, c2w_b, X)
        inside = (
            (z > 0)
            & (uv[:, 0] >= 0)
            & (uv[:, 0] <= small_room.width - 1)
            & (uv[:, 1] >= 0)
            & (uv[:, 1] <= small_room.height - 1)
        )
        o, d = rays_of(small_room, b, uv[inside][None])
        t, _ = cast(small_room, o[0].numpy(), d[0].numpy())
        hit = o[0].numpy() + t[:, None] * d[0].numpy()
        gap = np.linalg.norm(hit - X[inside].numpy(), axis=1)
        # Unoccluded points (most of them) are hit exactly; occluded ones are hit in front.
        visible = gap < 1e-6
        assert visible.mean() > 0.5
        distance = np.linalg.norm(X[inside].numpy() - o[0].numpy(), axis=1)
        assert (t[~visible] < distance[~visible]).all()
        checked += int(visible.sum())
    assert checked > 1000


def test_colour_is_view_independent(small_room):
    """Lambertian shading: a surface point has the same colour in every view (up to resampling)."""
    pixels = pixel_grid(small_room.height, small_room.width, dtype=D)
    K = torch.from_numpy(small_room.K)
    ra, rb = render_view(small_room, 0), render_view(small_room, 1)
    X = backproject(
        K, torch.from_numpy(small_room.c2w[0]), pixels, torch.from_numpy(ra.depth.reshape(-1) * 1.0)
    )
    uv, z = project(K, torch.from_numpy(small_room.c2w[1]), X)
    uvi = torch.round(uv).long()
    ok = (
        (z > 0)
        & (uvi[:, 0] >= 0)
        & (uvi[:, 0] < small_room.width)
        & (uvi[:, 1] >= 0)
        & (uvi[:, 1] < small_room.height)
    )
    ok_idx = torch.nonzero(ok)[:, 0]
    zb = rb.depth[uvi[ok_idx, 1], uvi[ok_idx, 0]]
    same = np.abs(zb - z[ok_idx].numpy()) < 0.01
    ca = ra.rgb.reshape(-1, 3)[ok_idx.numpy()[same]].astype(float)
    cb = rb.rgb[uvi[ok_idx, 1][same], uvi[ok_idx, 0][same]].astype(float)
    assert np.median(np.abs(ca - cb)) < 8


def test_gt_mesh_normals_face_the_cameras(small_room):
    mesh = small_room.gt_mesh()
    intersector = trimesh.ray.ray_pyembree.RayMeshIntersector(mesh)
    o, d = rays_of(small_room, 0, pixel_grid(small_room.height, small_room.width, dtype=D)[::7])
    _, ray_idx, tri = intersector.intersects_location(o.numpy(), d.numpy(), multiple_hits=False)
    facing = (mesh.face_normals[tri] * d.numpy()[ray_idx]).sum(1)
    assert (facing < 0).mean() > 0.99


def test_rendered_normals_are_unit_and_face_the_camera(small_room):
    r = render_view(small_room, 0)
    assert np.allclose(np.linalg.norm(r.normals, axis=-1), 1.0, atol=1e-5)
    _, d = rays_of(small_room, 0, pixel_grid(small_room.height, small_room.width, dtype=D))
    d_cam = d.numpy() @ small_room.c2w[0][:3, :3]
    assert ((r.normals.reshape(-1, 3) * d_cam).sum(1) < 0).all()


def test_cli_writes_a_readable_dataset(tmp_path, capsys):
    out = tmp_path / "room"
    assert main(["toy", str(out), "--views", "3", "--seed", "7", "--width", "80", "--height", "60"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["views"] == 3
    ds = read_native(out)
    assert len(ds.frames) == 3 and ds.gt_mesh == "gt_mesh.ply"
    scene = make_room(seed=7, views=3, width=80, height=60)
    for k, frame in enumerate(ds.frames):
        img = cv2.imread(str(out / frame.image))
        assert img.shape == (60, 80, 3)
        assert np.allclose(frame.c2w, scene.c2w[k])
        render = render_view(scene, k)
        assert np.array_equal(np.load(out / frame.depth), render.depth)
        assert np.abs(read_normal_png(out / frame.normal) - render.normals).max() < 1e-3
    assert trimesh.load(out / "gt_mesh.ply").faces.shape[0] > 12
    transforms = json.loads((out / "transforms.json").read_text())
    assert len(transforms["frames"]) == 3
    # depth as nerfstudio reads it: its loader multiplies any depth file by depth_unit_scale_factor
    # (1e-3 by default; nerfstudio/data/utils/data_utils.py get_depth_image_from_path), so 16-bit mm
    for k, frame in enumerate(transforms["frames"]):
        raw = cv2.imread(str(out / frame["depth_file_path"]), cv2.IMREAD_ANYDEPTH)
        assert raw.dtype == np.uint16
        metres = raw.astype(np.float64) * 1e-3
        true = render_view(scene, k).depth
        assert np.abs(metres - true)[true > 0].max() <= 0.0005 + 1e-6  # half a millimetre (float32 depth)
    assert load_dataset(out, format="nerfstudio").frames[0].depth == "depth/0000.png"
    # A non-empty output folder is refused with a message naming it.
    assert main(["toy", str(out)]) == 2
    assert str(out) in capsys.readouterr().err


def test_tiny_scene_is_small_and_overlapping(tiny_scene):
    assert (tiny_scene.width, tiny_scene.height) == (32, 32)
    renders = [render_view(tiny_scene, k) for k in range(len(tiny_scene.c2w))]
    for r in renders:
        labels = {tiny_scene.surfaces[i].label for i in np.unique(r.surface)}
        assert {"ball", "box"} <= labels
