"""Where job files live when the API and the workers do not share a disk: an fsspec URL every process
can reach (``s3://bucket/prefix`` on S3 or MinIO, ``gs://``, ...), mirroring the layout of
``DATA_DIR/jobs/<id>/``. Each process keeps a local working copy under its own ``DATA_DIR``.

Who moves what, and when:

- The API pushes ``input/`` and the GT mesh when a job is committed, before it is queued.
- A worker pulls them, and ``output/`` (the bundle of earlier attempts), before it runs a job; it pushes
  ``output/`` after every stage, every ``storage_sync_s`` during a stage, and when the job ends. A job
  re-delivered to another worker resumes from what was last pushed (the last checkpoint among it).
- The API pulls ``output/`` when a result is first asked for after the job finished.

A push uploads files that changed since this process last pushed them, deletes remote files that are
gone locally, and uploads zarr metadata (``zarr.json``) last, root last, so the remote bundle never
marks a stage complete before its arrays are there. Without ``storage_url`` nothing moves: ``DATA_DIR``
is local (one machine) or a shared path every worker mounts.
"""

from __future__ import annotations

import os
import shutil
import threading
import time
from pathlib import Path
from typing import Any, NamedTuple

import fsspec


class JobPaths(NamedTuple):
    """A job's folders under the data folder. Defined here only."""

    root: Path
    input: Path  #: the committed dataset
    upload: Path  #: archives as they arrive
    output: Path  #: bundle, meshes, metrics


def job_paths(data_dir: Path, job_id: str) -> JobPaths:
    root = Path(data_dir) / "jobs" / job_id
    return JobPaths(root, root / "input", root / "upload", root / "output")


class StorageError(Exception):
    """The object store could not be reached or refused an operation."""


def _metadata_last(rel: str) -> tuple[int, int, str]:
    # data first; then zarr.json files deepest first, so the root's (which lists finished stages) is last
    if Path(rel).name == "zarr.json":
        return (1, -rel.count("/"), rel)
    return (0, 0, rel)


class JobFiles:
    """The job trees of one ``DATA_DIR``, mirrored to ``url`` when one is set."""

    def __init__(self, data_dir: Path, url: str | None = None, options: dict | None = None):
        self.data_dir = Path(data_dir)
        self.url = url.rstrip("/") if url else None
        self._fs: Any = None
        self._root = ""
        if self.url:
            self._fs, self._root = fsspec.core.url_to_fs(self.url, **(options or {}))
        self._pushed: dict[str, tuple[int, int]] = {}  # local path -> (size, mtime_ns) at its last push
        self._locks: dict[str, threading.Lock] = {}  # one per job: jobs move files independently
        self._guard = threading.Lock()

    def _lock(self, job_id: str) -> threading.Lock:
        with self._guard:
            return self._locks.setdefault(job_id, threading.Lock())

    @property
    def remote(self) -> bool:
        return self._fs is not None

    def local(self, job_id: str) -> Path:
        return job_paths(self.data_dir, job_id).root

    def _remote(self, job_id: str, rel: str = "") -> str:
        return f"{self._root}/jobs/{job_id}" + (f"/{rel}" if rel else "")

    def _call(self, what: str, fn, *args):
        try:
            return fn(*args)
        except FileNotFoundError:
            raise
        except Exception as err:  # botocore, aiohttp and OS errors alike: say which operation failed
            message = f"object store {self.url}: {what} failed: {type(err).__name__}: {err}"
            raise StorageError(message) from err

    # --- push --------------------------------------------------------------------------------------

    def push(self, job_id: str, part: str) -> int:
        """Upload the job's ``part`` (a folder such as ``input`` or ``output``, or a root file); returns
        the files uploaded. Remote files of that part that no longer exist locally are deleted."""
        if not self.remote:
            return 0
        with self._lock(job_id):
            base = self.local(job_id)
            src = base / part
            files = sorted((p for p in src.rglob("*") if p.is_file()), key=lambda p: str(p))
            if src.is_file():
                files = [src]
            rels = {p.relative_to(base).as_posix(): p for p in files if not p.name.startswith(".")}
            remote = self._listing(job_id, part)
            sent = 0
            for rel in sorted(rels, key=_metadata_last):
                path = rels[rel]
                stat = path.stat()
                key = (stat.st_size, stat.st_mtime_ns)
                if rel in remote and self._pushed.get(str(path)) == key:
                    continue
                self._call(f"upload {rel}", self._fs.put_file, str(path), self._remote(job_id, rel))
                self._pushed[str(path)] = key
                sent += 1
            stale = [self._remote(job_id, r) for r in remote if r not in rels]
            if stale:
                self._call(f"delete {len(stale)} files of {part}", self._fs.rm, stale)
            return sent

    def _listing(self, job_id: str, part: str) -> set[str]:
        """Remote files under the job's ``part``, relative to the job's folder."""
        top = self._remote(job_id)
        self._fs.invalidate_cache(top)  # another process may have changed it since we last looked
        try:
            found = self._call(f"list {part}", self._fs.find, self._remote(job_id, part))
        except FileNotFoundError:
            return set()
        return {f[len(top) + 1 :] for f in found}

    # --- pull --------------------------------------------------------------------------------------

    def pull(self, job_id: str, part: str) -> bool:
        """Replace the local ``part`` with the remote one (False, and the local part removed, when the
        store has none). The download lands beside it first, so a failure leaves the old copy."""
        if not self.remote:
            return (self.local(job_id) / part).exists()
        with self._lock(job_id):
            return self._pull(job_id, part)

    def _pull(self, job_id: str, part: str) -> bool:
        base = self.local(job_id)
        remote = self._listing(job_id, part)
        dest = base / part
        if not remote:
            _remove(dest)
            return False
        tmp = base / f".{part}.{os.getpid()}.{threading.get_ident()}.part"
        _remove(tmp)
        try:
            for rel in sorted(remote):
                target = tmp / Path(rel).relative_to(part) if rel != part else tmp
                target.parent.mkdir(parents=True, exist_ok=True)
                self._call(f"download {rel}", self._fs.get_file, self._remote(job_id, rel), str(target))
        except BaseException:
            _remove(tmp)
            raise
        _remove(dest)
        os.replace(tmp, dest)
        # what was just pulled is what the store has: a later push need not send it back
        for path in [dest] if dest.is_file() else dest.rglob("*"):
            if path.is_file():
                stat = path.stat()
                self._pushed[str(path)] = (stat.st_size, stat.st_mtime_ns)
        return True

    def results(self, job_id: str, stamp: str) -> None:
        """Make the local ``output/`` the store's, once per ``stamp`` (the job's finish time): the API's
        cache of a finished job's results, refreshed when the job finishes again (a restart)."""
        if not self.remote:
            return
        marker = self.local(job_id) / ".output-pulled"
        with self._lock(job_id):
            if marker.exists() and marker.read_text() == stamp:
                return
            self._pull(job_id, "output")
            (self.local(job_id) / "bundle.zip").unlink(missing_ok=True)  # made from the old copy
            marker.write_text(stamp)

    def parts(self, job_id: str) -> set[str]:
        """Top-level names the store holds for the job (``input``, ``output``, ``gt_mesh.ply``...)."""
        if not self.remote:
            base = self.local(job_id)
            return {p.name for p in base.iterdir()} if base.is_dir() else set()
        self._fs.invalidate_cache(self._remote(job_id))
        try:
            names = self._call("list the job", self._fs.ls, self._remote(job_id), False)
        except FileNotFoundError:
            return set()
        return {str(n).rstrip("/").rsplit("/", 1)[-1] for n in names}

    def delete(self, job_id: str) -> None:
        """Remove the job's files, local and remote."""
        _remove(self.local(job_id))
        if self.remote:
            try:
                self._call("delete the job", self._fs.rm, self._remote(job_id), True)
            except FileNotFoundError:
                pass
            with self._guard:
                prefix = str(self.local(job_id)) + os.sep
                self._pushed = {k: v for k, v in self._pushed.items() if not k.startswith(prefix)}
                self._locks.pop(job_id, None)


class Syncer:
    """Pushes a running job's ``output/`` at most every ``every_s`` seconds (and on demand)."""

    def __init__(self, files: JobFiles, job_id: str, every_s: float):
        self.files, self.job_id, self.every_s = files, job_id, every_s
        self._last = time.monotonic()

    def maybe(self) -> None:
        if self.files.remote and time.monotonic() - self._last >= self.every_s:
            self.now()

    def now(self) -> None:
        if self.files.remote:
            self.files.push(self.job_id, "output")
            self._last = time.monotonic()


def _remove(path: Path) -> None:
    if path.is_dir():
        shutil.rmtree(path, ignore_errors=True)
    elif path.exists():
        path.unlink()
