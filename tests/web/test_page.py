"""The web page against a real server and the real pipeline (the tiny scene, smoke profile): submit
through the page, watch the job live, look at it in 3D, download; cancel; a bad upload's error; auth."""

from __future__ import annotations

import hashlib
import io
import json
import re
import shutil
import time
import zipfile
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image
from playwright.sync_api import expect

from sparis_client import Client

BACKGROUND = (244, 245, 247)  # the 3D view's clear colour (viewer3d.js)


def drawn_fraction(png: bytes) -> float:
    """The share of a screenshot's pixels that are not the 3D view's background."""
    rgb = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    return float((np.abs(rgb - BACKGROUND).sum(-1) > 24).mean())


def watch_status(page, until: str, timeout: float) -> list[str]:
    """The job page's status badge as it changes (read from the page, which follows the job's event
    stream), until it shows ``until``."""
    seen: list[str] = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        text = (page.text_content("#badge") or "").strip()
        if text and (not seen or seen[-1] != text):
            seen.append(text)
        if text == until:
            return seen
        time.sleep(0.2)
    raise AssertionError(f"the page never showed {until}: {seen}")


def test_submit_through_the_page_watch_it_live_view_and_download(
    server_factory, watched, tiny_dataset, tmp_path
):
    server = server_factory()
    w = watched(server.url)
    page = w.page
    root = Path(tiny_dataset.root)
    started = time.perf_counter()
    page.goto(f"{server.url}/#/submit")
    page.wait_for_selector("#opt-profile")
    assert time.perf_counter() - started < 5
    # the form is generated from GET /v1/options: every option has its field
    with Client(server.url) as client:
        names = [o["name"] for o in client.options()]
    for name in names:
        assert page.locator(f"#opt-{name}").count() == 1, name
    page.set_input_files("#folder", str(root))
    expect(page.locator("#picked")).to_contain_text("files")
    page.select_option("#opt-profile", "smoke")
    page.set_input_files("#gt", str(root / "gt_mesh.ply"))
    w.shot("submit")
    page.click("#send")
    page.wait_for_url(re.compile(r".*#/jobs/[0-9a-f]+$"), timeout=60_000)
    job_id = page.url.rsplit("/", 1)[1]

    seen = watch_status(page, "succeeded", timeout=240)
    assert {"queued", "running"} & set(seen), seen  # it changed on the page, live, before it finished
    expect(page.locator("#scene-note")).to_contain_text("mesh", timeout=30_000)
    expect(page.locator("#metrics table")).to_contain_text("F-score")
    expect(page.locator("#views figure")).to_have_count(4)
    expect(page.locator("#log")).to_contain_text("job succeeded")
    expect(page.locator("#timeline li.done")).to_have_count(8)
    page.wait_for_timeout(500)
    w.shot("job")

    scene = page.locator("#scene canvas")
    plain = scene.screenshot()
    assert drawn_fraction(plain) > 0.02  # WebGL drew the mesh, not only the background
    page.check("#show-error")
    expect(page.locator("#error-legend")).to_be_visible()
    page.check("#show-points")
    page.wait_for_timeout(300)
    coloured = scene.screenshot()
    assert drawn_fraction(coloured) > 0.02 and coloured != plain
    w.shot("job-error-mesh")

    # each view's image is drawn with its prior pixels on it
    view = page.locator("#views figure canvas").first
    assert drawn_fraction(view.screenshot()) > 0.5

    with page.expect_download() as download:
        page.click("button[data-get$='format=ply']")
    saved = tmp_path / "mesh.ply"
    download.value.save_as(saved)
    mesh = trimesh.load(saved, process=False)
    assert len(mesh.faces) > 0
    with Client(server.url) as client:
        assert client.job(job_id).data["result"]["faces"] == len(mesh.faces)

    page.goto(f"{server.url}/#/")
    row = page.locator(f"tr[data-id='{job_id}']")
    expect(row.locator(".badge")).to_have_text("succeeded")
    assert row.locator("td").nth(7).text_content().strip()  # its F-score
    # the page asks for each artefact once its stage has finished: not one refused request
    assert w.foreign() == [] and w.errors == [] and w.refused == []


def test_cancel_a_queued_job_and_see_a_bad_upload_refused(server_factory, watched, tiny_dataset, tmp_path):
    server = server_factory()  # one slot: the second job waits
    root = Path(tiny_dataset.root)
    with Client(server.url) as client:
        first = client.submit(root, options={"profile": "smoke"})
        second = client.submit(root, options={"profile": "smoke"})
    w = watched(server.url)
    page = w.page
    page.goto(f"{server.url}/#/")
    queued = page.locator(f"tr[data-id='{second.id}']")
    expect(queued.locator(".badge")).to_have_text("queued")
    running = page.locator(f"tr[data-id='{first.id}']")
    expect(running.locator(".badge")).to_have_text("running", timeout=60_000)
    w.shot("jobs")
    queued.locator("button[data-act='cancel']").click()
    expect(queued.locator(".badge")).to_have_text("canceled")
    # the running job's progress moves on the page, from the one event stream, with no reload
    before = running.locator("td").nth(3).text_content()
    expect(running.locator("td").nth(3)).not_to_have_text(before or "", timeout=60_000)
    running.locator("button[data-act='cancel']").click()
    expect(running.locator(".badge")).to_contain_text("cancel", timeout=30_000)

    bad = tmp_path / "bad"
    shutil.copytree(root, bad)
    (bad / "images" / "0001.png").write_bytes(b"not a png at all")
    page.goto(f"{server.url}/#/submit")
    page.wait_for_selector("#opt-profile")
    page.set_input_files("#folder", str(bad))
    expect(page.locator("#picked")).to_contain_text("files")
    page.click("#send")
    problem = page.locator("#result .problem")
    expect(problem).to_contain_text("images/0001.png", timeout=30_000)
    assert "/jobs/" not in problem.text_content()  # no server folder in the message
    expect(page.locator("#upload-text")).to_contain_text("nothing was kept")
    w.shot("submit-refused")
    assert w.foreign() == [] and w.errors == []
    assert [status for status, url in w.refused] == [422] and w.refused[0][1].endswith("/commit")
    with Client(server.url) as client:  # the refused upload was removed, not left to expire
        assert client.jobs(status="uploading") == []


def _zip(root: Path) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for path in sorted(root.rglob("*")):
            if path.is_file():
                zf.write(path, f"room/{path.relative_to(root).as_posix()}")
    return buf.getvalue()


def test_with_tokens_the_page_asks_for_one_keeps_it_in_the_tab_and_shows_only_its_jobs(
    server_factory, watched, tiny_dataset, tmp_path
):
    mine, theirs = "token-of-a", "token-of-b"
    digests = [hashlib.sha256(t.encode()).hexdigest() for t in (mine, theirs)]
    server = server_factory(SPARIS_TOKEN_HASHES=json.dumps(digests))
    root = Path(tiny_dataset.root)
    with Client(server.url, token=theirs) as client:
        other = client.submit(root, options={"profile": "smoke"})
        other.cancel()
    w = watched(server.url)
    page = w.page
    page.goto(f"{server.url}/#/")
    dialog = page.locator("#token-dialog")
    expect(dialog).to_be_visible()
    w.shot("token")
    dialog.locator("input").fill("not-a-token")
    dialog.locator("button").click()
    expect(dialog).to_be_visible()
    expect(dialog.locator(".why")).to_contain_text("not known")
    dialog.locator("input").fill(mine)
    dialog.locator("button").click()
    expect(page.locator("#empty")).to_be_visible()  # the other token's job is not listed
    assert page.evaluate("sessionStorage.getItem('sparis.token')") == mine
    assert page.evaluate("localStorage.length") == 0

    # an archive is unpacked in the browser and sent file by file (resumable like a folder)
    archive = tmp_path / "room.zip"
    archive.write_bytes(_zip(root))
    page.goto(f"{server.url}/#/submit")
    page.wait_for_selector("#opt-profile")
    page.set_input_files("#archive", str(archive))
    expect(page.locator("#picked")).to_contain_text("from room.zip")
    page.select_option("#opt-profile", "smoke")
    page.click("#send")
    page.wait_for_url(re.compile(r".*#/jobs/[0-9a-f]+$"), timeout=60_000)
    job_id = page.url.rsplit("/", 1)[1]
    page.locator("#acts button[data-act='cancel']").click()
    watch_status(page, "canceled", timeout=60)
    with Client(server.url, token=mine) as client:
        names = {f["name"] for f in client.job(job_id).files()}
    assert {"sparis.json", "images/0000.png"} <= names  # the archive's top folder is not in the names
    page.goto(f"{server.url}/#/")
    expect(page.locator(f"tr[data-id='{job_id}']")).to_have_count(1)
    expect(page.locator(f"tr[data-id='{other.id}']")).to_have_count(0)
    assert w.foreign() == [] and w.errors == []
    assert {status for status, _ in w.refused} == {401}  # before the token, and the wrong one


def test_a_dropped_upload_resumes_where_it_stopped(server_factory, watched, tiny_dataset):
    server = server_factory()
    w = watched(server.url)
    page = w.page
    page.goto(f"{server.url}/#/submit")
    page.wait_for_selector("#opt-profile")
    page.set_input_files("#folder", str(tiny_dataset.root))
    page.select_option("#opt-profile", "smoke")
    # one file's every try fails as a dropped connection would (the page retries it, then gives up)
    page.route("**/files/images/0002.png", lambda route: route.abort("connectionreset"))
    page.click("#send")
    resume = page.locator("#resume")
    expect(resume).to_be_visible(timeout=30_000)
    expect(page.locator("#upload-text")).to_contain_text("connection lost")
    with Client(server.url) as client:
        (job,) = client.jobs(status="uploading")
        arrived = {f["name"] for f in job.files()}
    assert "images/0002.png" not in arrived and "images/0001.png" in arrived
    page.unroute("**/files/images/0002.png")
    sent: list[str] = []
    page.on("request", lambda r: sent.append(r.url) if r.method == "PUT" else None)
    resume.click()
    page.wait_for_url(re.compile(rf".*#/jobs/{job.id}$"), timeout=30_000)
    assert [u.rsplit("/files/", 1)[1] for u in sent] == ["images/0002.png"]  # only what was missing
    page.locator("#acts button[data-act='cancel']").click()
    watch_status(page, "canceled", timeout=60)
