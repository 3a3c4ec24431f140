"""Small mesh utilities shared by extraction and evaluation."""

from __future__ import annotations

import numpy as np
import trimesh


def component_labels(mesh: trimesh.Trimesh) -> np.ndarray:
    """``(F,)`` connected-component label of each face (faces sharing an edge are connected).

    From the face adjacency graph: ``mesh.split`` builds every part and takes minutes on noisy meshes.
    """
    if len(mesh.faces) == 0:
        return np.zeros(0, dtype=np.int64)
    return trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))


def submesh(mesh: trimesh.Trimesh, keep: np.ndarray) -> trimesh.Trimesh:
    """The faces of ``mesh`` where ``keep`` is True (vertices re-indexed)."""
    out = mesh.submesh([np.flatnonzero(keep)], append=True) if keep.any() else trimesh.Trimesh()
    assert isinstance(out, trimesh.Trimesh)
    return out
