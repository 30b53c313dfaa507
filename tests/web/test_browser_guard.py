"""In headless Chromium: a page from another origin on this machine cannot open the editor's
websocket, even though the browser holds the editor's cookie (a cookie is shared by every
port of a host); the editor's own page can."""

from __future__ import annotations

import http.server
import threading

import pytest
from browser_kit import WAIT_MS, open_tab

pytestmark = pytest.mark.browser

EVIL = b"<!doctype html><title>another site</title><p>nothing to see</p>"

# Resolves to "open" or "refused" once the websocket opens or fails.
TRY_SOCKET = """url => new Promise(done => {
    const ws = new WebSocket(url, ["viser-v" + VERSION]);
    ws.onopen = () => { ws.close(); done("open"); };
    ws.onerror = () => done("refused");
})"""


class _Evil(http.server.BaseHTTPRequestHandler):
    def do_GET(self) -> None:  # noqa: N802 (the name http.server calls)
        self.send_response(200)
        self.send_header("Content-Type", "text/html")
        self.send_header("Content-Length", str(len(EVIL)))
        self.end_headers()
        self.wfile.write(EVIL)

    def log_message(self, *args: object) -> None:
        pass


@pytest.fixture
def evil_site():
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Evil)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


def test_a_foreign_page_cannot_open_the_websocket(browser, fresh_app, evil_site):
    import viser

    socket_url = f"ws://127.0.0.1:{fresh_app.server.get_port()}"
    script = TRY_SOCKET.replace("VERSION", repr(viser.__version__))
    own = open_tab(browser, fresh_app)  # the tokened URL: the browser now holds the cookie
    evil = browser.new_page()
    try:
        assert own.evaluate(script, socket_url) == "open"
        evil.goto(evil_site, timeout=WAIT_MS)
        assert evil.evaluate(script, socket_url) == "refused"
    finally:
        evil.close()
        own.close()
