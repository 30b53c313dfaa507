"""Agents on their own perception (``--perception vision``), seen from the world: what the
world tells each agent's body of the truth (so that its camera can paint the picture), and
what it makes of the beliefs the agents report back.

- ``truth_for``: the robot's true pose, the ball and the other robots on the field, in the
  robot's team frame (the away team sees the field turned by half a turn), plus the walk's
  odometry of the frame before (the command the world's walk carried out, robot frame).
- ``BeliefTally``: each frame, each agent's reported pose estimate against its true pose (the
  localization error, metres and radians) and whether its image showed the ball; ``report()``
  adds up the match, ``latest()`` holds each robot's last belief in the world frame for the
  live view (pose, covariance, a subsample of its particles).

The simulator never imports the agent: the belief arrives as plain values over the wire.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from coordination.sim.metrics import TEAM_NAMES
from playbook.runtime import wrap_angle


def to_team_frame(team: int, x: float, y: float, h: float | None = None):
    """A world-frame point (and heading) in team ``team``'s frame; the same turn back."""
    if team == 0:
        return (x, y) if h is None else (x, y, h)
    return (-x, -y) if h is None else (-x, -y, wrap_angle(h + math.pi))


def truth_for(index: int, teams: list[int], poses: np.ndarray, ball, on_field, command,
              dt: float) -> dict:  # fmt: skip
    """The ``truth`` and ``odometry`` of robot ``index``'s frame message."""
    team = teams[index]
    x, y, h = (float(v) for v in poses[index])
    robots = [
        [*to_team_frame(team, float(p[0]), float(p[1])), teams[j] == team]
        for j, p in enumerate(poses)
        if j != index and on_field[j]
    ]
    vx, vy, w = command[index]
    return {
        "truth": {
            "pose": list(to_team_frame(team, x, y, h)),
            "ball": list(to_team_frame(team, float(ball[0]), float(ball[1]))),
            "robots": robots,
        },
        "odometry": [vx * dt, vy * dt, w * dt],
    }


@dataclass(frozen=True, eq=False)
class RobotBelief:
    """One robot's belief, world frame: pose, the 2x2 position covariance, particles (n, 3)."""

    pose: tuple[float, float, float]
    covariance_xy: tuple[tuple[float, float], tuple[float, float]]
    particles: np.ndarray
    lost: bool


@dataclass
class _Robot:
    xy: list[float] = field(default_factory=list)
    rad: list[float] = field(default_factory=list)
    lost: int = 0
    frames: int = 0  # camera frames
    seen: int = 0
    visible: int = 0
    seen_visible: int = 0


def _mean(values) -> float | None:
    return float(np.mean(values)) if len(values) else None


class BeliefTally:
    def __init__(self, robots: dict[int, tuple[int, int]]) -> None:
        """``robots``: index -> (team, number) of the agents that report beliefs."""
        self.robots = dict(robots)
        self._tally = {i: _Robot() for i in robots}
        self._latest: dict[int, RobotBelief] = {}

    def record(self, index: int, belief: dict | None, true_pose, on_field: bool) -> None:
        """One frame's belief of robot ``index`` (team frame) against its true pose (world
        frame); nothing counts while the robot is off the field or said nothing."""
        if not belief or not on_field or index not in self._tally:
            return
        team = self.robots[index][0]
        r = self._tally[index]
        est = [float(v) for v in belief["pose"]]
        tx, ty, th = to_team_frame(team, *(float(v) for v in true_pose))
        r.xy.append(math.hypot(est[0] - tx, est[1] - ty))
        r.rad.append(abs(wrap_angle(est[2] - th)))
        r.lost += bool(belief.get("lost"))
        seen, visible = belief.get("ball_seen"), belief.get("ball_visible")
        if seen is not None:
            r.frames += 1
            r.seen += bool(seen)
            r.visible += bool(visible)
            r.seen_visible += bool(seen and visible)
        self._latest[index] = _world_belief(team, est, belief)

    def latest(self) -> dict[int, RobotBelief]:
        """Each robot's last belief, by its index in the match."""
        return dict(self._latest)

    def report(self) -> dict:
        """``localization``: per robot ("home 2") mean and 95th-percentile position error (m),
        mean heading error (rad), the share of frames it flagged itself lost, and the
        frames measured; per team the mean over its robots' frames. ``ball_seen``: per robot
        and team, camera frames, how many showed a ball to vision (``seen``; its share
        ``seen_fraction``), how many truly showed at least 20 ball pixels (``visible``),
        and ``recall``, the share of those in which vision found it."""
        loc, seen = {}, {}
        for team in sorted({t for t, _ in self.robots.values()}):
            mine = [(n, self._tally[i]) for i, (t, n) in sorted(self.robots.items()) if t == team]
            name = TEAM_NAMES[team]
            for n, r in mine:
                loc[f"{name} {n}"] = _localization(r.xy, r.rad, r.lost)
                seen[f"{name} {n}"] = _ball(r.frames, r.seen, r.visible, r.seen_visible)
            xy = [v for _, r in mine for v in r.xy]
            rad = [v for _, r in mine for v in r.rad]
            loc[name] = _localization(xy, rad, sum(r.lost for _, r in mine))
            seen[name] = _ball(*(sum(getattr(r, k) for _, r in mine)
                                 for k in ("frames", "seen", "visible", "seen_visible")))  # fmt: skip
        return {"localization": loc, "ball_seen": seen}


def _localization(xy: list[float], rad: list[float], lost: int) -> dict:
    return {
        "mean_error_m": _mean(xy),
        "p95_error_m": float(np.percentile(xy, 95)) if xy else None,
        "heading_error_mean_rad": _mean(rad),
        "lost_fraction": lost / len(xy) if xy else None,
        "frames": len(xy),
    }


def _ball(frames: int, seen: int, visible: int, seen_visible: int) -> dict:
    return {
        "frames": frames,
        "seen": seen,
        "seen_fraction": seen / frames if frames else None,
        "visible": visible,
        "recall": seen_visible / visible if visible else None,
    }


def _world_belief(team: int, est: list[float], belief: dict) -> RobotBelief:
    cov = [float(v) for v in belief.get("cov", [0.0] * 9)]
    particles = np.frombuffer(belief.get("particles", b""), dtype=np.float32).reshape(-1, 3)
    particles = particles.astype(float)
    if team == 1:  # half a turn: positions negate, the covariance of x, y stays as it is
        particles[:, :2] *= -1.0
        particles[:, 2] += math.pi
    return RobotBelief(
        to_team_frame(team, *est), ((cov[0], cov[1]), (cov[3], cov[4])), particles,
        bool(belief.get("lost")),
    )  # fmt: skip
