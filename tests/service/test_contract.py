"""The committed OpenAPI document, the torch-free API process, the store's invariants, the options."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import jsonschema
import pytest

from service.openapi import render
from service.store import STAGES, STATUSES, JobStore, Status
from sparis.engine.config import ABLATIONS, PROFILES
from sparis.pipeline.options import (
    ABLATION_NAMES,
    PROFILE_NAMES,
    JobOptions,
    OptionError,
    describe,
    json_schema,
    parse_options,
    parse_pairs,
)

ROOT = Path(__file__).resolve().parents[2]


def test_openapi_describes_every_error_as_a_problem_with_its_codes():
    doc = json.loads((ROOT / "openapi.json").read_text())
    for path, methods in doc["paths"].items():
        for method, op in methods.items():
            errors = {int(k): v for k, v in op["responses"].items() if int(k) >= 400}
            assert 500 in errors, (method, path)
            for status, response in errors.items():
                assert list(response["content"]) == ["application/problem+json"], (method, path, status)
                assert response["description"].startswith("codes: "), (method, path, status)
            if path.startswith("/v1/jobs"):
                assert {401, 403, 404, 422} <= set(errors), (method, path)
    assert "Problem" in doc["components"]["schemas"]
    assert doc["components"]["schemas"]["Status"]["enum"] == list(STATUSES)
    stage = doc["components"]["schemas"]["RestartRequest"]["properties"]["from_stage"]
    assert stage["enum"] == [*STAGES, None]


def test_openapi_json_is_current():
    committed = (ROOT / "openapi.json").read_text()
    assert committed == render(), "openapi.json is stale: run `python -m service.openapi`"


def test_api_process_never_imports_torch(tiny_dataset, tmp_path):
    """Create the app, submit and validate the tiny scene, list options: no torch in that process."""
    script = textwrap.dedent(
        f"""
        import sys, time
        from pathlib import Path
        from fastapi.testclient import TestClient
        from service.app import create_app
        from service.settings import Settings

        if __name__ == "__main__":
            root = Path({str(tiny_dataset.root)!r})
            files = [("files", (p.relative_to(root).as_posix(), p.read_bytes(), "x"))
                     for p in sorted(root.rglob("*")) if p.is_file()]
            settings = Settings(data_dir=Path({str(tmp_path)!r}), runner="service.runners:FakeRunner",
                                runner_args={{"delay": 0.01, "steps": 1}})
            with TestClient(create_app(settings)) as client:
                job = client.post("/v1/jobs", files=files).json()
                assert job["input"]["views"] == 4, job
                client.get("/v1/options").raise_for_status()
                while client.get(f"/v1/jobs/{{job['id']}}").json()["status"] != "succeeded":
                    time.sleep(0.05)
                client.get(f"/v1/jobs/{{job['id']}}/mesh").raise_for_status()
            heavy = [m for m in ("torch", "kornia", "cv2", "onnxruntime") if m in sys.modules]
            print("heavy:", heavy)
            assert not heavy, heavy
        """
    )
    out = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120, cwd=ROOT
    )
    assert out.returncode == 0, out.stderr[-3000:]
    assert "heavy: []" in out.stdout


def test_client_package_imports_without_the_server_or_torch():
    code = (
        "import sys, sparis_client; "
        "print(sorted(m for m in ('torch', 'sparis', 'service', 'fastapi') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == "[]", out.stderr
    text = (ROOT / "clients" / "pyproject.toml").read_text()
    assert 'dependencies = ["httpx>=0.27"]' in text


def test_option_names_match_the_engine():
    assert set(PROFILE_NAMES) == set(PROFILES)
    assert set(ABLATION_NAMES) == set(ABLATIONS)
    assert [row["name"] for row in describe()] == list(JobOptions.__dataclass_fields__)


@pytest.mark.parametrize(
    ("values", "code", "field"),
    [
        ({"nope": 1}, "unknown_option", "nope"),
        ({"views": 0}, "invalid_option", "views"),
        ({"views": True}, "invalid_option", "views"),
        ({"profile": None}, "invalid_option", "profile"),
        ({"angular_filter": "yes"}, "invalid_option", "angular_filter"),
        ({"matcher": "onnx"}, "invalid_option", "onnx_model"),
        ({"iterations": 10**12}, "invalid_option", "iterations"),
        ({"views": 100_000}, "invalid_option", "views"),
        ({"views": 1}, "invalid_option", "views"),
        ({"device": "banana"}, "invalid_option", "device"),
        ({"device": "cuda:999"}, "invalid_option", "device"),
        ([], "invalid_options", "options"),
    ],
)
def test_parse_options_refuses(values, code, field):
    with pytest.raises(OptionError) as err:
        parse_options(values)
    assert (err.value.code, err.value.field) == (code, field)


@pytest.mark.parametrize(
    "values",
    [
        *({"nope": 1}, {"views": 0}, {"views": True}, {"profile": None}, {"angular_filter": "yes"}),
        *({"iterations": 10**12}, {"views": 100_000}, {"device": "banana"}, {"device": "cuda:999"}, []),
    ],
)
def test_the_documented_options_schema_refuses_what_parse_options_refuses(values):
    # the JSON Schema in the OpenAPI document is the same rules (cross-field ones excepted)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(values, json_schema())


@pytest.mark.parametrize(
    "values", [{}, {"views": 10, "profile": "smoke"}, {"device": "cuda:1", "sampling": None}]
)
def test_the_documented_options_schema_accepts_what_parse_options_accepts(values):
    parse_options(values)
    jsonschema.validate(values, json_schema())


def test_parse_options_and_pairs():
    assert parse_options({"views": 10, "profile": "smoke"}) == JobOptions(views=10, profile="smoke")
    pairs = parse_pairs(["views=10", "angular-filter=false", "sampling=none", "profile=fast"])
    assert pairs == {"views": 10, "angular_filter": False, "sampling": None, "profile": "fast"}
    with pytest.raises(OptionError):
        parse_pairs(["views=ten"])


def test_store_progress_never_goes_down_and_a_job_is_claimed_once(tmp_path):
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.db'}")
    assert store.migrate() == store.migrate()  # idempotent
    job = store.create({}, owner=None)
    assert store.queue(job.id, {"views": 1})
    assert not store.queue(job.id)  # already queued
    assert store.claim("a").status == "running"
    assert store.claim("b") is None
    store.progress(job.id, "training", 0.5)
    high = store.get(job.id).progress
    store.progress(job.id, "matches", 0.1)  # a resumed run reports an earlier stage
    assert store.get(job.id).progress == high
    assert high == pytest.approx(0.12 + 0.79 * 0.5)  # the stages before training weigh 0.12
    store.finish(job.id, Status.SUCCEEDED)
    assert store.get(job.id).progress == 1.0
    store.finish(job.id, Status.FAILED)  # a finished job stays finished
    assert store.get(job.id).status == "succeeded"


def test_serve_help_lists_every_setting():
    from service.settings import Settings

    run = [sys.executable, "-m", "sparis.cli"]
    text = subprocess.run([*run, "serve", "--help"], capture_output=True, text=True, check=True).stdout
    for name in Settings.model_fields:
        assert f"SPARIS_{name.upper()} " in text
    assert "SPARIS_JOB_SCHED_IDLE" in text and "SCHED_IDLE" in text
    version = subprocess.run([*run, "--version"], capture_output=True, text=True, check=True).stdout
    assert version.startswith("sparis 0.")
