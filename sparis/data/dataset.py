"""A dataset after import: frames with canonical cameras (see ``sparis.geometry.conventions``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sparis.data.errors import DatasetError


@dataclass
class Frame:
    """One posed image. ``K``: ``(3, 3)`` pixels, our pixel-centre convention; ``c2w``: ``(4, 4)`` OpenCV
    axes, metres (or the source's units, see ``Dataset.source``). Paths are relative to the dataset root."""

    name: str
    image: str
    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int
    depth: str | None = None  #: z-depth map, metres (``.npy`` float32 or 16-bit PNG with ``depth_scale``)
    normal: str | None = None  #: camera-frame normal map (16-bit PNG, see docs/formats.md)
    mask: str | None = None  #: 8-bit mask, non-zero = valid pixel
    distortion: np.ndarray | None = None  #: OpenCV ``(k1, k2, p1, p2, k3)``; None = none


@dataclass
class Dataset:
    """Frames of a scene, where they live, and what is known besides (GT mesh, provenance).

    ``source`` records the format and every conversion the importer applied, so a bundle can say where its
    cameras came from; ``depth_scale`` divides 16-bit depth PNG values to give metres.
    """

    root: Path
    frames: list[Frame]
    gt_mesh: str | None = None
    source: dict = field(default_factory=dict)
    depth_scale: float = 1000.0


def parse_matrix(value: object, shape: tuple[int, ...], *, file: str | Path, field: str) -> np.ndarray:
    """A JSON-ish nested list as a float64 array of ``shape``; a clear error otherwise (NaN passes)."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise DatasetError(
            "invalid_field",
            f"expected a {'x'.join(map(str, shape))} matrix of numbers",
            file=file,
            field=field,
        ) from None
    if arr.shape != shape:
        raise DatasetError(
            "invalid_field", f"expected shape {shape}, got {arr.shape}", file=file, field=field
        )
    return arr


def intrinsics(fx: float, fy: float, cx: float, cy: float) -> np.ndarray:
    """``(3, 3)`` K from focal lengths and principal point (pixels)."""
    return np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
