"""Errors for bad input datasets: one class, a stable machine-readable ``code``, and the file and field."""

from __future__ import annotations

from pathlib import Path


class DatasetError(ValueError):
    """A dataset that cannot be imported. ``str()`` reads ``file: field: message``.

    Codes (stable, also used by the service): ``unknown_format``, ``missing_file``, ``invalid_field``,
    ``unreadable_image``, ``image_size_mismatch``, ``count_mismatch``, ``non_finite_pose``,
    ``non_rigid_pose``, ``duplicate_name``, ``unsupported_camera_model``, ``path_escapes_dataset``,
    ``mixed_image_sizes``, ``no_views``, ``image_too_large``.
    """

    def __init__(self, code: str, message: str, *, file: str | Path | None = None, field: str | None = None):
        self.code = code
        self.message = message
        self.file = str(file) if file is not None else None
        self.field = field
        parts = [p for p in (self.file, field, message) if p]
        super().__init__(": ".join(parts))

    def to_dict(self) -> dict[str, str | None]:
        return {"code": self.code, "message": self.message, "file": self.file, "field": self.field}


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
