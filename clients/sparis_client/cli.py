"""``sparis-client``: submit datasets to a Sparis server and fetch results from the shell."""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import time
from collections.abc import Sequence
from typing import Any

from sparis_client.client import Client
from sparis_client.errors import ClientError, JobFailed


def parse_option(text: str) -> tuple[str, Any]:
    """``key=value``; the value is read as JSON when it parses (20, true, null), else kept as text."""
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise ClientError(f"--option {text!r}: expected key=value")
    try:
        parsed: Any = json.loads(value)
    except ValueError:
        parsed = value
    return key.strip().replace("-", "_"), parsed


def _print(value: Any) -> None:
    print(json.dumps(value, indent=1))


class _Upload:
    """``progress(sent, total)`` on stderr: redrawn on a terminal, a line every 5 s elsewhere."""

    def __init__(self) -> None:
        self.tty, self.last, self.lock = sys.stderr.isatty(), -1e9, threading.Lock()

    def __call__(self, sent: int, total: int) -> None:
        with self.lock:
            now = time.monotonic()
            if sent < total and now - self.last < (0.2 if self.tty else 5.0):
                return
            self.last = now
            text = f"upload {sent / max(total, 1):4.0%} ({sent / 1e6:.1f} / {total / 1e6:.1f} MB)"
            end = "\n" if sent >= total or not self.tty else ""
            print(f"\r{text}" if self.tty else text, end=end, file=sys.stderr, flush=True)


def _submit(client: Client, args: argparse.Namespace) -> int:
    options = dict(parse_option(o) for o in args.option)
    job = client.submit(
        args.path,
        options=options,
        gt_mesh=args.gt_mesh,
        resume=args.resume,
        progress=None if args.quiet else _Upload(),
        parallel=args.parallel,
    )
    print(job.id, flush=True)
    if not (args.wait or args.mesh):
        return 0
    return _finish(job, args)


def _finish(job, args: argparse.Namespace) -> int:
    try:
        job.wait(progress=not args.quiet)
    except JobFailed as err:
        print(f"sparis-client: {err}", file=sys.stderr)
        return 1
    if args.mesh:
        job.download_mesh(args.mesh, format=args.format)
        print(f"mesh written to {args.mesh}", file=sys.stderr)
    _print(job.metrics())
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sparis-client", description=__doc__)
    p.add_argument(
        "--url",
        default=os.environ.get("SPARIS_URL", "http://127.0.0.1:8000"),
        help="server URL ($SPARIS_URL)",
    )
    p.add_argument("--token", default=os.environ.get("SPARIS_TOKEN"), help="bearer token ($SPARIS_TOKEN)")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("submit", help="submit a dataset folder or archive; prints the job id")
    s.add_argument("path", help="dataset folder (any supported format) or .zip/.tar of one")
    s.add_argument(
        "--option", action="append", default=[], metavar="KEY=VALUE", help="job option (repeatable)"
    )
    s.add_argument("--gt-mesh", default=None, help="ground-truth mesh (PLY/OBJ) for the F-score family")
    s.add_argument(
        "--resume", default=None, metavar="JOB_ID", help="finish an interrupted upload of this job"
    )
    s.add_argument("--wait", action="store_true", help="wait with progress, then print the metrics")
    s.add_argument("--mesh", default=None, help="with --wait: write the mesh here")
    s.add_argument("--format", choices=["ply", "obj", "glb"], default=None, help="mesh format (from --mesh)")
    s.add_argument("--quiet", action="store_true", help="no progress bar")
    s.add_argument("--parallel", type=int, default=4, help="files uploaded at once (folders)")
    w = sub.add_parser("wait", help="wait for a job, then print its metrics")
    w.add_argument("job")
    w.add_argument("--mesh", default=None)
    w.add_argument("--format", choices=["ply", "obj", "glb"], default=None)
    w.add_argument("--quiet", action="store_true")
    for name, text in (
        ("status", "print a job"),
        ("logs", "print a job's log"),
        ("cancel", "cancel a job"),
        ("metrics", "print a job's metrics"),
        ("delete", "delete a job"),
    ):
        sub.add_parser(name, help=text).add_argument("job")
    r = sub.add_parser("restart", help="run a finished job again")
    r.add_argument("job")
    r.add_argument("--from-stage", default=None, help="redo this stage and the later ones")
    m = sub.add_parser("mesh", help="download a job's mesh")
    m.add_argument("job")
    m.add_argument("output")
    m.add_argument("--format", choices=["ply", "obj", "glb"], default=None)
    b = sub.add_parser("bundle", help="download a job's scene bundle (zip)")
    b.add_argument("job")
    b.add_argument("output")
    ls = sub.add_parser("list", help="list jobs")
    ls.add_argument("--status", default=None)
    sub.add_parser("info", help="print the server's info")
    return p


def run(args: argparse.Namespace) -> int:
    with Client(args.url, token=args.token) as client:
        cmd = args.command
        if cmd == "submit":
            return _submit(client, args)
        if cmd == "info":
            _print(client.info())
        elif cmd == "list":  # every job, one JSON object per line as the pages arrive
            for job in client.iter_jobs(status=args.status):
                print(json.dumps(job.data), flush=True)
        else:
            job = client.job(args.job)
            if cmd == "wait":
                return _finish(job, args)
            if cmd == "status":
                _print(job.data)
            elif cmd == "logs":
                print("\n".join(job.logs()))
            elif cmd == "cancel":
                _print(job.cancel())
            elif cmd == "restart":
                _print(job.restart(args.from_stage))
            elif cmd == "metrics":
                _print(job.metrics())
            elif cmd == "delete":
                job.delete()
            elif cmd == "mesh":
                print(job.download_mesh(args.output, format=args.format))
            elif cmd == "bundle":
                print(job.download_bundle(args.output))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return run(args)
    except ClientError as err:  # the server's refusals (ApiError) and the client's own
        print(f"sparis-client {args.command}: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `sparis-client list | head`: the reader left; say nothing more
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
