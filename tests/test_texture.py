"""Textured meshes: texels land on their triangles, a baked atlas seen again by its camera gives back the
photo, and a surface another one hides from a view is coloured from a view that sees it."""

from __future__ import annotations

import numpy as np
import trimesh

from sparis.pipeline import texture
from sparis.pipeline.texture import TextureConfig, bake, psnr, render_texture, texel_points, textured, unwrap

K = np.array([[60.0, 0, 31.5], [0, 60.0, 23.5], [0, 0, 1]])


def _plane(z: float, half: float, n: int = 16, colour=(128, 128, 128)) -> trimesh.Trimesh:
    """An n x n grid of quads at depth ``z`` facing the origin (OpenCV camera at identity)."""
    xs = np.linspace(-half, half, n + 1)
    gx, gy = np.meshgrid(xs, xs)
    vertices = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)], -1)
    faces = []
    for r in range(n):
        for c in range(n):
            a = r * (n + 1) + c
            faces += [[a, a + n + 1, a + 1], [a + 1, a + n + 1, a + n + 2]]
    mesh = trimesh.Trimesh(vertices, np.array(faces), process=False)
    mesh.visual.vertex_colors = np.tile([*colour, 255], (len(vertices), 1))
    return mesh


def _photo(h: int = 48, w: int = 64) -> np.ndarray:
    y, x = np.mgrid[0:h, 0:w]
    return np.stack([x * 4 % 256, y * 5 % 256, (x + y) * 2 % 256], -1).astype(np.uint8)


def test_texels_are_on_their_triangles_and_the_atlas_in_the_unit_square():
    mesh = _plane(2.0, 1.0, n=4)
    cut, uv = unwrap(mesh)
    assert len(cut.faces) == len(mesh.faces) and uv.min() >= 0 and uv.max() <= 1
    rows, cols, points, normals = texel_points(cut, uv, 64)
    assert len(set(zip(rows.tolist(), cols.tolist(), strict=True))) == len(rows) > 500  # one texel each
    assert np.allclose(points[:, 2], 2.0) and np.abs(points[:, :2]).max() <= 1.0 + 1e-9
    assert np.allclose(np.abs(normals[:, 2]), 1.0)


def test_a_baked_atlas_gives_back_the_photo():
    photo = _photo()
    mesh = _plane(2.0, 1.2, n=24)
    cut, uv = unwrap(mesh)
    atlas, seen = bake(cut, uv, [photo], K[None], np.eye(4)[None], TextureConfig(size=512))
    assert seen > 0.5
    again, mask = render_texture(cut, uv, atlas, K, np.eye(4), 64, 48)
    assert mask.mean() > 0.9 and psnr(again, photo, mask) > 25.0
    # vertex colours (flat grey) are far from it: the texture carries the photo's detail
    grey = np.full_like(photo, 128)
    assert psnr(again, photo, mask) > psnr(grey, photo, mask) + 10
    out = textured(cut, uv, atlas)
    assert isinstance(out.visual, trimesh.visual.TextureVisuals) and out.visual.uv.shape == (
        len(out.vertices),
        2,
    )


def test_a_hidden_surface_takes_its_colour_from_a_view_that_sees_it():
    back = _plane(3.0, 0.4, n=4)
    front = _plane(2.0, 0.6, n=4)  # hides the back plane from the camera at the origin
    mesh = trimesh.util.concatenate([back, front])
    cut, uv = unwrap(mesh)
    red = np.zeros((48, 64, 3), np.uint8)
    red[..., 0] = 255
    blue = np.zeros((48, 64, 3), np.uint8)
    blue[..., 2] = 255
    # the second camera sits between the planes, looking at the back one
    beside = np.eye(4)
    beside[2, 3] = 2.1
    # (no exposure gains: the flat grey vertex colours are no reference for pure red and blue views)
    config = TextureConfig(size=256, gains=False)
    atlas, _ = bake(cut, uv, [red, blue], np.stack([K, K]), np.stack([np.eye(4), beside]), config)
    rows, cols, points, _ = texel_points(cut, uv, 256)
    on_back = points[:, 2] > 2.9
    seen_back = atlas[rows[on_back], cols[on_back]]
    assert (seen_back[:, 2] > 200).mean() > 0.8  # blue: from the view that sees it (edge texels: grey)
    assert (seen_back[:, 0] > 200).mean() == 0.0  # never red: the first camera's view of it is blocked
    on_front = points[:, 2] < 2.1
    assert (atlas[rows[on_front], cols[on_front], 0] > 200).mean() > 0.9  # red: the first camera's


def test_exposure_gains_bring_a_darker_photo_to_the_others_and_the_vertex_colours():
    photo = _photo()
    mesh = _plane(2.0, 1.2, n=24)
    mesh.visual.vertex_colors = np.tile([128, 128, 128, 255], (len(mesh.vertices), 1)).astype(np.uint8)
    cut, uv = unwrap(mesh)
    dark = (photo * 0.5).astype(np.uint8)  # the same view, exposed a stop lower
    views, poses = [photo, dark], np.stack([np.eye(4), np.eye(4)])
    scores = {}
    for gains in (False, True):
        atlas, _ = bake(cut, uv, views, np.stack([K, K]), poses, TextureConfig(size=512, gains=gains))
        again, mask = render_texture(cut, uv, atlas, K, np.eye(4), 64, 48)
        scores[gains] = psnr(again, photo, mask)
    assert scores[True] > scores[False] + 3.0, scores
    assert np.allclose(texture.exposure_gain(np.full((50, 3), 60.0), np.full((50, 3), 120.0)), 121 / 61)
    assert (texture.exposure_gain(np.full((5, 3), 60.0), np.full((5, 3), 120.0)) == 1).all()  # too few
