"""Normal maps as 16-bit PNG: each component n in [-1, 1] stored as round((n + 1) / 2 * 65535)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from sparis.data.errors import DatasetError

_MAX = 65535.0


def write_normal_png(path: Path, normals: np.ndarray) -> None:
    """Write ``(H, W, 3)`` unit normals (camera frame, OpenCV axes) as an RGB 16-bit PNG (R = x)."""
    encoded = np.round((np.clip(normals, -1.0, 1.0) + 1.0) / 2.0 * _MAX).astype(np.uint16)
    if not cv2.imwrite(str(path), encoded[..., ::-1]):
        raise OSError(f"could not write {path}")


def read_normal_png(path: Path) -> np.ndarray:
    """Read a normal map written by :func:`write_normal_png` -> ``(H, W, 3)`` float32, renormalised."""
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if raw is None or raw.ndim != 3 or raw.dtype != np.uint16:
        raise DatasetError("unreadable_image", "not a 16-bit RGB normal map (docs/formats.md)", file=path)
    n = raw[..., ::-1].astype(np.float32) / _MAX * 2.0 - 1.0
    return n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-8)
