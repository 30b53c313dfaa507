"""The team ball: one ball estimate fused from the robot's own sighting and its teammates'
reports, weighted by age and uncertainty (issue #10).

Each sighting gets a standard deviation that grows with the observer's distance to the ball
(far balls are seen worse) and with the sighting's age (the ball may have rolled). The most
certain sighting anchors the fusion; sightings further from it than ``gate_m`` plus their
combined uncertainty are left out (a teammate whose ball differs a lot from the best one has
seen something else, as Northern Bites' 2008 code assumed); the rest are averaged with
weights 1/sigma^2. Pure: the same sightings give the same team ball on every robot.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from coordination.checks import check_nonnegative
from playbook.records import quick

Point = tuple[float, float]


@quick
@dataclass(frozen=True)
class Sighting:
    """One robot's ball. position: field frame (m); age_s: seconds since it was seen, now;
    distance_m: from the observer to the ball when seen."""

    player_number: int
    position: Point
    age_s: float
    distance_m: float


@dataclass(frozen=True)
class TeamBallParams:
    """sigma0_m: a close, fresh sighting's uncertainty, m; sigma_per_m: extra per metre of
    distance; roll_mps: extra per second of age (how fast a ball drifts unseen); gate_m: how
    far beyond the combined uncertainty a sighting may lie from the best one; max_age_s:
    older sightings are not used at all."""

    sigma0_m: float = 0.05
    sigma_per_m: float = 0.05
    roll_mps: float = 0.3
    gate_m: float = 0.75
    max_age_s: float = 5.0

    def __post_init__(self) -> None:
        check_nonnegative(self, "sigma0_m", "sigma_per_m", "roll_mps", "gate_m", "max_age_s")
        if self.sigma0_m <= 0.0:
            raise ValueError("sigma0_m must be positive")


@dataclass(frozen=True)
class TeamBall:
    """The fused ball (field frame, m), the age of its freshest sighting (s), its standard
    deviation (m) and the player numbers whose sightings went into it."""

    position: Point
    age_s: float
    sigma_m: float
    contributors: tuple[int, ...]


def sighting_sigma(s: Sighting, params: TeamBallParams = TeamBallParams()) -> float:
    """One sighting's standard deviation, m.

    >>> sighting_sigma(Sighting(2, (0.0, 0.0), age_s=1.0, distance_m=2.0))
    0.45
    """
    return params.sigma0_m + params.sigma_per_m * s.distance_m + params.roll_mps * s.age_s


def fuse(
    sightings: Sequence[Sighting], params: TeamBallParams = TeamBallParams()
) -> TeamBall | None:
    """The team ball from ``sightings``, or None when none is recent enough. Ties for the
    anchor go to the fresher sighting, then to the lower player number.

    >>> b = fuse([Sighting(2, (1.0, 0.0), 0.0, 1.0), Sighting(3, (1.2, 0.0), 0.0, 1.0)])
    >>> round(b.position[0], 3), b.contributors
    (1.1, (2, 3))
    """
    usable = [
        s for s in sightings
        if 0.0 <= s.age_s <= params.max_age_s and all(map(math.isfinite, s.position))
    ]  # fmt: skip
    if not usable:
        return None
    sigma = {id(s): sighting_sigma(s, params) for s in usable}
    anchor = min(usable, key=lambda s: (sigma[id(s)], s.age_s, s.player_number))
    kept = [
        s for s in usable
        if math.dist(s.position, anchor.position)
        <= params.gate_m + 2.0 * math.hypot(sigma[id(s)], sigma[id(anchor)])
    ]  # fmt: skip
    weights = [1.0 / sigma[id(s)] ** 2 for s in kept]
    total = sum(weights)
    x = sum(w * s.position[0] for w, s in zip(weights, kept, strict=True)) / total
    y = sum(w * s.position[1] for w, s in zip(weights, kept, strict=True)) / total
    return TeamBall(
        position=(x, y),
        age_s=min(s.age_s for s in kept),
        sigma_m=1.0 / math.sqrt(total),
        contributors=tuple(sorted(s.player_number for s in kept)),
    )
