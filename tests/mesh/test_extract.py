import numpy as np
import trimesh

from sparis.mesh.extract import extract_surface, remove_small_components, search_box


def test_marching_cubes_recovers_a_sphere_with_normals_into_free_space():
    def sdf(x):  # free space outside a sphere of radius 0.5 (positive outside)
        return x.norm(dim=-1) - 0.5

    mesh = extract_surface(sdf, np.full(3, -1.0), np.full(3, 1.0), resolution=64)
    r = np.linalg.norm(mesh.vertices, axis=1)
    assert np.abs(r - 0.5).max() < 0.01
    outward = (mesh.face_normals * mesh.triangles_center).sum(1)
    assert (outward > 0).mean() > 0.99  # normals point where the SDF grows: into free space


def test_blocks_far_from_the_surface_are_skipped_without_losing_it():
    calls = []

    def sdf(x):
        calls.append(len(x))
        return x.norm(dim=-1) - 0.1

    mesh = extract_surface(sdf, np.full(3, -1.0), np.full(3, 1.0), resolution=256)
    assert np.abs(np.linalg.norm(mesh.vertices, axis=1) - 0.1).max() < 0.01
    assert sum(calls) < 0.5 * 257**3  # most of the 256^3 grid was never evaluated


def test_small_components_are_dropped():
    big = trimesh.creation.icosphere(subdivisions=3)
    small = trimesh.creation.icosphere(subdivisions=0, radius=0.1).apply_translation([3, 0, 0])
    cleaned = remove_small_components(trimesh.util.concatenate([big, small]), 0.05)
    assert len(cleaned.faces) == len(big.faces)


def test_search_box_is_the_union_of_each_kinds_padded_box_inside_the_cube():
    grid = np.stack(np.meshgrid(*[np.linspace(0, 1, 10)] * 3), -1).reshape(-1, 3)  # [0, 1]^3
    side = grid * [1.0, 0.5, 0.5] + [2.0, 0, 0]  # [2, 3] x [0, 0.5]^2
    lo, hi = search_box([grid, side], bound=3.0, min_points=100, quantile=0.0)
    # each grows by 0.1 of its size + 0.05: [-0.15, 1.15]^3 and [1.85, 3.15] x [-0.1, 0.6]^2; x clipped
    np.testing.assert_allclose(lo, [-0.15, -0.15, -0.15])
    np.testing.assert_allclose(hi, [3.0, 1.15, 1.15])
    # a set under min_points counts for nothing; no set at all: the whole cube
    lo, hi = search_box([grid, side[:5]], bound=3.0, min_points=100, quantile=0.0)
    np.testing.assert_allclose(hi, [1.15, 1.15, 1.15])
    lo, hi = search_box([side[:5]], bound=3.0, min_points=100)
    assert lo.tolist() == [-3.0] * 3 and hi.tolist() == [3.0] * 3


def test_search_box_ignores_a_few_far_points():
    rng = np.random.default_rng(0)
    pts = np.concatenate([rng.uniform(0, 1, (2000, 3)), [[9.0, 9.0, 9.0]]])
    lo, hi = search_box([pts], bound=10.0, min_points=100)
    assert np.all(hi < 1.2) and np.all(lo > -0.2)
