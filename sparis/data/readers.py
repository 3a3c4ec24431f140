"""Readers of a dataset's pixel and mesh files: images, depth maps, meshes; each a clear
:class:`~sparis.data.errors.DatasetError` (naming the file) instead of a decoder's exception. Normal
maps have their format module (``formats/normals.py``). The service's API process validates uploads
with :func:`read_image`, so OpenCV and trimesh load only in the readers that need them."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PIL import Image as PILImage

from sparis.data.errors import DatasetError

if TYPE_CHECKING:
    import trimesh

    from sparis.data.dataset import Dataset, Frame


def read_image(path: Path, max_pixels: int | None = None) -> np.ndarray:
    """Decode an image fully as ``(H, W, 3)`` uint8 RGB; truncated or corrupt files are a clear error."""
    try:
        with PILImage.open(path) as im:
            if max_pixels is not None and im.size[0] * im.size[1] > max_pixels:
                raise DatasetError(
                    "image_too_large", f"{im.size[0]}x{im.size[1]} exceeds {max_pixels} pixels", file=path
                )
            return np.asarray(im.convert("RGB"))
    except FileNotFoundError:
        raise DatasetError("missing_file", "file not found", file=path) from None
    except (OSError, PILImage.DecompressionBombError, ValueError, SyntaxError) as err:
        raise DatasetError("unreadable_image", f"cannot decode image ({err})", file=path) from None


def read_depth(path: Path, depth_scale: float) -> np.ndarray:
    """A z-depth map in metres from ``.npy`` (float, metres) or a 16-bit PNG (value / ``depth_scale``)."""
    import cv2

    if path.suffix == ".npy":
        try:
            return np.load(path).astype(np.float32)
        except (ValueError, OSError) as err:
            raise DatasetError("invalid_field", f"not a readable .npy ({err})", file=path) from None
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if raw is None or raw.ndim != 2:
        raise DatasetError("unreadable_image", "not a single-channel depth image", file=path)
    return raw.astype(np.float32) / np.float32(depth_scale)


def load_mesh(path: Path) -> trimesh.Trimesh:
    """A triangle mesh (PLY/OBJ/...) or a clear error."""
    import trimesh

    try:
        mesh = trimesh.load(path, force="mesh")
    except Exception as err:  # trimesh raises many kinds for bad files
        raise DatasetError("invalid_field", f"cannot read mesh ({err})", file=path) from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise DatasetError("invalid_field", "no triangles in mesh", file=path)
    return mesh


def read_frame_maps(dataset: Dataset, frame: Frame, width: int, height: int) -> dict[str, np.ndarray]:
    """The frame's depth (metres), normal and mask maps, those it has, decoded and checked against the
    image size: ``{"depth": (H, W), "normals": (H, W, 3), "mask": (H, W) uint8}``."""
    from sparis.data.errors import resolve_inside
    from sparis.data.formats.normals import read_normal_png

    readers = {
        "depth": lambda p: read_depth(p, dataset.depth_scale),
        "normals": read_normal_png,
        "mask": lambda p: (read_image(p)[..., 0] > 0).astype(np.uint8),
    }
    out = {}
    for kind, reader in readers.items():
        rel = getattr(frame, "normal" if kind == "normals" else kind)
        if rel is None:
            continue
        arr = reader(resolve_inside(dataset.root, rel, file=dataset.root, field=f"{frame.name}.{kind}"))
        if arr.shape[:2] != (height, width):
            raise DatasetError(
                "image_size_mismatch",
                f"{kind} map is {arr.shape[1]}x{arr.shape[0]}, image is {width}x{height}",
                file=dataset.root / rel,
            )
        out[kind] = arr
    return out


def check_frame_maps(dataset: Dataset, frame: Frame, width: int, height: int) -> None:
    """What :func:`read_frame_maps` would refuse, without decoding into OpenCV (the service's API process
    stays free of it): each map file readable (``.npy`` header, or an image PIL can decode) at the
    image's size, else :class:`DatasetError` naming the file."""
    from sparis.data.errors import resolve_inside

    for kind in ("depth", "normal", "mask"):
        rel = getattr(frame, kind)
        if rel is None:
            continue
        path = resolve_inside(dataset.root, rel, file=dataset.root, field=f"{frame.name}.{kind}")
        if path.suffix == ".npy":
            try:
                shape = np.load(path, mmap_mode="r").shape
            except (ValueError, OSError) as err:
                raise DatasetError("invalid_field", f"not a readable .npy ({err})", file=path) from None
        else:
            try:
                with PILImage.open(path) as im:
                    im.load()
                    shape = (im.height, im.width)
            except FileNotFoundError:
                raise DatasetError("missing_file", "file not found", file=path) from None
            except (OSError, PILImage.DecompressionBombError, ValueError, SyntaxError) as err:
                raise DatasetError(
                    "unreadable_image", f"cannot decode {kind} map ({err})", file=path
                ) from None
        if tuple(shape[:2]) != (height, width):
            raise DatasetError(
                "image_size_mismatch",
                f"{kind} map is {shape[1]}x{shape[0]}, image is {width}x{height}",
                file=path,
            )
