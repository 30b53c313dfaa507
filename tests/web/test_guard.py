"""Only the user's own browser drives the editor: raw clients on loopback with a foreign
Origin, a foreign (DNS-rebinding) Host or no token are refused, for the page and for the
websocket handshake; the tokened URL sets the cookie that lets the page's websocket in."""

from __future__ import annotations

import base64
import http.client
import os
import socket
from urllib.parse import urlsplit

import pytest
import viser
from websockets.sync.client import connect

from web.app import EditorApp
from web.commands.edit import default_playbook
from web.guard import Guard, cookie_name, tokened_url


@pytest.fixture(scope="module")
def app():
    a = EditorApp(str(default_playbook()), host="127.0.0.1", port=0, live=False)
    yield a
    a.stop()


def _parts(app) -> tuple[int, str]:
    url = urlsplit(app.url)
    return url.port, url.query.removeprefix("token=")


def _handshake(port: int, headers: dict[str, str], path: str = "/") -> int:
    """The status a raw websocket opening handshake gets (101: the websocket is open)."""
    key = base64.b64encode(os.urandom(16)).decode()
    lines = [
        f"GET {path} HTTP/1.1",
        "Upgrade: websocket",
        "Connection: Upgrade",
        f"Sec-WebSocket-Key: {key}",
        "Sec-WebSocket-Version: 13",
        f"Sec-WebSocket-Protocol: viser-v{viser.__version__}",
        *(f"{k}: {v}" for k, v in headers.items()),
    ]
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(("\r\n".join(lines) + "\r\n\r\n").encode())
        status = s.recv(4096).split(b"\r\n", 1)[0]
    return int(status.split()[1])


def _own(port: int, token: str, **changes: str) -> dict[str, str]:
    headers = {
        "Host": f"127.0.0.1:{port}",
        "Origin": f"http://127.0.0.1:{port}",
        "Cookie": f"{cookie_name(port)}={token}",
    }
    headers.update(changes)
    return {k: v for k, v in headers.items() if v}


def test_the_users_own_page_opens_the_websocket(app):
    port, token = _parts(app)
    assert _handshake(port, _own(port, token)) == 101
    # localhost and 127.0.0.1 both name the user's own host.
    assert _handshake(port, _own(port, token, Origin=f"http://localhost:{port}")) == 101
    assert _handshake(port, _own(port, token, Host=f"localhost:{port}")) == 101


def test_a_foreign_origin_is_refused(app):
    port, token = _parts(app)
    assert _handshake(port, _own(port, token, Origin="http://evil.example")) == 403
    assert _handshake(port, _own(port, token, Origin=f"http://evil.example:{port}")) == 403
    assert _handshake(port, _own(port, token, Origin="null")) == 403
    assert _handshake(port, _own(port, token, Origin="")) == 403  # none at all


def test_a_foreign_host_is_refused(app):
    port, token = _parts(app)
    # DNS rebinding: a foreign name resolved to 127.0.0.1, same-origin with the attacker's page.
    rebound = {"Host": f"evil.example:{port}", "Origin": f"http://evil.example:{port}"}
    assert _handshake(port, _own(port, token, **rebound)) == 403
    assert _handshake(port, _own(port, token, Host=f"evil.example:{port}")) == 403
    assert _handshake(port, _own(port, token, Host="127.0.0.1:1")) == 403  # another port


def test_a_missing_or_wrong_token_is_refused(app):
    port, token = _parts(app)
    assert _handshake(port, _own(port, token, Cookie="")) == 403
    assert _handshake(port, _own(port, token, Cookie=f"{cookie_name(port)}=x{token}")) == 403
    assert _handshake(port, _own(port, token, Cookie=f"{cookie_name(port + 1)}={token}")) == 403
    assert _handshake(port, _own(port, "", Cookie=""), path=f"/?token={token}") == 101


def _get(port: int, path: str, headers: dict[str, str]) -> http.client.HTTPResponse:
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.request("GET", path, headers=headers)
    response = conn.getresponse()
    response.read()
    conn.close()
    return response


def test_the_page_needs_the_token_and_its_own_host(app):
    port, token = _parts(app)
    host = {"Host": f"127.0.0.1:{port}"}
    assert _get(port, "/", host).status == 403
    assert _get(port, "/", {"Host": f"evil.example:{port}"}).status == 403
    opened = _get(port, f"/?token={token}", host)
    assert opened.status == 200
    cookie = opened.getheader("Set-Cookie")
    assert cookie.startswith(f"{cookie_name(port)}={token};")
    assert "HttpOnly" in cookie and "SameSite=Strict" in cookie
    # The page's scripts come with the cookie, not the query.
    assert _get(port, "/", {**host, "Cookie": cookie.split(";")[0]}).status == 200
    assert _get(port, f"/?token={token}", {"Host": f"evil.example:{port}"}).status == 403


def test_a_websocket_client_with_the_tokened_url_gets_the_playbook(app):
    port, _ = _parts(app)
    with connect(
        app.url.replace("http://", "ws://"),
        subprotocols=[f"viser-v{viser.__version__}"],
        origin=f"http://127.0.0.1:{port}",
        open_timeout=10,
    ) as ws:
        assert len(ws.recv(timeout=10)) > 0


class _Req:
    def __init__(self, host: str, origin: str | None = None, path: str = "/?token=t") -> None:
        self.path = path
        self.headers = {"Host": host} | ({"Origin": origin} if origin else {})


@pytest.mark.parametrize(
    ("bound", "host", "served"),
    [
        ("127.0.0.1", "127.0.0.1:80", True),
        ("127.0.0.1", "localhost:80", True),
        ("127.0.0.1", "[::1]:80", True),
        ("127.0.0.1", "192.168.1.5:80", False),
        ("0.0.0.0", "192.168.1.5:80", True),  # every interface: any address, never a name
        ("0.0.0.0", "evil.example:80", False),
        ("editor.lan", "editor.lan:80", True),
        ("editor.lan", "localhost:80", False),
        ("127.0.0.1", "127.0.0.1", True),  # no port: 80
        ("127.0.0.1", "127.0.0.1:81", False),
        ("127.0.0.1", "127.0.0.1:80/x", False),
    ],
)
def test_which_host_names_the_editor(bound, host, served):
    assert (Guard(bound, "t").refusal(_Req(host), 80) is None) is served


def test_the_printed_url_names_an_address_a_browser_opens():
    assert tokened_url("127.0.0.1", 8080, "t") == "http://127.0.0.1:8080/?token=t"
    assert tokened_url("0.0.0.0", 8080, "t") == "http://127.0.0.1:8080/?token=t"
    assert tokened_url("::1", 8080, "t") == "http://[::1]:8080/?token=t"


def test_markup_helpers_doctests():
    import doctest

    from web import guard, markup

    for module in (guard, markup):
        assert doctest.testmod(module).failed == 0
