"""MonoSDF / IDR ``cameras.npz``: ``world_mat_i`` (the 4x4 projection ``K [R | t]`` from the world) and
``scale_mat_i`` (normalised -> world). Poses are recovered in the world frame of ``world_mat`` by
decomposing the projection (OpenCV axes; IDR's pixel centres are at integer coordinates, as ours).
Images are ``image/`` (IDR) or ``*_rgb.png`` (MonoSDF) in sorted order; ``scale_mat_0`` is recorded."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image as PILImage

from sparis.data.dataset import Dataset, Frame
from sparis.data.errors import DatasetError

FILENAME = "cameras.npz"


def decompose_projection(P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(3, 4)`` projection -> ``K (3, 3)`` and camera-to-world ``(4, 4)`` (OpenCV axes)."""
    import cv2  # here, not at import: the service's API process validates datasets without OpenCV

    K, R, centre, *_ = cv2.decomposeProjectionMatrix(np.asarray(P, dtype=np.float64))
    K = K / K[2, 2]
    c2w = np.eye(4)
    c2w[:3, :3] = R.T
    c2w[:3, 3] = (centre[:3] / centre[3]).ravel()
    return K, c2w


def _images(root: Path) -> list[Path]:
    for pattern in ("image/*.png", "image/*.jpg", "*_rgb.png", "rgb/*.png"):
        found = sorted(root.glob(pattern))
        if found:
            return found
    return []


def read_monosdf(root: Path) -> Dataset:
    root = Path(root)
    path = root / FILENAME
    try:
        cams = dict(np.load(path))
    except FileNotFoundError:
        raise DatasetError("missing_file", "file not found", file=path) from None
    except (ValueError, OSError) as err:
        raise DatasetError("invalid_field", f"not a readable .npz ({err})", file=path) from None
    images = _images(root)
    n = len([k for k in cams if k.startswith("world_mat_") and not k.startswith("world_mat_inv")])
    if n != len(images):
        raise DatasetError("count_mismatch", f"{n} world_mat entries but {len(images)} images", file=path)
    frames = []
    for i, img in enumerate(images):
        key = f"world_mat_{i}"
        if key not in cams:
            raise DatasetError("invalid_field", "missing", file=path, field=key)
        P = np.asarray(cams[key], dtype=np.float64)
        if P.shape not in ((4, 4), (3, 4)) or not np.isfinite(P).all():
            raise DatasetError(
                "non_finite_pose" if P.shape in ((4, 4), (3, 4)) else "invalid_field",
                "expected a finite 3x4 or 4x4 projection",
                file=path,
                field=key,
            )
        K, c2w = decompose_projection(P[:3, :4])
        with PILImage.open(img) as im:
            width, height = im.size
        frames.append(Frame(img.stem.removesuffix("_rgb"), str(img.relative_to(root)), K, c2w, width, height))
    source: dict = {"format": "monosdf", "conversions": ["decomposed world_mat into K and camera-to-world"]}
    if "scale_mat_0" in cams:
        source["scale_mat"] = np.asarray(cams["scale_mat_0"], dtype=float).tolist()
    return Dataset(root, frames, None, source)


def write_monosdf(dataset: Dataset, folder: Path) -> None:
    """Write ``cameras.npz`` (identity ``scale_mat``) for the dataset's frames, in their order."""
    out: dict[str, Any] = {}
    for i, f in enumerate(dataset.frames):
        P = np.eye(4)
        P[:3, :4] = np.asarray(f.K) @ np.linalg.inv(f.c2w)[:3, :4]
        out[f"world_mat_{i}"] = P
        out[f"scale_mat_{i}"] = np.eye(4)
    np.savez(Path(folder) / FILENAME, **out)
