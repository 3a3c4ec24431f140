"""Uploads: safe file names, atomic streamed writes with a checksum, archive extraction that refuses
escapes and bombs, and the validation of a committed dataset (torch-free: the data layer is numpy)."""

from __future__ import annotations

import errno
import hashlib
import os
import shutil
import tarfile
import uuid
import zipfile
import zlib
from collections.abc import AsyncIterator, Callable, Iterable
from pathlib import Path, PurePosixPath
from typing import IO, Any

from starlette.concurrency import run_in_threadpool

from service.errors import ApiError
from service.settings import Settings

ARCHIVE_SUFFIXES = (".zip", ".tar", ".tar.gz", ".tgz", ".tar.bz2", ".tar.xz")
MESH_SUFFIXES = (".ply", ".obj")
CHUNK = 1 << 20
#: a path component's most UTF-8 bytes: 255 (the file systems' limit) less the temporary name's 39
MAX_COMPONENT_BYTES = 200
#: errors of a corrupt or truncated archive member, beyond the archive modules' own
_CORRUPT = (zipfile.BadZipFile, tarfile.TarError, zlib.error, EOFError)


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
    too_long = any(len(p.encode("utf-8", "surrogatepass")) > MAX_COMPONENT_BYTES for p in parts)
    if bad or not parts or too_long or any(p in ("..", ".", "") for p in parts) or parts[0] == ".sparis":
        why = f"a part is over {MAX_COMPONENT_BYTES} bytes" if too_long else "not a relative path"
        raise ApiError(
            400,
            "invalid_path",
            f"file name {name[:300]!r} is not a relative path inside the dataset ({why})",
            field=field,
            file=name[:300],
        )
    return "/".join(parts)


def path_conflicts(names: Iterable[str], field: str = "files") -> None:
    """400 ``path_conflict`` when one name is a folder of another (``images`` and ``images/0.png``)."""
    names = list(names)
    folders = {
        "/".join(PurePosixPath(n).parts[:i]) for n in names for i in range(1, len(PurePosixPath(n).parts))
    }
    for name in names:
        if name in folders:
            raise ApiError(
                400,
                "path_conflict",
                f"{name!r} is both a file and a folder in this upload",
                field=field,
                file=name,
            )


def model_path(name: str, input_dir: Path, model_dir: Path | None) -> Path | None:
    """The file a job's ``onnx_model`` names: one uploaded with the job (a dataset-relative path), else
    one in the operator's ``model_dir``; None when neither has it. Names are confined (:func:`safe_name`),
    so no other server path is ever opened or reported on."""
    rel = safe_name(name, field="options.onnx_model")
    for root in (input_dir, model_dir):
        if root is not None and (Path(root) / rel).is_file():
            return Path(root) / rel
    return None


def os_error(err: OSError, name: str) -> ApiError:
    """The answer to a failed write: 507 on a full disk, 409 where a file and a folder share a name."""
    if err.errno in (errno.ENOSPC, errno.EDQUOT):
        return ApiError(507, "insufficient_storage", "the server's disk is full; nothing was kept", file=name)
    if isinstance(err, (IsADirectoryError, NotADirectoryError, FileExistsError)):
        return ApiError(
            409, "path_conflict", f"{name!r} clashes with a file or folder of that name", file=name
        )
    if err.errno == errno.ENAMETOOLONG:
        return ApiError(400, "invalid_path", f"file name {name[:300]!r} is too long", file=name[:300])
    raise err


class Sink:
    """Writes a stream to ``dest`` atomically (temp file + fsync + rename), hashing and counting it."""

    def __init__(self, dest: Path, limit: int, name: str, too_large: ApiError | None = None):
        self.dest, self.limit, self.name = dest, limit, name
        self.too_large = too_large or ApiError(
            413, "upload_too_large", f"upload exceeds the limit of {limit} bytes", file=name
        )
        self.tmp = dest.parent / f".{dest.name}.{uuid.uuid4().hex}.part"
        try:
            dest.parent.mkdir(parents=True, exist_ok=True)
            self.fh: IO[bytes] = open_part(self.tmp)  # closed in finish or abort
        except OSError as err:
            raise os_error(err, name) from None
        self.sha = hashlib.sha256()
        self.size = 0

    def write(self, chunk: bytes) -> None:
        self.size += len(chunk)
        if self.size > self.limit:
            self.abort()
            raise self.too_large
        self.sha.update(chunk)
        try:
            self.fh.write(chunk)
        except OSError as err:
            self.abort()
            raise os_error(err, self.name) from None

    def finish(
        self, expected_sha256: str | None = None, admit: Callable[[int, str], bool] | None = None
    ) -> tuple[int, str]:
        """Put the file in place; ``admit(size, sha256)``, called just before, may refuse it (413)."""
        try:
            self.fh.flush()
            os.fsync(self.fh.fileno())
        except OSError as err:
            self.abort()
            raise os_error(err, self.name) from None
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
        if self.dest.is_dir():  # before it is recorded: the rename below would fail
            self.tmp.unlink(missing_ok=True)
            raise os_error(IsADirectoryError(errno.EISDIR, "is a folder"), self.name)
        if admit is not None and not admit(self.size, digest):
            self.tmp.unlink(missing_ok=True)
            raise self.too_large
        try:
            os.replace(self.tmp, self.dest)
        except OSError as err:
            self.tmp.unlink(missing_ok=True)
            raise os_error(err, self.name) from None
        return self.size, digest

    def abort(self) -> None:
        if not self.fh.closed:
            try:
                self.fh.close()
            except OSError:  # a full disk fails the flush on close too; the file goes anyway
                pass
        self.tmp.unlink(missing_ok=True)


def open_part(path: Path) -> IO[bytes]:
    """The temporary file an upload is written to (a seam: tests give it a full disk)."""
    return open(path, "wb")


async def write_stream(
    chunks: AsyncIterator[bytes],
    dest: Path,
    limit: int,
    name: str,
    sha256: str | None = None,
    admit: Callable[[int, str], bool] | None = None,
) -> tuple[int, str]:
    sink = Sink(dest, limit, name)
    pending, held = [], 0
    try:
        async for chunk in chunks:  # written by a thread in pieces of CHUNK: the event loop never waits
            pending.append(chunk)  # on the disk
            held += len(chunk)
            if held >= CHUNK:
                await run_in_threadpool(sink.write, b"".join(pending))
                pending, held = [], 0
        await run_in_threadpool(sink.write, b"".join(pending))
    except BaseException:
        sink.abort()
        raise
    return await run_in_threadpool(sink.finish, sha256, admit)


def write_file(
    src: IO[bytes], dest: Path, limit: int, name: str, too_large: ApiError | None = None
) -> tuple[int, str]:
    sink = Sink(dest, limit, name, too_large)
    try:
        while chunk := src.read(CHUNK):
            sink.write(chunk)
    except BaseException:
        sink.abort()
        raise
    return sink.finish()


def is_archive(name: str) -> bool:
    return name.lower().endswith(ARCHIVE_SUFFIXES)


def _members(archive: Path) -> Iterable[tuple[str, int, int, bool, tuple[str, Any]]]:
    """(name, size, compressed size, is_regular_file, handle) per member; links and devices come out as
    not regular. A corrupt or truncated archive is 400 ``invalid_archive``."""
    try:
        yield from _read_members(archive)
    except _CORRUPT as err:
        raise ApiError(
            400, "invalid_archive", f"the archive is corrupt or truncated ({err})", field="archive"
        ) from None


def _read_members(archive: Path) -> Iterable[tuple[str, int, int, bool, tuple[str, Any]]]:
    if zipfile.is_zipfile(archive):
        with zipfile.ZipFile(archive) as zf:
            for info in zf.infolist():
                if (info.external_attr >> 16) & 0o170000 == 0o120000:
                    raise ApiError(
                        400, "invalid_archive", "archives may not contain links", file=info.filename
                    )
                yield info.filename, info.file_size, info.compress_size, not info.is_dir(), ("zip", info)
        return
    try:
        tf = tarfile.open(archive)
    except tarfile.ReadError:
        raise ApiError(
            400, "invalid_archive", "archive is neither a zip nor a tar file", field="archive"
        ) from None
    with tf:
        for member in tf.getmembers():  # reads the whole (compressed) stream: truncation shows here
            if member.issym() or member.islnk() or member.isdev() or member.isfifo():
                raise ApiError(
                    400, "invalid_archive", "archives may not contain links or devices", file=member.name
                )
            yield member.name, member.size, member.size, member.isfile(), ("tar", member)


def extract_archive(archive: Path, dest: Path, settings: Settings) -> list[tuple[str, int, str]]:
    """Extract into ``dest``; every name checked first (no ``../``, no links, no file that is also a
    folder), total size and file count bounded, and the bytes actually written bounded as they are
    written: at most ``max_archive_ratio`` times the archive's size in all, and a zip member at most
    that times its compressed size (zip bombs; the headers' sizes may lie). A single top-level folder is
    stripped. Returns (name, size, sha256) per file."""
    entries, safe = [], []
    total = 0
    for name, size, _packed, regular, _ in _members(archive):
        if not regular:
            continue
        safe.append(safe_name(name.rstrip("/"), field="archive"))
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
    path_conflicts(safe, field="archive")
    tops = {PurePosixPath(n).parts[0] for n in entries}
    strip = len(tops) == 1 and all(len(PurePosixPath(n).parts) > 1 for n in entries)
    written = []
    ratio = settings.max_archive_ratio
    budget = min(settings.max_upload_bytes, int(ratio * max(archive.stat().st_size, 1)))
    for name, _size, packed, regular, handle in _members(archive):
        if not regular:
            continue
        rel = safe_name(name, field="archive")
        if strip:
            rel = "/".join(PurePosixPath(rel).parts[1:])
        kind, info = handle
        limit = budget if kind == "tar" else min(budget, int(ratio * max(packed, 1)) + CHUNK)
        bomb = ApiError(
            413,
            "archive_bomb",
            f"the archive expands more than {ratio:g} times its size (or over the upload limit)",
            field="archive",
            file=rel,
        )
        try:
            with _open_member(archive, kind, info) as src:
                size, sha = write_file(src, dest / rel, limit, rel, bomb)  # bytes read, not the header's
        except _CORRUPT as err:
            raise ApiError(
                400, "invalid_archive", f"member {rel!r} is corrupt ({err})", field="archive", file=rel
            ) from None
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
    from sparis.data.errors import DatasetError, resolve_inside
    from sparis.data.importers import detect_format, image_size, load_dataset
    from sparis.data.readers import check_frame_maps, load_mesh, read_image

    def problem(err: DatasetError, status: int = 422) -> ApiError:
        message = scrub(err.message, input_dir)
        return ApiError(status, err.code, message, field=err.field, file=dataset_path(err.file, input_dir))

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
        for frame in dataset.frames:  # decoded as the pipeline will: corrupt files fail here, not later
            read_image(dataset.root / frame.image, max_pixels=settings.max_pixels)
            check_frame_maps(dataset, frame, frame.width, frame.height)
        if dataset.gt_mesh:
            load_mesh(resolve_inside(dataset.root, dataset.gt_mesh, file=dataset.root, field="gt_mesh"))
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


def scrub(message: str, root: Path) -> str:
    """A message with the server's own folders taken out: paths read relative to the dataset."""
    for prefix in {f"{root.resolve()}/", f"{root}/"}:
        message = message.replace(prefix, "")
    return message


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
