"""Only the user's own browser may open the editor's page or its websocket.

Binding 127.0.0.1 keeps other machines out, not other pages: any web page the user visits can
open a websocket to 127.0.0.1, and a DNS-rebinding name makes a foreign page same-origin in
all but its ``Host``. viser accepts every handshake, so the editor puts this check in front of
viser's own request handler. A request is served only when

- its ``Host`` names the address the editor serves on (``localhost`` and ``127.0.0.1`` both
  name the user's own host) and the port it listens on;
- its ``Origin``, which browsers send with every websocket handshake and every cross-site
  request, is that same address (required for the websocket);
- it carries the random token printed in the URL, either as ``?token=`` (the URL the user
  opens) or as the cookie the tokened page sets (viser's client drops the query when it opens
  the websocket, and a page's own scripts and images carry the cookie).

The hook reaches into viser 1.1.1 (``viser.infra._infra`` passes its request handler to
``websockets.asyncio.server.serve``): pyproject pins that version.
"""

from __future__ import annotations

import contextlib
import hmac
import http
import ipaddress
import secrets
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from http.cookies import CookieError, SimpleCookie
from typing import Any
from urllib.parse import parse_qs, urlsplit

import websockets.asyncio.server as ws_server

LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1"})
WILDCARDS = frozenset({"", "0.0.0.0", "::"})
TOKEN_PARAM = "token"

Handler = Callable[[Any, Any], Any]


def new_token() -> str:
    return secrets.token_urlsafe(24)


def cookie_name(port: int) -> str:
    # Cookies are shared by every port of a host: one name per port keeps two editors apart.
    return f"playbook_edit_{port}"


def _is_ip(name: str) -> bool:
    try:
        ipaddress.ip_address(name)
    except ValueError:
        return False
    return True


def _is_loopback(name: str) -> bool:
    return name in LOOPBACK_NAMES or (_is_ip(name) and ipaddress.ip_address(name).is_loopback)


@dataclass(frozen=True)
class Guard:
    """The check for one server: the address it was asked to serve on and its token."""

    bound_host: str
    token: str
    max_message: int | None = None  # bytes of one incoming websocket message; None: viser's

    def host_allowed(self, name: str) -> bool:
        """Whether ``name`` (a Host or Origin host name, lower case) is this server's address.
        A server on every interface answers to any IP address: only a DNS name can be
        rebound to this machine, and of names only ``localhost``."""
        bound = self.bound_host.lower().strip("[]")
        if name == bound:
            return True
        if bound in WILDCARDS:
            return name == "localhost" or _is_ip(name)
        return _is_loopback(bound) and _is_loopback(name)

    def refusal(self, request: Any, port: int) -> str | None:
        """Why ``request`` (a websockets ``Request``) is refused, or None when it is served."""
        headers = request.headers
        websocket = headers.get("Upgrade", "").lower() == "websocket"
        host = headers.get("Host")
        if host is None or not self._names_me(f"http://{host}", port):
            return "the Host header does not name this editor's address"
        origin = headers.get("Origin")
        if origin is None and websocket:
            return "a websocket without an Origin header"
        if origin is not None and not self._names_me(origin, port):
            return "the request comes from another site (Origin)"
        if not self.token_given(request, port):
            return "no token: open the URL that `playbook edit` printed, with its ?token="
        return None

    def _names_me(self, url: str, port: int) -> bool:
        try:
            parts = urlsplit(url)
            given_port = parts.port
        except ValueError:
            return False
        if parts.scheme not in ("http", "ws") or parts.path not in ("", "/"):
            return False
        if (given_port if given_port is not None else 80) != port:
            return False
        return self.host_allowed((parts.hostname or "").lower())

    def query_token(self, request: Any) -> str | None:
        values = parse_qs(urlsplit(request.path).query).get(TOKEN_PARAM)
        return values[0] if values else None

    def token_given(self, request: Any, port: int) -> bool:
        given = self.query_token(request)
        if given is None:
            cookie = SimpleCookie()
            try:
                cookie.load(request.headers.get("Cookie", ""))
            except CookieError:
                return False
            morsel = cookie.get(cookie_name(port))
            given = morsel.value if morsel is not None else None
        return given is not None and hmac.compare_digest(given.encode(), self.token.encode())

    def wrap(self, inner: Handler | None) -> Handler:
        """``inner`` (viser's page server) behind the check; a tokened page sets the cookie."""

        def process_request(connection: Any, request: Any) -> Any:
            port = connection.local_address[1]
            reason = self.refusal(request, port)
            if reason is not None:
                return connection.respond(http.HTTPStatus.FORBIDDEN, f"refused: {reason}\n")
            response = inner(connection, request) if inner is not None else None
            if response is not None and self.query_token(request) is not None:
                response.headers["Set-Cookie"] = (
                    f"{cookie_name(port)}={self.token}; Path=/; HttpOnly; SameSite=Strict"
                )
            return response

        return process_request


_hook_lock = threading.Lock()


@contextlib.contextmanager
def guarding(guard: Guard) -> Iterator[None]:
    """While active, a websockets server started by viser gets ``guard`` in front of its
    request handler. Wrap the construction of one ``viser.ViserServer`` in it: viser starts
    its server (and so calls ``serve``) before its constructor returns."""
    original = ws_server.serve

    def serve(*args: Any, process_request: Handler | None = None, **kwargs: Any) -> Any:
        if guard.max_message is not None:
            kwargs["max_size"] = guard.max_message
        return original(*args, process_request=guard.wrap(process_request), **kwargs)

    with _hook_lock:
        ws_server.serve = serve  # type: ignore[misc,assignment]
        try:
            yield
        finally:
            ws_server.serve = original  # type: ignore[misc]


def tokened_url(host: str, port: int, token: str) -> str:
    """The URL to open. On every interface (0.0.0.0), this machine's own address: browsers
    refuse to open 0.0.0.0 itself, or soon will.

    >>> tokened_url("0.0.0.0", 8080, "t")
    'http://127.0.0.1:8080/?token=t'
    """
    host = "127.0.0.1" if host in WILDCARDS else host
    shown = f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}/?{TOKEN_PARAM}={token}"


__all__ = ["Guard", "cookie_name", "guarding", "new_token", "tokened_url"]
