"""Replica renders in the NICE-SLAM layout: ``results/frameNNNNNN.jpg``, ``results/depthNNNNNN.png``
(16-bit, metres x 6553.5) and ``traj.txt`` (one row-major 4x4 camera-to-world pose per line, OpenCV axes).
The files carry no intrinsics: give them, or use the ``replica`` preset (NICE-SLAM's 1200 x 680 renders)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset, Frame, intrinsics
from sparis.data.errors import DatasetError

#: NICE-SLAM's Replica camera: width, height, fx, fy, cx, cy.
PRESETS = {"replica": (1200, 680, 600.0, 600.0, 599.5, 339.5)}
DEPTH_SCALE = 6553.5


def read_replica(
    root: Path, camera: tuple[int, int, float, float, float, float] | str = "replica"
) -> Dataset:
    root = Path(root)
    if isinstance(camera, str):
        if camera not in PRESETS:
            raise DatasetError(
                "invalid_field",
                f"unknown intrinsics preset {camera!r} (have {list(PRESETS)})",
                field="intrinsics",
            )
        camera = PRESETS[camera]
    width, height, fx, fy, cx, cy = camera
    traj = root / "traj.txt"
    try:
        rows = np.loadtxt(traj, dtype=np.float64, ndmin=2)
    except FileNotFoundError:
        raise DatasetError("missing_file", "file not found", file=traj) from None
    except ValueError as err:
        raise DatasetError("invalid_field", f"not rows of 16 numbers ({err})", file=traj) from None
    if rows.shape[1] != 16:
        raise DatasetError("invalid_field", f"expected 16 numbers per line, got {rows.shape[1]}", file=traj)
    images = sorted((root / "results").glob("frame*.jpg")) or sorted((root / "results").glob("frame*.png"))
    if len(images) != len(rows):
        raise DatasetError(
            "count_mismatch", f"{len(rows)} poses but {len(images)} images in results/", file=traj
        )
    K = intrinsics(fx, fy, cx, cy)
    frames = []
    for img, row in zip(images, rows, strict=True):
        index = img.stem.removeprefix("frame")
        depth = root / "results" / f"depth{index}.png"
        frames.append(
            Frame(
                img.stem,
                f"results/{img.name}",
                K.copy(),
                row.reshape(4, 4),
                int(width),
                int(height),
                depth=f"results/{depth.name}" if depth.exists() else None,
            )
        )
    source = {"format": "replica", "conversions": [], "intrinsics": list(camera)}
    return Dataset(root, frames, None, source, depth_scale=DEPTH_SCALE)
