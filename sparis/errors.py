"""The one base of every failure a user can act on: a stable machine-readable ``code``, a human message,
and the file and field when known. The CLI catches it once (a message, exit status 2) and so does the
job runner (the job fails with that code); anything else is a bug and keeps its traceback.

Codes by family (docs/service.md lists them): datasets (:class:`sparis.data.errors.DatasetError`),
bundles (``bundle_*``, ``stage_missing``), options (``unknown_option``, ``invalid_option``), models
(``matcher_unavailable``), training (``training_diverged``).
"""

from __future__ import annotations

from pathlib import Path


class SparisError(Exception):
    """``str()`` reads ``file: field: message``."""

    def __init__(self, code: str, message: str, *, file: str | Path | None = None, field: str | None = None):
        self.code = code
        self.message = message
        self.file = str(file) if file is not None else None
        self.field = field
        super().__init__(": ".join(p for p in (self.file, field, message) if p))

    def to_dict(self) -> dict[str, str | None]:
        return {"code": self.code, "message": self.message, "file": self.file, "field": self.field}
