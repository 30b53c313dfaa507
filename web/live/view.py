"""The live simulator view: a scenario played on the field, with its controls and measures.

Robots are in their team's colour, plainly (home red, away blue: a match read at a glance),
their roles in the captions, the chaser ringed, and each delivered team message drawn for
a moment as a line from sender to receiver. The panel has
play / pause / step, speed, the scenario, the network knobs (packet loss, total breakdown, a
deaf or mute robot), a plot of the number of chasers over time and the running measures of
the ``playbook simulate`` report.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import viser
import viser.uplot as uplot

from coordination.sim.replay import Snapshot
from coordination.sim.scenario import Scenario
from coordination.sim.scenario import load as load_scenario
from coordination.sim.scenario import loads as loads_scenario
from playbook.io import PlaybookError
from playbook.shipped import shipped_files
from web.editor.state import EditorState
from web.field_view import FieldView
from web.live.beliefs import BeliefLayer
from web.live.runner import Frame, LiveRunner
from web.markers import OPPONENTS, TEAM, BallMarker, RobotLook, RobotPool, carpet_box
from web.markup import code, plain
from web.typed import checked_slider

CHASER_RING = (255, 230, 0)
MESSAGE = {0: (255, 255, 120), 1: (160, 220, 255)}
PLOT_SECONDS = 60.0
PLOT_HZ = 4.0
METRICS_HZ = 2.0
Z_MESSAGE = 0.02

# A 5-vs-5 match of the shipped SPL playbook against the simple team, always available.
BUILTIN_5V5 = """\
format: 1
name: spl7 5 vs 5
description: the shipped spl7 playbook, five players, against five simple robots
seed: 1
match: {minutes: 10}
teams:
  home: {playbook: spl7, players: 5}
  away: {policy: simple, players: 5}
"""
EDITED = "the playbook being edited vs simple"


@dataclass(frozen=True)
class ScenarioChoice:
    label: str
    load: Callable[[], Scenario]


def shipped_scenarios() -> list[Path]:
    """``scenarios/*.yaml`` where the package is installed (a data folder, like strategies)."""
    return shipped_files("scenarios")


def edited_scenario(state: EditorState) -> Scenario:
    """The playbook in the editor (saved or not) at full strength against as many simple
    robots."""
    pb = state.playbook
    text = (
        f"format: 1\nname: edited\nseed: 1\nmatch: {{minutes: 10}}\nfield: {pb.field.name}\n"
        f"teams:\n  home: {{playbook: edited.yaml, players: {pb.team_size}}}\n"
        f"  away: {{policy: simple, players: {pb.team_size}}}\n"
    )
    return loads_scenario(text, "<edited>", load_playbook=lambda _p: pb)


FIRST = "five-a-side"  # the shipped 5-vs-5 benchmark match, when it is installed


def scenario_choices(state: EditorState) -> list[ScenarioChoice]:
    """The shipped scenarios (five-a-side first), a built-in 5 vs 5 and the playbook being
    edited against simple robots."""
    shipped = sorted(shipped_scenarios(), key=lambda p: (p.stem != FIRST, p.stem))
    choices = [ScenarioChoice(p.stem, lambda p=p: load_scenario(p)) for p in shipped]
    choices.append(
        ScenarioChoice("spl7 5 vs 5 simple", lambda: loads_scenario(BUILTIN_5V5, "<builtin 5v5>"))
    )
    choices.append(ScenarioChoice(EDITED, lambda: edited_scenario(state)))
    return choices


TEAM_COLOURS = {0: TEAM, 1: OPPONENTS}
# Step moves the match on by this much, paused: one decision frame (33 ms) moves a robot
# about a centimetre, too little to see.
STEP_SECONDS = 0.5


def robot_looks(snap: Snapshot, poses: tuple[tuple[float, float, float], ...]) -> list[RobotLook]:
    """Each robot in its team's colour, its role in the caption; the chaser ringed."""
    looks = []
    for r, pose in zip(snap.robots, poses, strict=True):
        caption = f"{r.role} · {r.sub_role}" if r.sub_role else r.role
        if r.penalized:
            caption = "penalized"
        looks.append(
            RobotLook(
                pose[0],
                pose[1],
                pose[2],
                r.number,
                caption,
                TEAM_COLOURS.get(r.team, OPPONENTS),
                ring=CHASER_RING if r.chasing else None,
            )  # fmt: skip
        )
    return looks


def message_segments(snap: Snapshot, poses, messages) -> tuple[np.ndarray, np.ndarray]:
    """(points, colours) of a line from sender to receiver for each message."""
    where = {(r.team, r.number): p for r, p in zip(snap.robots, poses, strict=True)}
    pts, cols = [], []
    for team, sender, receiver in messages:
        a, b = where.get((team, sender)), where.get((team, receiver))
        if a is None or b is None:
            continue
        pts.append([(a[0], a[1], Z_MESSAGE), (b[0], b[1], Z_MESSAGE)])
        cols.append([MESSAGE.get(team, (255, 255, 255))] * 2)
    return np.array(pts, dtype=np.float32).reshape(-1, 2, 3), np.array(
        cols, dtype=np.uint8
    ).reshape(-1, 2, 3)


def metrics_markdown(report: dict, snap: Snapshot) -> str:
    ch = report.get("chasers", {}).get("home", {})
    msgs = report.get("messages", {}).get("home", {})
    rows = [
        f"**{snap.state}** t = {snap.time:.1f} s, score {snap.score[0]}:{snap.score[1]}",
        "",
        "| measure | home |",
        "|---|---:|",
        f"| playing seconds | {report.get('playing_seconds', 0):.1f} |",
        *(f"| chasers = {k} (share of play) | {v:.3f} |" for k, v in ch.items()),
        f"| role switches / min | {report.get('role_switches_per_minute', {}).get('home', 0):.2f} |",
        f"| messages sent | {msgs.get('sent', 0)} |",
        f"| messages delivered | {msgs.get('delivered', 0)} |",
        f"| messages dropped | {msgs.get('dropped', 0)} |",
        f"| illegal defender s | {report.get('illegal_defender_seconds', {}).get('home', 0):.1f} |",
        f"| backup position s | {report.get('backup_position_seconds', {}).get('home', 0):.1f} |",
        f"| goals (home:away) | {report.get('goals', {}).get('home', 0)}:{report.get('goals', {}).get('away', 0)} |",
        f"| falls, kicks | {report.get('falls', 0)}, {report.get('kicks', 0)} |",
    ]
    return "\n".join(rows)


def roles_markdown(snap: Snapshot) -> str:
    """The home team's roles; with agent processes, each robot's FSA states too."""
    fsa = any(r.fsa_state for r in snap.robots)
    head = "| team | # | role | sub-role | chasing |" + (" FSA states |" if fsa else "")
    rows = [head, "|---|---|---|---|---|" + ("---|" if fsa else "")]
    for r in snap.robots:
        if r.team == 0:
            row = (
                f"| home | {r.number} | {plain(r.role)} | {plain(r.sub_role)} | "
                f"{'yes' if r.chasing else ''} |"
            )
            rows.append(row + (f" {plain(r.fsa_state)} |" if fsa else ""))
    return "\n".join(rows)


class ChaserPlot:
    """Number of home and away chasers over the last minute, sampled per decision frame."""

    def __init__(self, gui: viser.GuiApi) -> None:
        self.t: list[float] = []
        self.home: list[float] = []
        self.away: list[float] = []
        self.handle = gui.add_uplot(
            (np.zeros(2), np.zeros(2), np.zeros(2)),
            (
                uplot.Series(label="time (s)"),
                uplot.Series(label="home chasers", stroke="#e6461e", width=2),
                uplot.Series(label="away chasers", stroke="#4a90d9", width=1),
            ),
            title="Chasers",
            scales={"x": uplot.Scale(time=False, auto=True), "y": uplot.Scale(range=(0, 5))},
            aspect=2.0,
        )  # fmt: skip

    def add(self, snap: Snapshot) -> None:
        if self.t and snap.time <= self.t[-1]:
            if snap.time < self.t[-1]:  # a reset
                self.clear()
            else:
                return
        self.t.append(snap.time)
        self.home.append(float(sum(r.chasing for r in snap.robots if r.team == 0)))
        self.away.append(float(sum(r.chasing for r in snap.robots if r.team == 1)))
        while self.t and self.t[0] < snap.time - PLOT_SECONDS:
            del self.t[0], self.home[0], self.away[0]

    def clear(self) -> None:
        self.t, self.home, self.away = [], [], []

    def publish(self) -> None:
        if len(self.t) < 2:
            return
        step = max(1, len(self.t) // 400)  # a few hundred points draw as well as thousands
        self.handle.data = (
            np.array(self.t[::step]), np.array(self.home[::step]), np.array(self.away[::step])
        )  # fmt: skip


class LiveView:
    def __init__(
        self,
        server: viser.ViserServer,
        gui: viser.GuiApi,
        state: EditorState,
        field_view: FieldView,
        *,
        on_play: Callable[[], None] | None = None,
    ) -> None:
        self._server = server
        self._state = state
        self._field_view = field_view
        self.on_play = on_play
        self._lock = threading.Lock()
        self.visible = False
        self._field_name: str | None = None
        self.choices = scenario_choices(state)
        self._last_plot = 0.0
        self._last_metrics = 0.0
        self.updates_sent = 0  # frames drawn to the scene, for the benchmark
        self._roles_text = ""
        self._load_error: str | None = None  # the chosen scenario did not load: nothing runs

        labels = tuple(c.label for c in self.choices)
        self.scenario = gui.add_dropdown("Scenario", labels, initial_value=labels[0])
        self.scenario.on_update(lambda e: e.client is not None and self._load())
        self.controls = gui.add_button_group("Run", ("Play", "Pause", "Step", "Reset"))
        self.controls.on_click(lambda e: self._control(e.target.value))
        self.speed = gui.add_slider(
            "Speed (x real time)", min=0.25, max=8.0, step=0.25, initial_value=1.0
        )
        self.speed_note = gui.add_markdown("")
        checked_slider(self.speed, self.speed_note, lambda: self.runner.speed, self.runner_speed)
        with gui.add_folder("Network"):
            self.loss = gui.add_slider(
                "Packet loss", min=0.0, max=1.0, step=0.05, initial_value=0.0
            )
            self.loss_note = gui.add_markdown("")
            checked_slider(self.loss, self.loss_note, lambda: self.runner.loss, self.runner_loss)
            self.breakdown = gui.add_checkbox("Total breakdown", initial_value=False)
            self.breakdown.on_update(
                lambda e: e.client is not None and self.runner.set_breakdown(self.breakdown.value)
            )
            self.robot = gui.add_dropdown("Robot", ("1",), initial_value="1")
            self.robot.on_update(lambda e: e.client is not None and self._sync_robot())
            self.deaf = gui.add_checkbox("Deaf (hears nothing)", initial_value=False)
            self.deaf.on_update(
                lambda e: (
                    e.client is not None
                    and self.runner.set_deaf(int(self.robot.value), self.deaf.value)
                )
            )
            self.mute = gui.add_checkbox("Mute (sends nothing)", initial_value=False)
            self.mute.on_update(
                lambda e: (
                    e.client is not None
                    and self.runner.set_mute(int(self.robot.value), self.mute.value)
                )
            )
        self.agents = gui.add_checkbox("Home robots as agent processes", initial_value=False)
        self.agents.on_update(
            lambda e: e.client is not None and self._set_agents(self.agents.value)
        )
        self._add_belief_controls(gui)
        self.status = gui.add_markdown("")
        self.roles = gui.add_markdown("")
        self.plot = ChaserPlot(gui)
        self.metrics = gui.add_markdown("")
        self.robots = RobotPool(server.scene, "/live/robots")
        self.ball = BallMarker(server.scene, "/live/ball", 0.1)
        self.beliefs = BeliefLayer(server.scene, "/live/beliefs")
        self.ball.hide()
        self.lines = server.scene.add_line_segments(
            "/live/messages", np.zeros((1, 2, 3), dtype=np.float32), (255, 255, 255),
            thickness=0.02, visible=False,
        )  # fmt: skip
        self.runner = LiveRunner(self.choices[0].load(), self._on_frame)
        self._after_load()

    # --- controls --------------------------------------------------------------------------

    def _load(self) -> None:
        choice = next(c for c in self.choices if c.label == self.scenario.value)
        try:
            scenario = choice.load()
        except PlaybookError as err:
            # The match of the scenario before stays on the field, stopped; Play must not
            # quietly run it as if it were the one chosen.
            self._load_error = "cannot load the scenario:\n\n" + "\n".join(
                f"- {code(p)}" for p in err.problems
            )
            self.runner.pause()
            self.status.content = self._load_error
            return
        self._load_error = None
        self.runner.load(scenario)
        self._after_load()

    def _after_load(self) -> None:
        sc = self.runner.scenario
        self.plot.clear()
        players = tuple(str(n) for n in sc.home.players)
        self.robot.options = players
        self.robot.value = players[0]
        self.loss.value = self.runner.loss
        self.breakdown.value = False
        self._sync_robot()
        self.runner.set_speed(self.speed.value)

    def _set_agents(self, on: bool) -> None:
        self.status.content = "starting the agents..." if on else ""
        self.runner.set_agents(on)
        self._after_load()
        self.status.content = ""

    def _add_belief_controls(self, gui: viser.GuiApi) -> None:
        self.vision = gui.add_checkbox("Agents on their own vision and MCL", initial_value=False)
        self.vision.on_update(lambda e: e.client is not None and self._set_vision())
        self.show_beliefs = gui.add_checkbox("Show beliefs (particles, ellipse)",
                                             initial_value=True)  # fmt: skip
        self.show_beliefs.on_update(lambda e: e.client is not None and self._toggle_beliefs())

    def _set_vision(self) -> None:
        """The agents on their own vision (which makes the home robots agent processes)."""
        on = self.vision.value
        self.status.content = "starting the agents on their own vision..." if on else ""
        self.runner.perception = "vision" if on else "model"
        if on and not self.agents.value:
            self.agents.value = True
        self.runner.set_agents(self.agents.value)
        self._after_load()
        self.status.content = ""

    def _toggle_beliefs(self) -> None:
        with self._lock:
            self.beliefs.enabled = self.show_beliefs.value
        self.runner.redraw()

    # Named methods rather than lambdas of self.runner: the runner is made after the panel.
    def runner_speed(self, value: float) -> None:
        self.runner.set_speed(value)

    def runner_loss(self, value: float) -> None:
        self.runner.set_loss(value)

    def _sync_robot(self) -> None:
        n = int(self.robot.value)
        self.deaf.value = n in self.runner.deaf
        self.mute.value = n in self.runner.mute

    def _control(self, action: str) -> None:
        if self._load_error is not None and action in ("Play", "Step", "Reset"):
            self.status.content = (
                f"{self._load_error}\n\n{action} refused: no scenario is loaded; "
                "choose one that loads"
            )
            return
        if action == "Play":
            if self.on_play is not None:
                self.on_play()
            self.runner.play()
        elif action == "Pause":
            self.runner.pause()
        elif action == "Step":
            if self.on_play is not None:
                self.on_play()
            hz = self.runner.scenario.match.decision_hz
            self.runner.step(max(1, round(STEP_SECONDS * hz)))
        elif action == "Reset":
            self.runner.reset()
            self.plot.clear()

    def select(self, label: str) -> None:
        """Picks a scenario by its label (what the dropdown does)."""
        self.scenario.value = label
        self._load()

    # --- drawing ---------------------------------------------------------------------------

    def _on_frame(self, frame: Frame) -> None:
        with self._lock:
            snap = frame.snapshot
            self.plot.add(snap)
            if not self.visible:
                return
            now = time.perf_counter()
            with self._server.atomic():
                if snap.robots and self._field_name != self.runner.scenario.field.name:
                    self._field_name = self.runner.scenario.field.name
                    self._field_view.draw(self.runner.scenario.field)
                self.robots.area = carpet_box(self.runner.scenario.field)
                self.robots.show(robot_looks(snap, frame.poses))
                self.ball.set(*frame.ball)
                teams = {i: r.team for i, r in enumerate(snap.robots)}
                self.beliefs.show(frame.beliefs, teams)
                pts, cols = message_segments(snap, frame.poses, frame.messages)
                if len(pts):
                    self.lines.points = pts
                    self.lines.colors = cols
                    self.lines.visible = True
                else:
                    self.lines.visible = False
                roles = roles_markdown(snap)
                if roles != self._roles_text:
                    self._roles_text = self.roles.content = roles
                if now - self._last_plot >= 1.0 / PLOT_HZ or not frame.playing:
                    self._last_plot = now
                    self.plot.publish()
                due = now - self._last_metrics >= 1.0 / METRICS_HZ or not frame.playing
                if due and self._load_error is None:
                    self._last_metrics = now
                    self.metrics.content = metrics_markdown(self.runner.report(), snap)
                    self.status.content = (
                        f"{'playing' if frame.playing else 'paused'} at {frame.speed:g}x; "
                        f"loss {self.runner.loss:.2f}"
                        + ("; **breakdown**" if self.runner.breakdown else "")
                        + (f"; deaf {sorted(self.runner.deaf)}" if self.runner.deaf else "")
                        + (f"; mute {sorted(self.runner.mute)}" if self.runner.mute else "")
                    )
            self.updates_sent += 1

    def show(self) -> None:
        with self._lock:
            self.visible = True
            self._field_name = None
        self.runner.redraw()

    def hide(self) -> None:
        self.runner.pause()
        with self._lock:
            self.visible = False
            with self._server.atomic():
                self.robots.hide()
                self.ball.hide()
                self.beliefs.hide()
                self.lines.visible = False
        self._field_view.draw(self._state.playbook.field)

    def stop(self) -> None:
        self.runner.stop()
