"""The codec of the ``mesh`` bundle group (no other module reads or writes it) and mesh files.

Layout (``docs/bundle.md``)::

    mesh/   vertices (N, 3) float64 world frame (metres), faces (M, 3) int64, colours (N, 4) uint8 RGBA;
            attrs: statistics
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import trimesh

from sparis.data.bundle import Bundle, read_array, write_array

MESH = "mesh"
FORMATS = (".ply", ".obj", ".glb")


def write_mesh(
    bundle: Bundle,
    mesh: trimesh.Trimesh,
    statistics: dict[str, Any],
    config: dict[str, Any] | None = None,
    **info: Any,
) -> None:
    """Stage ``mesh``: the extracted mesh (world frame), its statistics and the extraction's config."""
    with bundle.stage(MESH, **info) as g:
        g.attrs["config"] = config or {}
        write_array(g, "vertices", np.asarray(mesh.vertices, dtype=np.float64).reshape(-1, 3))
        write_array(g, "faces", np.asarray(mesh.faces, dtype=np.int64).reshape(-1, 3))
        visual = mesh.visual
        has = len(mesh.faces) and isinstance(visual, trimesh.visual.ColorVisuals)
        colours = visual.vertex_colors if has else np.zeros((len(mesh.vertices), 4), np.uint8)  # type: ignore[union-attr]
        write_array(g, "colours", np.asarray(colours, dtype=np.uint8).reshape(-1, 4))
        g.attrs["statistics"] = statistics


def read_mesh(bundle: Bundle) -> trimesh.Trimesh:
    """The mesh stage's mesh (an empty mesh when extraction found no surface)."""
    g = bundle.require(MESH)
    faces = read_array(g, "faces")
    if len(faces) == 0:
        return trimesh.Trimesh()
    return trimesh.Trimesh(
        read_array(g, "vertices"), faces, vertex_colors=read_array(g, "colours"), process=False
    )


def export_mesh(mesh: trimesh.Trimesh, path: Path) -> Path:
    """Write PLY, OBJ or GLB by the file's suffix."""
    path = Path(path)
    if path.suffix.lower() not in FORMATS:
        raise ValueError(f"{path}: mesh format must be .ply, .obj or .glb")
    mesh.export(path)
    return path
