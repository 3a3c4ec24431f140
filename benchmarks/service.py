"""Service benchmark: with one job training, ``GET /v1/jobs/{id}`` latency under 50 concurrent clients,
and a 200 MB upload's throughput on loopback. Prints one JSON document. Uses ``wrk`` for the latency
when it is installed (``apt install wrk``), else a Python load generator that is itself the bottleneck.

    python -m benchmarks.service [--clients 50] [--requests 40] [--upload-mb 200] [--runs 3]
"""

from __future__ import annotations

import argparse
import asyncio
import hashlib
import json
import os
import re
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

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


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--clients", type=int, default=50)
    p.add_argument("--requests", type=int, default=40, help="requests per client (without wrk)")
    p.add_argument("--seconds", type=int, default=10, help="seconds per run (with wrk)")
    p.add_argument("--upload-mb", type=int, default=200)
    p.add_argument("--runs", type=int, default=3)
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        write_toy_dataset(make_tiny(), root / "tiny")
        port, url = _port(), ""
        url = f"http://127.0.0.1:{port}"
        cmd = [sys.executable, "-m", "sparis.cli", "serve", "--port", str(port), "--data", str(root / "data")]
        with open(root / "server.log", "wb") as log:
            server = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ))
        try:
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
        finally:
            server.send_signal(signal.SIGTERM)
            server.wait(60)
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
