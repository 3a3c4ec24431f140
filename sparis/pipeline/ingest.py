"""Stage ``input``: decode, undistort and store a dataset's images, cameras, extras and GT mesh."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from sparis.data.bundle import Bundle
from sparis.data.dataset import Dataset, Frame
from sparis.data.errors import DatasetError, resolve_inside
from sparis.data.readers import load_mesh, read_frame_maps, read_image


def _undistort_maps(frame: Frame) -> tuple[np.ndarray, np.ndarray] | None:
    if frame.distortion is None:
        return None
    return cv2.initUndistortRectifyMap(
        frame.K, frame.distortion, None, frame.K, (frame.width, frame.height), cv2.CV_32FC1
    )


def run_input(
    bundle: Bundle, dataset: Dataset, gt_mesh: Path | None = None, max_pixels: int | None = None
) -> None:
    """Stage ``input``: decode, undistort and store images, cameras, optional extras and the GT mesh."""
    frames = dataset.frames
    w, h = frames[0].width, frames[0].height
    with bundle.write_input(len(frames), w, h) as out:
        extras: dict[str, list[np.ndarray]] = {"depth": [], "normals": [], "mask": []}
        for i, f in enumerate(frames):
            maps = _undistort_maps(f)
            img = read_image(dataset.root / f.image, max_pixels=max_pixels)
            if img.shape[:2] != (h, w):
                raise DatasetError(
                    "image_size_mismatch",
                    f"decoded {img.shape[1]}x{img.shape[0]}, expected {w}x{h}",
                    file=dataset.root / f.image,
                )
            out.image(i, img if maps is None else cv2.remap(img, *maps, cv2.INTER_LINEAR))
            for kind, arr in read_frame_maps(dataset, f, w, h).items():
                extras[kind].append(arr if maps is None else cv2.remap(arr, *maps, cv2.INTER_NEAREST))
        for kind, arrays in extras.items():
            # An extra is kept only when every view has it, so per-view indexing stays simple.
            if arrays and len(arrays) == len(frames):
                out.extra(kind, np.stack(arrays))
        out.cameras(np.stack([f.K for f in frames]), np.stack([f.c2w for f in frames]))
        mesh_path = (
            gt_mesh
            if gt_mesh is not None
            else (
                resolve_inside(dataset.root, dataset.gt_mesh, file=dataset.root, field="gt_mesh")
                if dataset.gt_mesh
                else None
            )
        )
        if mesh_path is not None:
            mesh = load_mesh(Path(mesh_path))
            out.gt_mesh(mesh.vertices, mesh.faces)
        out.describe(
            {
                "names": [f.name for f in frames],
                "files": [f.image for f in frames],
                "width": w,
                "height": h,
                "undistorted": [f.distortion is not None for f in frames],
            },
            {**dataset.source, "root": str(dataset.root)},
        )
