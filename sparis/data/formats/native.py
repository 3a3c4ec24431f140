"""The native input format: a folder with ``sparis.json`` beside the images (see docs/formats.md)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset, Frame

FILENAME = "sparis.json"
FORMAT = "sparis-dataset"
VERSION = 1


def write_native(dataset: Dataset) -> Path:
    """Write ``dataset.root / sparis.json`` describing frames already saved under the root."""
    doc = {
        "format": FORMAT,
        "version": VERSION,
        "units": "metres",
        "camera_axes": "opencv",
        "pose": "camera_to_world",
        "pixel_centre": 0.0,
        "depth": "z",
        "frames": [
            {
                "name": f.name,
                "image": f.image,
                "width": f.width,
                "height": f.height,
                "K": np.asarray(f.K, dtype=float).tolist(),
                "c2w": np.asarray(f.c2w, dtype=float).tolist(),
                **({"depth": f.depth} if f.depth else {}),
                **({"normal": f.normal} if f.normal else {}),
            }
            for f in dataset.frames
        ],
        **({"gt_mesh": dataset.gt_mesh} if dataset.gt_mesh else {}),
        "source": dataset.source,
    }
    path = Path(dataset.root) / FILENAME
    path.write_text(json.dumps(doc, indent=1))
    return path


def read_native(root: Path) -> Dataset:
    """Read a native dataset folder. Validation of the values is the importers' job (issue: bundle)."""
    root = Path(root)
    doc = json.loads((root / FILENAME).read_text())
    if doc.get("format") != FORMAT:
        raise ValueError(f"{root / FILENAME}: field 'format' must be {FORMAT!r}")
    frames = [
        Frame(
            name=f["name"],
            image=f["image"],
            K=np.asarray(f["K"], dtype=np.float64),
            c2w=np.asarray(f["c2w"], dtype=np.float64),
            width=int(f["width"]),
            height=int(f["height"]),
            depth=f.get("depth"),
            normal=f.get("normal"),
        )
        for f in doc["frames"]
    ]
    return Dataset(root, frames, doc.get("gt_mesh"), doc.get("source", {}))
