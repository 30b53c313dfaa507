"""Fixtures for the browser tests: the editor served on a free loopback port, and Debian's
headless Chromium driven by Playwright. Screenshots go to test-artifacts/web/.

Every wait is bounded, so a test that cannot get what it waits for fails instead of hanging.
Set PLAYBOOK_CHROMIUM to use another Chromium binary; without one the browser tests skip.
"""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
from browser_kit import (
    ARTIFACTS,
    CHROMIUM,
    CHROMIUM_ARGS,
    VIEWPORT,
    WAIT_MS,
    open_tab,
)

from web.commands.edit import default_playbook


@pytest.fixture(scope="session")
def browser(tmp_path_factory) -> Iterator[object]:
    if not Path(CHROMIUM).exists():
        pytest.skip(
            f"no Chromium at {CHROMIUM} (apt-get install chromium, or set PLAYBOOK_CHROMIUM)"
        )
    sync_api = pytest.importorskip("playwright.sync_api")
    profile = tmp_path_factory.mktemp("chromium-profile")
    with sync_api.sync_playwright() as pw:
        # A persistent context on a new empty folder: no state from any earlier run.
        context = pw.chromium.launch_persistent_context(
            str(profile), executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True,
            viewport=VIEWPORT, accept_downloads=True, timeout=WAIT_MS,
        )  # fmt: skip
        context.set_default_timeout(WAIT_MS)
        yield context
        context.close()


def _copy_shipped(folder: Path) -> Path:
    path = folder / "nbites2008.yaml"
    shutil.copy(default_playbook(), path)
    return path


def _serve(path: Path):
    from web.app import EditorApp

    a = EditorApp(str(path), host="127.0.0.1", port=0)
    assert a.server.get_host() == "127.0.0.1"
    return a


BROWSER_RERUNS = 1

# Loading the page in software WebGL takes seconds, so the single-tab tests share one editor
# and one tab, in file order; each sets up the view it needs.


def pytest_collection_modifyitems(config, items) -> None:
    """Each browser test file runs whole on one xdist worker, in file order, so its shared
    editor and tab are never split across workers or interleaved with another file's
    (scripts/test.sh distributes by loadgroup)."""
    for item in items:
        if not item.get_closest_marker("browser"):
            continue
        if not item.get_closest_marker("xdist_group"):
            item.add_marker(pytest.mark.xdist_group(item.module.__name__))
        # Every wait polls what the test needs (the model, the page, the drawn scene); with
        # those, runs on a loaded machine came out clean (the figures are in the commit
        # that lowered this from two). One rerun stays as insurance against what is left;
        # scripts/test.sh lists each rerun by name (-rR), so none goes unseen.
        if not item.get_closest_marker("flaky"):
            item.add_marker(pytest.mark.flaky(reruns=BROWSER_RERUNS))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """A browser test that fails leaves a picture of its tab and the page's pointer state in
    test-artifacts/web/FAILED_<test>.png and its report: what the page showed then."""
    outcome = yield
    report = outcome.get_result()
    page = item.funcargs.get("page") or item.funcargs.get("team_page")
    if report.when != "call" or not report.failed or page is None:
        return
    try:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / f"FAILED_{item.name}.png"), timeout=5000)
        state = page.evaluate(_POINTER_STATE)
        state["console"] = [t for t in getattr(page, "console_lines", []) if "DPR" in t]
    except Exception as err:  # the page may be gone; the failure itself is what matters
        state = f"no page state: {err}"
    report.sections.append(("page state", str(state)))


_POINTER_STATE = """() => ({
    gesture: JSON.stringify(window.__viserPointer?.getGesture() ?? null),
    cameraLocks: window.__viserPointer?.cameraLockReasons() ?? null,
    queued: (window.__viserMutable?.messageQueue ?? []).length,
    scrolled: [scrollX, scrollY, document.scrollingElement.scrollTop],
    focused: document.activeElement?.outerHTML.slice(0, 200) ?? null,
})"""


@pytest.fixture(scope="module")
def playbook_file(tmp_path_factory) -> Path:
    return _copy_shipped(tmp_path_factory.mktemp("playbook"))


@pytest.fixture(scope="module")
def app(playbook_file) -> Iterator[object]:
    a = _serve(playbook_file)
    yield a
    a.stop()


@pytest.fixture(scope="module")
def page(browser, app) -> Iterator[object]:
    p = open_tab(browser, app)
    yield p
    p.close()


@pytest.fixture
def fresh_app(tmp_path) -> Iterator[object]:
    """An editor of its own, for tests that open several tabs."""
    a = _serve(_copy_shipped(tmp_path))
    yield a
    a.stop()


def pytest_configure(config) -> None:
    config.addinivalue_line("markers", "browser: drives the page in headless Chromium")


@pytest.fixture
def live_app(tmp_path):
    """The editor app with its live view, on a free port, without a browser."""
    from web.app import EditorApp

    path = tmp_path / "pb.yaml"
    shutil.copy(Path(__file__).parent / "data" / "edit_me.yaml", path)
    a = EditorApp(str(path), port=0)
    yield a
    a.stop()
