"""How fast the page is: live-view updates delivered per second for a 5-vs-5 match, and how
long a drag takes to reach the editor's model.

Both are measured through a real WebSocket connection to the editor, with the messages the
browser itself would exchange (viser's wire format), so the numbers include the server's
encoding, batching and dispatch:

- live: the client counts the frames it receives that move a live robot, over wall-clock
  seconds, with the match playing at 1x (and at 4x);
- drag: the client sends the node-drag messages the browser sends when the point handle of a
  ``point`` sub-role is dragged, and times each update from sending it to the moment the
  editor's playbook (what Save writes) holds the new position; the release is timed to the
  full re-check of the document.

    .venv/bin/python benchmarks/web_latency.py [--seconds 8] [--drags 60] [--json]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import math
import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import msgspec
import viser
import websockets
import zstandard
from viser._messages import SceneNodeDragMessage, ViewerCameraMessage

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from web.app import EditorApp  # noqa: E402
from web.commands.edit import default_playbook  # noqa: E402
from web.editor.state import Selection  # noqa: E402

FIVE_V_FIVE = "five-a-side"  # scenarios/five-a-side.yaml: spl7 against spl7, 5 robots each
SUB_ROLE = "MIDFIELD_WAIT"  # a point sub-role of the shipped playbook
HANDLE = "/edit/handles/point"


def decode(frame: bytes) -> list[dict]:
    """The messages of one server frame (see viser.infra._infra._message_producer)."""
    size = int.from_bytes(frame[0:8], "little")
    compressed = int.from_bytes(frame[8:16], "little")
    inner = zstandard.ZstdDecompressor().decompress(
        frame[16 : 16 + compressed], max_output_size=size
    )
    return msgspec.msgpack.decode(inner)["messages"]


class _Client:
    """A WebSocket connection that introduces itself as the browser does: viser counts a
    client as connected (and dispatches its drags) from its first camera report."""

    def __init__(self, url: str) -> None:
        self.url = url.replace("http://", "ws://")
        # The editor refuses a websocket without its own Origin (web.guard); the URL's
        # ?token= stands in for the cookie a browser would carry.
        self.origin = url.split("/?")[0]

    async def __aenter__(self):
        self.ws = await websockets.connect(
            self.url,
            subprotocols=[f"viser-v{viser.__version__}"],
            max_size=None,
            compression=None,
            origin=self.origin,
        )
        camera = ViewerCameraMessage(
            wxyz=(1.0, 0.0, 0.0, 0.0), position=(0.0, 0.0, 6.0), fov=0.87, near=0.01, far=100.0,
            image_height=720, image_width=800, look_at=(0.0, 0.0, 0.0), up_direction=(0.0, 1.0, 0.0),
        )  # fmt: skip
        await self.ws.send(msgspec.msgpack.encode(camera.as_serializable_dict()))
        return self.ws

    async def __aexit__(self, *exc: object) -> None:
        await self.ws.close()


def _connect(url: str) -> _Client:
    return _Client(url)


async def count_live_updates(
    url: str, started: threading.Event, stop: threading.Event
) -> list[float]:
    """Arrival times of frames that move at least one live robot."""
    times: list[float] = []
    async with _connect(url) as ws:
        started.set()
        while not stop.is_set():
            try:
                frame = await asyncio.wait_for(ws.recv(), timeout=1.0)
            except TimeoutError:
                continue
            except websockets.ConnectionClosed:
                break
            if not isinstance(frame, bytes):
                continue
            now = time.perf_counter()
            for m in decode(frame):
                if m.get("type") == "SetPositionMessage" and str(m.get("name", "")).startswith(
                    "/live/robots/"
                ):
                    times.append(now)
                    break
    return times


def measure_live(app: EditorApp, seconds: float, speed: float) -> dict:
    started, stop = threading.Event(), threading.Event()
    result: dict = {}

    def client() -> None:
        async def run() -> list[float]:
            return await asyncio.wait_for(
                count_live_updates(app.url, started, stop), seconds + 60.0
            )

        try:
            result["times"] = asyncio.run(run())
        except TimeoutError:
            result.setdefault("times", [])

    t = threading.Thread(target=client, daemon=True)
    t.start()
    started.wait(10.0)
    live = app.live
    labels = [c.label for c in live.choices]
    live.select(FIVE_V_FIVE if FIVE_V_FIVE in labels else "spl7 5 vs 5 simple")
    live.runner.set_speed(speed)
    app.show("Live simulator")
    live.runner.play()
    time.sleep(1.0)  # settle: first frames, field redraw
    t0 = time.perf_counter()
    drawn0 = live.updates_sent
    time.sleep(seconds)
    t1 = time.perf_counter()
    drawn1 = live.updates_sent
    live.runner.pause()
    app.show("Editor")
    stop.set()
    t.join(5.0)
    snap = live.runner.frame().snapshot
    times = [x for x in result.get("times", []) if t0 <= x <= t1]
    robots = sum(1 for r in snap.robots)
    return {
        "scenario": live.runner.scenario.name,
        "speed": speed,
        "robots": robots,
        "seconds": round(t1 - t0, 3),
        "updates_per_second_received": round(len(times) / (t1 - t0), 1),
        "updates_per_second_drawn": round((drawn1 - drawn0) / (t1 - t0), 1),
        "sim_time_s": round(snap.time, 2),
    }


def drag_message(phase: str, grab: tuple[float, float], at: tuple[float, float]) -> bytes:
    msg = SceneNodeDragMessage(
        phase=phase, name=HANDLE, instance_index=None,
        start_position=(grab[0], grab[1], 0.07), start_screen_pos=(0.0, 0.0),
        end_position=(at[0], at[1], 0.07), end_screen_pos=(0.0, 0.0),
        button="left", modifier=None,
    )  # fmt: skip
    return msgspec.msgpack.encode(msg.as_serializable_dict())


def measure_drag(app: EditorApp, n: int) -> dict:
    state = app.state
    state.select(Selection("sWin", "Goalbox", "ATTACKER", SUB_ROLE))
    deadline = time.monotonic() + 5.0
    while app.model_view.handles.node("point") is None and time.monotonic() < deadline:
        time.sleep(0.01)
    handle = app.model_view.handles.node("point")
    assert handle is not None, "the point handle was not drawn"
    start = (float(handle.position[0]), float(handle.position[1]))

    arrived: dict[tuple[float, float], float] = {}

    def on_change(_change) -> None:
        at = state.playbook.sub_roles[SUB_ROLE].position.at
        arrived.setdefault(at, time.perf_counter())

    unsubscribe = state.subscribe(on_change)
    # A path across the field, at millimetre positions so the model's rounding is exact.
    path = [
        (
            round(start[0] + 1.2 * math.sin(i / n * 2 * math.pi), 3),
            round(start[1] + 0.8 * math.sin(i / n * 4 * math.pi) + 0.001 * i, 3),
        )
        for i in range(1, n + 1)
    ]
    latencies: list[float] = []

    async def run() -> float:
        async with _connect(app.url) as ws:
            await ws.send(drag_message("start", start, start))
            for at in path:
                sent = time.perf_counter()
                await ws.send(drag_message("update", start, at))
                while at not in arrived and time.perf_counter() - sent < 2.0:
                    await asyncio.sleep(0.0005)
                latencies.append(arrived.get(at, math.inf) - sent)
                await asyncio.sleep(0.05)  # the browser throttles drag updates to about 20 Hz
            assert state.needs_check
            sent = time.perf_counter()
            await ws.send(drag_message("end", start, path[-1]))
            while state.needs_check and time.perf_counter() - sent < 5.0:
                await asyncio.sleep(0.001)
            return time.perf_counter() - sent

    release = asyncio.run(run())
    unsubscribe()
    t = time.perf_counter()
    saved = state.save()
    save_s = time.perf_counter() - t
    ms = sorted(x * 1000 for x in latencies)
    return {
        "drag_updates": len(ms),
        "model_latency_ms_median": round(statistics.median(ms), 2),
        "model_latency_ms_p95": round(ms[int(0.95 * (len(ms) - 1))], 2),
        "model_latency_ms_max": round(ms[-1], 2),
        "release_to_full_check_ms": round(release * 1000, 1),
        "save_ms": round(save_s * 1000, 1),
        "saved_ok": saved.ok,
        "final_position": state.playbook.sub_roles[SUB_ROLE].position.at,
        "expected_position": path[-1],
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seconds", type=float, default=8.0, help="live measuring time per speed")
    p.add_argument("--drags", type=int, default=60, help="drag updates to time")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "nbites2008.yaml"
        shutil.copy(default_playbook(), path)
        app = EditorApp(str(path), port=0)
        try:
            drag = measure_drag(app, args.drags)
            live = [measure_live(app, args.seconds, s) for s in (1.0, 4.0)]
        finally:
            app.stop()
    report = {"live": live, "drag": drag}
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for row in live:
            print(
                f"live view, {row['scenario']} ({row['robots']} robots) at {row['speed']:g}x: "
                f"{row['updates_per_second_received']} updates/s received by a WebSocket client "
                f"({row['updates_per_second_drawn']} drawn/s) over {row['seconds']} s"
            )
        print(
            f"drag -> model: median {drag['model_latency_ms_median']} ms, p95 "
            f"{drag['model_latency_ms_p95']} ms, max {drag['model_latency_ms_max']} ms over "
            f"{drag['drag_updates']} updates; release -> full check {drag['release_to_full_check_ms']} ms; "
            f"save {drag['save_ms']} ms"
        )
    ok = (
        all(r["updates_per_second_received"] >= 30 for r in live)
        and drag["model_latency_ms_max"] <= 100
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
