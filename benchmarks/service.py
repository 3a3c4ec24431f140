"""Service benchmark: with one job training, ``GET /v1/jobs/{id}`` latency under 50 concurrent clients,
and a 200 MB upload's throughput on loopback. Prints one JSON document. Uses ``wrk`` for the latency
when it is installed (``apt install wrk``), else a Python load generator that is itself the bottleneck.

    python -m benchmarks.service [--clients 50] [--requests 40] [--upload-mb 200] [--runs 3]
    python -m benchmarks.service --abuse [--seconds 30]

``--abuse``: 4 clients send oversized (chunked JSON and multipart bodies of 300 MiB, a lying
Content-Length), slow (a body at a few KB/s) and chunked bodies for ``--seconds`` while one normal client
polls ``GET /v1/jobs/{id}``; prints the API process's peak RSS and that client's latency.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import hashlib
import json
import multiprocessing
import os
import re
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx

from benchmarks.common import machine
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_tiny
from sparis_client import Client


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


async def _hammer(url: str, path: str, clients: int, requests: int) -> tuple[list[float], int]:
    latencies: list[float] = []
    errors = 0
    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=30) as http:

        async def one_client() -> None:
            nonlocal errors
            for _ in range(requests):
                t = time.perf_counter()
                try:
                    r = await http.get(path)
                    ok = r.status_code == 200
                except httpx.HTTPError:
                    ok = False
                latencies.append(time.perf_counter() - t)
                errors += not ok

        await asyncio.gather(*(one_client() for _ in range(clients)))
    return latencies, errors


def _wrk(url: str, clients: int, seconds: int) -> dict | None:
    """Latency percentiles from wrk (a C load generator: the Python one measures mostly itself)."""
    if shutil.which("wrk") is None:
        return None
    out = subprocess.run(
        ["wrk", "-t1", f"-c{clients}", f"-d{seconds}s", "--latency", url], capture_output=True, text=True
    ).stdout
    scale = {"us": 1e-3, "ms": 1.0, "s": 1e3}

    def ms(text: str) -> float:
        m = re.match(r"([\d.]+)(us|ms|s)", text)
        assert m, text
        return round(float(m.group(1)) * scale[m.group(2)], 2)

    pct = dict(re.findall(r"^\s+(50|90|99)%\s+(\S+)", out, re.M))
    errors = sum(int(n) for n in re.findall(r"Non-2xx or 3xx responses: (\d+)", out))
    errors += sum(int(n) for n in re.findall(r"(?:connect|read|write|timeout) (\d+)", out))
    return {
        "tool": "wrk",
        "requests": int(re.search(r"(\d+) requests in", out).group(1)),  # type: ignore[union-attr]
        "errors": errors,
        "p50_ms": ms(pct["50"]),
        "p90_ms": ms(pct["90"]),
        "p99_ms": ms(pct["99"]),
        "requests_per_s": float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1)),  # type: ignore[union-attr]
    }


def _pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def _upload(client: Client, blob_path: Path, size: int) -> float:
    job = client.json("POST", "/v1/jobs", json={"options": {}})
    sha = hashlib.sha256(blob_path.read_bytes()).hexdigest()
    start = time.perf_counter()
    client._put(job["id"], "big.bin", blob_path, {})
    seconds = time.perf_counter() - start
    assert sha == client.json("GET", f"/v1/jobs/{job['id']}/files")["files"][0]["sha256"]
    client.request("DELETE", f"/v1/jobs/{job['id']}")
    return size / seconds / 1e6


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


class _Answer:
    def __init__(self, status_code: int):
        self.status_code = status_code


def _lying(url: str, size: int) -> _Answer:
    """A JSON body of ``size`` bytes declared as 10 (an HTTP client refuses to send that: a raw socket)."""
    host, port = url.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=30) as sock:
        head = f"POST /v1/jobs HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\n"
        sock.sendall(head.encode() + b"Content-Length: 10\r\nConnection: close\r\n\r\n")
        try:
            sock.sendall(b"{" + b" " * size + b"}")
        except OSError:
            pass  # the server answered and closed after the 10 bytes it was told of
        reply = sock.recv(64).split(b" ")
    return _Answer(int(reply[1]) if len(reply) > 1 and reply[1].isdigit() else 0)


def _abuse_process(url: str, stop: Any, out: Any) -> None:
    """The four abusers in a process of their own (a client's threads would share the GIL with the
    normal client being measured and slow it, not the server); their answer counts go to ``out``."""
    threads, answers = _abusers(url, stop)
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    out.put(answers)


def _abusers(url: str, stop: Any) -> tuple[list[threading.Thread], dict[str, dict[int, int]]]:
    """Four clients that send what a careless or hostile one does, until ``stop``, and the count of
    each one's answers by status (0: the connection was closed)."""
    mib = 1 << 20

    def body(total: int, piece: int = mib, pause: float = 0.0):
        sent = 0
        while sent < total and not stop.is_set():
            yield b" " * piece
            sent += piece
            if pause:
                time.sleep(pause)

    def multipart(total: int):
        yield b'--x\r\nContent-Disposition: form-data; name="files"; filename="big.png"\r\n\r\n'
        yield from body(total)
        yield b"\r\n--x--\r\n"

    json_kind = {"content-type": "application/json"}
    senders = {
        "chunked JSON of 300 MiB": lambda h: h.post("/v1/jobs", content=body(300 * mib), headers=json_kind),
        "chunked multipart of 300 MiB": lambda h: h.post(
            "/v1/jobs",
            content=multipart(300 * mib),
            headers={"content-type": "multipart/form-data; boundary=x"},
        ),
        "lying Content-Length": lambda h: _lying(url, 8 * mib),
        "slow body (4 KB/s)": lambda h: h.post(
            "/v1/jobs", content=body(64 * mib, 4096, 1.0), headers=json_kind
        ),
    }
    answers: dict[str, dict[int, int]] = {name: {} for name in senders}

    def run(name: str) -> None:
        with httpx.Client(base_url=url, timeout=120) as http:
            while not stop.is_set():
                try:
                    status = senders[name](http).status_code
                except (httpx.HTTPError, OSError):
                    status = 0  # the server closed the connection mid-body
                answers[name][status] = answers[name].get(status, 0) + 1

    return [threading.Thread(target=run, args=(n,), daemon=True) for n in senders], answers


@contextlib.contextmanager
def _serving(root: Path) -> Iterator[tuple[subprocess.Popen, str]]:
    """The tiny scene in ``root / "tiny"`` and a ``sparis serve`` on a free port (stopped after)."""
    write_toy_dataset(make_tiny(), root / "tiny")
    port = _port()
    cmd = [sys.executable, "-m", "sparis.cli", "serve", "--port", str(port), "--data", str(root / "data")]
    with open(root / "server.log", "wb") as log:
        server = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ))
    try:
        yield server, f"http://127.0.0.1:{port}"
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(60)


def abuse(seconds: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        with _serving(root) as (server, url):
            with Client(url, retries=8) as client:
                client.health()
                job = client.submit(root / "tiny", options={"profile": "smoke", "iterations": 100000})
                idle_mb = _rss_mb(server.pid)
                spawn = multiprocessing.get_context("spawn")
                stop, out = spawn.Event(), spawn.Queue()
                abusers = spawn.Process(target=_abuse_process, args=(url, stop, out), daemon=True)
                peak = [idle_mb]

                def sample() -> None:
                    while not stop.is_set():
                        peak.append(_rss_mb(server.pid))
                        time.sleep(0.05)

                sampler = threading.Thread(target=sample, daemon=True)
                abusers.start()
                sampler.start()
                latency = []
                end = time.monotonic() + seconds
                with httpx.Client(base_url=url, timeout=30) as http:
                    while time.monotonic() < end:
                        start = time.perf_counter()
                        assert http.get(f"/v1/jobs/{job.id}").status_code == 200
                        latency.append(time.perf_counter() - start)
                        time.sleep(0.02)
                stop.set()
                answers = out.get(timeout=130)
                abusers.join(10)
                after_mb = _rss_mb(server.pid)
                job.cancel()
    return {
        "benchmark": "service --abuse",
        "machine": machine(),
        "seconds": seconds,
        "abusers": {name: {str(k): v for k, v in sorted(codes.items())} for name, codes in answers.items()},
        "api_rss_mb": {"idle": round(idle_mb, 1), "peak": round(max(peak), 1), "after": round(after_mb, 1)},
        "target_peak_rss_mb": 300,
        "status_latency": {
            "requests": len(latency),
            "p50_ms": round(1000 * _pct(latency, 0.5), 2),
            "p99_ms": round(1000 * _pct(latency, 0.99), 2),
            "max_ms": round(1000 * max(latency), 2),
            "target_p99_ms": 100,
        },
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--abuse", action="store_true", help="peak API RSS under oversized, slow, chunked bodies")
    p.add_argument("--clients", type=int, default=50)
    p.add_argument("--requests", type=int, default=40, help="requests per client (without wrk)")
    p.add_argument("--seconds", type=int, default=10, help="seconds per run (with wrk)")
    p.add_argument("--upload-mb", type=int, default=200)
    p.add_argument("--runs", type=int, default=3)
    args = p.parse_args(argv)
    if args.abuse:
        print(json.dumps(abuse(args.seconds), indent=1))
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        with _serving(root) as (_server, url):
            with Client(url, retries=8) as client:
                client.health()
                # a job that trains for the whole measurement
                job = client.submit(root / "tiny", options={"profile": "smoke", "iterations": 100000})
                while job.refresh()["stage"] != "training":
                    time.sleep(0.2)
                path = f"/v1/jobs/{job.id}"
                runs = []
                for _ in range(args.runs):
                    measured = _wrk(url + path, args.clients, args.seconds)
                    if measured is not None:
                        runs.append(measured)
                        continue
                    lat, errors = asyncio.run(_hammer(url, path, args.clients, args.requests))
                    runs.append(
                        {
                            "tool": "python httpx (wrk is not installed; this generator is the bottleneck)",
                            "requests": len(lat),
                            "errors": errors,
                            "p50_ms": round(1000 * _pct(lat, 0.5), 2),
                            "p99_ms": round(1000 * _pct(lat, 0.99), 2),
                            "max_ms": round(1000 * max(lat), 2),
                        }
                    )
                blob = root / "blob.bin"
                blob.write_bytes(os.urandom(args.upload_mb * 1_000_000))
                rates = [_upload(client, blob, args.upload_mb * 1_000_000) for _ in range(args.runs)]
                still = job.refresh()
                job.cancel()
    doc = {
        "benchmark": "service",
        "machine": machine(),
        "while": f"job {still['status']} in stage {still['stage']} (smoke profile on the tiny scene)",
        "status_latency": {
            "clients": args.clients,
            "runs": runs,
            "median_p99_ms": statistics.median(r["p99_ms"] for r in runs),
            "errors": sum(r["errors"] for r in runs),
            "target_p99_ms": 50,
        },
        "upload": {
            "mb": args.upload_mb,
            "runs_mb_s": [round(r, 1) for r in rates],
            "median_mb_s": round(statistics.median(rates), 1),
            "target_mb_s": 100,
        },
    }
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
