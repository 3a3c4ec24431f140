"""The README's commands run as written, on a small room (issue #20): every command line of its code
blocks has its concrete form here (placeholders filled, sizes made small), so a README that changes
without this table fails, and a command that no longer runs fails. The Python block runs against a
real server."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

from tests.service.conftest import _free_port

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent

#: README line -> what runs (the same command, placeholders filled, the room small), or why not here.
#: Run in order in one folder; ``ROOM`` is an exact toy room, ``OUT`` a reconstruction.
COMMANDS: dict[str, str | None] = {
    # the set-up commands: `make test` is what runs this suite; `make demo` (6 minutes) runs by hand
    "make demo    # set-up + the main job end to end on the embedded default": None,
    "make test    # set-up + the tests": None,
    ".venv/bin/sparis toy ROOM --views 20 --seed 7 [--width 624 --height 468]": (
        "sparis toy ROOM --views 8 --seed 7 --width 96 --height 72"
    ),
    ".venv/bin/sparis fuse RGBD_DATASET --output gt.ply        # TSDF of sensor depth: a real capture's GT": (
        "sparis fuse ROOM --output gt.ply"
    ),
    ".venv/bin/sparis evaluate MESH gt.ply --cameras ROOM/eval  # true cameras; range from their depth": (
        "sparis evaluate ROOM/gt_mesh.ply gt.ply --cameras ROOM"
    ),
    ".venv/bin/sparis bundle ROOM --output SCENE.zarr [--views K --sampling coverage|uniform|all]": (
        "sparis bundle ROOM --output SCENE.zarr --views 6 --sampling coverage"
    ),
    ".venv/bin/sparis info SCENE.zarr": "sparis info SCENE.zarr",
    ".venv/bin/sparis priors SCENE.zarr [--matcher xfeat|sift|onnx] [--export-points PRIORS.ply]": (
        "sparis priors SCENE.zarr --matcher sift --export-points PRIORS.ply"
    ),
    ".venv/bin/sparis reconstruct ROOM --output OUT [--profile smoke|fast|paper] [--views K] [--gt-mesh GT.ply]": (  # noqa: E501
        "sparis reconstruct ROOM --output OUT --profile smoke --views 6 --gt-mesh ROOM/gt_mesh.ply --quiet"
    ),
    ".venv/bin/sparis mesh OUT/scene.zarr --resolution 512 --format glb": (
        "sparis mesh OUT/scene.zarr --resolution 64 --format glb"
    ),
    ".venv/bin/sparis evaluate OUT/mesh.ply ROOM/gt_mesh.ply --cameras ROOM": (
        "sparis evaluate OUT/mesh.ply ROOM/gt_mesh.ply --cameras ROOM"
    ),
    ".venv/bin/sparis serve --port 8000 --data sparis-data [--slots 1]      # settings also from SPARIS_*": (
        None  # runs below, in the background, for the client's lines
    ),
    ".venv/bin/sparis-client --url http://127.0.0.1:8000 submit ROOM --option profile=fast --wait --mesh room.ply": (  # noqa: E501
        "sparis-client --url URL submit ROOM --option profile=smoke --option views=4 --wait --mesh room.ply"
        " --quiet"
    ),
}
#: what each command leaves behind, checked after it ran
LEAVES = {
    "sparis toy": ["ROOM/sparis.json", "ROOM/gt_mesh.ply"],
    "sparis fuse": ["gt.ply"],
    "sparis bundle": ["SCENE.zarr/zarr.json"],
    "sparis priors": ["PRIORS.ply"],
    "sparis reconstruct": ["OUT/mesh.ply", "OUT/metrics.json", "OUT/viewer/cameras.json"],
    "sparis mesh": ["OUT/mesh-64.glb"],
    "sparis-client": ["room.ply"],
}


def readme_blocks() -> list[tuple[str, str]]:
    """``(language, body)`` of each fenced block of the README."""
    text = (ROOT / "README.md").read_text()
    return [(m.group(1), m.group(2)) for m in re.finditer(r"```(\w*)\n(.*?)```", text, re.S)]


def readme_commands() -> list[str]:
    return [
        line for lang, body in readme_blocks() if lang in ("", "sh", "bash") for line in body.splitlines()
    ]


def test_every_readme_command_has_its_concrete_form_here():
    assert readme_commands() == list(COMMANDS), "README commands changed: update tests/test_readme.py"


def test_the_readme_commands_and_python_block_run(tmp_path):
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ['PATH']}", "SPARIS_JOB_THREADS": "2"}
    port = _free_port()
    url = f"http://127.0.0.1:{port}"
    server = None
    try:
        for line, command in COMMANDS.items():
            if command is None:
                continue
            if command.startswith("sparis-client") and server is None:
                server = subprocess.Popen(
                    ["sparis", "serve", "--port", str(port), "--data", "sparis-data", "--slots", "1"],
                    cwd=tmp_path,
                    env=env,
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                )
            run = subprocess.run(
                command.replace("URL", url).split(),
                cwd=tmp_path,
                env=env,
                capture_output=True,
                text=True,
                timeout=600,
            )
            assert run.returncode == 0, f"{line}\n-> {command}\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}"
            for prefix, files in LEAVES.items():
                if command.startswith(prefix + " "):
                    for name in files:
                        assert (tmp_path / name).exists(), (command, name)
        # the Python block, as written, with the server's address and a small job
        (code,) = [body for lang, body in readme_blocks() if lang == "python"]
        small = code.replace("http://127.0.0.1:8000", url)
        small = small.replace('"profile": "fast", "views": 20', '"profile": "smoke", "views": 4')
        assert small.count(url) == 1 and "smoke" in small, "the README's Python block changed"
        run = subprocess.run(
            [sys.executable, "-c", textwrap.dedent(small)],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=600,
        )
        assert run.returncode == 0, run.stderr[-3000:]
        assert (tmp_path / "room.glb").stat().st_size > 0 and "'faces'" in run.stdout
    finally:
        if server is not None:
            server.terminate()
            server.wait(30)
