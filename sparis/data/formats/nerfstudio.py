"""nerfstudio ``transforms.json``: OpenGL camera axes, pixel centres at +0.5, optional ``applied_transform``.

Reading converts to our conventions: ``c2w = inv(applied) @ transform_matrix @ diag(1, -1, -1, 1)`` and
``cx = cx_ns - 0.5``. Camera models PINHOLE, SIMPLE_PINHOLE and OPENCV (radial-tangential distortion,
undistorted when the bundle is written) are accepted; fisheye and equirectangular ones are refused.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset, Frame, intrinsics, parse_matrix
from sparis.data.errors import DatasetError
from sparis.data.formats.native import frame_entries, load_json
from sparis.geometry.conventions import HALF_PIXEL_CONVENTION_SHIFT, opengl_to_opencv_c2w

FILENAME = "transforms.json"
SUPPORTED_MODELS = ("PINHOLE", "SIMPLE_PINHOLE", "OPENCV")
_DIST_KEYS = ("k1", "k2", "p1", "p2", "k3")


def write_transforms(dataset: Dataset, path: Path | None = None) -> Path:
    """Write ``transforms.json`` (per-frame intrinsics, OpenGL-axes ``transform_matrix``)."""
    frames = []
    for f in dataset.frames:
        K = np.asarray(f.K, dtype=float)
        frame = {
            "file_path": f.image,
            "transform_matrix": opengl_to_opencv_c2w(f.c2w).tolist(),
            "fl_x": K[0, 0],
            "fl_y": K[1, 1],
            # Ours has the first pixel centre at 0, nerfstudio's at 0.5.
            "cx": K[0, 2] - HALF_PIXEL_CONVENTION_SHIFT,
            "cy": K[1, 2] - HALF_PIXEL_CONVENTION_SHIFT,
            "w": f.width,
            "h": f.height,
        }
        if f.distortion is not None:
            frame.update(dict(zip(_DIST_KEYS, np.asarray(f.distortion, dtype=float).tolist(), strict=True)))
        for key, value in (
            ("depth_file_path", f.depth),
            ("normal_file_path", f.normal),
            ("mask_path", f.mask),
        ):
            if value:
                frame[key] = value
        frames.append(frame)
    doc = {"camera_model": "OPENCV", "frames": frames}
    path = Path(path) if path else Path(dataset.root) / FILENAME
    path.write_text(json.dumps(doc, indent=1))
    return path


def _number(doc: dict, frame: dict, key: str, file: Path, where: str, default: float | None = None) -> float:
    value = frame.get(key, doc.get(key, default))
    if value is None:
        raise DatasetError(
            "invalid_field",
            "missing (neither in the frame nor at the top level)",
            file=file,
            field=f"{where}.{key}",
        )
    try:
        return float(value)
    except (TypeError, ValueError):
        raise DatasetError(
            "invalid_field", f"expected a number, got {value!r}", file=file, field=f"{where}.{key}"
        ) from None


def read_transforms(root: Path, path: Path | None = None) -> Dataset:
    """Read a nerfstudio dataset folder (``root / transforms.json`` unless ``path`` is given)."""
    root = Path(root)
    path = Path(path) if path else root / FILENAME
    doc = load_json(path)
    conversions = ["camera axes OpenGL -> OpenCV", "principal point -0.5 px (pixel centre convention)"]
    applied = np.eye(4)
    if "applied_transform" in doc:
        applied[:3, :] = parse_matrix(doc["applied_transform"], (3, 4), file=path, field="applied_transform")
        conversions.append("undid applied_transform (poses back in the source's original world frame)")
    inv_applied = np.linalg.inv(applied)
    frames = []
    for i, f in enumerate(frame_entries(doc, path)):
        where = f"frames[{i}]"
        model = str(f.get("camera_model", doc.get("camera_model", "OPENCV")))
        if model not in SUPPORTED_MODELS:
            raise DatasetError(
                "unsupported_camera_model",
                f"{model!r} is not supported (use one of {', '.join(SUPPORTED_MODELS)})",
                file=path,
                field=f"{where}.camera_model",
            )
        if "file_path" not in f:
            raise DatasetError("invalid_field", "missing", file=path, field=f"{where}.file_path")
        fx = _number(doc, f, "fl_x", path, where)
        fy = _number(doc, f, "fl_y", path, where, default=fx)
        cx = _number(doc, f, "cx", path, where) + HALF_PIXEL_CONVENTION_SHIFT
        cy = _number(doc, f, "cy", path, where) + HALF_PIXEL_CONVENTION_SHIFT
        width, height = int(_number(doc, f, "w", path, where)), int(_number(doc, f, "h", path, where))
        dist = np.array([_number(doc, f, k, path, where, default=0.0) for k in _DIST_KEYS])
        if "k4" in f or "k4" in doc:
            if _number(doc, f, "k4", path, where, default=0.0) != 0.0:
                raise DatasetError(
                    "unsupported_camera_model",
                    "k4 is a fisheye coefficient; not supported",
                    file=path,
                    field=f"{where}.k4",
                )
        gl = parse_matrix(f.get("transform_matrix"), (4, 4), file=path, field=f"{where}.transform_matrix")
        image = str(f["file_path"])
        frames.append(
            Frame(
                name=Path(image).stem,
                image=image[2:] if image.startswith("./") else image,
                K=intrinsics(fx, fy, cx, cy),
                c2w=opengl_to_opencv_c2w(inv_applied @ gl),
                width=width,
                height=height,
                depth=_relative(f.get("depth_file_path")),
                normal=_relative(f.get("normal_file_path")),
                mask=_relative(f.get("mask_path")),
                distortion=dist if np.any(dist != 0.0) else None,
            )
        )
    source = {"format": "nerfstudio", "file": path.name, "conversions": conversions}
    if "applied_transform" in doc:
        source["applied_transform"] = applied[:3].tolist()
    # nerfstudio multiplies 16-bit depth by depth_unit_scale_factor (default 1e-3: millimetres)
    scale = doc.get("depth_unit_scale_factor", 1e-3)
    if isinstance(scale, bool) or not isinstance(scale, int | float) or not scale > 0:
        raise DatasetError("invalid_field", "must be positive", file=path, field="depth_unit_scale_factor")
    return Dataset(root, frames, None, source, depth_scale=1.0 / scale)


def _relative(value: object) -> str | None:
    """nerfstudio writes ``./images/x.png``; keep paths relative (``resolve_inside`` checks them later)."""
    if value is None:
        return None
    text = str(value)
    return text[2:] if text.startswith("./") else text
