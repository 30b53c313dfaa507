"""Helpers shared by the browser tests and their fixtures."""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = ROOT / "test-artifacts" / "web"
CHROMIUM = os.environ.get("PLAYBOOK_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-unsafe-swiftshader",
    "--use-gl=angle",
    "--use-angle=swiftshader",
]
VIEWPORT = {"width": 1200, "height": 720}
WAIT_MS = 20_000


def wait_for(
    condition: Callable[[], object], timeout: float = 30.0, what: str = "condition"
) -> object:
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.05)


def dismiss_notifications(page) -> list[str]:
    """Closes notices over the field (viser's "software WebGL" one covers its top-left);
    returns the ids of those it closed."""
    ids = page.locator(".mantine-Notification-root").evaluate_all("els => els.map(e => e.id)")
    closed = []
    for notice in ids:
        if not notice:
            continue
        try:
            page.locator(f"[id='{notice}'] .mantine-Notification-closeButton").click(timeout=1000)
        except Exception:
            continue
        closed.append(notice)
    return closed


_NEXT_FRAMES = "() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))"


def drawn(page) -> None:
    """Wait until the page has drawn two more animation frames: whatever it received before
    this call is on the screen."""
    page.evaluate(_NEXT_FRAMES)


def synced(app, page) -> None:
    """Wait until the page has received and drawn everything the server sent before this
    call. The server's messages arrive in order, so once a marker sent now shows in the page,
    so has all that came before it."""
    marker = f"sync-{time.monotonic_ns()}"
    handle = app.server.gui.add_markdown(marker)
    try:
        page.get_by_text(marker).wait_for(state="attached", timeout=WAIT_MS)
    finally:
        handle.remove()
    drawn(page)


# Resolves to the middle of the element once it holds still (a folder that was just opened
# slides its contents into place) and a click there would reach it (no notice or sliding
# panel over it); or to null at the deadline. Still: no transition or animation is running
# in the page, or its box is the same as one animation frame before. Playwright's own
# actionability wait always waits frames, with retries spaced out to a second: far slower
# in software WebGL.
_STEADY_CENTRE = """(el, ms) => new Promise(done => {
    const deadline = performance.now() + ms;
    let last = null;
    const reaches = (x, y) => {
        const hit = document.elementFromPoint(x, y);
        if (!hit) return false;
        const label = hit.closest("label");
        return hit === el || el.contains(hit) || (label !== null && label.control === el);
    };
    const look = () => {
        let r = el.getBoundingClientRect();
        if (r.top < 0 || r.left < 0 || r.bottom > innerHeight || r.right > innerWidth) {
            el.scrollIntoViewIfNeeded(false);
            r = el.getBoundingClientRect();
        }
        const x = r.left + r.width / 2, y = r.top + r.height / 2;
        const still = (last !== null && r.left === last.left && r.top === last.top
            && r.width === last.width && r.height === last.height)
            || !document.getAnimations().some(a => a.playState === "running");
        last = r;
        if (still && r.width > 0 && r.height > 0 && reaches(x, y)) return done([x, y]);
        if (performance.now() > deadline) return done(null);
        requestAnimationFrame(look);
    };
    look();
})"""


def tap(page, locator) -> None:
    """Clicks the middle of an element once it is attached, in view, holding still and not
    covered, so the click cannot land where the element was a frame ago."""
    centre = locator.evaluate(_STEADY_CENTRE, WAIT_MS)
    if centre is None:
        raise AssertionError(f"{locator} did not hold still where a click reaches it")
    page.mouse.click(*centre)


def screenshot(page, name: str) -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS / f"{name}.png"
    # the closed notices slide out before the picture is taken
    for notice in dismiss_notifications(page):
        page.locator(f"[id='{notice}']").wait_for(state="detached", timeout=WAIT_MS)
    drawn(page)
    page.screenshot(path=str(path))
    return path
