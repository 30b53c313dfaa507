"""What localization consumes, as plain data: an odometry delta from the walk and one frame of
landmark observations from vision.

Every observation is in the robot frame (+x forward, +y left; DESIGN.md): a distance in metres
and a bearing in radians, counter-clockwise from the robot's nose, each with the standard
deviation vision claims for it. A landmark observation carries its identity as a list of
candidate field positions: one for an identified post, both posts of the goal for a post whose
side vision could not tell (the two hypotheses), and the seed's candidate ConcreteCorners for a
VisualCorner. The filters never see a colour: the adapter from vision turns a goal colour into
an own / opponent side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

Pose = tuple[float, float, float]  # x m, y m, heading rad; field frame
Point = tuple[float, float]


@dataclass(frozen=True)
class Odometry:
    """How far the walk believes the robot moved since the previous frame, in the robot
    frame at the previous pose: dx, dy metres and dtheta radians."""

    dx: float = 0.0
    dy: float = 0.0
    dtheta: float = 0.0


@dataclass(frozen=True)
class LandmarkObservation:
    """A post or a corner. kind: "post" or "corner" (kept for reports and negative
    information). goal: for a post, the side of its goal (-1 own, +1 opponent), else 0.
    candidates: field positions it may be; more than one is an ambiguous landmark."""

    kind: str
    distance: float
    bearing: float
    candidates: tuple[Point, ...]
    sigma_distance: float
    sigma_bearing: float
    goal: int = 0

    def __post_init__(self) -> None:
        if not self.candidates:
            raise ValueError("a landmark observation needs at least one candidate position")
        if not (self.distance >= 0.0 and self.sigma_distance > 0.0 and self.sigma_bearing > 0.0):
            raise ValueError("distance must be >= 0 and both sigmas > 0")


@dataclass(frozen=True)
class LineObservation:
    """A straight field line seen as a segment, in its normal form: ``distance`` from the
    robot to the infinite line, ``normal`` the robot-frame angle of the perpendicular from the
    robot to the line, ``midpoint`` of the seen segment (robot frame), used to tell which part
    of the field the segment may belong to."""

    distance: float
    normal: float
    midpoint: Point
    sigma_distance: float
    sigma_normal: float

    @classmethod
    def from_segment(
        cls, a: Point, b: Point, sigma_distance: float, sigma_normal: float
    ) -> LineObservation:
        """The observation of the segment from ``a`` to ``b`` (robot frame).

        >>> o = LineObservation.from_segment((1.0, -1.0), (1.0, 1.0), 0.05, 0.05)
        >>> round(o.distance, 6), abs(round(o.normal, 6)), o.midpoint
        (1.0, 0.0, (1.0, 0.0))
        """
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = math.hypot(dx, dy)
        if length <= 0.0:
            raise ValueError("a line segment needs two distinct end points")
        nx, ny = -dy / length, dx / length
        signed = nx * a[0] + ny * a[1]
        if signed < 0.0:
            nx, ny, signed = -nx, -ny, -signed
        mid = ((a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0)
        return cls(signed, math.atan2(ny, nx), mid, sigma_distance, sigma_normal)


@dataclass(frozen=True)
class View:
    """Where the camera looked this frame, for negative information: the centre of the view
    (robot-frame angle: head yaw), half the horizontal field of view, and the range within
    which vision reliably reports a post."""

    yaw: float
    half_fov: float
    max_range: float
    min_range: float = 0.3


@dataclass(frozen=True)
class LandmarkFrame:
    """One camera frame's worth of landmark observations. ``view`` None: the camera did not
    look (no negative information this frame)."""

    landmarks: tuple[LandmarkObservation, ...] = ()
    lines: tuple[LineObservation, ...] = ()
    view: View | None = None

    def posts_seen(self, goal: int) -> int:
        return sum(1 for o in self.landmarks if o.kind == "post" and o.goal == goal)


@dataclass(frozen=True)
class PoseEstimate:
    """A filter's belief: the pose, its 3x3 covariance (x, y, heading; row-major tuples), and
    ``lost`` when the filter no longer trusts itself (the kidnapped robot)."""

    pose: Pose
    covariance: tuple[tuple[float, float, float], ...] = field(
        default=((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    )
    lost: bool = False

    @property
    def sigma_xy(self) -> float:
        """The root of the summed x and y variances, metres."""
        return math.sqrt(max(0.0, self.covariance[0][0] + self.covariance[1][1]))

    def ellipse(self, k: float = 2.0) -> tuple[float, float, float]:
        """The position's k-sigma ellipse for drawing: semi-axes (major, minor) in metres and
        the major axis's angle in the field frame.

        >>> PoseEstimate((0, 0, 0), ((0.04, 0, 0), (0, 0.01, 0), (0, 0, 0))).ellipse()
        (0.4, 0.2, 0.0)
        """
        (a, b), c = (self.covariance[0][0], self.covariance[0][1]), self.covariance[1][1]
        mean, half = (a + c) / 2.0, math.hypot((a - c) / 2.0, b)
        major, minor = math.sqrt(max(0.0, mean + half)), math.sqrt(max(0.0, mean - half))
        angle = 0.5 * math.atan2(2.0 * b, a - c)
        return (round(k * major, 12), round(k * minor, 12), angle)
