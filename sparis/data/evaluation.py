"""Evaluation-only data beside a dataset: ``eval/cameras.json`` with the true cameras, depth and normal maps.

A realistic capture (``sparis toy --realistic``) gives the method only what a user has: images and
noisy poses. What the evaluation needs besides (the true poses, exact depth and normals) lives in a
sub-folder that no importer reads, so it can never leak into training:

    ROOM/eval/cameras.json     {"format": "sparis-evaluation", "version": 1, "frames": [...]}
    ROOM/eval/depth/0000.npy   z-depth, metres, float32 (0: no surface)
    ROOM/eval/normals/0000.png camera-frame normals (docs/formats.md)

Each frame: ``name``, ``K`` (3x3, pixel centres at integers), ``c2w`` (4x4, OpenCV axes, metres),
``width``, ``height`` and optional ``depth``, ``normal`` (paths relative to ``eval/``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sparis.data.dataset import parse_matrix
from sparis.data.errors import DatasetError, resolve_inside
from sparis.data.formats.native import frame_entries, load_json

FOLDER = "eval"
FILENAME = "cameras.json"
FORMAT = "sparis-evaluation"


@dataclass
class EvalFrame:
    """One view's true camera and its evaluation maps (paths relative to the eval folder)."""

    name: str
    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int
    depth: str | None = None
    normal: str | None = None


@dataclass
class EvalData:
    root: Path
    frames: list[EvalFrame]

    @property
    def K(self) -> np.ndarray:
        return np.stack([f.K for f in self.frames])

    @property
    def c2w(self) -> np.ndarray:
        return np.stack([f.c2w for f in self.frames])

    def index(self, names: list[str]) -> list[int]:
        """Positions of the frames called ``names`` (the views a bundle selected, by name)."""
        where = {f.name: i for i, f in enumerate(self.frames)}
        missing = [n for n in names if n not in where]
        if missing:
            raise DatasetError(
                "invalid_field", f"no evaluation frames named {missing[:3]}", file=self.root / FILENAME
            )
        return [where[n] for n in names]

    def depth_maps(self, views: list[int] | None = None) -> list[np.ndarray] | None:
        """The z-depth maps (metres) of ``views`` (default: all), or None when a frame has none."""
        frames = [self.frames[v] for v in views] if views is not None else self.frames
        if any(f.depth is None for f in frames):
            return None
        out = []
        for f in frames:
            assert f.depth is not None
            path = resolve_inside(self.root, f.depth, file=self.root / FILENAME, field=f"{f.name}.depth")
            out.append(np.load(path).astype(np.float32))
        return out


def write_eval(root: Path, frames: list[EvalFrame], note: str = "") -> Path:
    """Write ``root / cameras.json`` (``root`` is the eval folder; the maps are already saved in it)."""
    doc = {
        "format": FORMAT,
        "version": 1,
        "note": note,
        "camera_axes": "opencv",
        "units": "metres",
        "frames": [
            {
                "name": f.name,
                "K": np.asarray(f.K, dtype=float).tolist(),
                "c2w": np.asarray(f.c2w, dtype=float).tolist(),
                "width": f.width,
                "height": f.height,
                **({"depth": f.depth} if f.depth else {}),
                **({"normal": f.normal} if f.normal else {}),
            }
            for f in frames
        ],
    }
    path = Path(root) / FILENAME
    path.write_text(json.dumps(doc, indent=1))
    return path


def is_eval_folder(path: Path) -> bool:
    file = Path(path) / FILENAME
    if not file.is_file():
        return False
    try:
        return json.loads(file.read_text()).get("format") == FORMAT
    except (OSError, ValueError, AttributeError):
        return False


def read_eval(root: Path) -> EvalData:
    """Read an eval folder (``root`` holds ``cameras.json``), or a clear error naming file and field."""
    root = Path(root)
    path = root / FILENAME
    doc = load_json(path)
    if doc.get("format") != FORMAT:
        raise DatasetError("invalid_field", f"expected format {FORMAT!r}", file=path, field="format")
    frames = []
    for i, f in enumerate(frame_entries(doc, path)):
        where = f"frames[{i}]"
        try:
            name, width, height = str(f["name"]), int(f["width"]), int(f["height"])
        except (KeyError, TypeError, ValueError):
            raise DatasetError(
                "invalid_field", "needs name, width and height", file=path, field=where
            ) from None
        frames.append(
            EvalFrame(
                name,
                parse_matrix(f.get("K"), (3, 3), file=path, field=f"{where}.K"),
                parse_matrix(f.get("c2w"), (4, 4), file=path, field=f"{where}.c2w"),
                width,
                height,
                f.get("depth"),
                f.get("normal"),
            )
        )
    if not frames:
        raise DatasetError("no_views", "no frames", file=path, field="frames")
    return EvalData(root, frames)
