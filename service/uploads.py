"""Uploads: safe file names, atomic streamed writes with a checksum, archive extraction that refuses
escapes and bombs, and the validation of a committed dataset (torch-free: the data layer is numpy)."""

from __future__ import annotations

import hashlib
import os
import shutil
import tarfile
import uuid
import zipfile
from collections.abc import AsyncIterator, Iterable
from pathlib import Path, PurePosixPath
from typing import IO, Any

from service.errors import ApiError
from service.settings import Settings

ARCHIVE_SUFFIXES = (".zip", ".tar", ".tar.gz", ".tgz", ".tar.bz2", ".tar.xz")
MESH_SUFFIXES = (".ply", ".obj")
CHUNK = 1 << 20


def safe_name(name: str, field: str = "files") -> str:
    """A dataset-relative POSIX path, or 400 ``invalid_path`` (absolute, ``..``, backslash, control chars)."""
    bad = (
        not name
        or len(name) > 1024
        or "\\" in name
        or any(ord(c) < 32 for c in name)
        or name.startswith("/")
        or (len(name) > 1 and name[1] == ":")
    )
    parts = PurePosixPath(name).parts
    if bad or not parts or any(p in ("..", ".", "") or len(p) > 255 for p in parts) or parts[0] == ".sparis":
        raise ApiError(
            400,
            "invalid_path",
            f"file name {name!r} is not a relative path inside the dataset",
            field=field,
            file=name,
        )
    return "/".join(parts)


class Sink:
    """Writes a stream to ``dest`` atomically (temp file + fsync + rename), hashing and counting it."""

    def __init__(self, dest: Path, limit: int, name: str):
        self.dest, self.limit, self.name = dest, limit, name
        dest.parent.mkdir(parents=True, exist_ok=True)
        self.tmp = dest.parent / f".{dest.name}.{uuid.uuid4().hex}.part"
        self.fh: IO[bytes] = open(self.tmp, "wb")  # closed in finish or abort
        self.sha = hashlib.sha256()
        self.size = 0

    def write(self, chunk: bytes) -> None:
        self.size += len(chunk)
        if self.size > self.limit:
            self.abort()
            raise ApiError(
                413, "upload_too_large", f"upload exceeds the limit of {self.limit} bytes", file=self.name
            )
        self.sha.update(chunk)
        self.fh.write(chunk)

    def finish(self, expected_sha256: str | None = None) -> tuple[int, str]:
        self.fh.flush()
        os.fsync(self.fh.fileno())
        self.fh.close()
        digest = self.sha.hexdigest()
        if expected_sha256 and expected_sha256.lower() != digest:
            self.tmp.unlink(missing_ok=True)
            raise ApiError(
                400,
                "checksum_mismatch",
                f"sha256 of the received bytes is {digest}, expected {expected_sha256}",
                file=self.name,
            )
        os.replace(self.tmp, self.dest)
        return self.size, digest

    def abort(self) -> None:
        if not self.fh.closed:
            self.fh.close()
        self.tmp.unlink(missing_ok=True)


async def write_stream(
    chunks: AsyncIterator[bytes], dest: Path, limit: int, name: str, sha256: str | None = None
) -> tuple[int, str]:
    sink = Sink(dest, limit, name)
    try:
        async for chunk in chunks:
            sink.write(chunk)
    except BaseException:
        sink.abort()
        raise
    return sink.finish(sha256)


def write_file(src: IO[bytes], dest: Path, limit: int, name: str) -> tuple[int, str]:
    sink = Sink(dest, limit, name)
    try:
        while chunk := src.read(CHUNK):
            sink.write(chunk)
    except BaseException:
        sink.abort()
        raise
    return sink.finish()


def is_archive(name: str) -> bool:
    return name.lower().endswith(ARCHIVE_SUFFIXES)


def _members(archive: Path) -> Iterable[tuple[str, int, bool, tuple[str, Any]]]:
    """(name, size, is_regular_file, handle) per member; links and devices come out as not regular."""
    if zipfile.is_zipfile(archive):
        with zipfile.ZipFile(archive) as zf:
            for info in zf.infolist():
                if (info.external_attr >> 16) & 0o170000 == 0o120000:
                    raise ApiError(
                        400, "invalid_archive", "archives may not contain links", file=info.filename
                    )
                yield info.filename, info.file_size, not info.is_dir(), ("zip", info)
        return
    try:
        tf = tarfile.open(archive)
    except tarfile.TarError:
        raise ApiError(
            400, "invalid_archive", "archive is neither a zip nor a tar file", field="archive"
        ) from None
    with tf:
        for member in tf.getmembers():
            if member.issym() or member.islnk() or member.isdev() or member.isfifo():
                raise ApiError(
                    400, "invalid_archive", "archives may not contain links or devices", file=member.name
                )
            yield member.name, member.size, member.isfile(), ("tar", member)


def extract_archive(archive: Path, dest: Path, settings: Settings) -> list[tuple[str, int, str]]:
    """Extract into ``dest``; every name checked first (no ``../``, no links), total size and file count
    bounded (zip bombs). A single top-level folder is stripped. Returns (name, size, sha256) per file."""
    entries = []
    total = 0
    for name, size, regular, _ in _members(archive):
        if not regular:
            continue
        safe_name(name.rstrip("/"), field="archive")
        total += size
        if total > settings.max_upload_bytes:
            raise ApiError(
                413, "upload_too_large", "archive expands beyond the upload limit", field="archive"
            )
        entries.append(name)
    if not entries:
        raise ApiError(400, "invalid_archive", "archive holds no files", field="archive")
    if len(entries) > 20 * settings.max_images + 100:
        raise ApiError(413, "too_many_files", f"archive holds {len(entries)} files", field="archive")
    tops = {PurePosixPath(n).parts[0] for n in entries}
    strip = len(tops) == 1 and all(len(PurePosixPath(n).parts) > 1 for n in entries)
    written = []
    budget = settings.max_upload_bytes
    for name, _size, regular, handle in _members(archive):
        if not regular:
            continue
        rel = safe_name(name, field="archive")
        if strip:
            rel = "/".join(PurePosixPath(rel).parts[1:])
        kind, info = handle
        with _open_member(archive, kind, info) as src:
            size, sha = write_file(src, dest / rel, budget, rel)  # actual bytes, not the header's claim
        budget -= size
        written.append((rel, size, sha))
    return written


def _open_member(archive: Path, kind: str, info: Any) -> _Closing:
    if kind == "zip":
        zf = zipfile.ZipFile(archive)
        return _Closing(zf.open(info), zf)
    tf = tarfile.open(archive)
    fh = tf.extractfile(info)
    assert fh is not None
    return _Closing(fh, tf)


class _Closing:
    def __init__(self, fh: IO[bytes], owner):
        self.fh, self.owner = fh, owner

    def __enter__(self) -> IO[bytes]:
        return self.fh

    def __exit__(self, *exc) -> None:
        self.fh.close()
        self.owner.close()


def validate_dataset(input_dir: Path, settings: Settings) -> dict:
    """Check a committed dataset as the pipeline will read it; 4xx with the file and field, or a summary."""
    from sparis.data.errors import DatasetError
    from sparis.data.importers import detect_format, image_size, load_dataset
    from sparis.data.readers import read_image

    def problem(err: DatasetError, status: int = 422) -> ApiError:
        return ApiError(
            status, err.code, err.message, field=err.field, file=dataset_path(err.file, input_dir)
        )

    try:
        name = detect_format(input_dir)
        dataset = load_dataset(input_dir, format=name, check_images=False)
        if len(dataset.frames) > settings.max_images:
            raise ApiError(
                413, "too_many_images", f"{len(dataset.frames)} views; the limit is {settings.max_images}"
            )
        for i, frame in enumerate(dataset.frames):
            path = dataset.root / frame.image
            w, h = image_size(path)  # the header only: a decompression bomb is refused before decoding
            if w * h > settings.max_pixels:
                raise ApiError(
                    413,
                    "image_too_large",
                    f"{w}x{h} exceeds the limit of {settings.max_pixels} pixels",
                    field=f"frames[{i}].image",
                    file=dataset_path(path, input_dir),
                )
        load_dataset(input_dir, format=name, check_images=True)
        for frame in dataset.frames:
            read_image(dataset.root / frame.image, max_pixels=settings.max_pixels)  # decodes: corrupt files
    except DatasetError as err:
        raise problem(err) from None
    first = dataset.frames[0]
    return {
        "format": name,
        "views": len(dataset.frames),
        "width": first.width,
        "height": first.height,
        "depth": all(f.depth is not None for f in dataset.frames),
        "normals": all(f.normal is not None for f in dataset.frames),
    }


def validate_mesh(path: Path) -> dict:
    import trimesh

    try:
        mesh = trimesh.load(path, force="mesh", process=False)
    except Exception as err:
        raise ApiError(
            422, "invalid_gt_mesh", f"cannot read the mesh ({type(err).__name__})", field="gt_mesh"
        ) from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ApiError(422, "invalid_gt_mesh", "the mesh has no faces", field="gt_mesh")
    return {"vertices": len(mesh.vertices), "faces": len(mesh.faces)}


def dataset_path(file: str | Path | None, root: Path) -> str | None:
    """An error's file as a path inside the dataset (what the client uploaded), else its name."""
    if file is None:
        return None
    try:
        return str(Path(file).resolve().relative_to(root.resolve()))
    except ValueError:
        return Path(file).name


def remove_tree(path: Path) -> None:
    shutil.rmtree(path, ignore_errors=True)
