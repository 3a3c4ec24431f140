"""The native input format: a folder with ``sparis.json`` beside the images (see docs/formats.md)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset, Frame, parse_matrix
from sparis.data.errors import DatasetError

FILENAME = "sparis.json"
FORMAT = "sparis-dataset"
VERSION = 1
#: header fields with the one value this version reads (written by :func:`write_native`)
HEADER = {
    "version": VERSION,
    "units": "metres",
    "camera_axes": "opencv",
    "pose": "camera_to_world",
    "pixel_centre": 0.0,
    "depth": "z",
}


def write_native(dataset: Dataset) -> Path:
    """Write ``dataset.root / sparis.json`` describing frames already saved under the root."""
    doc = {
        "format": FORMAT,
        **HEADER,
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
                **({"mask": f.mask} if f.mask else {}),
                **({"distortion": np.asarray(f.distortion).tolist()} if f.distortion is not None else {}),
            }
            for f in dataset.frames
        ],
        **({"gt_mesh": dataset.gt_mesh} if dataset.gt_mesh else {}),
        "source": dataset.source,
    }
    path = Path(dataset.root) / FILENAME
    path.write_text(json.dumps(doc, indent=1))
    return path


def load_json(path: Path) -> dict:
    """A JSON object from a file, or a :class:`DatasetError` naming the file."""
    try:
        doc = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise DatasetError("missing_file", "file not found", file=path) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise DatasetError("invalid_field", f"not valid JSON ({err})", file=path) from None
    if not isinstance(doc, dict):
        raise DatasetError("invalid_field", "expected a JSON object at the top level", file=path)
    return doc


def frame_entries(doc: dict, path: Path) -> list[dict]:
    """The ``frames`` list of a camera file, each entry an object, or a clear error."""
    frames = doc.get("frames")
    if not isinstance(frames, list):
        raise DatasetError("invalid_field", "expected a list of frames", file=path, field="frames")
    for i, f in enumerate(frames):
        if not isinstance(f, dict):
            raise DatasetError("invalid_field", "expected an object", file=path, field=f"frames[{i}]")
    return frames


def read_native(root: Path) -> Dataset:
    """Read a native dataset folder (values are checked by ``sparis.data.validate``)."""
    root = Path(root)
    path = root / FILENAME
    doc = load_json(path)
    if doc.get("format") != FORMAT:
        raise DatasetError("invalid_field", f"must be {FORMAT!r}", file=path, field="format")
    # conventions this reader assumes: any other value would be misread, so it is refused
    for key, value in HEADER.items():
        if key in doc and doc[key] != value:
            raise DatasetError(
                "invalid_field",
                f"must be {value!r} (docs/formats.md), got {doc[key]!r}",
                file=path,
                field=key,
            )
    frames = []
    for i, f in enumerate(frame_entries(doc, path)):
        where = f"frames[{i}]"
        try:
            width, height = int(f["width"]), int(f["height"])
            image = f["image"]
        except KeyError as err:
            raise DatasetError(
                "invalid_field", "missing", file=path, field=f"{where}.{err.args[0]}"
            ) from None
        except (TypeError, ValueError):
            raise DatasetError(
                "invalid_field", "width and height must be integers", file=path, field=where
            ) from None
        dist = f.get("distortion")
        frames.append(
            Frame(
                name=str(f.get("name", Path(str(image)).stem)),
                image=image,
                K=parse_matrix(f.get("K"), (3, 3), file=path, field=f"{where}.K"),
                c2w=parse_matrix(f.get("c2w"), (4, 4), file=path, field=f"{where}.c2w"),
                width=width,
                height=height,
                depth=f.get("depth"),
                normal=f.get("normal"),
                mask=f.get("mask"),
                distortion=None
                if dist is None
                else parse_matrix(dist, (5,), file=path, field=f"{where}.distortion"),
            )
        )
    source = {
        "format": "native",
        "conversions": [],
        **({"origin": doc["source"]} if doc.get("source") else {}),
    }
    return Dataset(root, frames, doc.get("gt_mesh"), source)
