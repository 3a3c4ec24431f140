"""The API against its own OpenAPI document: schemathesis, every check, against a live ``sparis serve``.

Runs the coverage, fuzzing and stateful phases (the stateful one follows the document's links from a
created job) with up to 100 examples per operation; passes with no 5xx, no schema violation and no
undocumented status. What the document cannot express is widened in ``schemathesis.toml``, with why.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from tests.service.conftest import FAKE

HERE = Path(__file__).resolve().parent
TOKEN = "schemathesis-token"


def test_schemathesis_finds_no_server_error_and_no_schema_violation(server_factory, tmp_path):
    server = server_factory(
        SPARIS_RUNNER=FAKE,
        SPARIS_RUNNER_ARGS=json.dumps({"delay": 0.02, "steps": 2}),
        SPARIS_TOKEN_HASHES=json.dumps([hashlib.sha256(TOKEN.encode()).hexdigest()]),
    )
    report = tmp_path / "schemathesis"
    st = Path(sys.executable).parent / "st"
    cmd = [str(st), "--config-file", str(HERE / "schemathesis.toml"), "run", f"{server.url}/openapi.json"]
    cmd += ["--checks", "all", "--max-examples", "100", "--seed", "1", "--generation-database", "none"]
    cmd += ["--header", f"Authorization: Bearer {TOKEN}", "--no-color"]
    cmd += ["--report", "junit", "--report-dir", str(report)]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=tmp_path)  # its cache there
    assert run.returncode == 0, run.stdout[-8000:] + run.stderr[-2000:]

    suite = ET.parse(next(report.glob("junit*.xml"))).getroot()
    cases = {case.get("name") for case in suite.iter("testcase")}
    operations = {
        f"{method.upper()} {path}"
        for path, ops in json.loads((HERE.parents[1] / "openapi.json").read_text())["paths"].items()
        for method in ops
    }
    assert operations <= cases  # every operation was tested
    assert suite.get("failures") == "0" and suite.get("errors") == "0"
