"""The one interface through which the simulator hosts a robot: whatever decides for it (the
playbook brain, the all-chase opponent, the robot-side agent) is a ``Controller``.

Each decision frame the match hands every robot on the field its ``Inputs``: what it perceives
(its own world model, team frame), the packets its network delivered to it (bytes, exactly as
they arrived), the game controller's state, and whether its network has a send slot for it
now. The controller answers with an ``Output``: a walk target or a walk velocity, whether to
kick, and the packet to send (bytes, or None). The match never looks inside a controller.

The default is the playbook brain (``BrainController`` over ``PlaybookBrain``). A caller of
``Match`` may supply others per robot, as a mapping ``(team, number) -> factory`` with
``factory(team, number) -> Controller``, so the agent's robots plug in without this package
importing ``agent``. The interface is small on purpose; it grows where later work needs more
(the walk's odometry, head angles for a camera pose, rendered frames).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import NamedTuple, Protocol

from coordination.brain import Decision, GameInfo, Perceived, Pose
from coordination.messages import Decoder, TeamMessage, encode

Velocity = tuple[float, float, float]  # (forward m/s, left m/s, turn rad/s), robot frame

# Inputs and Output are named tuples, not dataclasses: one of each is made per robot per
# frame, and a tuple is the cheapest immutable record to make.


class Inputs(NamedTuple):
    """One robot's view of one decision frame. ``heard``: the packets delivered to it since
    the last frame; ``may_send``: a packet returned now goes out (else it is not sent)."""

    perceived: Perceived
    heard: tuple[bytes, ...]
    game: GameInfo
    may_send: bool


class Output(NamedTuple):
    """What the robot does this frame. ``target``: walk target, team frame; or ``velocity``:
    the walk command itself (the body still enforces the walk's limits); neither: stand.
    ``message``: the packet to broadcast. ``decision``: what it decided, when it can say, for
    the metrics and the views (role, chasing, formation, fail-safe)."""

    target: Pose | None = None
    velocity: Velocity | None = None
    kick: bool = False
    message: bytes | None = None
    decision: Decision | None = None


class Controller(Protocol):
    """Decides for one robot, one frame at a time."""

    def step(self, inputs: Inputs) -> Output: ...


ControllerFactory = Callable[[int, int], Controller]  # (team index, player number)
Controllers = Mapping[tuple[int, int], ControllerFactory]


class Brain(Protocol):
    """What ``BrainController`` needs of a brain: ``PlaybookBrain`` and the opponents have it."""

    def hear(self, messages: list[TeamMessage | None], now: float) -> None: ...

    def decide(self, p: Perceived, g: GameInfo) -> Decision: ...

    def message(self, p: Perceived, now: float) -> TeamMessage | None: ...

    def should_send(self, p: Perceived, g: GameInfo) -> bool:
        """Its send policy: whether it has something to send now (``message`` is asked
        only then)."""
        ...

    def sent(self, msg: TeamMessage, now: float) -> None:
        """``msg`` went out at ``now``."""
        ...


class TeamDecoder:
    """Decodes each distinct packet once per frame for all of a team's controllers: a
    broadcast reaches several teammates as the same bytes, and decoding is a pure function of
    them, so every receiver gets what its own decoder would have given it."""

    def __init__(self, team: int) -> None:
        self.team = team
        self.decoder = Decoder()
        self._now = -1.0
        self._seen: dict[bytes, TeamMessage | None] = {}
        # What the team's compiled controllers share (coordination.sim.fast: their banks, the
        # rows of decoded packets), held here so that it lives and dies with the match.
        self.shared: dict[str, object] = {}

    def decode(self, payload: bytes, now: float) -> TeamMessage | None:
        if now != self._now:
            self._now = now
            self._seen.clear()
        seen = self._seen
        if payload in seen:
            return seen[payload]
        msg = seen[payload] = self.decoder.decode(payload, team=self.team)
        return msg


class BrainController:
    """A brain as a ``Controller``: hears the decoded packets, decides, and reports when its
    network may send and its send policy wants to."""

    def __init__(self, brain: Brain, decoder: TeamDecoder | None = None) -> None:
        self.brain = brain
        self._decoder = decoder if decoder is not None else TeamDecoder(getattr(brain, "team", 0))

    def step(self, inputs: Inputs) -> Output:
        brain, now = self.brain, inputs.game.now
        if inputs.heard:
            decode = self._decoder.decode
            brain.hear([decode(b, now) for b in inputs.heard], now)
        p = inputs.perceived
        d = brain.decide(p, inputs.game)
        packet = None
        if inputs.may_send and brain.should_send(p, inputs.game):
            msg = brain.message(p, now)
            if msg is not None:
                packet = encode(msg)
                brain.sent(msg, now)
        return Output(target=d.target, kick=d.kick, message=packet, decision=d)
