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


def screenshot(page, name: str) -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS / f"{name}.png"
    # the closed notices slide out before the picture is taken
    for notice in dismiss_notifications(page):
        page.locator(f"[id='{notice}']").wait_for(state="detached", timeout=WAIT_MS)
    drawn(page)
    page.screenshot(path=str(path))
    return path
