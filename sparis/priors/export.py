"""Write the triangulated prior points as a PLY point cloud a user can look at."""

from __future__ import annotations

from pathlib import Path

import numpy as np

_FIELDS = [
    ("x", "<f8", "double"),
    ("y", "<f8", "double"),
    ("z", "<f8", "double"),
    ("certainty", "<f4", "float"),
    ("weight", "<f4", "float"),
    ("view", "<i4", "int"),
    ("kind", "u1", "uchar"),
    ("red", "u1", "uchar"),
    ("green", "u1", "uchar"),
    ("blue", "u1", "uchar"),
]


def write_points_ply(
    path: Path,
    points: np.ndarray,
    certainty: np.ndarray,
    weight: np.ndarray,
    view: np.ndarray,
    colours: np.ndarray,
    kind: np.ndarray | None = None,
) -> Path:
    """Binary little-endian PLY with per-vertex ``certainty``, ``weight``, ``view``, ``kind`` and colour.

    Args:
        points: ``(N, 3)`` world frame, metres; certainty, weight: ``(N,)``; view: ``(N,)`` reference view;
        colours: ``(N, 3)`` uint8 RGB; kind: ``(N,)`` index into the prior set's kinds (0 triangulated,
            1 plane; default all 0).
    """
    data = np.zeros(len(points), dtype=[(name, dt) for name, dt, _ in _FIELDS])
    data["x"], data["y"], data["z"] = points[:, 0], points[:, 1], points[:, 2]
    data["certainty"], data["weight"], data["view"] = certainty, weight, view
    data["kind"] = 0 if kind is None else kind
    data["red"], data["green"], data["blue"] = colours[:, 0], colours[:, 1], colours[:, 2]
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(points)}"]
    header += [f"property {ply} {name}" for name, _, ply in _FIELDS]
    header += ["end_header"]
    path = Path(path)
    with open(path, "wb") as fh:
        fh.write(("\n".join(header) + "\n").encode("ascii"))
        fh.write(data.tobytes())
    return path
