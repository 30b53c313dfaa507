"""The Brain: one robot's behaviour, run once per frame in the seed's order.

1. perception (the body's percept: the simulator's perception model until vision lands);
2. world model (own pose, own ball, in the team frame);
3. team messages in (decoded; malformed ones counted and dropped);
4. GameController (state, penalties, kick-off, budget);
5. team decisions (``coordination``'s ``PlaybookBrain``, the one the simulator runs, playing
   the exported playbook module);
6. the player FSA; 7. the head-tracking FSA; 8. the navigator FSA;
9. motion (the request for the body);
10. the outgoing message (when the send policy says so).

``step`` is a function of its ``FrameInput`` and the Brain's past: the agent's runner
gathers the input (body, sockets), hands the output to the body and the team socket, and
may log both, so that a log replays offline (``agent.log``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from agent.behavior.geometry import to_robot
from agent.behavior.navigator import Navigator
from agent.behavior.player import Player
from agent.behavior.skills import AGENT_SKILLS
from agent.behavior.tracking import Tracking
from agent.comm import send_policy
from agent.game import GameTracker, GameView
from agent.platform.base import HeadRequest, MotionKind, MotionRequest
from agent.playbook_module import ExportedPlaybook
from coordination.brain import BrainConfig, Decision, Perceived, PlaybookBrain
from coordination.messages import Decoder, encode

STEPS = (
    "perception", "world model", "team messages in", "GameController", "team decisions",
    "player FSA", "tracking FSA", "navigator FSA", "motion", "outgoing message",
)  # fmt: skip

Percept = tuple[tuple[float, float, float], tuple[float, float], float, int, bool]


@dataclass(frozen=True)
class AgentConfig:
    brain: BrainConfig = field(default_factory=BrainConfig)
    navigator: str = "omni"  # or "spin-walk-spin"
    send_rate_hz: float = 6.0


@dataclass(frozen=True)
class FrameInput:
    """Everything a frame depends on. ``percept``: (pose, ball, ball_age, ball_frames,
    fallen), team frame, or None when the body perceives nothing for the agent."""

    time_s: float
    percept: Percept | None
    team_packets: tuple[bytes, ...] = ()
    gc_packets: tuple[bytes, ...] = ()
    # The body's network gate, where it has one (a simulated world's send slot); None: the
    # agent keeps to its own send rate.
    may_send: bool | None = None


@dataclass(frozen=True)
class FrameOutput:
    motion: MotionRequest
    head: HeadRequest
    decision: Decision
    packet: bytes | None
    states: tuple[str, str, str]  # player, tracking, navigator


class Brain:
    def __init__(
        self, team_number: int, player: int, playbook: ExportedPlaybook,
        config: AgentConfig = AgentConfig(),
    ) -> None:  # fmt: skip
        self.team_number = team_number
        self.number = player
        self.playbook = playbook
        self.field = playbook.field
        self.config = config.brain
        self.agent_config = config
        self.now = 0.0
        clock = self._clock
        self.team = PlaybookBrain(team_number, player, playbook, config.brain, skills=AGENT_SKILLS)
        self.decoder: Decoder = self.team.decoder
        self.gc = GameTracker(team_number, player)
        self.nav = Navigator(clock, self.field, config.navigator)
        self.head = Tracking(clock)
        self.player = Player(clock, self, self.nav, self.head)
        self.perceived = Perceived((0.0, 0.0, 0.0), (0.0, 0.0), math.inf, 0, False)
        self.game: GameView = self.gc.update((), 0.0)
        self.decision: Decision = self.team.decide(self.perceived, self.game.info)
        self._last_sent = -math.inf
        self._input: FrameInput | None = None
        self._motion = MotionRequest(MotionKind.SIT)
        self._packet: bytes | None = None
        self.on_step = None  # a callable(name) the tests hang in

    def _clock(self) -> float:
        return self.now

    def avoids_own_box(self, sub_role: str) -> bool:
        entry = self.playbook.module._SUB_ROLES.get(sub_role)
        return bool(entry and entry[3])

    # -- one frame ------------------------------------------------------------------------------

    def step(self, inp: FrameInput) -> FrameOutput:
        self._input = inp
        self.now = inp.time_s
        for name, run in zip(STEPS, self._steps(), strict=True):
            if self.on_step is not None:
                self.on_step(name)
            run()
        return FrameOutput(
            self._motion, self.head.request, self.decision, self._packet,
            (self.player.lastState, self.head.lastState, self.nav.lastState),
        )  # fmt: skip

    def _steps(self):
        return (
            self._perception, self._world_model, self._team_in, self._gamecontroller,
            self._decide, self.player.run, self.head.run, self.nav.run, self._motion_out,
            self._message_out,
        )  # fmt: skip

    def _perception(self) -> None:
        assert self._input is not None
        self._percept = self._input.percept

    def _world_model(self) -> None:
        """Until localisation lands the body's percept is the world model; with none, the
        robot keeps its last belief and its ball ages."""
        p = self._percept
        if p is None:
            old = self.perceived
            self.perceived = Perceived(old.pose, old.ball, math.inf, 0, old.fallen)
        else:
            pose, ball, age, frames, fallen = p
            self.perceived = Perceived(tuple(pose), tuple(ball), age, frames, fallen)
        seen = math.isfinite(self.perceived.ball_age)
        rel = to_robot(self.perceived.pose, *self.perceived.ball) if seen else None
        self.head.see(rel, self.perceived.ball_age)
        self.nav.pose = self.perceived.pose

    def _team_in(self) -> None:
        assert self._input is not None
        self.team.hear_packets(self._input.team_packets, self.now)

    def _gamecontroller(self) -> None:
        assert self._input is not None
        self.game = self.gc.update(self._input.gc_packets, self.now)

    def _decide(self) -> None:
        self.decision = self.team.decide(self.perceived, self.game.info)

    def _motion_out(self) -> None:
        self._motion = (
            MotionRequest(MotionKind.STAND_UP) if self.perceived.fallen else self.nav.request
        )

    def _message_out(self) -> None:
        g = self.game
        self._packet = None
        gate = self._input.may_send if self._input is not None else None
        if gate is None:
            gate = send_policy.may_send(
                self.now, self._last_sent, state=g.state, rate_hz=self.agent_config.send_rate_hz
            )
        if g.penalised or not gate:
            return
        if self.team.should_send(self.perceived, g.info):
            msg = self.team.message(self.perceived, self.now)
            self._packet = encode(msg)
            self._last_sent = self.now
            self.team.sent(msg, self.now)
