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


# Presses the close button of every notice that has an id and returns those ids. Pressed in
# the page: Playwright's click waits for the notice to stop sliding in, which on a loaded
# machine outlasted any short timeout and left the notice over the field.
_CLOSE_NOTICES = """() => [...document.querySelectorAll(".mantine-Notification-root")]
    .map(n => [n.id, n.querySelector(".mantine-Notification-closeButton")])
    .filter(([id, close]) => id && close)
    .map(([id, close]) => { close.click(); return id; })"""


def dismiss_notifications(page) -> list[str]:
    """Closes notices over the field (viser's "software WebGL" one covers its top-left);
    returns the ids of those it closed."""
    return page.evaluate(_CLOSE_NOTICES)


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


# Resolves to the middle of the element once it holds still and a click there would reach
# it (no notice or sliding panel over it), or to null at the deadline. Still: the same box
# for two frames in a row while the page has no server message left to apply (a folder
# that was just opened slides its contents into place; a message that is still to be
# applied may move the rows). Playwright's own actionability wait does the same with
# retries spaced out to a second, far slower in software WebGL.
_STEADY_CENTRE = """(el, ms) => new Promise(done => {
    const deadline = performance.now() + ms;
    const queue = () => (window.__viserMutable?.messageQueue ?? []).length;
    const scroller = () => {
        for (let p = el.parentElement; p !== null && p !== document.body; p = p.parentElement) {
            const y = getComputedStyle(p).overflowY;
            if ((y === "auto" || y === "scroll") && p.scrollHeight > p.clientHeight) return p;
        }
        return null;
    };
    let last = null, still = 0;
    const reaches = (x, y) => {
        const hit = document.elementFromPoint(x, y);
        if (!hit) return false;
        const label = hit.closest("label");
        return hit === el || el.contains(hit) || (label !== null && label.control === el);
    };
    const look = () => {
        if (!el.isConnected) return done("gone");  // remade: the locator finds the new one
        let r = el.getBoundingClientRect();
        if (r.top < 0 || r.bottom > innerHeight) {
            // Into the middle of the panel's scroller, never by scrolling the page itself:
            // the editor fills the window, and a scrolled page moves the field off it.
            const box = scroller();
            if (box !== null) {
                const b = box.getBoundingClientRect();
                box.scrollTop += r.top + r.height / 2 - (b.top + b.height / 2);
                r = el.getBoundingClientRect();
            }
        }
        const x = r.left + r.width / 2, y = r.top + r.height / 2;
        const same = last !== null && r.left === last.left && r.top === last.top
            && r.width === last.width && r.height === last.height;
        still = same && queue() === 0 && r.width > 0 && r.height > 0 ? still + 1 : 0;
        last = r;
        if (still >= 2 && reaches(x, y)) return done([x, y]);
        if (performance.now() > deadline) return done(null);
        requestAnimationFrame(look);
    };
    look();
})"""

# Resolves to true once scene node ``name`` stands at (x, y) (within 0.1 mm), shown, with
# every received message applied, and the scene has been drawn after that (the pointer's
# hit test uses the node's matrices of the last drawing); false at the deadline. A message
# that has arrived is applied on a later frame, and a new node is made by React later still:
# on a loaded machine that can be many frames after the page has the message.
_SCENE_HAS = """([name, x, y, ms]) => new Promise(done => {
    const viewer = window.__viserMutable, info = window.__viserTestpoints.rendererInfo;
    const deadline = performance.now() + ms;
    let frame = null;
    const look = () => {
        const node = viewer.nodeRefFromName[name];
        let shown = node !== undefined && Math.abs(node.position.x - x) < 1e-4
            && Math.abs(node.position.y - y) < 1e-4;
        for (let n = node; shown && n; n = n.parent) shown = n.visible;
        if (!shown || viewer.messageQueue.length > 0) {
            frame = null;
        } else if (frame === null) {
            frame = info.render.frame;
            viewer.requestRender();
        } else if (info.render.frame > frame) {
            return done(true);
        }
        if (performance.now() > deadline) return done(false);
        requestAnimationFrame(look);
    };
    look();
})"""


def scene_has(page, handle, xy: tuple[float, float] | None = None) -> None:
    """Waits until the page has drawn scene node ``handle`` where the server holds it (or
    at ``xy``), so a press or a click there reaches it."""
    x, y = xy if xy is not None else (float(handle.position[0]), float(handle.position[1]))
    if not page.evaluate(_SCENE_HAS, [handle.name, x, y, WAIT_MS]):
        raise AssertionError(f"the page did not draw {handle.name} at ({x:.3f}, {y:.3f})")


def tap(page, locator) -> None:
    """Clicks the middle of an element once it is attached, in view, holding still and not
    covered, so the click cannot land where the element was a frame ago."""
    deadline = time.monotonic() + WAIT_MS / 1000
    centre = "gone"
    while centre == "gone" and time.monotonic() < deadline:
        centre = locator.evaluate(_STEADY_CENTRE, WAIT_MS)
    if not isinstance(centre, list):
        raise AssertionError(f"{locator} did not hold still where a click reaches it")
    page.mouse.click(*centre)


def open_folder(page, title: str, inside: str, tries: int = 3) -> None:
    """Opens folder ``title`` until the text ``inside`` it (a row's label, a button's, a
    folder's title) shows. A tap can land before the folder listens (the panel is still
    being built on a busy machine) and do nothing, so it is tapped again (at most ``tries``
    times) when the text has not shown a while after."""
    shown = page.get_by_text(inside, exact=True).first
    for _ in range(tries):
        if shown.is_visible():
            return
        tap(page, page.get_by_text(title, exact=True).first)
        try:
            shown.wait_for(timeout=WAIT_MS / tries)
            return
        except Exception:  # not shown yet: look again, tap again if still closed
            continue
    shown.wait_for(timeout=WAIT_MS)


def pick_option(page, box, option: str) -> None:
    """Picks ``option`` of a dropdown (viser's searchable select) whose input is ``box``. The
    option's text is typed as the search first: the dropdown lists only options matching
    its search, and a search left over from an earlier value (the server relabels the
    options) could list none."""
    tap(page, box)
    box.fill(option)
    tap(page, page.get_by_role("option", name=option, exact=True))


def screenshot(page, name: str) -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS / f"{name}.png"
    # the closed notices slide out before the picture is taken
    for notice in dismiss_notifications(page):
        page.locator(f"[id='{notice}']").wait_for(state="detached", timeout=WAIT_MS)
    drawn(page)
    page.screenshot(path=str(path))
    return path


def open_tab(browser, app, before_load: Callable[[object], None] | None = None):
    """Opens the editor in a new tab and waits until it is drawn and its camera fitted."""
    before = set(app.server.get_clients())
    page = browser.new_page()
    if before_load is not None:
        before_load(page)
    # The page's console says when viser changes the drawing's resolution (below).
    page.console_lines = []  # type: ignore[attr-defined]
    page.on("console", lambda message: page.console_lines.append(message.text))
    # fixedDpr: viser lowers the canvas resolution while frames are slow (software WebGL on a
    # loaded machine), and after such a change the tab drew the field scaled up and shifted,
    # with presses mapped to the wrong places; the tests hold the resolution fixed.
    page.goto(f"{app.url}&fixedDpr=1", timeout=WAIT_MS)
    page.get_by_role("button", name="Preview", exact=True).wait_for(timeout=WAIT_MS)
    new = wait_for(lambda: set(app.server.get_clients()) - before, what="the tab to connect")
    client_id = min(new)
    wait_for(lambda: client_id in app.field._fitted, what="the camera to be fitted")
    # The software-WebGL notice comes once the renderer has started; close it.
    try:
        page.locator("#webgl-software-rendering").wait_for(timeout=3000)
    except Exception:
        pass
    dismiss_notifications(page)
    page.client_id = client_id  # type: ignore[attr-defined]
    return page
