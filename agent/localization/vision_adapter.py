"""From vision's frame result (``agent.vision.process``) to localization's observations.

- A post: its goal colour names the goal (``goals``: colour by side, -1 own, +1 opponent); its
  side "left" / "right" names the post unless vision was unsure which it is (below LIKELY),
  when both posts of that goal are the candidates (the two hypotheses).
- A corner: the ConcreteCorners vision kept as candidates, all of its shape when it kept none.
- A line: the segment vision placed on the ground.
- The view: where the camera's optical axis points in the robot's ground frame, and its
  horizontal field of view, for negative information.

The standard deviations are this adapter's model of vision's errors; distances from a post's
foot are better than from its top or width, and everything degrades with distance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from agent.localization.landmarks import corner_candidates, post_candidates
from agent.localization.observations import (
    LandmarkFrame,
    LandmarkObservation,
    LineObservation,
    View,
)
from agent.vision.camera import Camera
from agent.vision.goals import Certainty
from agent.vision.process import FrameResult
from playbook.field import FieldGeometry


@dataclass(frozen=True)
class VisionErrors:
    """Sigmas "a + b d" (d the distance in m) of what vision reports, and the range within
    which it reliably sees a post (for negative information)."""

    post_foot: tuple[float, float] = (0.05, 0.05)
    post_other: tuple[float, float] = (0.10, 0.15)
    post_bearing: float = 0.03
    corner: tuple[float, float] = (0.05, 0.08)
    corner_bearing: float = 0.04
    line: tuple[float, float] = (0.04, 0.05)
    line_normal: float = 0.08
    post_range: float = 4.0


def camera_yaw(camera: Camera) -> float:
    """The optical axis's direction in the robot's ground frame, rad."""
    return math.atan2(float(camera.pose[1, 0]), float(camera.pose[0, 0]))


def landmarks_from_vision(
    result: FrameResult,
    camera: Camera,
    field: FieldGeometry,
    goals: dict[int, str],
    errors: VisionErrors = VisionErrors(),
) -> LandmarkFrame:
    side_of = {colour: side for side, colour in goals.items()}
    out: list[LandmarkObservation] = []
    for p in result.posts:
        goal = side_of.get(p.colour)
        if goal is None:
            continue  # a colour neither goal has (a misconfigured table)
        known = p.side in ("left", "right") and p.id_certainty >= Certainty.LIKELY
        ab = errors.post_foot if p.distance_from == "foot" else errors.post_other
        out.append(
            LandmarkObservation(
                "post",
                p.distance,
                p.bearing,
                post_candidates(field, goal, p.side if known else None),
                ab[0] + ab[1] * p.distance,
                errors.post_bearing,
                goal,
            )
        )
    for c in result.corners:
        cand = corner_candidates(field, c.shape.value, c.candidates)
        d = math.hypot(*c.position)
        a, b = errors.corner
        bearing = math.atan2(c.position[1], c.position[0])
        out.append(
            LandmarkObservation("corner", d, bearing, tuple(cand), a + b * d, errors.corner_bearing)
        )
    lines = []
    for ln in result.lines:
        if ln.ground is None:
            continue
        (ax, ay), (bx, by) = ln.ground
        if math.hypot(bx - ax, by - ay) < 0.2:
            continue
        near = min(math.hypot(ax, ay), math.hypot(bx, by))
        sigma = errors.line[0] + errors.line[1] * near
        lines.append(LineObservation.from_segment((ax, ay), (bx, by), sigma, errors.line_normal))
    view = View(camera_yaw(camera), camera.intrinsics.hfov / 2.0, errors.post_range)
    return LandmarkFrame(tuple(out), tuple(lines), view)
