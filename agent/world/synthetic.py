"""Percepts made from the ground truth through a seeded noise and miss model: the stand-in for
rendered vision (``--observations model`` of the localization benchmark), producing the same
observation types vision's adapter does.

What it models: a camera of about 61 degrees looking where the head points; posts up to 5 m,
missed more often far away, a lone post identified only half of the time (else both of its
goal's posts are candidates), now and then identified as the wrong post; corners with their
kind and a candidate list that is sometimes the true corner, sometimes a few, sometimes every
corner of the kind (the seed's fallback), and sometimes wrong (the true corner left out); the
visible part of each field line as a noisy segment; the ball and robots with range-dependent
noise; now and then a false post. What it does not model: occlusion by robots, motion blur,
a wrong goal colour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.localization.landmarks import corner_candidates
from agent.localization.models import wrap
from agent.localization.observations import (
    LandmarkFrame,
    LandmarkObservation,
    LineObservation,
    Point,
    Pose,
    View,
)
from agent.vision.camera import NAO_HFOV
from agent.world.percepts import BallObservation, RobotObservation
from playbook.field import FieldGeometry


@dataclass(frozen=True)
class SyntheticVisionConfig:
    """Ranges in m, angles in rad; a sigma "a + b d" grows with the distance d."""

    half_fov: float = NAO_HFOV / 2.0
    post_range: float = 5.0
    post_miss: tuple[float, float] = (0.08, 0.03)
    post_sigma_d: tuple[float, float] = (0.05, 0.06)
    post_sigma_b: float = 0.03
    lone_post_identified: float = 0.5
    post_wrong_side: float = 0.03
    false_post: float = 0.02
    corner_range: tuple[float, float] = (0.4, 3.0)
    corner_miss: float = 0.35
    corner_sigma_d: tuple[float, float] = (0.03, 0.05)
    corner_sigma_b: float = 0.04
    corner_identified: float = 0.3
    corner_some: float = 0.3
    corner_wrong: float = 0.05
    line_range: tuple[float, float] = (0.3, 3.0)
    line_miss: float = 0.25
    line_sigma: tuple[float, float] = (0.02, 0.03)
    line_sigma_normal: float = 0.06
    ball_range: float = 5.0
    ball_miss: tuple[float, float] = (0.05, 0.02)
    ball_sigma_d: tuple[float, float] = (0.02, 0.05)
    ball_sigma_b: float = 0.02
    robot_range: tuple[float, float] = (0.3, 4.0)
    robot_miss: float = 0.2
    robot_sigma_d: tuple[float, float] = (0.05, 0.1)
    robot_sigma_b: float = 0.04
    negative_range: float = 4.0  # where vision reliably reports a post (for the View)


def _grow(ab: tuple[float, float], d: float) -> float:
    return ab[0] + ab[1] * d


def _polar(pose: Pose, head_yaw: float, x: float, y: float) -> tuple[float, float, float]:
    """(distance, bearing from the nose, angle off the view centre) of a field point."""
    dx, dy = x - pose[0], y - pose[1]
    bearing = float(wrap(math.atan2(dy, dx) - pose[2]))
    return math.hypot(dx, dy), bearing, abs(float(wrap(bearing - head_yaw)))


class SyntheticVision:
    """One seeded generator; ``percepts`` is called once per frame."""

    def __init__(
        self,
        field: FieldGeometry,
        rng: np.random.Generator,
        config: SyntheticVisionConfig = SyntheticVisionConfig(),
    ) -> None:
        self.field = field
        self.rng = rng
        self.config = config

    def landmarks(self, pose: Pose, head_yaw: float) -> LandmarkFrame:
        c = self.config
        view = View(head_yaw, c.half_fov, c.negative_range)
        found = self._posts(pose, head_yaw) + self._corners(pose, head_yaw)
        return LandmarkFrame(tuple(found), self._lines(pose, head_yaw), view)

    def _noisy(self, d: float, b: float, sd: float, sb: float) -> tuple[float, float]:
        r = self.rng.standard_normal(2)
        return abs(d + sd * r[0]), float(wrap(b + sb * r[1]))

    def _posts(self, pose: Pose, head_yaw: float) -> list[LandmarkObservation]:
        c, rng, out = self.config, self.rng, []
        for goal in (-1, 1):
            posts = [p for p in self.field.goal_posts if p.side == goal]
            seen = []
            for p in posts:
                d, b, off = _polar(pose, head_yaw, p.x, p.y)
                if off < c.half_fov and d < c.post_range and rng.random() >= _grow(c.post_miss, d):
                    seen.append((p, d, b))
            both = tuple((p.x, p.y) for p in posts)
            lone_known = len(seen) == 2 or rng.random() < c.lone_post_identified
            for p, d, b in seen:
                sd, sb = _grow(c.post_sigma_d, d), c.post_sigma_b
                dn, bn = self._noisy(d, b, sd, sb)
                cand = ((p.x, p.y),) if lone_known else both
                if lone_known and rng.random() < c.post_wrong_side:
                    cand = tuple(q for q in both if q != (p.x, p.y))
                out.append(LandmarkObservation("post", dn, bn, cand, sd, sb, goal))
        if rng.random() < c.false_post:
            goal = int(rng.choice((-1, 1)))
            d = float(rng.uniform(1.0, c.post_range))
            b = head_yaw + float(rng.uniform(-c.half_fov, c.half_fov))
            both = tuple((p.x, p.y) for p in self.field.goal_posts if p.side == goal)
            sd = _grow(c.post_sigma_d, d)
            out.append(LandmarkObservation("post", d, b, both, sd, c.post_sigma_b, goal))
        return out

    def _corners(self, pose: Pose, head_yaw: float) -> list[LandmarkObservation]:
        c, rng, out = self.config, self.rng, []
        lo, hi = c.corner_range
        for corner in self.field.concrete_corners:
            d, b, off = _polar(pose, head_yaw, corner.x, corner.y)
            if not (off < c.half_fov and lo < d < hi) or rng.random() < c.corner_miss:
                continue
            same = [k for k in self.field.concrete_corners if k.kind == corner.kind]
            u = rng.random()
            if u < c.corner_wrong:
                names = [k.name for k in same if k.name != corner.name][: int(rng.integers(1, 4))]
            elif u < c.corner_wrong + c.corner_identified:
                names = [corner.name]
            elif u < c.corner_wrong + c.corner_identified + c.corner_some:
                others = [k.name for k in same if k.name != corner.name]
                pick = rng.choice(len(others), size=min(2, len(others)), replace=False)
                names = [corner.name] + [others[int(i)] for i in pick]
            else:
                names = None
            sd, sb = _grow(c.corner_sigma_d, d), c.corner_sigma_b
            dn, bn = self._noisy(d, b, sd, sb)
            cand = corner_candidates(self.field, corner.kind, names)
            out.append(LandmarkObservation("corner", dn, bn, cand, sd, sb))
        return out

    def _lines(self, pose: Pose, head_yaw: float) -> tuple[LineObservation, ...]:
        c, rng, out = self.config, self.rng, []
        lo, hi = c.line_range
        cos, sin = math.cos(pose[2]), math.sin(pose[2])
        for line in self.field.concrete_lines:
            length = math.hypot(line.x2 - line.x1, line.y2 - line.y1)
            t = np.linspace(0.0, 1.0, max(2, int(length / 0.05) + 1))
            dx = line.x1 + t * (line.x2 - line.x1) - pose[0]
            dy = line.y1 + t * (line.y2 - line.y1) - pose[1]
            rx, ry = cos * dx + sin * dy, -sin * dx + cos * dy
            d = np.hypot(rx, ry)
            off = np.abs(wrap(np.arctan2(ry, rx) - head_yaw))
            ok = np.flatnonzero((off < c.half_fov) & (d > lo) & (d < hi))
            if len(ok) < 6 or rng.random() < c.line_miss:
                continue
            i, j = ok[0], ok[-1]
            ends = []
            for k in (i, j):
                s = _grow(c.line_sigma, float(d[k]))
                e = rng.standard_normal(2) * s
                ends.append((float(rx[k] + e[0]), float(ry[k] + e[1])))
            if math.hypot(ends[1][0] - ends[0][0], ends[1][1] - ends[0][1]) < 0.2:
                continue
            near = float(d[ok].min())
            sigma = _grow(c.line_sigma, near) * 1.5
            out.append(LineObservation.from_segment(ends[0], ends[1], sigma, c.line_sigma_normal))
        return tuple(out)

    def ball(self, pose: Pose, head_yaw: float, ball: Point) -> BallObservation | None:
        c = self.config
        d, b, off = _polar(pose, head_yaw, ball[0], ball[1])
        if off >= c.half_fov or d >= c.ball_range or self.rng.random() < _grow(c.ball_miss, d):
            return None
        sd = _grow(c.ball_sigma_d, d)
        dn, bn = self._noisy(d, b, sd, c.ball_sigma_b)
        return BallObservation(dn, bn, sd, c.ball_sigma_b)

    def robots(
        self, pose: Pose, head_yaw: float, others: list[tuple[float, float, bool]]
    ) -> tuple[RobotObservation, ...]:
        """``others``: (x, y, is an opponent) of every other robot on the field."""
        c, out = self.config, []
        lo, hi = c.robot_range
        for x, y, opponent in others:
            d, b, off = _polar(pose, head_yaw, x, y)
            if off >= c.half_fov or not lo < d < hi or self.rng.random() < c.robot_miss:
                continue
            sd = _grow(c.robot_sigma_d, d)
            dn, bn = self._noisy(d, b, sd, c.robot_sigma_b)
            out.append(RobotObservation(dn, bn, sd, c.robot_sigma_b, opponent))
        return tuple(out)
