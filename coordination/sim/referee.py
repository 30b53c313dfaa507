"""The referee and game controller: SPL game states, kick-off, goals, ball out and its
replacement, penalties that take a robot off the field for a while, and illegal defenders.

The referee looks at the true world and answers with actions (place the ball, place or remove
a robot) that the match carries out, so it can be tested without physics. It keeps one clock,
the match clock: seconds since the match began, whatever the state.

Simplified rules, as implemented:

- INITIAL for ``initial_seconds``, READY for ``ready_seconds`` (robots walk to their kick-off
  positions), SET for ``set_seconds``, then PLAYING until a goal (back to READY, the team that
  conceded kicks off) or the end of the match (FINISHED). Home kicks off first.
- At SET every robot outside its own half, or of the defending team inside the centre circle,
  is carried to its manual placement position (by player number).
- A goal: the whole ball beyond the goal line between the posts. Ball out: the whole ball
  beyond an outer line elsewhere. It is put back 0.4 m inside the line where it left and 1 m
  toward the own goal of the team that touched it last (the team that played it out loses
  ground), never closer than 0.5 m to a goal line.
- Illegal defender: more than ``goal_box_limit`` robots of a team in its own goal box. After
  ``illegal_defender_grace_s`` of it, field players in the box (highest number first) are
  penalised until the box is legal again.
- A penalised robot comes back after its time on the sideline of its own half at the penalty
  mark, on the side away from the ball, facing the field.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from coordination.sim.world import RobotSpec, WorldState
from playbook.field import FieldGeometry
from playbook.runtime import wrap_angle

INITIAL, READY, SET, PLAYING, FINISHED = "INITIAL", "READY", "SET", "PLAYING", "FINISHED"


@dataclass(frozen=True)
class RefereeConfig:
    """Durations in s of the match clock, distances in m."""

    initial_seconds: float = 1.0
    ready_seconds: float = 10.0
    set_seconds: float = 2.0
    penalty_seconds: float = 45.0
    goal_box_limit: int = 1
    illegal_defender_grace_s: float = 1.0
    penalize_illegal_defender: bool = True
    placement_jitter_m: float = 0.05


@dataclass(frozen=True)
class ScheduledPenalty:
    """Robot (row index) ``robot`` is penalised at ``at_s`` for ``seconds``."""

    robot: int
    at_s: float
    seconds: float


@dataclass(frozen=True)
class PlaceBall:
    x: float
    y: float


@dataclass(frozen=True)
class PlaceRobot:
    robot: int
    x: float
    y: float
    heading: float


@dataclass(frozen=True)
class RemoveRobot:
    robot: int


Action = PlaceBall | PlaceRobot | RemoveRobot


@dataclass(frozen=True)
class Event:
    """Something worth logging: kind is one of "state", "goal", "ball_out", "penalty",
    "unpenalty"; team is 0 / 1 or -1; robot a row index or -1."""

    time: float
    kind: str
    detail: str = ""
    team: int = -1
    robot: int = -1


# Manual placement and entry positions as fractions of the half-length (x, from -1 at the own
# goal line to 0 at the halfway line) and half-width (y), team frame, by player number.
_PLACEMENT = {
    1: (-0.95, 0.0),
    2: (-0.55, 0.0),
    3: (-0.4, 0.55),
    4: (-0.4, -0.55),
    5: (-0.7, 0.35),
    6: (-0.7, -0.35),
    7: (-0.25, 0.8),
}


def to_team(team: int, x: float, y: float, heading: float = 0.0) -> tuple[float, float, float]:
    """World frame (home's field frame) -> ``team``'s field frame; the map is its own
    inverse."""
    if team == 0:
        return (x, y, heading)
    h = heading + math.pi
    return (-x, -y, wrap_angle(h))


class Referee:
    def __init__(
        self,
        field: FieldGeometry,
        robots: Sequence[RobotSpec],
        goalie_numbers: tuple[int | None, int | None],
        rng: np.random.Generator,
        match_seconds: float,
        config: RefereeConfig = RefereeConfig(),
        penalties: Sequence[ScheduledPenalty] = (),
        robot_radius_m: float = 0.15,
    ) -> None:
        self.field = field
        self.robots = tuple(robots)
        self.goalie_numbers = goalie_numbers
        self.config = config
        self.match_seconds = match_seconds
        self._rng = rng
        self._radius = robot_radius_m
        self._pending = sorted(penalties, key=lambda p: (p.at_s, p.robot))
        n = len(self.robots)
        self.state = INITIAL
        self.state_since = 0.0
        self.kickoff_team = 0
        self.kickoff_time = 0.0  # when the current PLAYING began
        self.score = [0, 0]
        self.penalized_until = np.full(n, -math.inf)
        self.illegal_defender_seconds = [0.0, 0.0]
        self._illegal_for = [0.0, 0.0]
        self.events: list[Event] = []
        self._teams = np.array([r.team for r in self.robots], dtype=np.int64)
        self._ball_r = field.ball_diameter / 2.0

    # -- what robots hear from the game controller ----------------------------------------------

    def penalized(self, now: float) -> np.ndarray:
        return self.penalized_until > now

    def since_kickoff(self, now: float) -> float:
        """0 before play starts (robots set up for the kick-off), then seconds of PLAYING."""
        return now - self.kickoff_time if self.state == PLAYING else 0.0

    # -- placements -----------------------------------------------------------------------------

    def placement(self, i: int) -> tuple[float, float, float]:
        """Robot ``i``'s manual placement pose, world frame."""
        spec = self.robots[i]
        fx, fy = _PLACEMENT.get(spec.number, (-0.5, 0.0))
        x, y = fx * self.field.half_length, fy * self.field.half_width
        return to_team(spec.team, x, y, 0.0)

    def entry(self, i: int) -> tuple[float, float, float]:
        """Where robot ``i`` waits in INITIAL: on the sideline of its own half, facing in."""
        spec = self.robots[i]
        mates = sorted(r.number for r in self.robots if r.team == spec.team)
        k = mates.index(spec.number)
        x = -self.field.half_length * (k + 1) / (len(mates) + 1)
        return to_team(spec.team, x, -self.field.half_width, math.pi / 2)

    def start(self) -> list[Action]:
        """The match begins: everyone on the sideline, the ball on the centre spot."""
        self.events.append(Event(0.0, "state", INITIAL))
        acts: list[Action] = [PlaceBall(0.0, 0.0)]
        acts += [PlaceRobot(i, *self.entry(i)) for i in range(len(self.robots))]
        return acts

    def _jitter(self) -> tuple[float, float]:
        j = self._rng.normal(0.0, self.config.placement_jitter_m, 2)
        return float(j[0]), float(j[1])

    def _return_pose(self, i: int, ball: np.ndarray) -> tuple[float, float, float]:
        spec = self.robots[i]
        bx, by, _ = to_team(spec.team, float(ball[0]), float(ball[1]))
        side = -1.0 if by >= 0.0 else 1.0
        x = -self.field.half_length + self.field.penalty_mark_distance
        return to_team(spec.team, x, side * self.field.half_width, -side * math.pi / 2)

    # -- the referee's frame --------------------------------------------------------------------

    def update(
        self, now: float, dt: float, world: WorldState, on_field: Sequence[bool],
        last_touch_team: int | None,
    ) -> list[Action]:  # fmt: skip
        """Look at the world at ``now`` (``dt`` since the last look) and act. ``on_field``:
        which robots are on the field."""
        acts: list[Action] = []
        self._penalties(now, world, on_field, acts)
        if self.state != FINISHED and now >= self.match_seconds:
            self._enter(FINISHED, now)
            return acts
        c = self.config
        elapsed = now - self.state_since
        if self.state == INITIAL and elapsed >= c.initial_seconds:
            self._enter(READY, now)
        elif self.state == READY and elapsed >= c.ready_seconds:
            acts += self._manual_placement(world, on_field)
            self._enter(SET, now)
        elif self.state == SET and elapsed >= c.set_seconds:
            self.kickoff_time = now
            self._enter(PLAYING, now)
        elif self.state == PLAYING:
            acts += self._ball_rules(now, world, last_touch_team)
            if self.state == PLAYING:
                acts += self._illegal_defence(now, dt, world, on_field)
        return acts

    def _enter(self, state: str, now: float) -> None:
        self.state = state
        self.state_since = now
        self.events.append(Event(now, "state", state))

    def _penalties(
        self, now: float, world: WorldState, on_field: Sequence[bool], acts: list[Action]
    ) -> None:
        until = self.penalized_until
        for i, on in enumerate(on_field):  # plain loop: most frames nobody is off the field
            if not on and until[i] <= now and math.isfinite(until[i]):
                until[i] = -math.inf
                acts.append(PlaceRobot(i, *self._return_pose(i, world.ball)))
                self.events.append(Event(now, "unpenalty", team=self.robots[i].team, robot=i))
        while self._pending and self._pending[0].at_s <= now:
            p = self._pending.pop(0)
            self.penalize(p.robot, now, p.seconds, acts, "scheduled")

    def penalize(self, i: int, now: float, seconds: float, acts: list[Action], why: str) -> None:
        self.penalized_until[i] = max(self.penalized_until[i], now + seconds)
        acts.append(RemoveRobot(i))
        self.events.append(Event(now, "penalty", why, team=self.robots[i].team, robot=i))

    def _manual_placement(self, world: WorldState, on_field: Sequence[bool]) -> list[Action]:
        acts: list[Action] = []
        circle = self.field.centre_circle_diameter / 2.0
        for i, spec in enumerate(self.robots):
            if not on_field[i]:
                continue
            x, y, _ = to_team(spec.team, *world.poses[i])
            legal = x < 0.0 and (spec.team == self.kickoff_team or math.hypot(x, y) >= circle)
            if not legal:
                acts.append(PlaceRobot(i, *self.placement(i)))
        return acts

    def _ball_rules(
        self, now: float, world: WorldState, last_touch_team: int | None
    ) -> list[Action]:
        f = self.field
        bx, by = float(world.ball[0]), float(world.ball[1])
        r = self._ball_r
        past_end = abs(bx) > f.half_length + r
        if past_end and abs(by) < f.goal_width / 2.0:
            scorer = 0 if bx > 0 else 1
            self.score[scorer] += 1
            self.events.append(Event(now, "goal", team=scorer))
            self.kickoff_team = 1 - scorer
            self._enter(READY, now)
            return [PlaceBall(0.0, 0.0)]
        if past_end or abs(by) > f.half_width + r:
            x = bx
            if last_touch_team is not None:
                x += -1.0 if last_touch_team == 0 else 1.0
            x = min(max(x, -f.half_length + 0.5), f.half_length - 0.5)
            y = min(max(by, -f.half_width + 0.4), f.half_width - 0.4)
            jx, jy = self._jitter()
            self.events.append(
                Event(now, "ball_out", team=-1 if last_touch_team is None else last_touch_team)
            )
            return [PlaceBall(x + jx, y + jy)]
        return []

    def goal_box_counts(self, world: WorldState, on_field: Sequence[bool]) -> list[np.ndarray]:
        """Per team, the row indices of its robots on the field inside its own goal box."""
        on_field = np.asarray(on_field, dtype=bool)
        box = self.field.region("own_goal_box")
        out = []
        for team in (0, 1):
            sign = 1.0 if team == 0 else -1.0
            x = sign * world.poses[:, 0]
            y = sign * world.poses[:, 1]
            inside = (
                (self._teams == team) & on_field
                & (x >= box.x_min) & (x <= box.x_max) & (y >= box.y_min) & (y <= box.y_max)
            )  # fmt: skip
            out.append(np.flatnonzero(inside))
        return out

    def _in_own_box(self, world: WorldState, on_field: Sequence[bool]) -> list[list[int]]:
        """``goal_box_counts`` as lists, in plain floats: numpy costs more than it saves on a
        dozen robots, and this runs every playing frame."""
        box = self.field.region("own_goal_box")
        x_min, y_min, x_max, y_max = box.x_min, box.y_min, box.x_max, box.y_max
        out: list[list[int]] = [[], []]
        poses = world.poses.tolist()
        for i, (spec, (px, py, _)) in enumerate(zip(self.robots, poses, strict=True)):
            if not on_field[i]:
                continue
            sign = 1.0 if spec.team == 0 else -1.0
            x, y = sign * px, sign * py
            if x_min <= x <= x_max and y_min <= y <= y_max:
                out[spec.team].append(i)
        return out

    def _illegal_defence(
        self, now: float, dt: float, world: WorldState, on_field: Sequence[bool]
    ) -> list[Action]:
        acts: list[Action] = []
        c = self.config
        for team, inside in enumerate(self._in_own_box(world, on_field)):
            if len(inside) <= c.goal_box_limit:
                self._illegal_for[team] = 0.0
                continue
            self.illegal_defender_seconds[team] += dt
            self._illegal_for[team] += dt
            if (
                not c.penalize_illegal_defender
                or self._illegal_for[team] < c.illegal_defender_grace_s
            ):
                continue
            goalie = self.goalie_numbers[team]
            field_players = sorted(
                (i for i in inside if self.robots[i].number != goalie),
                key=lambda i: -self.robots[i].number,
            )
            excess = len(inside) - c.goal_box_limit
            for i in field_players[:excess]:
                self.penalize(i, now, c.penalty_seconds, acts, "illegal defender")
            self._illegal_for[team] = 0.0
        return acts
