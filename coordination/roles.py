"""Who is CHASER, DEFENDER or ATTACKER in the Normal formation (seed section 4.2.5).

Every field player runs the same decision on its own view, with no negotiation. The CHASER
rule, quoted from the seed: robot A chases if

1. chasetime(A) - min(chasetime(A, B)) < epsilon and no higher robot is calling off A, or
2. chasetime(A) - min(chasetime(A, B)) < delta and it was already chasing and no higher robot
   is calling off A, or
3. chasetime(A) < chasetime(B) - lambda where the Robot B is the higher ranked robot calling
   off A.

A robot "calls the ball" while it chases, and a higher player number calls off a lower one.
The DEFENDER is chosen among the remaining field players by "the same" rule with distance to
own goal as the metric, and the rest become ATTACKER. One generic function, ``tiered_claim``,
implements the rule for any metric where lower is better.

Readings of the seed that the text leaves open:

- ``min`` runs over A itself and the active teammates it heard from; teammates not heard from
  count for nothing, which is what lets every robot chase once messages stop.
- With several higher-numbered robots calling A off, rule 3 needs A to beat *every* one of them
  by lambda: one caller A cannot beat is enough to hold it back.
- Rule 3 does not ask A to be near the minimum; taken literally it lets A override a wrong
  higher caller on local information alone. Rules 1 and 2 of the other robots then sort it out.
- The inequalities are strict, so epsilon = 0 means rule 1 never fires.
- With perfect shared information and nobody claiming at first, the rule settles on one
  claimer (the highest-numbered robot within epsilon of the best) after two rounds, provided
  lambda >= epsilon; otherwise two robots less than epsilon but more than lambda apart both keep
  it. From an arbitrary start it settles on one claimer only when lambda >= delta: otherwise a
  higher-numbered robot within delta of the best keeps claiming by rule 2 while the best robot,
  beating it by more than lambda, claims by rule 3, and both stay CHASER for as long as the
  numbers hold still. The default thresholds therefore take lambda = delta.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Protocol

from coordination.checks import check_nonnegative
from playbook.records import quick

CHASER = "CHASER"
DEFENDER = "DEFENDER"
ATTACKER = "ATTACKER"


@dataclass(frozen=True)
class Thresholds:
    """The seed's tie-breaking thresholds, in the unit of the metric they apply to (seconds for
    chase time, metres for distance to own goal). epsilon: how close to the best a robot must
    be to start claiming; delta (> epsilon): how far it may fall behind before letting go;
    lambda_: by how much it must beat a higher-numbered claimer to ignore that claim."""

    epsilon: float
    delta: float
    lambda_: float

    def __post_init__(self) -> None:
        check_nonnegative(self, "epsilon", "delta", "lambda_")
        if not self.epsilon < self.delta:
            raise ValueError(
                f"the seed needs epsilon < delta, got epsilon={self.epsilon}, delta={self.delta}"
            )


# Starting points, to be tuned (the seed gives no numbers). Chase times in seconds: half a
# second is about 15 cm of walking at 0.3 m/s, well above the frame-to-frame noise. lambda_ is
# not below delta so that two chasers cannot coexist on steady data (see the module docstring).
DEFAULT_CHASER_THRESHOLDS = Thresholds(epsilon=0.5, delta=1.0, lambda_=1.0)
# Distances to own goal in metres, same reasoning.
DEFAULT_DEFENDER_THRESHOLDS = Thresholds(epsilon=0.3, delta=0.6, lambda_=0.6)


@dataclass(frozen=True)
class Claim:
    """One robot's standing in a tiered decision: its metric value (lower is better, may be
    ``math.inf`` for "cannot") and whether it currently claims the role."""

    player_number: int
    value: float
    claiming: bool

    def __post_init__(self) -> None:
        if not self.value >= 0.0:  # also rejects NaN
            raise ValueError(f"metric value must be >= 0, got {self.value}")


def tiered_claim(
    me: Claim, others: Iterable[Claim], *, holding: bool, thresholds: Thresholds
) -> bool:
    """The seed's three-rule decision for any metric: should ``me`` claim the role?

    ``others`` are the teammates heard from that compete for the role; ``holding`` says whether
    ``me`` claimed it last time. ``me.claiming`` is not read: only higher numbers call off.
    """
    return _claim(
        me.player_number, me.value,
        [(o.player_number, o.value, o.claiming) for o in others], holding, thresholds,
    )  # fmt: skip


def _claim(
    number: int, value: float, others: list[tuple[int, float, bool]], holding: bool,
    thresholds: Thresholds,
) -> bool:  # fmt: skip
    """``tiered_claim`` on plain values: (player number, value, claiming) per teammate. The
    checks are ``Claim``'s and ``tiered_claim``'s, in the same order; the arithmetic is the
    same, so the answer is too (this runs for every robot in every simulated frame)."""
    if not value >= 0.0:  # also rejects NaN
        raise ValueError(f"metric value must be >= 0, got {value}")
    best = value
    for _, v, _ in others:
        if not v >= 0.0:
            raise ValueError(f"metric value must be >= 0, got {v}")
        if v < best:
            best = v
    if others:
        numbers = [number, *(o[0] for o in others)]
        if len(set(numbers)) != len(numbers):
            raise ValueError(f"player numbers must be unique, got {numbers}")
    if value == math.inf:
        return False  # inf - inf would be NaN; a robot that cannot reach never claims
    gap = value - best
    callers = False
    beats_all = True
    lambda_ = thresholds.lambda_
    for n, v, claiming in others:
        if claiming and n > number:
            callers = True
            if not value < v - lambda_:
                beats_all = False
    if not callers:
        return gap < thresholds.epsilon or (holding and gap < thresholds.delta)
    return beats_all


def incumbent_claim(
    number: int, value: float, others: Sequence[tuple[int, float, bool]], *, holding: bool,
    thresholds: Thresholds,
) -> bool:  # fmt: skip
    """The seed's three rules with one change (issue #10, the 'forecast' decider): a robot
    not holding the role treats *every* claimer as calling it off, not only the
    higher-numbered ones, so it takes a held role over only by beating each claimer by
    lambda. Between two robots that both hold it, the seed's call-off by player number still
    decides. ``others``: (player number, value, claiming) per teammate heard.

    >>> incumbent_claim(3, 2.0, [(2, 2.4, True)], holding=False,
    ...                 thresholds=DEFAULT_CHASER_THRESHOLDS)  # the seed's rule 1 would claim
    False
    """
    if not value >= 0.0 or not all(v >= 0.0 for _, v, _ in others):
        raise ValueError("metric values must be >= 0")
    if value == math.inf:
        return False
    callers = [v for n, v, claiming in others if claiming and (n > number or not holding)]
    if callers:
        return all(value < v - thresholds.lambda_ for v in callers)
    gap = value - min([value, *(v for _, v, _ in others)])
    return gap < thresholds.epsilon or (holding and gap < thresholds.delta)


class ChaseCandidate(Protocol):
    """What ``decide_chaser`` reads from a robot."""

    @property
    def player_number(self) -> int: ...
    @property
    def chase_time(self) -> float: ...
    @property
    def calling(self) -> bool: ...


@quick
@dataclass(frozen=True)
class Candidate:
    """One field player as seen for the CHASER decision. chase_time in s; calling: it calls
    the ball (it is chasing). ball_distance (m) is only read by the 'nearest' baseline
    decider; ``math.inf`` means unknown. Read only by the 'forecast' decider: chase_sigma
    (s), the uncertainty of a predicted chase time, and lined_up_bonus (s), the lined-up
    bonus already taken off chase_time (0 when it is not lined up). Read only by the
    'keeper' decider: claim_age (s), how long the deciding robot has heard it call the ball
    (``math.inf``: longer than anyone remembers, or not known)."""

    player_number: int
    chase_time: float
    calling: bool
    ball_distance: float = math.inf
    chase_sigma: float = 0.0
    lined_up_bonus: float = 0.0
    claim_age: float = math.inf


def decide_chaser(
    me: ChaseCandidate,
    mates: Sequence[ChaseCandidate],
    *,
    was_chasing: bool,
    thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS,
) -> bool:
    """The seed's CHASER rule. ``mates`` are the active field players heard from (never the
    goalie: it takes no part in field role switching).

    >>> decide_chaser(Candidate(2, 3.0, False), [Candidate(3, 3.2, True)], was_chasing=False)
    False
    """
    return _claim(
        me.player_number, me.chase_time,
        [(m.player_number, m.chase_time, m.calling) for m in mates], was_chasing, thresholds,
    )  # fmt: skip


@quick
@dataclass(frozen=True)
class DefenderCandidate:
    """One non-chasing field player as seen for the DEFENDER decision."""

    player_number: int
    distance_to_own_goal: float  # m
    claims_defender: bool


def decide_defender(
    me: DefenderCandidate,
    mates: Sequence[DefenderCandidate],
    *,
    was_defending: bool,
    thresholds: Thresholds = DEFAULT_DEFENDER_THRESHOLDS,
) -> bool:
    """The CHASER rule with distance to own goal as the metric and "claims DEFENDER" as the
    call. ``mates`` must already exclude the chasers (see ``field_role``)."""
    return _claim(
        me.player_number, me.distance_to_own_goal,
        [(m.player_number, m.distance_to_own_goal, m.claims_defender) for m in mates],
        was_defending, thresholds,
    )  # fmt: skip


@dataclass(frozen=True)
class FieldPlayerView:
    """Everything one field player's role decision needs about a robot, own or heard.

    calling: it calls the ball, i.e. its last message said it chases. claims_defender: its
    last message gave role DEFENDER."""

    player_number: int
    chase_time: float  # s
    calling: bool
    distance_to_own_goal: float  # m
    claims_defender: bool


def field_role(
    me: FieldPlayerView,
    mates: Sequence[FieldPlayerView],
    *,
    previous_role: str,
    goalie_number: int = 1,
    chaser_thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS,
    defender_thresholds: Thresholds = DEFAULT_DEFENDER_THRESHOLDS,
) -> str:
    """CHASER, DEFENDER or ATTACKER for ``me`` in the Normal formation.

    A teammate counts as chasing when its last message had the calling flag set: a robot calls
    the ball exactly while it chases, and the calling flag is what the call-off rule already
    trusts, so the DEFENDER pool is the heard teammates that were not calling. The goalie
    (``goalie_number``) is dropped from ``mates`` and may not ask.
    """
    if me.player_number == goalie_number:
        raise ValueError("the goalie takes no part in field role switching")
    field_mates = [m for m in mates if m.player_number != goalie_number]
    chasing = decide_chaser(
        Candidate(me.player_number, me.chase_time, me.calling),
        [Candidate(m.player_number, m.chase_time, m.calling) for m in field_mates],
        was_chasing=previous_role == CHASER,
        thresholds=chaser_thresholds,
    )
    if chasing:
        return CHASER
    defending = decide_defender(
        DefenderCandidate(me.player_number, me.distance_to_own_goal, me.claims_defender),
        [
            DefenderCandidate(m.player_number, m.distance_to_own_goal, m.claims_defender)
            for m in field_mates
            if not m.calling
        ],
        was_defending=previous_role == DEFENDER,
        thresholds=defender_thresholds,
    )
    return DEFENDER if defending else ATTACKER


def distance_to_own_goal(position: tuple[float, float], own_goal: tuple[float, float]) -> float:
    """The DEFENDER metric: straight-line distance (m) from a robot to the centre of its own
    goal, field frame."""
    return math.dist(position, own_goal)
