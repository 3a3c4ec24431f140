"""Errors for bad input datasets: one class, a stable machine-readable ``code``, and the file and field."""

from __future__ import annotations

from pathlib import Path

from sparis.errors import SparisError


class DatasetError(SparisError, ValueError):
    """A dataset that cannot be imported. ``str()`` reads ``file: field: message``.

    Codes (stable, also used by the service): ``unknown_format``, ``missing_file``, ``invalid_field``,
    ``unreadable_image``, ``image_size_mismatch``, ``count_mismatch``, ``non_finite_pose``,
    ``non_rigid_pose``, ``duplicate_name``, ``unsupported_camera_model``, ``path_escapes_dataset``,
    ``mixed_image_sizes``, ``no_views``, ``image_too_large``.
    """


def resolve_inside(root: Path, relative: str, *, file: str | Path, field: str) -> Path:
    """``root / relative``, refusing absolute paths and ``..`` that leave the dataset folder."""
    if not isinstance(relative, str) or not relative:
        raise DatasetError("invalid_field", "expected a relative path", file=file, field=field)
    root = Path(root).resolve()
    path = (root / relative).resolve()
    if Path(relative).is_absolute() or not path.is_relative_to(root):
        raise DatasetError(
            "path_escapes_dataset", f"{relative!r} is outside the dataset folder", file=file, field=field
        )
    return path
