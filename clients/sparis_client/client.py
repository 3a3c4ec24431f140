"""``Client`` and ``Job``: submit a dataset, follow it, fetch its results."""

from __future__ import annotations

import hashlib
import json
import sys
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import IO, Any

import httpx

from sparis_client.errors import (
    ApiError,
    ClientError,
    JobFailed,
    TransportError,
    UploadInterrupted,
    WaitTimeout,
    from_response,
)

ARCHIVE_SUFFIXES = (".zip", ".tar", ".tar.gz", ".tgz", ".tar.bz2", ".tar.xz")
TERMINAL = ("succeeded", "failed", "canceled")
#: Answers worth retrying: the server is restarting, overloaded or briefly unavailable.
RETRY_STATUS = (502, 503, 504)
#: Answers that say nothing was done (a full queue, an object store that did not answer): retried
#: whatever the method, after the server's ``Retry-After``.
REFUSED_STATUS = (429, 503)
#: the longest ``Retry-After`` honoured, seconds (a longer one is waited for this long)
MAX_RETRY_AFTER_S = 60.0
#: ``Job.wait``'s default timeout: the server's own runtime limit
WAIT_TIMEOUT_S = 24 * 3600.0
MESH_FORMATS = ("ply", "obj", "glb")
#: ``progress(sent, total)`` of an upload, in bytes
UploadProgress = Callable[[int, int], None]

Files = Mapping[str, bytes | str | Path]


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        while chunk := fh.read(1 << 20):
            digest.update(chunk)
    return digest.hexdigest()


class Client:
    """A Sparis server at ``url``; ``token`` is the bearer token when the server has auth on."""

    def __init__(
        self,
        url: str = "http://127.0.0.1:8000",
        token: str | None = None,
        timeout: float = 120.0,
        retries: int = 5,
        backoff_s: float = 0.5,
        transport: httpx.BaseTransport | None = None,
    ):
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        self.url = url.rstrip("/")
        self.retries, self.backoff_s = retries, backoff_s
        self.http = httpx.Client(base_url=self.url, headers=headers, timeout=timeout, transport=transport)

    def close(self) -> None:
        self.http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- transport ----------------------------------------------------------------------------------

    def request(self, method: str, path: str, *, idempotent: bool = True, **kwargs: Any) -> httpx.Response:
        """One call; connection failures and 502-504 are retried with backoff when it is safe to, and
        429/503 (nothing was done) always, after the server's ``Retry-After``."""
        for attempt in range(self.retries + 1):
            wait = self.backoff_s * 2**attempt
            try:
                response = self.http.request(method, path, **kwargs)
            except httpx.ConnectError as err:  # nothing was sent: always safe to retry
                failure: Exception = err
            except httpx.TransportError as err:
                if not idempotent:
                    raise TransportError(f"{method} {path}: {err}") from None
                failure = err
            else:
                if not response.is_error:
                    return response
                if not retryable(response.status_code, idempotent) or attempt == self.retries:
                    raise _error(response)
                failure = _error(response)
                wait = max(wait, _retry_after(response))
            if attempt == self.retries:
                raise TransportError(f"{method} {self.url}{path}: {failure}") from None
            time.sleep(wait)
            for value in kwargs.values():  # rewind file bodies before sending them again
                if hasattr(value, "seek"):
                    value.seek(0)
        raise AssertionError("unreachable")

    def json(self, method: str, path: str, **kwargs: Any) -> Any:
        return self.request(method, path, **kwargs).json()

    # --- service ------------------------------------------------------------------------------------

    def health(self) -> dict:
        return self.json("GET", "/v1/health")

    def info(self) -> dict:
        return self.json("GET", "/v1/info")

    def options(self) -> list[dict]:
        return self.json("GET", "/v1/options")["options"]

    def jobs(self, status: str | None = None, limit: int = 50, offset: int = 0) -> list[Job]:
        """One page of jobs, newest first (:meth:`iter_jobs` walks them all)."""
        return [Job(self, j) for j in self._page(status, limit, offset)["jobs"]]

    def iter_jobs(self, status: str | None = None, page: int = 100) -> Iterator[Job]:
        """Every job (of ``status``), page by page over the server's ``total``."""
        offset = 0
        while True:
            body = self._page(status, page, offset)
            for data in body["jobs"]:
                yield Job(self, data)
            offset += len(body["jobs"])
            if not body["jobs"] or offset >= body["total"]:
                return

    def _page(self, status: str | None, limit: int, offset: int) -> dict:
        return self.json("GET", "/v1/jobs", params=page_params(status, limit, offset))

    def job(self, job_id: str) -> Job:
        return Job(self, self.json("GET", f"/v1/jobs/{job_id}"))

    def submit(
        self,
        source: str | Path | Files,
        options: Mapping[str, Any] | None = None,
        gt_mesh: str | Path | None = None,
        resume: str | None = None,
        progress: UploadProgress | None = None,
        parallel: int = 4,
    ) -> Job:
        """Submit a dataset: a folder (uploaded file by file, ``parallel`` at a time, each retried and
        checksummed; ``resume`` with a job id skips what already arrived), a ``.zip``/``.tar`` archive
        (one multipart request), or a mapping of dataset paths to bytes or files. ``progress(sent,
        total)`` follows the bytes. Returns the queued job.

        If the upload fails, a refused dataset's job is deleted; after a network failure it is kept and
        :class:`UploadInterrupted` names it (``resume=`` that id finishes the upload)."""
        options = dict(options or {})
        if isinstance(source, (str, Path)) and Path(source).is_file():
            if not str(source).lower().endswith(ARCHIVE_SUFFIXES):
                raise ClientError(f"{source}: not a dataset folder or a .zip/.tar archive")
            return self._submit_archive(Path(source), options, gt_mesh, progress)
        if isinstance(source, (str, Path)):
            root = Path(source)
            if not root.is_dir():
                raise ClientError(f"{root}: no such folder or archive")
            files: dict[str, bytes | str | Path] = {
                p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*")) if p.is_file()
            }
        else:
            files = dict(source)
        if not files:
            raise ClientError("no files to submit")
        job = (
            self.job(resume)
            if resume
            else Job(self, self.json("POST", "/v1/jobs", json={"options": options}, idempotent=False))
        )
        if gt_mesh is not None:
            files[f"_gt_mesh{Path(gt_mesh).suffix.lower()}"] = Path(gt_mesh)
        try:
            self._upload(job.id, files, progress, parallel)
            job.data = self.json("POST", f"/v1/jobs/{job.id}/commit")
        except ApiError:
            if not resume:  # the server refused the dataset: nothing to resume
                job.delete()
            raise
        except TransportError as err:
            raise UploadInterrupted(job.id, err) from None
        return job

    def _upload(
        self,
        job_id: str,
        files: Mapping[str, bytes | str | Path],
        progress: UploadProgress | None,
        parallel: int,
    ) -> None:
        have = {f["name"]: f["sha256"] for f in self.json("GET", f"/v1/jobs/{job_id}/files")["files"]}
        sizes = {
            name: len(v) if isinstance(v, bytes) else Path(v).stat().st_size for name, v in files.items()
        }
        counter = _Sent(sum(sizes.values()), progress)
        with ThreadPoolExecutor(max(1, parallel)) as pool:
            done = [pool.submit(self._put, job_id, n, v, have, counter) for n, v in files.items()]
            for future in done:
                future.result()  # the first failure is raised, the others still finish or fail

    def _put(
        self, job_id: str, name: str, value: bytes | str | Path, have: Mapping[str, str], sent: _Sent
    ) -> None:
        if isinstance(value, bytes):
            digest = hashlib.sha256(value).hexdigest()
        else:
            digest = _sha256(Path(value))
        if have.get(name) == digest:
            sent.add(len(value) if isinstance(value, bytes) else Path(value).stat().st_size)
            return  # arrived in an earlier try
        headers = {"Content-SHA256": digest, "Content-Type": "application/octet-stream"}
        path = f"/v1/jobs/{job_id}/files/{name}"
        if isinstance(value, bytes):
            self.request("PUT", path, content=value, headers=headers)
            sent.add(len(value))
            return
        with open(value, "rb") as fh:
            self.request("PUT", path, content=_FileBody(fh, sent), headers=headers)

    def _submit_archive(
        self, archive: Path, options: dict, gt_mesh: str | Path | None, progress: UploadProgress | None
    ) -> Job:
        with open(archive, "rb") as fh:
            sent = _Sent(archive.stat().st_size, progress)
            parts: list[tuple[str, tuple[str, Any, str]]] = [
                ("archive", (archive.name, _Counted(fh, sent), "application/octet-stream"))
            ]
            mesh_fh = open(gt_mesh, "rb") if gt_mesh else None
            try:
                if mesh_fh is not None:
                    parts.append(("gt_mesh", (Path(str(gt_mesh)).name, mesh_fh, "application/octet-stream")))
                body = self.json(
                    "POST", "/v1/jobs", files=parts, data={"options": json.dumps(options)}, idempotent=False
                )
            finally:
                if mesh_fh is not None:
                    mesh_fh.close()
        return Job(self, body)


class _Sent:
    """Bytes sent so far by every upload thread, reported to ``progress(sent, total)``."""

    def __init__(self, total: int, progress: UploadProgress | None):
        self.total, self.progress, self.sent = total, progress, 0
        self.lock = threading.Lock()

    def add(self, n: int) -> None:
        with self.lock:
            self.sent += n
            sent = self.sent
        if self.progress is not None:
            self.progress(sent, self.total)


class _FileBody:
    """A file streamed in 1 MiB chunks that :meth:`Client.request` can rewind for a retry (what a
    failed try counted is taken back)."""

    def __init__(self, fh: IO[bytes], sent: _Sent):
        self.fh, self.sent, self.counted = fh, sent, 0

    def __iter__(self) -> Iterator[bytes]:
        while chunk := self.fh.read(1 << 20):
            self.counted += len(chunk)
            self.sent.add(len(chunk))
            yield chunk

    def seek(self, offset: int) -> None:
        self.fh.seek(offset)
        self.sent.add(-self.counted)
        self.counted = 0


class _Counted:
    """A file object whose reads are counted (the multipart encoder reads the archive through it)."""

    def __init__(self, fh: IO[bytes], sent: _Sent):
        self.fh, self.sent = fh, sent

    def read(self, n: int = -1) -> bytes:
        chunk = self.fh.read(n)
        self.sent.add(len(chunk))
        return chunk

    def __getattr__(self, name: str) -> Any:  # seek, tell, name... of the file itself
        return getattr(self.fh, name)


def page_params(status: str | None, limit: int, offset: int) -> dict[str, Any]:
    """The query of one page of ``GET /v1/jobs``."""
    return {"limit": limit, "offset": offset, **({"status": status} if status else {})}


def mesh_format(path: str | Path, format: str | None) -> str:
    """``format``, else the file name's suffix, else PLY; a format the server does not write is refused."""
    fmt = (format or Path(path).suffix.lstrip(".") or "ply").lower()
    if fmt not in MESH_FORMATS:
        raise ClientError(f"{path}: no mesh format {fmt!r}; the server writes {', '.join(MESH_FORMATS)}")
    return fmt


def retryable(status: int, idempotent: bool) -> bool:
    """Whether an error answer may be sent again: nothing was done (429, 503), or the request is safe
    to repeat and a proxy or a restarting server answered (502-504)."""
    return status in REFUSED_STATUS or (status in RETRY_STATUS and idempotent)


def _retry_after(response: httpx.Response) -> float:
    try:
        return min(MAX_RETRY_AFTER_S, max(0.0, float(response.headers.get("retry-after", 0))))
    except ValueError:  # an HTTP date: not sent by this server
        return 0.0


def _error(response: httpx.Response) -> ApiError:
    try:
        body = response.json()
    except ValueError:
        body = {"code": "http_error", "detail": response.text[:200]}
    return from_response(response.status_code, body if isinstance(body, dict) else {})


class JobState:
    """What the sync and the async job share: the last known state ``data`` and its id and status."""

    def __init__(self, client: Any, data: dict):
        self.client, self.data = client, data

    @property
    def id(self) -> str:
        return str(self.data["id"])

    @property
    def status(self) -> str:
        return str(self.data["status"])


class Job(JobState):
    """A job on the server; ``data`` is its last known state (``refresh()`` fetches it again)."""

    client: Client

    def __repr__(self) -> str:
        return f"Job({self.id}, {self.status}, {self.data.get('stage')}, {self.data.get('progress', 0):.0%})"

    def refresh(self) -> dict:
        self.data = self.client.json("GET", f"/v1/jobs/{self.id}")
        return self.data

    def files(self) -> list[dict]:
        return self.client.json("GET", f"/v1/jobs/{self.id}/files")["files"]

    def wait(
        self,
        progress: bool = False,
        poll_s: float = 1.0,
        timeout_s: float | None = WAIT_TIMEOUT_S,
        check: bool = True,
        on_status: Callable[[dict], None] | None = None,
    ) -> dict:
        """Block until the job ends; ``progress`` draws a bar per stage on stderr; ``on_status(job)`` is
        called whenever its status, stage or progress changes. Raises :class:`JobFailed` if it failed or
        was canceled (unless ``check=False``), :class:`WaitTimeout` after ``timeout_s`` (None: never)."""
        start = time.monotonic()
        bar = _Bar(sys.stderr) if progress else None
        seen = None
        while True:
            job = self.refresh()
            if bar:
                bar.show(job)
            key = (job["status"], job.get("stage"), job.get("progress"))
            if on_status is not None and key != seen:
                on_status(job)
            seen = key
            if job["status"] in TERMINAL:
                break
            if timeout_s is not None and time.monotonic() - start > timeout_s:
                raise WaitTimeout(f"job {self.id} still {job['status']} after {timeout_s} s")
            time.sleep(poll_s)
        if bar:
            bar.close()
        if check and job["status"] != "succeeded":
            raise JobFailed(job)
        return job

    def logs(self, since: int = 0) -> list[str]:
        return [
            line["line"]
            for line in self.client.json("GET", f"/v1/jobs/{self.id}/logs", params={"since": since})["lines"]
        ]

    def events(self, reconnects: int = 5) -> Iterator[tuple[str, dict]]:
        """Server-sent events as ``(event, data)``: ``job`` on each change, ``log`` per line; ends with
        the job. A dropped stream is opened again (``reconnects`` times) from the last line seen
        (``Last-Event-ID``), so no line comes twice."""
        last: str | None = None
        for attempt in range(reconnects + 1):
            headers = {"Last-Event-ID": last} if last else {}
            try:
                with self.client.http.stream(
                    "GET", f"/v1/jobs/{self.id}/events", timeout=None, headers=headers
                ) as response:
                    if response.is_error:
                        response.read()
                        raise _error(response)
                    for event, data, ident in _parse_events(response.iter_lines()):
                        last = ident or last
                        yield event, data
                    return
            except httpx.TransportError as err:
                if attempt == reconnects:
                    raise TransportError(f"events of job {self.id}: {err}") from None
                time.sleep(self.client.backoff_s * 2**attempt)

    def cancel(self) -> dict:
        self.data = self.client.json("POST", f"/v1/jobs/{self.id}/cancel")
        return self.data

    def restart(self, from_stage: str | None = None) -> dict:
        self.data = self.client.json("POST", f"/v1/jobs/{self.id}/restart", json={"from_stage": from_stage})
        return self.data

    def delete(self) -> None:
        self.client.request("DELETE", f"/v1/jobs/{self.id}")

    def metrics(self) -> dict:
        return self.client.json("GET", f"/v1/jobs/{self.id}/metrics")

    def download_mesh(self, path: str | Path, format: str | None = None) -> Path:
        """The mesh as PLY, OBJ or GLB (``format``, else from the file name's suffix, else PLY)."""
        fmt = mesh_format(path, format)
        return self._download(f"/v1/jobs/{self.id}/mesh", Path(path), params={"format": fmt})

    def download_bundle(self, path: str | Path) -> Path:
        return self._download(f"/v1/jobs/{self.id}/bundle", Path(path))

    # what a viewer shows (each once its stage has finished; docs/web.md)

    def viewer(self, what: str) -> dict:
        """``cameras``, ``priors``, ``priors/points``, ``losses`` or ``views/N/priors`` of the job."""
        return self.client.json("GET", f"/v1/jobs/{self.id}/{what}")

    def download_view_image(self, view: int, path: str | Path) -> Path:
        return self._download(f"/v1/jobs/{self.id}/views/{view}/image", Path(path))

    def download_error_mesh(self, path: str | Path) -> Path:
        """With a GT mesh: the mesh coloured by its distance to it (PLY, 0..5 cm green to red)."""
        return self._download(f"/v1/jobs/{self.id}/mesh/error", Path(path))

    def _download(self, url: str, path: Path, params: dict | None = None) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.part")
        with self.client.http.stream("GET", url, params=params) as response:
            if response.is_error:
                response.read()
                raise _error(response)
            with open(tmp, "wb") as fh:
                for chunk in response.iter_bytes(1 << 20):
                    fh.write(chunk)
        tmp.replace(path)
        return path


def _parse_events(lines: Iterator[str]) -> Iterator[tuple[str, dict, str | None]]:
    """``text/event-stream`` lines -> ``(event, data, id)`` per event."""
    event, data, ident = "message", "", None
    for line in lines:
        if not line:
            if data:
                yield event, json.loads(data), ident
            event, data, ident = "message", "", None
        elif line.startswith("event:"):
            event = line[6:].strip()
        elif line.startswith("data:"):
            data += line[5:].strip()
        elif line.startswith("id:"):
            ident = line[3:].strip()


class _Bar:
    """One line per stage: ``training [#########-----]  62%  eta 120 s``."""

    def __init__(self, out: Any):
        self.out, self.stage = out, None

    def show(self, job: dict) -> None:
        stage = job.get("stage") or job["status"]
        if self.stage is not None and stage != self.stage:
            self.out.write("\n")
        self.stage = stage
        frac = float(job.get("stage_progress") or 0)
        filled = round(frac * 24)
        eta = f"  eta {job['eta_s']:.0f} s" if job.get("eta_s") else ""
        total = f"  (job {float(job.get('progress') or 0):.0%})"
        self.out.write(f"\r  {stage:<9} [{'#' * filled}{'-' * (24 - filled)}] {frac:4.0%}{eta}{total}   ")
        self.out.flush()

    def close(self) -> None:
        self.out.write("\n")
        self.out.flush()
