"""sdfstudio ``meta_data.json``: per-frame ``camtoworld`` (OpenCV axes) and 4x4 ``intrinsics`` (nerfstudio
pixel centres at +0.5), in a normalised frame that ``worldtogt`` (a similarity) maps to the GT world.
Reading applies ``worldtogt`` so cameras come back in the GT world frame, metres."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset, Frame, parse_matrix
from sparis.data.errors import DatasetError
from sparis.data.formats.native import frame_entries, load_json
from sparis.geometry.conventions import HALF_PIXEL_CONVENTION_SHIFT

FILENAME = "meta_data.json"


def read_sdfstudio(root: Path) -> Dataset:
    root = Path(root)
    path = root / FILENAME
    doc = load_json(path)
    model = doc.get("camera_model", "OPENCV")
    if model != "OPENCV":
        raise DatasetError(
            "unsupported_camera_model",
            f"{model!r} is not supported (OPENCV only)",
            file=path,
            field="camera_model",
        )
    try:
        width, height = int(doc["width"]), int(doc["height"])
    except (KeyError, TypeError, ValueError):
        raise DatasetError("invalid_field", "width and height must be integers", file=path) from None
    world_to_gt = parse_matrix(doc.get("worldtogt", np.eye(4).tolist()), (4, 4), file=path, field="worldtogt")
    scale = float(np.cbrt(np.linalg.det(world_to_gt[:3, :3])))
    if not np.isfinite(scale) or scale <= 0:
        raise DatasetError(
            "invalid_field", "must be a similarity with positive scale", file=path, field="worldtogt"
        )
    frames = []
    for i, f in enumerate(frame_entries(doc, path)):
        where = f"frames[{i}]"
        if "rgb_path" not in f:
            raise DatasetError("invalid_field", "missing rgb_path", file=path, field=where)
        c2w_n = parse_matrix(f.get("camtoworld"), (4, 4), file=path, field=f"{where}.camtoworld")
        K4 = parse_matrix(f.get("intrinsics"), (4, 4), file=path, field=f"{where}.intrinsics")
        c2w = world_to_gt @ c2w_n
        c2w[:3, :3] /= scale
        K = K4[:3, :3].copy()
        K[0, 2] += HALF_PIXEL_CONVENTION_SHIFT
        K[1, 2] += HALF_PIXEL_CONVENTION_SHIFT
        rgb = str(f["rgb_path"])
        frames.append(
            Frame(
                Path(rgb).stem,
                rgb,
                K,
                c2w,
                width,
                height,
                depth=f.get("sensor_depth_path"),
                mask=f.get("foreground_mask"),
            )
        )
    source = {
        "format": "sdfstudio",
        "conversions": ["applied worldtogt (poses in the GT world frame)", "principal point -0.5 px"],
        "worldtogt": world_to_gt.tolist(),
    }
    return Dataset(root, frames, None, source)


def write_sdfstudio(dataset: Dataset, path: Path | None = None) -> Path:
    """Write ``meta_data.json`` with identity ``worldtogt`` (poses already in the world frame)."""
    first = dataset.frames[0]
    frames = []
    for f in dataset.frames:
        K4 = np.eye(4)
        K4[:3, :3] = f.K
        K4[0, 2] -= HALF_PIXEL_CONVENTION_SHIFT
        K4[1, 2] -= HALF_PIXEL_CONVENTION_SHIFT
        frame = {"rgb_path": f.image, "camtoworld": np.asarray(f.c2w).tolist(), "intrinsics": K4.tolist()}
        if f.depth:
            frame["sensor_depth_path"] = f.depth
        frames.append(frame)
    centres = np.stack([f.c2w[:3, 3] for f in dataset.frames])
    doc = {
        "camera_model": "OPENCV",
        "height": first.height,
        "width": first.width,
        "has_mono_prior": False,
        "worldtogt": np.eye(4).tolist(),
        "scene_box": {
            "aabb": [centres.min(0).tolist(), centres.max(0).tolist()],
            "near": 0.05,
            "far": 10.0,
            "radius": 1.0,
            "collider_type": "near_far",
        },
        "frames": frames,
    }
    path = Path(path) if path else Path(dataset.root) / FILENAME
    path.write_text(json.dumps(doc, indent=1))
    return path
