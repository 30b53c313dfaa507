"""A match of agent processes: the simulator process is the world, the project's
GameController (driven on simulated time) is the referee's voice, each chosen robot is its
own ``playbook agent`` process.

- Control channel (``coordination.sim.wire``, loopback TCP): every frame the world sends each
  agent its percept and how many team and GameController packets have been sent to it so far;
  the agent answers with its motion request, its decision and how many team packets it sent.
- Team packets are real UDP on loopback: agents send to the world's relay, which passes them
  through the scenario's network model (the match's ``Network``: loss, latency, budget,
  breakdowns, deaf and mute robots) and on to the receivers' UDP ports; the relay also mirrors
  each to the GameController's team port, where it counts the budget.
- Perception (``ProcessMatchConfig.perception``): the simulator's perception model's percept
  in each frame message, or "vision": ahead of each frame every agent gets a ``look`` with
  what its camera needs of the truth (``coordination.sim.beliefs``), renders and sees on its
  own, and answers with its belief, which the world measures against the truth.
- Lockstep: each side waits until it holds what the other announced, so the same seed gives
  the same report. A slow agent is waited for ``agent_wait_s``, then counted late (its last
  decision stands). An agent that dies is reported with the tail of its stderr and taken off
  the field; the match goes on without it.

The simulator never imports ``agent``: agents and the GameController are started by command
line (``coordination.sim.processes``).
"""

from __future__ import annotations

import math
import select
import socket
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

from coordination.brain import Decision, Perceived
from coordination.messages import Decoder, encode
from coordination.sim import wire
from coordination.sim.beliefs import BeliefTally, truth_for
from coordination.sim.controller import Inputs, Output
from coordination.sim.match import Match, team_brain_config
from coordination.sim.processes import PLAYBOOK, Child, DrivenGameController
from coordination.sim.referee import RemoveRobot
from coordination.sim.scenario import Scenario

#: Team numbers on the wire for the home and the away team.
TEAM_NUMBERS = (1, 2)
NO_BUDGET = 65535  # the most a GameController packet can say: no budget in practice
PERCEPTIONS = ("model", "vision")


@dataclass
class AgentSeat:
    """One agent process and what the world knows of it."""

    index: int  # the robot's index in the match
    team: int  # 0 home, 1 away
    number: int
    child: Child
    conn: socket.socket | None = None
    team_addr: tuple[str, int] | None = None
    team_sent_to: int = 0  # team packets the relay sent to it
    sent_by: int = 0  # team packets received from it
    outgoing: bytes | None = None
    crashed: str | None = None  # why, with the tail of its stderr
    late: int = 0
    states: tuple[str, str, str] = ("", "", "")
    perceived: Perceived | None = None  # its last percept on the field
    last: Decision | None = None
    removed: bool = False

    @property
    def team_number(self) -> int:
        return TEAM_NUMBERS[self.team]


class RemoteController:
    """The ``Controller`` of a robot whose mind is an agent process: what it heard goes out
    by UDP, what it does comes back from the process."""

    def __init__(self, hub: ProcessMatch, seat: AgentSeat) -> None:
        self.hub = hub
        self.seat = seat
        self._in = Decoder()  # packets as the match's network carries them (team index)
        self._out = Decoder()  # packets as the agent sends them (team number)

    @property
    def fsa_state(self) -> str:
        """What the live view shows: the agent's player / tracking / navigator states."""
        if self.seat.crashed:
            return "crashed"
        return " / ".join(x for x in self.seat.states if x)

    def step(self, inputs: Inputs) -> Output:
        hub, seat, p = self.hub, self.seat, inputs.perceived
        hub.frame_begin(inputs.game.now)
        seat.perceived = p
        if seat.crashed:
            return Output(decision=seat.last)
        for packet in inputs.heard:
            msg = self._in.decode(packet, team=seat.team)
            if msg is not None and seat.team_addr is not None:
                hub.relay_send(encode(replace(msg, team=seat.team_number)), seat.team_addr)
                seat.team_sent_to += 1
        out = hub.exchange(seat, p, inputs.game.now, inputs.may_send)
        if out is None:  # late or dead: it goes on as it went
            return Output(target=seat.last.target if seat.last else None, decision=seat.last)
        seat.last = out.decision
        message = None
        data, seat.outgoing = seat.outgoing, None
        if data is not None and inputs.may_send:
            msg = self._out.decode(data, team=seat.team_number)
            if msg is not None:
                message = encode(replace(msg, team=seat.team))
        return out._replace(message=message)


@dataclass(frozen=True)
class ProcessMatchConfig:
    """teams: which teams' robots are agent processes (0 home, 1 away). agent_wait_s: how
    long a frame waits for a slow agent (generous: two cores may be busy). start_s: how long
    agents may take to start and connect. agent_args: extra arguments for every agent.
    log_dir: where each agent writes its per-frame log, ``agent-TEAM-PLAYER.log``, next to
    the exported modules they played (so that ``playbook replay`` finds them)."""

    teams: tuple[int, ...] = (0,)
    agent_wait_s: float = 10.0
    start_s: float = 60.0
    agent_args: tuple[str, ...] = ()
    log_dir: str | None = None  # each agent logs its frames there (with the modules it played)
    # For tests: ((team, player), seconds) of agents to kill during the match.
    kill_after_s: tuple[tuple[tuple[int, int], float], ...] = ()
    # "vision": each agent renders its own camera from the truth the world sends, and runs
    # vision and Monte Carlo localization (``coordination.sim.beliefs``); camera_hz its rate.
    perception: str = "model"
    camera_hz: float = 10.0

    def __post_init__(self) -> None:
        if self.perception not in PERCEPTIONS:
            raise ValueError(f"perception must be one of {PERCEPTIONS}, not {self.perception!r}")


class ProcessMatch:
    """``run()`` plays the scenario with agent processes and returns the report (the keys
    of an in-process match's); ``crashed`` and ``late`` say how the agents fared."""

    def __init__(self, scenario: Scenario, config: ProcessMatchConfig | None = None):
        config = config if config is not None else ProcessMatchConfig()
        for t in config.teams:
            if scenario.teams[t].playbook is None:
                raise ValueError(
                    f"team {t} plays the simple policy, which has no playbook to run as agents"
                )
        self.scenario = scenario
        self.config = config
        robots = [(t, n) for t, team in enumerate(scenario.teams) for n in team.players]
        self._index = {key: i for i, key in enumerate(robots)}
        remote = {(t, n): self._controller for t in config.teams for n in scenario.teams[t].players}
        self.match = Match(scenario, controllers=remote)
        self.seats: list[AgentSeat] = []
        self.gc: DrivenGameController | None = None
        self._dir = tempfile.TemporaryDirectory(prefix="nbplaybook-match-")
        self._frame_synced = -1
        self._penalised: dict[int, float] = {}
        self.pids: list[int] = []
        self._listen: socket.socket | None = None
        self._relay: socket.socket | None = None
        self._seed = scenario.seed
        self.tally: BeliefTally | None = None
        self._truth: tuple | None = None

    # -- the loop (the shape of ``Match``: reset, step, snapshot, report, close) ------------

    def run(self, progress=None, *, seed: int | None = None) -> dict:
        """Play the whole match and end every process; returns the report."""
        try:
            self.reset(seed)
            m = self.match
            total = self.scenario.match.seconds
            every = max(1, int(round(1.0 / m.decision_dt)))
            while not self.step():
                if progress is not None and m.frame % every == 0:
                    progress(m.time, total)
            return self.report()
        finally:
            self.close()

    def reset(self, seed: int | None = None):
        """Start afresh: the match reset, agents and GameController (re)started."""
        if self.seats or self.gc is not None:
            self._end_processes()
        self.seats = []
        self._frame_synced = -1
        self._penalised = {}
        seed = self.scenario.seed if seed is None else int(seed)
        self._seed = seed
        self._start()
        return self.match.reset(seed)

    def _controller(self, team: int, number: int) -> RemoteController:
        """The factory the match calls at reset, once the agents have joined."""
        seat = next(s for s in self.seats if (s.team, s.number) == (team, number))
        return RemoteController(self, seat)

    def step(self) -> bool:
        """One decision frame with every agent; True once the match is over."""
        done = self.match.step()
        self._kill_scheduled(self.match.time)
        return done

    @property
    def done(self) -> bool:
        return self.match.done

    def snapshot(self):
        return self.match.snapshot()

    @property
    def vision(self) -> bool:
        return self.config.perception == "vision"

    def report(self) -> dict:
        """The match's report; on agents' own vision also each robot's localization error and
        how often its camera showed it the ball (``coordination.sim.beliefs``)."""
        report = self.match.report()
        if self.tally is not None:
            report = {**report, "perception": self.config.perception, **self.tally.report()}
        return report

    def beliefs(self) -> dict:
        """Each agent's last reported belief by robot index, world frame (vision only)."""
        return self.tally.latest() if self.tally is not None else {}

    def set_loss(self, p: float, team: int = 0) -> None:
        self.match.set_loss(p, team)

    def set_breakdown(self, on: bool, team: int = 0) -> None:
        self.match.set_breakdown(on, team)

    def set_deaf(self, player: int, on: bool, team: int = 0) -> None:
        self.match.set_deaf(player, on, team)

    def set_mute(self, player: int, on: bool, team: int = 0) -> None:
        self.match.set_mute(player, on, team)

    @property
    def crashed(self) -> list[tuple[int, int, str]]:
        """(team, player, why and stderr tail) of every agent that died during the match."""
        return [(s.team, s.number, s.crashed) for s in self.seats if s.crashed]

    @property
    def late(self) -> dict[tuple[int, int], int]:
        return {(s.team, s.number): s.late for s in self.seats if s.late}

    # -- start and end ----------------------------------------------------------------------------

    def _start(self) -> None:
        from playbook.export import export_source

        sc = self.scenario
        self._listen = socket.create_server(("127.0.0.1", 0))
        self._relay = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._relay.bind(("127.0.0.1", 0))
        port = self._listen.getsockname()[1]
        folder = Path(self.config.log_dir or self._dir.name)
        for t in self.config.teams:
            team = sc.teams[t]
            path = folder / f"team{TEAM_NUMBERS[t]}.py"
            path.write_text(export_source(team.playbook, f"{sc.name} team {t}"), encoding="utf-8")
            for n in team.players:
                argv = [*PLAYBOOK, "agent", "--team", str(TEAM_NUMBERS[t]), "--player", str(n),
                        "--playbook", str(path), "--world", f"127.0.0.1:{port}",
                        *self.config.agent_args]  # fmt: skip
                if self.config.log_dir is not None:
                    argv += ["--log", str(folder / f"agent-{TEAM_NUMBERS[t]}-{n}.log")]
                if self.vision:
                    argv += ["--perception", "vision", "--camera-hz", str(self.config.camera_hz)]
                child = Child(f"agent {TEAM_NUMBERS[t]}/{n}", argv)
                self.pids.append(child.pid)
                self.seats.append(AgentSeat(self._index[(t, n)], t, n, child))
        self._accept()
        if self.vision:
            self.tally = BeliefTally({s.index: (s.team, s.number) for s in self.seats})
        self._start_gamecontroller()
        for seat in self.seats:
            if seat.crashed is None:
                self._configure(seat)

    def _accept(self) -> None:
        """Take each agent's hello: who it is, its team and GameController ports."""
        deadline = time.monotonic() + self.config.start_s
        waiting = {(s.team_number, s.number): s for s in self.seats}
        self._gc_addrs: list[tuple[str, int]] = []
        while waiting and time.monotonic() < deadline:
            for s in list(waiting.values()):
                if not s.child.alive():
                    s.crashed = f"ended before joining the match:\n{s.child.stderr_tail()}"
                    del waiting[(s.team_number, s.number)]
            ready, _, _ = select.select([self._listen], [], [], 0.2)
            if not ready:
                continue
            conn, _ = self._listen.accept()
            try:
                hello = wire.receive(conn, 10.0)
            except wire.ChannelClosed:
                hello = None  # not an agent of this match
            key = (hello.get("team"), hello.get("player")) if hello else None
            if key not in waiting:
                conn.close()
                continue
            seat = waiting.pop(key)
            seat.conn = conn
            seat.team_addr = ("127.0.0.1", int(hello["team_port"]))
            self._gc_addrs.append(("127.0.0.1", int(hello["gc_port"])))
        for s in waiting.values():
            s.crashed = f"did not join within {self.config.start_s} s:\n{s.child.stderr_tail()}"

    def _start_gamecontroller(self) -> None:
        g = gamecontroller_settings(self.scenario, self.config.teams)
        args = ["--teams", f"{TEAM_NUMBERS[0]},{TEAM_NUMBERS[1]}", "--players", str(g["players"]),
                "--half-seconds", str(g["half_seconds"]),
                "--penalty-seconds", str(g["penalty_seconds"]),
                "--budget", str(g["budget"]), "--team-port", "0", "--team-port", "0", "--return-port", "0",
                "--wait-s", str(self.config.agent_wait_s)]  # fmt: skip
        for host, gc_port in self._gc_addrs:
            args += ["--dest", f"{host}:{gc_port}"]
        self.gc = DrivenGameController(args, self.config.agent_wait_s + 5.0)
        self.pids.append(self.gc.child.pid)
        self._mirrored = 0

    def _configure(self, seat: AgentSeat) -> None:
        team = self.scenario.teams[seat.team]
        net = team.network
        wire.send(seat.conn, {
            "type": "config", "relay": list(self._relay.getsockname()),
            "decision_hz": self.scenario.match.decision_hz,
            "send_rate_hz": net.send_rate_hz if net is not None else 6.0,
            # The brain settings an in-process robot of the team gets (its network's send
            # policy and rate among them), so that both kinds of match decide alike.
            "brain": wire.brain_to_wire(team_brain_config(team)),
            "side": seat.team, "seed": [self._seed, seat.index],
        })  # fmt: skip

    def close(self) -> None:
        """End every process and remove the match's temporary files (idempotent)."""
        self._end_processes()
        self._dir.cleanup()

    def _end_processes(self) -> None:
        """Agents first, by a message, then the GameController; sockets closed."""
        for s in self.seats:
            if s.conn is not None:
                try:
                    wire.send(s.conn, {"type": "end"})
                except wire.ChannelClosed:
                    pass
        for s in self.seats:
            s.child.end()
            if s.conn is not None:
                s.conn.close()
                s.conn = None
            s.child.remove_log()
        if self.gc is not None:
            self.gc.close()
            self.gc = None
        for sock in (getattr(self, "_listen", None), getattr(self, "_relay", None)):
            if sock is not None:
                sock.close()
        self._listen = self._relay = None

    # -- each frame -------------------------------------------------------------------------------

    def frame_begin(self, now: float) -> None:
        """Once per frame, before the first agent decides: take crashed robots off, tell the
        GameController what the referee decided and advance it to ``now``; the agents of
        penalised robots (off the field, so not asked by the match) get their frame too, so
        that they hear the GameController and stand penalised as the rules say."""
        m = self.match
        if self._frame_synced == m.frame:
            return
        self._frame_synced = m.frame
        if self.vision:
            self._look(now)
        for s in self.seats:
            if s.crashed and not s.removed:
                s.removed = True
                m._apply([RemoveRobot(s.index)])
        self._drain_relay(0.0)
        gc = self.gc
        assert gc is not None
        lines, self._penalised = referee_commands(m, now, self._penalised)
        for line in lines:
            gc.ask(line)
        gc.ask(f"time {now:.6f} {self._mirrored}")
        for s in self.seats:
            if s.index in self._penalised and s.conn is not None and not s.crashed:
                self.exchange(s, sideline_percept(s.perceived), now, False)

    def exchange(
        self, seat: AgentSeat, p: Perceived, now: float, may_send: bool = True
    ) -> Output | None:
        """One frame with one agent; None when it is late or has died. ``may_send``: the
        network has a send slot for the robot this frame (as an in-process brain is told)."""
        assert self.gc is not None and seat.conn is not None
        frame = self.match.frame
        try:
            wire.send(seat.conn, {
                "type": "frame", "frame": frame, "t": now, "pose": list(p.pose),
                "ball": list(p.ball), "age": p.ball_age, "frames": p.ball_frames,
                "fallen": p.fallen, "team": seat.team_sent_to, "gc": self.gc.sent,
                "may_send": may_send,
            })  # fmt: skip
            reply = self._reply(seat, frame)
        except wire.ChannelClosed as exc:
            self._crash(seat, f"connection lost ({exc})")
            return None
        if reply is None:
            if not seat.child.alive():
                self._crash(seat, "died")
            else:
                seat.late += 1
            return None
        self._await_packets(seat, int(reply.get("sent", 0)))
        if self.tally is not None and self._truth is not None:
            ws, on_field = self._truth
            self.tally.record(seat.index, reply.get("belief"), ws.poses[seat.index],
                              on_field[seat.index])  # fmt: skip
        seat.states = tuple(reply.get("states", ("", "", "")))[:3]
        return reply_output(p, reply)

    def _look(self, now: float) -> None:
        """Vision only: before any agent decides, every agent is sent what its camera needs
        of the world this frame (the truth, the walk's odometry, whether it lies on the
        ground), so that all of them render and see at once while the frames go round."""
        m = self.match
        w = m.world
        self._truth = (w.state(), list(w.on_field))
        ws, on_field = self._truth
        teams = [s.team for s in m.robots]
        fallen = w.fallen()
        for seat in self.seats:
            if seat.crashed or seat.conn is None:
                continue
            look = truth_for(seat.index, teams, ws.poses, ws.ball, on_field, w.command,
                             m.decision_dt)  # fmt: skip
            try:
                wire.send(seat.conn, {"type": "look", "frame": m.frame, "t": now,
                                      "fallen": bool(fallen[seat.index]), **look})  # fmt: skip
            except wire.ChannelClosed as exc:
                self._crash(seat, f"connection lost ({exc})")

    def _reply(self, seat: AgentSeat, frame: int) -> dict | None:
        deadline = time.monotonic() + self.config.agent_wait_s
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            reply = wire.receive(seat.conn, min(left, 0.5))
            if reply is None:
                if not seat.child.alive():
                    return None
                continue
            if reply.get("frame") == frame:
                return reply
            # an answer to a frame it was late for: dropped

    def _crash(self, seat: AgentSeat, why: str) -> None:
        seat.child.end(grace_s=1.0)
        seat.crashed = (
            f"{why}; exit status {seat.child.proc.returncode}:\n{seat.child.stderr_tail()}"
        )

    def _kill_scheduled(self, now: float) -> None:
        kills = dict(self.config.kill_after_s)
        for s in self.seats:
            at = kills.get((s.team, s.number))
            if at is not None and now >= at and s.child.alive():
                s.child.proc.kill()

    # -- the relay --------------------------------------------------------------------------------

    def relay_send(self, data: bytes, addr: tuple[str, int]) -> None:
        try:
            self._relay.sendto(data, addr)
        except OSError:
            pass

    def _await_packets(self, seat: AgentSeat, total: int) -> None:
        deadline = time.monotonic() + self.config.agent_wait_s
        while seat.sent_by < total:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            self._drain_relay(left)

    def _drain_relay(self, timeout_s: float) -> None:
        ready, _, _ = select.select([self._relay], [], [], timeout_s)
        if not ready:
            return
        by_port = {s.team_addr[1]: s for s in self.seats if s.team_addr is not None}
        assert self.gc is not None
        while True:
            try:
                data, (_, port) = self._relay.recvfrom(2048)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                break
            seat = by_port.get(port)
            if seat is None:
                continue
            seat.sent_by += 1
            seat.outgoing = data
            # The GameController hears the team port as the real one does: every packet.
            self.relay_send(data, ("127.0.0.1", self.gc.team_ports[seat.team_number]))
            self._mirrored += 1
            self._relay.setblocking(False)
        self._relay.setblocking(True)


def sideline_percept(last: Perceived | None) -> Perceived:
    """What the agent of a penalised robot, off the field, is told it perceives: where it
    last believed it was, no ball."""
    pose = last.pose if last is not None else (0.0, 0.0, 0.0)
    return Perceived(pose, (0.0, 0.0), math.inf, 0, False)


def gamecontroller_settings(scenario: Scenario, teams: tuple[int, ...]) -> dict[str, int]:
    """What a match's GameController runs with: players per team, the half's and a
    penalty's seconds, and one message budget for the game, as the GameController has: the
    agent teams' (the tightest when both teams are agents and differ)."""
    budgets = [scenario.teams[t].network.budget for t in teams]
    budget = min((b for b in budgets if b is not None), default=NO_BUDGET)
    m = scenario.match
    return {
        "players": max(len(t.players) for t in scenario.teams),
        "half_seconds": max(1, math.ceil(m.seconds)),
        "penalty_seconds": min(255, math.ceil(m.penalty_seconds)),
        "budget": min(budget, NO_BUDGET),
    }


def referee_commands(
    match: Match, now: float, penalised: dict[int, float]
) -> tuple[list[str], dict[int, float]]:
    """The GameController commands (driven mode's words) that tell it what the simulator's
    referee decided at ``now``: the game state, kick-off, score and time left, and who was
    penalised, had a penalty lengthened, or came back since ``penalised`` (robot index -> end
    of its penalty, s); returns them and who is penalised now. A penalty is sent with its own
    length, so the robots' countdown is the referee's, whatever the match's default length."""
    ref = match.referee
    secs = max(0.0, match.scenario.match.seconds - now)
    kicking = TEAM_NUMBERS[ref.kickoff_team]
    lines = [f"sync {ref.state} {kicking} {ref.score[0]} {ref.score[1]} {secs:.3f}"]
    until = ref.penalized_until.tolist()
    now_penalised = {i: u for i, u in enumerate(until) if u > now}
    for i in sorted(now_penalised.keys() | penalised.keys()):
        spec, team = match.robots[i], TEAM_NUMBERS[match.robots[i].team]
        if i not in now_penalised:
            lines.append(f"unpenalise {spec.number} {team}")
        elif penalised.get(i) != now_penalised[i]:
            left = now_penalised[i] - now
            lines.append(f"penalise {spec.number} {team} manual {left:.3f}")
    return lines, now_penalised


def reply_output(p: Perceived, reply: dict) -> Output:
    """The agent's answer as a controller's Output: its motion request as a walk target
    (team frame), a walk velocity or a kick, with the team decision it made."""
    d = reply["decision"]
    kind, target, velocity = reply["motion"]
    decision = Decision(
        p.pose, d["role"], d["sub_role"], d["formation"], bool(d["chasing"]), kind == "kick",
        bool(d["backup"]), tuple(d["ball"]), float(d["ball_lost_for"]), float(d["chase_time"]),
    )  # fmt: skip
    if kind == "walk_to":
        x, y, h = p.pose
        rx, ry, rh = target
        c, s = math.cos(h), math.sin(h)
        goal = (x + c * rx - s * ry, y + s * rx + c * ry, h + rh)
        return Output(target=goal, decision=replace(decision, target=goal))
    if kind == "walk":
        return Output(velocity=tuple(velocity), decision=decision)
    # stand, sit, stand_up, kick: no walking
    return Output(kick=kind == "kick", decision=decision)
