"""``AsyncClient`` and ``AsyncJob``: the :class:`~sparis_client.Client` surface for asyncio code (the
same retries, errors, resumable uploads and events), on ``httpx.AsyncClient``."""

from __future__ import annotations

import asyncio
import hashlib
import time
from collections.abc import AsyncIterator, Callable, Mapping
from pathlib import Path
from typing import Any

import httpx

from sparis_client.client import (
    TERMINAL,
    WAIT_TIMEOUT_S,
    Files,
    JobState,
    _error,
    _parse_events,
    _retry_after,
    _Sent,
    mesh_format,
    page_params,
    retryable,
)
from sparis_client.errors import (
    ApiError,
    ClientError,
    JobFailed,
    TransportError,
    UploadInterrupted,
    WaitTimeout,
)


class AsyncClient:
    """A Sparis server at ``url`` for asyncio; ``async with AsyncClient(url) as client: ...``."""

    def __init__(
        self,
        url: str = "http://127.0.0.1:8000",
        token: str | None = None,
        timeout: float = 120.0,
        retries: int = 5,
        backoff_s: float = 0.5,
        transport: httpx.AsyncBaseTransport | None = None,
    ):
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        self.url = url.rstrip("/")
        self.retries, self.backoff_s = retries, backoff_s
        self.http = httpx.AsyncClient(
            base_url=self.url, headers=headers, timeout=timeout, transport=transport
        )

    async def aclose(self) -> None:
        await self.http.aclose()

    async def __aenter__(self) -> AsyncClient:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def request(
        self, method: str, path: str, *, idempotent: bool = True, **kwargs: Any
    ) -> httpx.Response:
        """As :meth:`Client.request`: connection failures and 502-504 retried when safe, 429/503 always,
        after ``Retry-After``."""
        for attempt in range(self.retries + 1):
            wait = self.backoff_s * 2**attempt
            try:
                response = await self.http.request(method, path, **kwargs)
            except httpx.ConnectError as err:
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
                failure, wait = _error(response), max(wait, _retry_after(response))
            if attempt == self.retries:
                raise TransportError(f"{method} {self.url}{path}: {failure}") from None
            await asyncio.sleep(wait)
        raise AssertionError("unreachable")

    async def json(self, method: str, path: str, **kwargs: Any) -> Any:
        return (await self.request(method, path, **kwargs)).json()

    async def health(self) -> dict:
        return await self.json("GET", "/v1/health")

    async def info(self) -> dict:
        return await self.json("GET", "/v1/info")

    async def options(self) -> list[dict]:
        return (await self.json("GET", "/v1/options"))["options"]

    async def jobs(self, status: str | None = None, limit: int = 50, offset: int = 0) -> list[AsyncJob]:
        body = await self.json("GET", "/v1/jobs", params=page_params(status, limit, offset))
        return [AsyncJob(self, j) for j in body["jobs"]]

    async def iter_jobs(self, status: str | None = None, page: int = 100) -> AsyncIterator[AsyncJob]:
        offset = 0
        while True:
            body = await self.json("GET", "/v1/jobs", params=page_params(status, page, offset))
            for data in body["jobs"]:
                yield AsyncJob(self, data)
            offset += len(body["jobs"])
            if not body["jobs"] or offset >= body["total"]:
                return

    async def job(self, job_id: str) -> AsyncJob:
        return AsyncJob(self, await self.json("GET", f"/v1/jobs/{job_id}"))

    async def submit(
        self,
        source: str | Path | Files,
        options: Mapping[str, Any] | None = None,
        gt_mesh: str | Path | None = None,
        resume: str | None = None,
        progress: Callable[[int, int], None] | None = None,
        parallel: int = 4,
    ) -> AsyncJob:
        """As :meth:`Client.submit` for a folder or a mapping of paths to bytes or files (archives: the
        sync client)."""
        if isinstance(source, (str, Path)):
            root = Path(source)
            if not root.is_dir():
                raise ClientError(f"{root}: no such folder (archives: use Client.submit)")
            files: dict[str, bytes | str | Path] = {
                p.relative_to(root).as_posix(): p for p in sorted(root.rglob("*")) if p.is_file()
            }
        else:
            files = dict(source)
        if not files:
            raise ClientError("no files to submit")
        if gt_mesh is not None:
            files[f"_gt_mesh{Path(gt_mesh).suffix.lower()}"] = Path(gt_mesh)
        if resume:
            job = await self.job(resume)
        else:
            body = await self.json(
                "POST", "/v1/jobs", json={"options": dict(options or {})}, idempotent=False
            )
            job = AsyncJob(self, body)
        try:
            await self._upload(job.id, files, progress, parallel)
            job.data = await self.json("POST", f"/v1/jobs/{job.id}/commit")
        except ApiError:
            if not resume:
                await job.delete()
            raise
        except TransportError as err:
            raise UploadInterrupted(job.id, err) from None
        return job

    async def _upload(
        self,
        job_id: str,
        files: Mapping[str, bytes | str | Path],
        progress: Callable[[int, int], None] | None,
        parallel: int,
    ) -> None:
        have = {f["name"]: f["sha256"] for f in (await self.json("GET", f"/v1/jobs/{job_id}/files"))["files"]}
        sizes = {n: len(v) if isinstance(v, bytes) else Path(v).stat().st_size for n, v in files.items()}
        sent = _Sent(sum(sizes.values()), progress)
        gate = asyncio.Semaphore(max(1, parallel))

        async def put(name: str, value: bytes | str | Path) -> None:
            async with gate:
                data = value if isinstance(value, bytes) else await asyncio.to_thread(Path(value).read_bytes)
                digest = hashlib.sha256(data).hexdigest()
                if have.get(name) != digest:
                    headers = {"Content-SHA256": digest, "Content-Type": "application/octet-stream"}
                    await self.request(
                        "PUT", f"/v1/jobs/{job_id}/files/{name}", content=data, headers=headers
                    )
                sent.add(sizes[name])

        await asyncio.gather(*(put(n, v) for n, v in files.items()))


class AsyncJob(JobState):
    """A job on the server for asyncio code; ``data`` is its last known state."""

    client: AsyncClient

    def __repr__(self) -> str:
        return f"AsyncJob({self.id}, {self.status}, {self.data.get('stage')})"

    async def refresh(self) -> dict:
        self.data = await self.client.json("GET", f"/v1/jobs/{self.id}")
        return self.data

    async def files(self) -> list[dict]:
        return (await self.client.json("GET", f"/v1/jobs/{self.id}/files"))["files"]

    async def wait(
        self,
        poll_s: float = 1.0,
        timeout_s: float | None = WAIT_TIMEOUT_S,
        check: bool = True,
        on_status: Callable[[dict], None] | None = None,
    ) -> dict:
        start, seen = time.monotonic(), None
        while True:
            job = await self.refresh()
            key = (job["status"], job.get("stage"), job.get("progress"))
            if on_status is not None and key != seen:
                on_status(job)
            seen = key
            if job["status"] in TERMINAL:
                break
            if timeout_s is not None and time.monotonic() - start > timeout_s:
                raise WaitTimeout(f"job {self.id} still {job['status']} after {timeout_s} s")
            await asyncio.sleep(poll_s)
        if check and job["status"] != "succeeded":
            raise JobFailed(job)
        return job

    async def logs(self, since: int = 0) -> list[str]:
        body = await self.client.json("GET", f"/v1/jobs/{self.id}/logs", params={"since": since})
        return [line["line"] for line in body["lines"]]

    async def events(self, reconnects: int = 5) -> AsyncIterator[tuple[str, dict]]:
        """As :meth:`Job.events`: reopened from ``Last-Event-ID`` when the stream drops."""
        last: str | None = None
        for attempt in range(reconnects + 1):
            headers = {"Last-Event-ID": last} if last else {}
            try:
                async with self.client.http.stream(
                    "GET", f"/v1/jobs/{self.id}/events", timeout=None, headers=headers
                ) as response:
                    if response.is_error:
                        await response.aread()
                        raise _error(response)
                    lines = [line async for line in response.aiter_lines()]
                    for event, data, ident in _parse_events(iter(lines)):
                        last = ident or last
                        yield event, data
                    return
            except httpx.TransportError as err:
                if attempt == reconnects:
                    raise TransportError(f"events of job {self.id}: {err}") from None
                await asyncio.sleep(self.client.backoff_s * 2**attempt)

    async def cancel(self) -> dict:
        self.data = await self.client.json("POST", f"/v1/jobs/{self.id}/cancel")
        return self.data

    async def restart(self, from_stage: str | None = None) -> dict:
        self.data = await self.client.json(
            "POST", f"/v1/jobs/{self.id}/restart", json={"from_stage": from_stage}
        )
        return self.data

    async def delete(self) -> None:
        await self.client.request("DELETE", f"/v1/jobs/{self.id}")

    async def metrics(self) -> dict:
        return await self.client.json("GET", f"/v1/jobs/{self.id}/metrics")

    async def download_mesh(self, path: str | Path, format: str | None = None) -> Path:
        return await self._download(
            f"/v1/jobs/{self.id}/mesh", Path(path), {"format": mesh_format(path, format)}
        )

    async def download_bundle(self, path: str | Path) -> Path:
        return await self._download(f"/v1/jobs/{self.id}/bundle", Path(path), None)

    async def viewer(self, what: str) -> dict:
        """``cameras``, ``priors``, ``priors/points``, ``losses`` or ``views/N/priors`` of the job."""
        return await self.client.json("GET", f"/v1/jobs/{self.id}/{what}")

    async def download_view_image(self, view: int, path: str | Path) -> Path:
        return await self._download(f"/v1/jobs/{self.id}/views/{view}/image", Path(path), None)

    async def download_error_mesh(self, path: str | Path) -> Path:
        return await self._download(f"/v1/jobs/{self.id}/mesh/error", Path(path), None)

    async def _download(self, url: str, path: Path, params: dict | None) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.part")
        async with self.client.http.stream("GET", url, params=params) as response:
            if response.is_error:
                await response.aread()
                raise _error(response)
            with open(tmp, "wb") as fh:
                async for chunk in response.aiter_bytes(1 << 20):
                    fh.write(chunk)
        tmp.replace(path)
        return path


__all__ = ["AsyncClient", "AsyncJob"]
