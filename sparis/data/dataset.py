"""A dataset on disk after import: frames with canonical cameras (see ``sparis.geometry.conventions``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class Frame:
    """One posed image. ``K``: ``(3, 3)`` pixels, our pixel-centre convention; ``c2w``: ``(4, 4)`` OpenCV
    axes, metres. Paths are relative to the dataset root."""

    name: str
    image: str
    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int
    depth: str | None = None  #: z-depth map, metres (``.npy`` float32; 0 = no hit)
    normal: str | None = None  #: camera-frame normal map (16-bit PNG, see docs/formats.md)


@dataclass
class Dataset:
    """Frames of a scene, where they live, and what is known besides (GT mesh, provenance)."""

    root: Path
    frames: list[Frame]
    gt_mesh: str | None = None
    source: dict = field(default_factory=dict)
