"""The brain's model of its teammates: what each last told it, and when, and each as predicted
now (the pure functions of ``coordination.teammates``). A robot never reads another robot's
state; teammates exist for it only as the messages it received."""

from __future__ import annotations

import math
from collections.abc import Iterable

from coordination.chase_time import RobotConfig
from coordination.messages import TeamMessage
from coordination.roles import DEFENDER, Candidate, DefenderCandidate
from coordination.teammates import (
    PredictionParams,
    chase_sigma,
    is_alive,
    predict,
    predicted_chase_time,
    predicted_pose,
)

Point = tuple[float, float]


class Heard:
    """A teammate's last message, when it came, and what this robot reads from it: the
    reported ball in the field frame, and the teammate as a candidate for the CHASER and
    DEFENDER decisions and its position, as the message said them (worked out once when it
    arrives) or as predicted at some moment (``predicted``)."""

    __slots__ = ("msg", "at", "called_at", "ball", "chaser", "defender", "position")

    def __init__(self, msg: TeamMessage, at: float, called_at: float = math.inf) -> None:
        self.msg = msg
        self.at = at
        # When this robot first heard the call it is still making (inf: it does not call).
        self.called_at = called_at if msg.calling else math.inf
        x, y, th = msg.pose_field
        bx, by = msg.ball_relative
        c, s = math.cos(th), math.sin(th)
        self.ball = (x + c * bx - s * by, y + s * bx + c * by)
        self.chaser = Candidate(msg.player_number, msg.chase_time_s, msg.calling,
                                math.hypot(bx, by) if msg.ball_seen else math.inf,
                                claim_age=_claim_age(at, self.called_at))  # fmt: skip
        self.defender = DefenderCandidate(
            msg.player_number, msg.distance_to_own_goal_m, msg.role == DEFENDER
        )
        self.position: Point = (x, y)

    def predicted(
        self, now: float, ball: Point | None, *, opponent_goal: Point, own_goal: Point,
        robot: RobotConfig, params: PredictionParams, lined_up_bonus_s: float,
    ) -> Heard:  # fmt: skip
        """This teammate as predicted at ``now`` against ``ball`` (None: unknown), team
        frame; ``lined_up_bonus_s``: the bonus its chase time includes when it says it is
        lined up."""
        return Predicted(self, now, ball, opponent_goal, own_goal, robot, params,
                         lined_up_bonus_s)  # fmt: skip


class Predicted(Heard):
    """A teammate heard, as predicted at some moment: the parts of
    ``coordination.teammates.predict`` this robot reads (the same functions, so the same
    numbers), each worked out when first read. A goalie, a robot in the fail-safe or one
    holding its kick-off slot never reads the chase time, and a robot keeping its share of
    the slots never reads the position."""

    __slots__ = ("_args", "_age", "_now", "_pose", "_chaser", "_defender")

    def __init__(self, heard: Heard, now: float, ball: Point | None, *args: object) -> None:
        self.msg, self.at, self.ball = heard.msg, heard.at, heard.ball
        self.called_at = heard.called_at
        self._args = (ball, heard.defender.claims_defender, *args)
        self._age = max(0.0, now - heard.at)
        self._now = now
        self._pose = self._chaser = self._defender = None

    @property
    def position(self) -> Point:  # type: ignore[override]
        if self._pose is None:
            self._pose = predicted_pose(self.msg, self._age)
        return self._pose[:2]

    @property
    def defender(self) -> DefenderCandidate:  # type: ignore[override]
        if self._defender is None:
            _, claims, _, own_goal, *_ = self._args
            self._defender = DefenderCandidate(
                self.msg.player_number, math.dist(self.position, own_goal), claims
            )
        return self._defender

    @property
    def chaser(self) -> Candidate:  # type: ignore[override]
        if self._chaser is None:
            ball, _, opponent_goal, _, robot, params, lined_up_bonus_s = self._args
            msg, age = self.msg, self._age
            x, y = self.position
            ct = predicted_chase_time(msg, age, self._pose, ball=ball,
                                      opponent_goal=opponent_goal, robot=robot)  # fmt: skip
            distance = math.hypot(ball[0] - x, ball[1] - y) if ball is not None else math.inf
            bonus = lined_up_bonus_s if msg.lined_up else 0.0
            self._chaser = Candidate(msg.player_number, ct, msg.calling, distance,
                                     chase_sigma(params, age), bonus,
                                     _claim_age(self._now, self.called_at))  # fmt: skip
        return self._chaser


def predicted_by_reference(
    heard: Heard, now: float, ball: Point | None, *, opponent_goal: Point, own_goal: Point,
    robot: RobotConfig, params: PredictionParams, lined_up_bonus_s: float,
) -> Heard:  # fmt: skip
    """``Heard.predicted`` by way of ``coordination.teammates.predict`` itself, everything
    worked out at once: the reference ``Predicted`` is tested against frame by frame
    (tests/coordination/sim/test_reference_equality.py) and timed against
    (benchmarks/sim_realtime.py)."""
    p = predict(heard.msg, heard.at, now, ball=ball, opponent_goal=opponent_goal,
                robot=robot, params=params)  # fmt: skip
    out = Heard.__new__(Heard)
    out.msg, out.at, out.ball = heard.msg, heard.at, heard.ball
    out.called_at = heard.called_at
    x, y = out.position = p.pose[:2]
    distance = math.hypot(ball[0] - x, ball[1] - y) if ball is not None else math.inf
    bonus = lined_up_bonus_s if heard.msg.lined_up else 0.0
    out.chaser = Candidate(heard.msg.player_number, p.chase_time_s, heard.msg.calling,
                           distance, p.chase_sigma_s, bonus,
                           _claim_age(now, heard.called_at))  # fmt: skip
    out.defender = DefenderCandidate(heard.msg.player_number, math.dist(out.position, own_goal),
                                     heard.defender.claims_defender)  # fmt: skip
    return out


def _claim_age(now: float, called_at: float) -> float:
    """How long a call heard first at ``called_at`` has gone on at ``now`` (inf: no call)."""
    return max(0.0, now - called_at) if math.isfinite(called_at) else math.inf


class Teammates:
    """The newest message of every teammate heard by robot ``number``, and when anything was
    last heard (the start counts as heard: no fail-safe before the kick-off)."""

    def __init__(self, number: int) -> None:
        self.number = number
        self.heard: dict[int, Heard] = {}
        self.last_heard = 0.0

    def hear(self, messages: Iterable[TeamMessage | None], now: float) -> None:
        """Take the messages delivered this frame, already decoded (None: a packet the decoder
        refused). Only the newest message of each teammate is kept."""
        for msg in messages:
            if msg is None or msg.player_number == self.number:
                continue
            old = self.heard.get(msg.player_number)
            # Sequence numbers wrap at 2**16: newer is "ahead by less than half the range".
            if old is None or (msg.sequence - old.msg.sequence) % 0x10000 < 0x8000:
                # A call goes on from the message that started it.
                called_at = old.called_at if old is not None and old.msg.calling else now
                self.heard[msg.player_number] = Heard(msg, now, called_at)
            self.last_heard = now

    def recent(self, now: float, active: frozenset[int], timeout_s: float) -> dict[int, Heard]:
        """Teammates that still count (``coordination.teammates.is_alive``), by player
        number: heard within the dead period ``timeout_s`` and listed on the field by the
        game controller (``active``)."""
        return {
            n: h for n, h in sorted(self.heard.items()) if is_alive(n, h.at, now, active, timeout_s)
        }
