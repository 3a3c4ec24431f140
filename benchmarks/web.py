"""How fast the web page loads with a full store: ``python -m benchmarks.web [--jobs 200] [--loads 7]``.

Fills a fresh data folder's store with ``--jobs`` jobs (every status, results on the finished ones),
starts ``sparis serve`` on it, and loads ``/`` in Debian's Chromium (headless, a fresh browser context
each time: nothing cached) until the job table shows its first page; then the submit page until its
form is built from ``GET /v1/options``. Prints JSON: per page the median and max of the loads, in ms,
from navigation start to the page being usable. Target (issue #21): under 1 s on loopback with 200 jobs.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from service.store import JobStore, Status
from sparis_client import Client

CHROMIUM = os.environ.get("SPARIS_CHROMIUM", "/usr/bin/chromium")
ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"]


def fill(store: JobStore, jobs: int, seed: int = 0) -> None:
    """``jobs`` jobs in every status, as a busy server holds them."""
    rng = random.Random(seed)
    summary = {"format": "native", "views": 20, "width": 624, "height": 468, "depth": False, "normals": False}
    for i in range(jobs):
        job = store.create({"profile": "fast", "views": 20}, None)
        kind = rng.choice(["queued", "succeeded", "succeeded", "failed", "canceled", "uploading"])
        if kind == "uploading":
            continue
        store.queue(job.id, summary)
        if kind == "queued":
            continue
        store.finish(job.id, Status(kind))
        if kind == "succeeded":
            store.set_result(job.id, {"fscore": round(rng.uniform(0.3, 0.8), 4), "faces": 200000 + i})


def load_times(url: str, loads: int, ready: str) -> list[float]:
    """Milliseconds from navigation start until ``ready`` (a CSS selector) is on the page."""
    from playwright.sync_api import sync_playwright

    out = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        for _ in range(loads):
            context = browser.new_context()
            page = context.new_page()
            page.goto(url)
            page.wait_for_selector(ready)
            out.append(page.evaluate("performance.now()"))  # ms since this page's navigation began
            context.close()
        browser.close()
    return out


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--jobs", type=int, default=200)
    parser.add_argument("--loads", type=int, default=7)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "data"
        data.mkdir()
        store = JobStore(f"sqlite:///{data / 'jobs.db'}")
        store.migrate()
        fill(store, args.jobs)
        port = _port()
        cmd = [sys.executable, "-m", "sparis.cli", "serve", "--port", str(port), "--data", str(data)]
        url = f"http://127.0.0.1:{port}"
        with open(Path(tmp) / "server.log", "wb") as log:
            server = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            with Client(url, retries=20) as client:
                client.health()
                total = client._page(None, 1, 0)["total"]
            pages = {
                "jobs": load_times(f"{url}/#/", args.loads, "table.jobs tbody tr:nth-child(50)"),
                "submit": load_times(f"{url}/#/submit", args.loads, "#opt-profile"),
            }
        finally:
            server.send_signal(signal.SIGTERM)
            server.wait(60)
    result = {
        "benchmark": "web",
        "jobs_in_store": total,
        "loads": args.loads,
        "pages": {
            name: {"median_ms": round(statistics.median(t), 1), "max_ms": round(max(t), 1)}
            for name, t in pages.items()
        },
        "target_ms": 1000,
        "cpus": os.cpu_count(),
    }
    print(json.dumps(result, indent=1))
    return result


def _port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


if __name__ == "__main__":
    started = time.perf_counter()
    main()
    print(f"# {time.perf_counter() - started:.0f} s", file=sys.stderr)
