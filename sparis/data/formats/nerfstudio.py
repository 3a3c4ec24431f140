"""nerfstudio ``transforms.json``: OpenGL camera axes and pixel centres at +0.5 (nerfstudio's convention)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset
from sparis.geometry.conventions import HALF_PIXEL_CONVENTION_SHIFT, opengl_to_opencv_c2w

FILENAME = "transforms.json"


def write_transforms(dataset: Dataset) -> Path:
    """Write ``transforms.json`` with per-frame intrinsics and OpenGL-axes ``transform_matrix``."""
    frames = []
    for f in dataset.frames:
        K = np.asarray(f.K, dtype=float)
        frame = {
            "file_path": f.image,
            "transform_matrix": opengl_to_opencv_c2w(f.c2w).tolist(),
            "fl_x": K[0, 0],
            "fl_y": K[1, 1],
            # Ours has the first pixel centre at 0, nerfstudio's at 0.5.
            "cx": K[0, 2] - HALF_PIXEL_CONVENTION_SHIFT,
            "cy": K[1, 2] - HALF_PIXEL_CONVENTION_SHIFT,
            "w": f.width,
            "h": f.height,
        }
        if f.depth:
            frame["depth_file_path"] = f.depth
        if f.normal:
            frame["normal_file_path"] = f.normal
        frames.append(frame)
    doc = {"camera_model": "OPENCV", "k1": 0.0, "k2": 0.0, "p1": 0.0, "p2": 0.0, "frames": frames}
    path = Path(dataset.root) / FILENAME
    path.write_text(json.dumps(doc, indent=1))
    return path
