"""The agent's Brain hosted in the simulator's own process: each chosen robot gets the frames
an agent process of ``playbook simulate --agents processes`` gets (the same percept, the team
packets relayed through the scenario's network model and re-addressed to its team number,
the project's GameController's packets at 2 Hz of simulated time, the network's send slot),
but by function call: no processes, sockets or lockstep.

It tells what the processes change from what the agent's behaviour changes. Against a match
of agent processes it must give the same report (the processes, UDP, the relay and the
GameController process are transparent; ``tests/agent/test_sim_host.py``); against the
in-process match (``coordination``'s brain with the simulator's ball skills and walk
targets) it differs only by the agent's behaviour: the player, tracking and navigator FSAs
and the agent's ball skills.

    host = AgentsInProcess(scenario)       # the home team's robots as in-process agents
    report = host.run()
"""

from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path

from agent.brain import AgentConfig, Brain, FrameInput
from agent.comm.gamecontroller import State, encode
from agent.gamecontroller.core import GameControllerCore, GCConfig
from agent.gamecontroller.server import SEND_PERIOD_S
from agent.platform.sim import decision_report, motion_to_wire
from agent.playbook_module import ExportedPlaybook, load_module
from coordination.brain import Perceived
from coordination.messages import Decoder
from coordination.messages import encode as encode_msg
from coordination.sim.controller import Inputs, Output
from coordination.sim.match import Match, team_brain_config
from coordination.sim.process_match import (
    TEAM_NUMBERS,
    gamecontroller_settings,
    referee_commands,
    reply_output,
    sideline_percept,
)
from coordination.sim.scenario import Scenario
from coordination.sim.wire import brain_from_wire, brain_to_wire
from playbook.export import export_source


class _GameController:
    """The match's GameController as the driven process runs it: each frame the referee's
    commands, then the team packets heard since the last frame counted, the clock advanced
    and a packet made whenever a 0.5 s step of simulated time is due."""

    def __init__(self, scenario: Scenario, teams: tuple[int, ...]) -> None:
        g = gamecontroller_settings(scenario, teams)
        self.core = GameControllerCore(GCConfig(
            teams=TEAM_NUMBERS, players_per_team=g["players"], half_seconds=g["half_seconds"],
            penalty_seconds=g["penalty_seconds"], budget=g["budget"], penalties_expire=False,
        ))  # fmt: skip
        self.packets: list[bytes] = []
        self.heard: list[int] = []  # team numbers of the packets sent since the last frame
        self._penalised: dict[int, float] = {}
        self._next_send = 0.0
        self._frame = -1

    def frame(self, match: Match, now: float) -> bool:
        """Once per frame (True the first time it is called in a frame)."""
        if self._frame == match.frame:
            return False
        self._frame = match.frame
        core = self.core
        lines, self._penalised = referee_commands(match, now, self._penalised)
        for line in lines:
            words = line.split()
            if words[0] == "sync":
                state, kicking, s0, s1, secs = words[1:6]
                core.sync(State[state], int(kicking), (int(s0), int(s1)), float(secs))
            else:
                core.command(line)
        for team_number in self.heard:
            core.count_message(team_number)
        self.heard = []
        core.advance(now)
        while self._next_send <= now + 1e-9:
            self.packets.append(encode(core.data()))
            self._next_send += SEND_PERIOD_S
        return True

    @property
    def penalised(self) -> frozenset[int]:
        """The indices of the robots penalised now."""
        return frozenset(self._penalised)


class _AgentController:
    """One robot's agent Brain as the simulator's ``Controller``."""

    def __init__(self, host: AgentsInProcess, team: int, number: int, module) -> None:
        self.host, self.team, self.number = host, team, number
        self.team_number = TEAM_NUMBERS[team]
        net = host.scenario.teams[team].network
        brain = brain_from_wire(brain_to_wire(team_brain_config(host.scenario.teams[team])))
        self.brain = Brain(self.team_number, number, ExportedPlaybook(module),
                           AgentConfig(brain=brain, send_rate_hz=net.send_rate_hz))  # fmt: skip
        self._in = Decoder()
        self._out = Decoder()
        self._gc_seen = 0
        self._sent = 0
        self.states = ("", "", "")
        self.perceived = None  # its last percept on the field

    @property
    def fsa_state(self) -> str:
        return " / ".join(x for x in self.states if x)

    def step(self, inputs: Inputs) -> Output:
        self.host.frame_begin(inputs.game.now)
        self.perceived = inputs.perceived
        return self.decide(inputs.game.now, inputs.perceived, inputs.heard, inputs.may_send)

    def decide(self, now: float, p: Perceived, heard: tuple[bytes, ...], may_send: bool) -> Output:
        """One agent frame, as an agent process would have it."""
        gc = self.host.gc
        team = []
        for packet in heard:
            msg = self._in.decode(packet, team=self.team)
            if msg is not None:
                team.append(encode_msg(replace(msg, team=self.team_number)))
        percept = (tuple(p.pose), tuple(p.ball), float(p.ball_age), int(p.ball_frames),
                   bool(p.fallen))  # fmt: skip
        new_gc = tuple(gc.packets[self._gc_seen :])
        self._gc_seen = len(gc.packets)
        out = self.brain.step(FrameInput(float(now), percept, tuple(team), new_gc, may_send))
        self.states = out.states
        message = None
        if out.packet is not None:
            self._sent += 1
            gc.heard.append(self.team_number)  # the GameController hears the team port
            msg = self._out.decode(out.packet, team=self.team_number)
            if msg is not None and may_send:
                message = encode_msg(replace(msg, team=self.team))
        reply = {"motion": motion_to_wire(out.motion),
                 **decision_report(out.decision, out.states, self._sent)}  # fmt: skip
        return reply_output(p, reply)._replace(message=message)


class AgentsInProcess:
    """A match in which the robots of ``teams`` (0 home, 1 away) are agent Brains in this
    process; ``run()`` returns the report (the keys of any match's)."""

    def __init__(self, scenario: Scenario, teams: tuple[int, ...] = (0,)) -> None:
        for t in teams:
            if scenario.teams[t].playbook is None:
                raise ValueError(f"team {t} plays the simple policy: no playbook for agents")
        self.scenario = scenario
        self.teams = teams
        # The module each agent process would import, exported as the processes' is.
        self._modules = {}
        with tempfile.TemporaryDirectory(prefix="nbplaybook-host-") as folder:
            for t in teams:
                path = Path(folder) / f"team{TEAM_NUMBERS[t]}.py"
                source = export_source(scenario.teams[t].playbook, f"{scenario.name} team {t}")
                path.write_text(source, encoding="utf-8")
                self._modules[t] = load_module(path)
        factories = {(t, n): self._controller for t in teams for n in scenario.teams[t].players}
        self.match = Match(scenario, controllers=factories)
        self.gc = _GameController(scenario, teams)

    def frame_begin(self, now: float) -> None:
        """As a match of agent processes does: the GameController first, then the agents of
        penalised robots (off the field) get their frame."""
        if not self.gc.frame(self.match, now):
            return
        m = self.match
        for i in sorted(self.gc.penalised):
            c = m.controllers[i]
            if isinstance(c, _AgentController):
                c.decide(now, sideline_percept(c.perceived), (), False)

    def _controller(self, team: int, number: int) -> _AgentController:
        return _AgentController(self, team, number, self._modules[team])

    def reset(self, seed: int | None = None):
        self.gc = _GameController(self.scenario, self.teams)
        return self.match.reset(seed)

    def run(self) -> dict:
        """Play the whole match afresh; returns the report."""
        self.reset()
        while not self.match.step():
            pass
        return self.match.report()
