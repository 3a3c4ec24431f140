"""Find a dataset's format, read it into canonical cameras, and check it before anything is written.

``load_dataset(path)`` auto-detects: native ``sparis.json``, sdfstudio ``meta_data.json``, nerfstudio
``transforms.json``, MonoSDF/IDR ``cameras.npz``, Replica (``traj.txt`` + ``results/``), ScanNet
(``color/`` + ``pose/``) and COLMAP (``sparse/`` or ``cameras``/``images`` files), in that order.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from PIL import Image as PILImage

from sparis.data.dataset import Dataset
from sparis.data.errors import DatasetError, resolve_inside
from sparis.data.formats.colmap import read_colmap
from sparis.data.formats.monosdf import read_monosdf
from sparis.data.formats.native import read_native
from sparis.data.formats.nerfstudio import read_transforms
from sparis.data.formats.replica import read_replica
from sparis.data.formats.scannet import read_scannet
from sparis.data.formats.sdfstudio import read_sdfstudio

FORMATS: dict[str, Callable[..., Dataset]] = {
    "native": read_native,
    "sdfstudio": read_sdfstudio,
    "nerfstudio": read_transforms,
    "monosdf": read_monosdf,
    "replica": read_replica,
    "scannet": read_scannet,
    "colmap": read_colmap,
}
#: Largest |R^T R - I| or |det R - 1| accepted for a pose's rotation.
RIGID_TOLERANCE = 1e-4


def rotation_error(c2w: np.ndarray) -> float:
    """Largest of ``|R^T R - I|`` and ``|det R - 1|`` for the ``(4, 4)`` pose's rotation (numpy: the data
    layer stays torch-free for the service's API process)."""
    R = np.asarray(c2w, dtype=np.float64)[:3, :3]
    return float(max(np.abs(R.T @ R - np.eye(3)).max(), abs(np.linalg.det(R) - 1.0)))


def detect_format(root: Path) -> str:
    """The name of the format of a dataset folder (a key of :data:`FORMATS`)."""
    root = Path(root)
    if not root.is_dir():
        raise DatasetError("missing_file", "not a folder", file=root)
    checks = [
        ("native", (root / "sparis.json").exists()),
        ("sdfstudio", (root / "meta_data.json").exists()),
        ("nerfstudio", (root / "transforms.json").exists()),
        ("monosdf", (root / "cameras.npz").exists()),
        ("replica", (root / "traj.txt").exists() and (root / "results").is_dir()),
        ("scannet", (root / "color").is_dir() and (root / "pose").is_dir()),
        (
            "colmap",
            any(
                (d / n).exists()
                for d in (root, root / "sparse", *(root / "sparse").glob("*"))
                for n in ("images.bin", "images.txt")
            ),
        ),
    ]
    for name, found in checks:
        if found:
            return name
    raise DatasetError("unknown_format", "no supported dataset format found (see docs/formats.md)", file=root)


def load_dataset(root: Path, format: str = "auto", check_images: bool = True, **options) -> Dataset:
    """Read and validate a dataset folder; ``options`` go to the format's reader (e.g. COLMAP ``model``)."""
    root = Path(root)
    name = detect_format(root) if format == "auto" else format
    if name not in FORMATS:
        raise DatasetError(
            "unknown_format", f"unknown format {name!r} (have {', '.join(FORMATS)})", field="format"
        )
    dataset = FORMATS[name](root, **options)
    validate(dataset, check_images=check_images)
    return dataset


def validate(dataset: Dataset, check_images: bool = True) -> None:
    """Refuse what cannot be reconstructed, naming the file and the field."""
    if not dataset.frames:
        raise DatasetError("no_views", "the dataset has no frames", file=dataset.root)
    names: dict[str, int] = {}
    for i, f in enumerate(dataset.frames):
        where = f"frames[{i}] ({f.name})"
        if f.name in names:
            raise DatasetError(
                "duplicate_name",
                f"view name {f.name!r} also used by frames[{names[f.name]}]",
                file=dataset.root,
                field=where,
            )
        names[f.name] = i
        if not np.isfinite(f.K).all() or f.K[0, 0] <= 0 or f.K[1, 1] <= 0:
            raise DatasetError(
                "invalid_field",
                "intrinsics must be finite with positive focal lengths",
                file=f.image,
                field=f"{where}.K",
            )
        if not np.isfinite(f.c2w).all():
            raise DatasetError(
                "non_finite_pose", "pose has NaN or infinite values", file=f.image, field=f"{where}.c2w"
            )
        err = rotation_error(f.c2w)
        bottom_ok = np.allclose(f.c2w[3], [0, 0, 0, 1], atol=RIGID_TOLERANCE)
        if err > RIGID_TOLERANCE or not bottom_ok:
            raise DatasetError(
                "non_rigid_pose",
                f"rotation is not orthonormal with det +1 (error {err:.2e})",
                file=f.image,
                field=f"{where}.c2w",
            )
        if f.width <= 0 or f.height <= 0:
            raise DatasetError(
                "invalid_field", "width and height must be positive", file=f.image, field=where
            )
        for kind in ("image", "depth", "normal", "mask"):
            rel = getattr(f, kind)
            if rel is not None:
                path = resolve_inside(dataset.root, rel, file=dataset.root, field=f"{where}.{kind}")
                if not path.exists():
                    raise DatasetError("missing_file", "file not found", file=path, field=f"{where}.{kind}")
        if check_images:
            size = image_size(dataset.root / f.image)
            if size != (f.width, f.height):
                raise DatasetError(
                    "image_size_mismatch",
                    f"image is {size[0]}x{size[1]} but its camera says {f.width}x{f.height}",
                    file=dataset.root / f.image,
                    field=where,
                )
    sizes = {(f.width, f.height) for f in dataset.frames}
    if len(sizes) > 1:
        raise DatasetError(
            "mixed_image_sizes",
            f"all views must share one resolution, found {sorted(sizes)}",
            file=dataset.root,
        )
    if dataset.gt_mesh is not None:
        path = resolve_inside(dataset.root, dataset.gt_mesh, file=dataset.root, field="gt_mesh")
        if not path.exists():
            raise DatasetError("missing_file", "file not found", file=path, field="gt_mesh")


def image_size(path: Path) -> tuple[int, int]:
    """``(width, height)`` from an image header, or a clear error for an unreadable file."""
    try:
        with PILImage.open(path) as im:
            return im.size
    except FileNotFoundError:
        raise DatasetError("missing_file", "file not found", file=path) from None
    except (OSError, PILImage.DecompressionBombError, ValueError) as err:
        raise DatasetError("unreadable_image", f"cannot read image ({err})", file=path) from None
