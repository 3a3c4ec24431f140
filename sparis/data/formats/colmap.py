"""COLMAP sparse models (text and binary ``cameras`` and ``images``; points are not read).

COLMAP stores world-to-camera poses as a unit quaternion ``(qw, qx, qy, qz)`` and a translation, with
OpenCV camera axes and the first pixel centre at 0.5. Reading inverts the poses and shifts the principal
point by -0.5 px. Several models under ``sparse/N``: the one with most images is taken unless one is
asked for. Models with radial-tangential distortion are undistorted when the bundle is written;
fisheye and other models are refused.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sparis.data.dataset import Dataset, Frame, intrinsics
from sparis.data.errors import DatasetError
from sparis.geometry.conventions import HALF_PIXEL_CONVENTION_SHIFT

#: COLMAP camera models: id -> (name, number of parameters).
MODELS = {
    0: ("SIMPLE_PINHOLE", 3),
    1: ("PINHOLE", 4),
    2: ("SIMPLE_RADIAL", 4),
    3: ("RADIAL", 5),
    4: ("OPENCV", 8),
    5: ("OPENCV_FISHEYE", 8),
    6: ("FULL_OPENCV", 12),
    7: ("FOV", 5),
    8: ("SIMPLE_RADIAL_FISHEYE", 4),
    9: ("RADIAL_FISHEYE", 5),
    10: ("THIN_PRISM_FISHEYE", 12),
}
MODEL_IDS = {name: (i, n) for i, (name, n) in MODELS.items()}
SUPPORTED = ("SIMPLE_PINHOLE", "PINHOLE", "SIMPLE_RADIAL", "RADIAL", "OPENCV")


@dataclass
class Camera:
    id: int
    model: str
    width: int
    height: int
    params: np.ndarray


@dataclass
class Image:
    id: int
    qvec: np.ndarray  #: (w, x, y, z), world-to-camera
    tvec: np.ndarray
    camera_id: int
    name: str


def qvec_to_rotation(q: np.ndarray) -> np.ndarray:
    """Unit quaternion ``(w, x, y, z)`` -> ``(3, 3)`` rotation (Hamilton convention, as COLMAP)."""
    w, x, y, z = np.asarray(q, dtype=np.float64) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def rotation_to_qvec(R: np.ndarray) -> np.ndarray:
    """``(3, 3)`` rotation -> unit quaternion ``(w, x, y, z)`` with ``w >= 0`` (Shepperd's method)."""
    m = np.asarray(R, dtype=np.float64)
    tr = np.trace(m)
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    out = np.array(q)
    return out if out[0] >= 0 else -out


# --- text -------------------------------------------------------------------------------------------


def _lines(path: Path) -> list[tuple[int, str]]:
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise DatasetError("invalid_field", "not a text file", file=path) from None
    return [(n, line.strip()) for n, line in enumerate(text.splitlines(), 1) if not line.startswith("#")]


def read_cameras_text(path: Path) -> dict[int, Camera]:
    cameras = {}
    for n, line in _lines(path):
        if not line:
            continue
        parts = line.split()
        try:
            cam_id, model, width, height = int(parts[0]), parts[1], int(parts[2]), int(parts[3])
            params = np.array([float(p) for p in parts[4:]])
        except (IndexError, ValueError):
            raise DatasetError(
                "invalid_field", "expected 'ID MODEL WIDTH HEIGHT PARAMS...'", file=path, field=f"line {n}"
            ) from None
        if model not in MODEL_IDS:
            raise DatasetError(
                "unsupported_camera_model", f"unknown model {model!r}", file=path, field=f"line {n}"
            )
        if len(params) != MODEL_IDS[model][1]:
            raise DatasetError(
                "invalid_field",
                f"{model} takes {MODEL_IDS[model][1]} parameters",
                file=path,
                field=f"line {n}",
            )
        cameras[cam_id] = Camera(cam_id, model, width, height, params)
    return cameras


def read_images_text(path: Path) -> dict[int, Image]:
    images = {}
    lines = _lines(path)
    k = 0
    while k < len(lines):
        n, line = lines[k]
        if not line:
            k += 1
            continue
        parts = line.split(maxsplit=9)
        try:
            img = Image(
                int(parts[0]),
                np.array([float(v) for v in parts[1:5]]),
                np.array([float(v) for v in parts[5:8]]),
                int(parts[8]),
                parts[9],
            )
        except (IndexError, ValueError):
            raise DatasetError(
                "invalid_field",
                "expected 'ID QW QX QY QZ TX TY TZ CAMERA_ID NAME'",
                file=path,
                field=f"line {n}",
            ) from None
        images[img.id] = img
        k += 2  # the next line lists the 2D points (possibly empty)
    return images


def write_text_model(folder: Path, cameras: dict[int, Camera], images: dict[int, Image]) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "cameras.txt", "w") as fh:
        fh.write("# CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n")
        for c in cameras.values():
            fh.write(f"{c.id} {c.model} {c.width} {c.height} {' '.join(repr(float(p)) for p in c.params)}\n")
    with open(folder / "images.txt", "w") as fh:
        fh.write("# IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n")
        for i in images.values():
            vals = " ".join(repr(float(v)) for v in (*i.qvec, *i.tvec))
            fh.write(f"{i.id} {vals} {i.camera_id} {i.name}\n\n")
    (folder / "points3D.txt").write_text("# 3D point list (empty)\n")


# --- binary -----------------------------------------------------------------------------------------


class _Reader:
    def __init__(self, path: Path):
        self.path = path
        self.data = path.read_bytes()
        self.pos = 0

    def take(self, fmt: str) -> tuple:
        size = struct.calcsize(fmt)
        if self.pos + size > len(self.data):
            raise DatasetError("invalid_field", f"truncated at byte {self.pos}", file=self.path)
        out = struct.unpack_from(fmt, self.data, self.pos)
        self.pos += size
        return out

    def name(self) -> str:
        end = self.data.find(b"\x00", self.pos)
        if end < 0:
            raise DatasetError("invalid_field", f"unterminated image name at byte {self.pos}", file=self.path)
        text = self.data[self.pos : end].decode("utf-8", errors="replace")
        self.pos = end + 1
        return text


def read_cameras_binary(path: Path) -> dict[int, Camera]:
    r = _Reader(path)
    cameras = {}
    for _ in range(r.take("<Q")[0]):
        cam_id, model_id, width, height = r.take("<iiQQ")
        if model_id not in MODELS:
            raise DatasetError(
                "unsupported_camera_model",
                f"unknown model id {model_id}",
                file=path,
                field=f"camera {cam_id}",
            )
        name, n = MODELS[model_id]
        cameras[cam_id] = Camera(cam_id, name, width, height, np.array(r.take(f"<{n}d")))
    return cameras


def read_images_binary(path: Path) -> dict[int, Image]:
    r = _Reader(path)
    images = {}
    for _ in range(r.take("<Q")[0]):
        image_id, *vals, camera_id = r.take("<i7di")
        name = r.name()
        (num_points,) = r.take("<Q")
        r.take(f"<{num_points * 24}x")  # skip the 2D points (x, y, point3D_id)
        images[image_id] = Image(image_id, np.array(vals[:4]), np.array(vals[4:]), camera_id, name)
    return images


def write_binary_model(folder: Path, cameras: dict[int, Camera], images: dict[int, Image]) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "cameras.bin", "wb") as fh:
        fh.write(struct.pack("<Q", len(cameras)))
        for c in cameras.values():
            fh.write(struct.pack("<iiQQ", c.id, MODEL_IDS[c.model][0], c.width, c.height))
            fh.write(struct.pack(f"<{len(c.params)}d", *c.params))
    with open(folder / "images.bin", "wb") as fh:
        fh.write(struct.pack("<Q", len(images)))
        for i in images.values():
            fh.write(struct.pack("<i7di", i.id, *i.qvec, *i.tvec, i.camera_id))
            fh.write(i.name.encode() + b"\x00")
            fh.write(struct.pack("<Q", 0))
    (folder / "points3D.bin").write_bytes(struct.pack("<Q", 0))


# --- dataset ----------------------------------------------------------------------------------------


def _model_dirs(root: Path) -> list[Path]:
    candidates = [root, root / "sparse", *sorted((root / "sparse").glob("*"))]
    return [
        d for d in candidates if d.is_dir() and ((d / "images.bin").exists() or (d / "images.txt").exists())
    ]


def read_model(folder: Path) -> tuple[dict[int, Camera], dict[int, Image]]:
    if (folder / "images.bin").exists():
        return read_cameras_binary(folder / "cameras.bin"), read_images_binary(folder / "images.bin")
    return read_cameras_text(folder / "cameras.txt"), read_images_text(folder / "images.txt")


def camera_to_intrinsics(cam: Camera, file: Path) -> tuple[np.ndarray, np.ndarray | None]:
    """COLMAP camera -> (``K`` in our pixel convention, OpenCV distortion or None)."""
    p = cam.params
    if cam.model not in SUPPORTED:
        raise DatasetError(
            "unsupported_camera_model",
            f"{cam.model} is not supported (use one of {', '.join(SUPPORTED)}, or undistort "
            "with 'colmap image_undistorter' first)",
            file=file,
            field=f"camera {cam.id}",
        )
    shift = HALF_PIXEL_CONVENTION_SHIFT
    dist = np.zeros(5)
    if cam.model in ("SIMPLE_PINHOLE", "SIMPLE_RADIAL", "RADIAL"):
        K = intrinsics(p[0], p[0], p[1] + shift, p[2] + shift)
        dist[: len(p) - 3] = p[3:]
    else:  # PINHOLE, OPENCV
        K = intrinsics(p[0], p[1], p[2] + shift, p[3] + shift)
        dist[:4] = p[4:8] if cam.model == "OPENCV" else 0.0
    return K, (dist if np.any(dist != 0) else None)


def read_colmap(root: Path, model: int | None = None, images_dir: str = "images") -> Dataset:
    """Read a COLMAP project folder: ``sparse/N/`` (or ``sparse/``, or the root) and ``images/``."""
    root = Path(root)
    dirs = _model_dirs(root)
    if not dirs:
        raise DatasetError("missing_file", "no COLMAP model (cameras/images .bin or .txt) found", file=root)
    if model is not None:
        chosen = root / "sparse" / str(model)
        if chosen not in dirs:
            raise DatasetError("missing_file", f"no COLMAP model sparse/{model}", file=root, field="model")
        models = {chosen: read_model(chosen)}
    else:
        models = {d: read_model(d) for d in dirs}
        chosen = max(models, key=lambda d: len(models[d][1]))
    cameras, images = models[chosen]
    image_file = chosen / ("images.bin" if (chosen / "images.bin").exists() else "images.txt")
    frames = []
    for img in sorted(images.values(), key=lambda i: i.name):
        if img.camera_id not in cameras:
            raise DatasetError(
                "invalid_field",
                f"image {img.name!r} refers to unknown camera {img.camera_id}",
                file=image_file,
                field=f"image {img.id}",
            )
        cam = cameras[img.camera_id]
        K, dist = camera_to_intrinsics(cam, image_file)
        w2c = np.eye(4)
        w2c[:3, :3] = qvec_to_rotation(img.qvec) if np.all(np.isfinite(img.qvec)) else np.full((3, 3), np.nan)
        w2c[:3, 3] = img.tvec
        c2w = np.linalg.inv(w2c) if np.all(np.isfinite(w2c)) else np.full((4, 4), np.nan)
        frames.append(
            Frame(
                Path(img.name).stem,
                f"{images_dir}/{img.name}",
                K,
                c2w,
                cam.width,
                cam.height,
                distortion=dist,
            )
        )
    source = {
        "format": "colmap",
        "model": str(chosen.relative_to(root)) if chosen != root else ".",
        "models_found": {
            str(d.relative_to(root)) if d != root else ".": len(m[1]) for d, m in models.items()
        },
        "conversions": ["world-to-camera quaternion -> camera-to-world", "principal point -0.5 px"],
    }
    return Dataset(root, frames, None, source)


def write_colmap(dataset: Dataset, folder: Path, binary: bool = False) -> None:
    """Export cameras as a COLMAP model (one PINHOLE/OPENCV camera per frame) into ``folder``."""
    cameras, images = {}, {}
    for k, f in enumerate(dataset.frames, start=1):
        K = np.asarray(f.K)
        shift = -HALF_PIXEL_CONVENTION_SHIFT
        if f.distortion is None:
            cameras[k] = Camera(
                k,
                "PINHOLE",
                f.width,
                f.height,
                np.array([K[0, 0], K[1, 1], K[0, 2] + shift, K[1, 2] + shift]),
            )
        else:
            cameras[k] = Camera(
                k,
                "OPENCV",
                f.width,
                f.height,
                np.array([K[0, 0], K[1, 1], K[0, 2] + shift, K[1, 2] + shift, *np.asarray(f.distortion)[:4]]),
            )
        w2c = np.linalg.inv(f.c2w)
        name = f.image.removeprefix("images/")
        images[k] = Image(k, rotation_to_qvec(w2c[:3, :3]), w2c[:3, 3], k, name)
    (write_binary_model if binary else write_text_model)(Path(folder), cameras, images)
