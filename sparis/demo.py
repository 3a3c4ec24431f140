"""``make demo``: the main job end to end on the embedded default. The default toy room (20 views at
624 x 468, seed 7) -> ``sparis serve`` (embedded executor, no external services) -> the Python client
submits it -> progress per stage -> mesh and metrics printed -> the server is stopped.

The ``fast`` profile with 400 rendering iterations (after its warm start) keeps the whole demo well
under 10 minutes on 2 CPU cores (the profile's own 1000 take about 4-8 minutes of training alone).
Writes ``out/demo/room`` (the dataset), ``out/demo/server`` (the service's data folder) and
``out/demo/mesh.ply``.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from sparis_client import Client

OPTIONS = {"profile": "fast", "iterations": 400}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_healthy(client: Client, server: subprocess.Popen, timeout_s: float = 60) -> None:
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            client.health()
            return
        except Exception:
            if server.poll() is not None or time.monotonic() > deadline:
                raise SystemExit("sparis demo: the server did not start (see out/demo/server.log)") from None
            time.sleep(0.3)


def main(out: Path = Path("out/demo")) -> int:
    start = time.perf_counter()
    room = out / "room"
    if not (room / "sparis.json").exists():
        from sparis.data.toy.export import write_toy_dataset
        from sparis.data.toy.scene import make_room

        print("sparis demo: writing the toy room (seed 7, 20 views)", file=sys.stderr)
        write_toy_dataset(make_room(seed=7, views=20), room)
    port = _free_port()
    out.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "sparis.cli", "serve", "--port", str(port), "--data", str(out / "server")]
    with open(out / "server.log", "ab") as log:
        server = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ))
    try:
        with Client(f"http://127.0.0.1:{port}", retries=2) as client:
            _wait_healthy(client, server)
            print(f"sparis demo: server on port {port}; submitting {room} with {OPTIONS}", file=sys.stderr)
            job = client.submit(room, options=OPTIONS)
            print(f"sparis demo: job {job.id}", file=sys.stderr)
            job.wait(progress=True)
            mesh = job.download_mesh(out / "mesh.ply")
            metrics = job.metrics()
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(60)
    keys = ("fscore", "precision", "recall", "accuracy", "completeness", "chamfer_l1", "seconds")
    summary = {"mesh": str(mesh), **{k: metrics.get(k) for k in keys}}
    summary["wall_s"] = round(time.perf_counter() - start, 1)
    print(json.dumps(summary, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
