"""Upload limits, through a raw websocket client speaking viser's upload messages: a declared
size over the cap (every upload kind), too many parts, parts adding up to more than declared
and an oversized frame are refused before they are kept; a huge file name is cut for the
panel; a slow import leaves the editor's lock free."""

from __future__ import annotations

import shutil
import threading
import time
import uuid
from pathlib import Path

import msgspec
import pytest
import viser
from browser_kit import wait_for
from viser._messages import FileTransferPart, FileTransferStartUpload, ViewerCameraMessage
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from web.app import EditorApp
from web.commands.edit import default_playbook
from web.editor import files as files_module
from web.editor.state import EditorState
from web.uploads import MAX_MESSAGE_BYTES, MAX_UPLOAD_BYTES, PART_BYTES

HELIOS = Path(__file__).resolve().parents[1] / "playbook" / "data" / "helios" / "v2-three.conf"


@pytest.fixture
def app(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    a = EditorApp(str(path), host="127.0.0.1", port=0, live=False)
    yield a
    a.stop()


def _client(app):
    port = app.server.get_port()
    ws = connect(
        app.url.replace("http://", "ws://"),
        subprotocols=[f"viser-v{viser.__version__}"],
        origin=f"http://127.0.0.1:{port}",
        open_timeout=10,
        max_size=None,
    )
    camera = ViewerCameraMessage(
        wxyz=(1.0, 0.0, 0.0, 0.0), position=(0.0, 0.0, 6.0), fov=0.87, near=0.01, far=100.0,
        image_height=720, image_width=800, look_at=(0.0, 0.0, 0.0), up_direction=(0.0, 1.0, 0.0),
    )  # fmt: skip
    _send(ws, camera)
    wait_for(lambda: app.server.get_clients(), what="the client to connect")
    return ws


def _send(ws, message) -> None:
    ws.send(msgspec.msgpack.encode(message.as_serializable_dict()))


def _start(app, ws, name: str, size: int, parts: int) -> str:
    transfer = uuid.uuid4().hex
    button = app.files.upload._impl.uuid
    _send(ws, FileTransferStartUpload(button, transfer, name, "text/plain", parts, size))
    return transfer


def _part(app, ws, transfer: str, index: int, content: bytes) -> None:
    _send(ws, FileTransferPart(app.files.upload._impl.uuid, transfer, index, content))


def _transfers(app) -> dict:
    return app.server.gui._current_file_upload_states


def test_a_small_upload_still_loads(app):
    with _client(app) as ws:
        data = HELIOS.read_bytes()
        transfer = _start(app, ws, "v2-three.conf", len(data), 1)
        _part(app, ws, transfer, 0, data)
        wait_for(lambda: "HELIOS_P2" in app.state.playbook.sub_roles, what="the import")


@pytest.mark.parametrize("name", ["big.yaml", "big.conf", "big"])
def test_every_kind_over_the_cap_is_refused_at_its_announcement(app, name):
    with _client(app) as ws:
        _start(app, ws, name, 200 * 1024 * 1024, 400)
        wait_for(lambda: "too large" in app.state.message, what="the refusal")
    assert f"at most {MAX_UPLOAD_BYTES}" in app.state.message
    assert _transfers(app) == {}


def test_too_many_parts_are_refused(app):
    with _client(app) as ws:
        _start(app, ws, "a.yaml", 1000, 1000)
        wait_for(lambda: "malformed" in app.state.message, what="the refusal")
    assert _transfers(app) == {}


def test_parts_beyond_the_declared_size_drop_the_upload(app):
    with _client(app) as ws:
        transfer = _start(app, ws, "a.yaml", 1000, 2)
        _part(app, ws, transfer, 0, b"x" * 900)
        wait_for(lambda: app.server.gui._current_file_upload_states, what="the first part")
        _part(app, ws, transfer, 1, b"x" * 900)
        wait_for(lambda: "more bytes than it declared" in app.state.message, what="the drop")
    assert _transfers(app) == {}


def test_no_more_than_two_uploads_in_flight(app):
    with _client(app) as ws:
        for _ in range(3):
            _start(app, ws, "a.yaml", 1000, 2)
        wait_for(lambda: "already under way" in app.state.message, what="the refusal")
    assert len(_transfers(app)) <= 2


def test_a_frame_larger_than_a_part_is_not_read(app):
    with _client(app) as ws:
        transfer = _start(app, ws, "a.yaml", MAX_UPLOAD_BYTES, 2)
        with pytest.raises(ConnectionClosed) as closed:
            _part(app, ws, transfer, 0, b"x" * MAX_MESSAGE_BYTES)
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:  # the server's frames, until it closes
                ws.recv(timeout=10)
    assert closed.value.rcvd is not None and closed.value.rcvd.code == 1009  # message too big
    assert PART_BYTES < MAX_MESSAGE_BYTES


def test_a_huge_file_name_is_cut_for_the_panel(app):
    name = "n" * 400_000 + ".yaml"
    with _client(app) as ws:
        transfer = _start(app, ws, name, 5, 1)
        _part(app, ws, transfer, 0, b"a: [\n")
        wait_for(lambda: app.state.message.startswith("nnn"), what="the refusal")
    assert len(app.state.message) < 1000 and "…" in app.state.message


def test_an_import_runs_off_the_lock(tmp_path, monkeypatch):
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    state = EditorState.open(path)
    converting, release = threading.Event(), threading.Event()
    real = files_module.to_sub_roles

    def slow(*args, **kwargs):
        converting.set()
        assert release.wait(10)
        return real(*args, **kwargs)

    monkeypatch.setattr(files_module, "to_sub_roles", slow)
    text = HELIOS.read_text()
    worker = threading.Thread(
        target=state.edit_off_lock,
        args=("import", lambda d: files_module.import_helios(d, text, "h.conf", None)),
    )
    worker.start()
    try:
        assert converting.wait(10)
        # While the formation converts, the editor answers: the lock is free.
        assert state.lock.acquire(timeout=5)
        state.lock.release()
        state.say("still here")
    finally:
        release.set()
        worker.join(10)
    assert "HELIOS_P2" in state.playbook.sub_roles


def test_an_import_is_refused_if_the_document_changed_meanwhile(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    state = EditorState.open(path)
    text = HELIOS.read_text()

    def change(d):
        files_module.import_helios(d, text, "h.conf", None)
        state.edit("rename", lambda doc: doc.__setitem__("name", "Changed meanwhile"))

    assert not state.edit_off_lock("import HELIOS h.conf", change)
    assert "changed meanwhile" in state.message
    assert "HELIOS_P2" not in state.playbook.sub_roles
    assert state.playbook.name == "Changed meanwhile"


def _formation(samples: int) -> str:
    """A HELIOS v3 formation of 5 players and ``samples`` sample positions."""
    lines = ["Formation DelaunayTriangulation 3", "Begin Roles", "1 G Goalie 0 x x"]
    lines += [f"{i} DF P{i} 0 marker setplay_marker" for i in range(2, 6)]
    lines += ["End Roles", f"Begin Samples 2 {samples}"]
    for k in range(samples):
        bx, by = -50 + (k * 7919 % 10000) / 100, -30 + (k * 104729 % 6000) / 100
        lines += [f"----- {k} -----", f"Ball {bx:.3f} {by:.3f}"]
        lines += [f"{i} {bx / 2 + i:.3f} {by / 2 - i:.3f}" for i in range(1, 6)]
    return "\n".join([*lines, "End Samples", "End", ""])


def test_an_import_too_large_for_a_playbook_is_refused_before_it_is_written(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    state = EditorState.open(path)
    text = _formation(3000)  # 4 players x 3000 samples: more values than a file may hold
    change = lambda d: files_module.import_helios(d, text, "big.conf", None)  # noqa: E731
    assert not state.edit_off_lock("import HELIOS big.conf", change)
    assert "12000 samples" in state.message and "larger than a file may be" in state.message
    assert state.valid and not state.dirty and "HELIOS_P2" not in state.playbook.sub_roles
