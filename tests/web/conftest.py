"""The web page in a real browser: Debian's Chromium driven by Playwright (its own browser download does
not work offline), against a real ``sparis serve``. Screenshots of each page go to ``SCREENSHOTS``."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from tests.service.conftest import server_factory  # noqa: F401  (the real server, shared)

ROOT = Path(__file__).resolve().parents[2]
#: where the tests leave a screenshot of each page (CI keeps the folder as an artefact)
SCREENSHOTS = Path(os.environ.get("SPARIS_SCREENSHOTS", ROOT / "out" / "screenshots"))
CHROMIUM = os.environ.get("SPARIS_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
#: software WebGL: the machines that run the tests have no GPU
ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"]


@pytest.fixture(scope="session")
def browser():
    if not Path(CHROMIUM).exists():
        if os.environ.get("SPARIS_REQUIRE_BROWSER"):
            pytest.fail(f"no Chromium at {CHROMIUM}: apt-get install -y chromium")
        pytest.skip("no Chromium (apt-get install -y chromium); .ci/run installs it and requires it")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield browser
        browser.close()


class Watched:
    """A page that records every request it makes and every script error it meets."""

    def __init__(self, browser, server_url: str):
        self.context = browser.new_context(viewport={"width": 1280, "height": 900}, accept_downloads=True)
        self.page = self.context.new_page()
        self.requests: list[str] = []
        self.errors: list[str] = []  #: script errors (a refused request is in ``refused``, not here)
        self.refused: list[tuple[int, str]] = []  #: (status, url) of every 4xx/5xx answer
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on(
            "response", lambda r: self.refused.append((r.status, r.url)) if r.status >= 400 else None
        )
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on(
            "console",
            lambda m: (
                self.errors.append(m.text)
                if m.type == "error" and not m.text.startswith("Failed to load resource")
                else None
            ),
        )
        self.url = server_url

    def shot(self, name: str) -> Path:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        path = SCREENSHOTS / f"{name}.png"
        self.page.screenshot(path=str(path), full_page=True)
        return path

    def foreign(self) -> list[str]:
        """Requests to any host but the server's (there must be none: no CDN, no beacon)."""
        return [u for u in self.requests if not u.startswith((self.url + "/", "blob:", "data:"))]


@pytest.fixture
def watched(browser):
    pages: list[Watched] = []

    def make(url: str) -> Watched:
        page = Watched(browser, url)
        pages.append(page)
        return page

    yield make
    for page in pages:
        page.context.close()
