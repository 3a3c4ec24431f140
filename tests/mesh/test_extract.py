import numpy as np
import trimesh

from sparis.mesh.extract import extract_surface, remove_small_components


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
