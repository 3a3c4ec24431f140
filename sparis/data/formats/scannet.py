"""ScanNet exports (SensReader layout): ``color/N.jpg``, ``pose/N.txt``, ``intrinsic/intrinsic_color.txt``,
optional ``depth/N.png`` (16-bit millimetres). Poses are camera-to-world with OpenCV axes already.
Frames sort numerically; frames whose pose is not finite (ScanNet marks lost tracking with ``-inf``)
are skipped and listed in ``source["skipped"]``. Sensor depth is kept only where its size matches the
colour image (ScanNet's raw 640x480 depth has its own intrinsics)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image as PILImage

from sparis.data.dataset import Dataset, Frame
from sparis.data.errors import DatasetError


def _load_matrix(path: Path, shape: tuple[int, int]) -> np.ndarray:
    try:
        arr = np.loadtxt(path, dtype=np.float64)
    except FileNotFoundError:
        raise DatasetError("missing_file", "file not found", file=path) from None
    except ValueError as err:
        raise DatasetError("invalid_field", f"not a matrix of numbers ({err})", file=path) from None
    if arr.shape != shape:
        raise DatasetError(
            "invalid_field", f"expected a {shape[0]}x{shape[1]} matrix, got {arr.shape}", file=path
        )
    return arr


def _numeric_key(path: Path) -> tuple[int, str]:
    digits = "".join(ch for ch in path.stem if ch.isdigit())
    return (int(digits) if digits else -1, path.stem)


def read_scannet(root: Path) -> Dataset:
    root = Path(root)
    K = _load_matrix(root / "intrinsic" / "intrinsic_color.txt", (4, 4))[:3, :3]
    images = sorted(
        [p for p in (root / "color").iterdir() if p.suffix.lower() in (".jpg", ".jpeg", ".png")],
        key=_numeric_key,
    )
    if not images:
        raise DatasetError("no_views", "no images in color/", file=root / "color")
    frames, skipped, depth_skipped = [], [], 0
    for img in images:
        pose_file = root / "pose" / f"{img.stem}.txt"
        if not pose_file.exists():
            raise DatasetError("count_mismatch", f"no pose for image {img.name}", file=pose_file)
        c2w = _load_matrix(pose_file, (4, 4))
        if not np.isfinite(c2w).all():
            skipped.append(img.stem)
            continue
        with PILImage.open(img) as im:
            width, height = im.size
        depth = root / "depth" / f"{img.stem}.png"
        depth_rel = None
        if depth.exists():
            with PILImage.open(depth) as dm:
                if dm.size == (width, height):
                    depth_rel = f"depth/{depth.name}"
                else:
                    depth_skipped += 1
        frames.append(Frame(img.stem, f"color/{img.name}", K.copy(), c2w, width, height, depth=depth_rel))
    source = {"format": "scannet", "conversions": [], "skipped": skipped}
    if depth_skipped:
        source["depth_skipped"] = f"{depth_skipped} sensor depth maps differ in size from the colour images"
    return Dataset(root, frames, None, source, depth_scale=1000.0)
