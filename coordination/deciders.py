"""CHASER deciders behind one interface, so the seed's rule can be measured against baselines.

Every decider has the call shape of ``roles.decide_chaser``:
``decider(me, mates, *, was_chasing, thresholds) -> bool``. Baselines ignore what they do not
need (the thresholds, and for 'nearest' the previous decision too).

- ``seed``: the seed's epsilon / delta / lambda rule with call-off by player number.
- ``nearest``: the robot nearest the ball chases; no hysteresis. Reads ``ball_distance`` (m).
- ``stay_bonus``: B-Human style; every robot currently chasing (``was_chasing`` for me,
  ``calling`` for a mate) has its chase time lowered by a bonus (1 s), then the least time
  chases.
- ``forecast`` (issue #10, docs/forecast-decider.md): the seed's thresholds on predicted
  chase times (the brain predicts teammates between messages), with the claim carried in
  the messages respected: a robot not chasing treats every chaser as calling it off
  (``roles.incumbent_claim``), so it takes the ball over only by beating the chaser by
  lambda, the chaser's time counted one uncertainty (``chase_sigma``) lower so that an old
  claim is overridden only for sure; and the decision changes only when it would change
  with every lined-up bonus taken back too, so the bonus alone never flips it. Two changes
  pass unguarded, so the guard never adds a chaser nor leaves the ball to nobody: letting go
  when a higher-numbered robot calls it off, and claiming a ball nobody else calls.
- ``keeper`` (issue #10, docs/keeper-decider.md): the claim is kept. A chaser never lets go
  on its own; it lets go only to a teammate that claims too and beats it pairwise (below).
  A robot not chasing claims only within epsilon of the best of the robots not calling (the
  seed's rule 1), and a called ball only when it also beats every caller by
  ``handover_margin_s`` plus ``sigma_weight`` uncertainties of that caller's predicted time:
  its claim then goes out at once, and the old chaser, hearing it, lets go. Two callers: B beats A when B is faster by more than
  lambda, or within lambda and higher-numbered (the seed's call-off). It compares chase
  times with the lined-up bonus taken back, so the bonus never flips a claim.

Ties in the baselines go to the higher player number, as the seed's call-off does.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from types import MappingProxyType
from typing import Protocol

from coordination.roles import (
    DEFAULT_CHASER_THRESHOLDS,
    Candidate,
    Thresholds,
    decide_chaser,
    incumbent_claim,
)


class ChaserDecider(Protocol):
    def __call__(
        self,
        me: Candidate,
        mates: Sequence[Candidate],
        *,
        was_chasing: bool,
        thresholds: Thresholds = ...,
    ) -> bool: ...


def _least(me: tuple[int, float], others: Iterable[tuple[int, float]]) -> bool:
    """True when ``me`` (player number, value) has the least value, ties going to the higher
    player number. An infinite value never wins: nobody knows where the ball is."""
    number, value = me
    if not value < math.inf:
        return False
    return all((value, -number) < (v, -n) for n, v in others)


def nearest_chases(
    me: Candidate,
    mates: Sequence[Candidate],
    *,
    was_chasing: bool,
    thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS,
) -> bool:
    """The robot nearest the ball chases, decided afresh every frame."""
    del was_chasing, thresholds  # the point of this baseline is to have no memory
    return _least(
        (me.player_number, me.ball_distance), ((m.player_number, m.ball_distance) for m in mates)
    )


def make_stay_bonus(bonus_s: float = 1.0) -> ChaserDecider:
    """A B-Human style decider: the current chaser's time counts ``bonus_s`` seconds less."""
    if not (0.0 <= bonus_s < math.inf):
        raise ValueError(f"bonus_s must be finite and >= 0, got {bonus_s}")

    def stay_bonus(
        me: Candidate,
        mates: Sequence[Candidate],
        *,
        was_chasing: bool,
        thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS,
    ) -> bool:
        del thresholds  # the bonus is this decider's only hysteresis

        def bonused(chase_time: float, chasing: bool) -> float:
            return chase_time - bonus_s if chasing else chase_time

        return _least(
            (me.player_number, bonused(me.chase_time, was_chasing)),
            ((m.player_number, bonused(m.chase_time, m.calling)) for m in mates),
        )

    return stay_bonus


def make_forecast(sigma_weight: float = 1.0) -> ChaserDecider:
    """The 'forecast' decider (docs/forecast-decider.md); a claimer's time counts
    ``sigma_weight`` uncertainties lower when deciding whether to override it."""
    if not (0.0 <= sigma_weight < math.inf):
        raise ValueError(f"sigma_weight must be finite and >= 0, got {sigma_weight}")

    def rule(me: Candidate, mates: Sequence[Candidate], was: bool, th: Thresholds,
             bonus: bool) -> bool:  # fmt: skip
        def value(c: Candidate) -> float:
            return c.chase_time if bonus else c.chase_time + c.lined_up_bonus

        others = [
            (m.player_number,
             max(0.0, value(m) - sigma_weight * m.chase_sigma) if m.calling else value(m),
             m.calling)
            for m in mates
        ]  # fmt: skip
        return incumbent_claim(me.player_number, value(me), others, holding=was, thresholds=th)

    def forecast(
        me: Candidate,
        mates: Sequence[Candidate],
        *,
        was_chasing: bool,
        thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS,
    ) -> bool:
        now = rule(me, mates, was_chasing, thresholds, bonus=True)
        if now == was_chasing:
            return now
        callers = [m for m in mates if m.calling]
        if not now and any(m.player_number > me.player_number for m in callers):
            return False  # called off: always obeyed, that is how two chasers become one
        if now and not callers:
            return True  # a claim nobody else makes is never held back
        # Otherwise a change must also be the answer with every lined-up bonus taken back.
        if rule(me, mates, was_chasing, thresholds, bonus=False) == now:
            return now
        return was_chasing

    return forecast


def _beats(b: tuple[int, float], a: tuple[int, float], lambda_: float,
           newer: bool | None = None) -> bool:  # fmt: skip
    """Between two callers (player number, chase time): does ``b`` take the ball from ``a``?
    Faster by more than ``lambda_``; or within it, the newer claim (``newer``: True when
    ``b``'s is, None when neither is clearly newer) or else the higher number. Antisymmetric
    when both are seen alike, so two callers agree on which of them keeps it."""
    (nb, tb), (na, ta) = b, a
    if tb < ta - lambda_:
        return True
    if abs(ta - tb) > lambda_:
        return False
    return newer if newer is not None else nb > na


# The keeper's defaults (coordination/params.py has the tunable copies).
HANDOVER_MARGIN_S = 8.0
HANDOVER_RATIO = 0.15
CLAIM_HOLD_S = 10.0
CLAIM_ORDER_S = 2.0
KEEPER_SIGMA_WEIGHT = 1.0


def _newer(b: float, a: float, order_s: float) -> bool | None:
    """Is a claim ``b`` s old newer than one ``a`` s old? None when they are less than
    ``order_s`` apart (an unknown age, ``math.inf``, is older than any known one)."""
    if a == b:
        return None
    if math.isinf(a) or math.isinf(b) or abs(a - b) > order_s:
        return b < a
    return None


def make_keeper(
    handover_margin_s: float = HANDOVER_MARGIN_S,
    sigma_weight: float = KEEPER_SIGMA_WEIGHT,
    handover_ratio: float = HANDOVER_RATIO,
    claim_hold_s: float = CLAIM_HOLD_S,
    claim_order_s: float = CLAIM_ORDER_S,
) -> ChaserDecider:
    """The 'keeper' decider (docs/keeper-decider.md): a claim is kept until a teammate beats
    it by ``handover_margin_s`` (s) plus ``sigma_weight`` of the claimer's uncertainties,
    needing at most ``handover_ratio`` of the claimer's time, and never in the first
    ``claim_hold_s`` (s) of a claim. Two callers within lambda of each other: the newer
    claim keeps it when they differ in age by more than ``claim_order_s`` (s) (it was made
    by beating the older), else the higher number."""
    for name, v in (("handover_margin_s", handover_margin_s), ("sigma_weight", sigma_weight),
                    ("claim_hold_s", claim_hold_s)):  # fmt: skip
        if not (0.0 <= v < math.inf):
            raise ValueError(f"{name} must be finite and >= 0, got {v}")
    if not claim_order_s >= 0.0:
        raise ValueError(f"claim_order_s must be >= 0, got {claim_order_s}")
    if not 0.0 < handover_ratio <= 1.0:
        raise ValueError(f"handover_ratio must be > 0 and <= 1, got {handover_ratio}")

    def keeper(
        me: Candidate,
        mates: Sequence[Candidate],
        *,
        was_chasing: bool,
        thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS,
    ) -> bool:
        if not me.chase_time < math.inf:
            return False  # it cannot reach the ball, or nobody knows where it is
        mine = (me.player_number, me.chase_time + me.lined_up_bonus)
        callers = [(m.player_number, m.chase_time + m.lined_up_bonus, m.chase_sigma,
                    m.claim_age) for m in mates if m.calling]  # fmt: skip
        if was_chasing:
            return not any(
                _beats((n, t), mine, thresholds.lambda_,
                       newer=_newer(age, me.claim_age, claim_order_s))
                for n, t, _, age in callers
            )  # fmt: skip
        # Among the robots not calling, only one near the best may claim: two that both beat
        # the caller would otherwise both take the ball over, and one of them let go again.
        best = min((m.chase_time + m.lined_up_bonus for m in mates if not m.calling),
                   default=math.inf)  # fmt: skip
        if mine[1] - min(best, mine[1]) >= thresholds.epsilon:
            return False
        return all(
            mine[1] < t - handover_margin_s - sigma_weight * s and mine[1] < handover_ratio * t
            and age >= claim_hold_s
            for _, t, s, age in callers
        )  # fmt: skip

    return keeper


DECIDERS: Mapping[str, ChaserDecider] = MappingProxyType(
    {
        "seed": decide_chaser,
        "nearest": nearest_chases,
        "stay_bonus": make_stay_bonus(),
        "forecast": make_forecast(),
        "keeper": make_keeper(),
    }
)


# Deciders whose team applies the same respect for the current holder to the DEFENDER
# decision (``roles.incumbent_claim`` on distance to own goal) instead of the seed's rule.
INCUMBENT_DEFENDER = frozenset({"forecast"})
# Deciders whose team keeps the claim in the brain too: a CHASER stays CHASER (and calls)
# while the ball is where a field player may not play it (deep in the own goal box, or the
# goalie calls it there), and the slots off the ball, DEFENDER's included, are shared out by
# least distance with the stay bonus (a robot keeps its slot unless a new share-out is better
# by more than the bonus), instead of the seed's DEFENDER rule.
KEEPS_CLAIM = frozenset({"keeper"})


def takeover_held(since: float, now: float, *, claims: bool, called: bool,
                  hold_s: float) -> tuple[float, bool]:  # fmt: skip
    """A keeper team's persistence on a takeover: ``claims`` is the decider's fresh "chase"
    for a robot that was not chasing, ``called`` whether a teammate calls the ball, ``since``
    when the decider began saying so (``math.inf``: it did not). Returns the new ``since`` and
    whether the robot chases now: a ball nobody calls at once, a called one only after
    ``hold_s`` of the same answer on end (an advantage that lasts only while the ball rolls
    past would cost two role switches, and a second handover soon after)."""
    if not claims:
        return math.inf, False
    if not called:
        return math.inf, True
    since = min(since, now)
    return since, now - since >= hold_s


def resumes_claim(*, was_claim: bool, known: bool, chase_plan: bool, now: float,
                  live_at: float, resume_s: float) -> bool:  # fmt: skip
    """Whether a keeper team's chaser keeps calling in a formation without a ball slot for
    field players (``chase_plan`` False: the goalie clears from its box, say): while it
    called, the ball is known and it held the ball slot at most ``resume_s`` ago
    (``live_at``). Back in a chase_time formation it then resumes its claim, instead of a
    nearer teammate making a fresh one (two role switches for a ball that came back)."""
    return was_claim and known and not chase_plan and now - live_at <= resume_s


def configured_decider(name: str, *, handover_margin_s: float = HANDOVER_MARGIN_S,
                       handover_ratio: float = HANDOVER_RATIO,
                       claim_hold_s: float = CLAIM_HOLD_S,
                       claim_order_s: float = CLAIM_ORDER_S) -> ChaserDecider:  # fmt: skip
    """The decider ``name``, made with a team's settings where it has any ('keeper')."""
    if name == "keeper":
        return make_keeper(handover_margin_s, handover_ratio=handover_ratio,
                           claim_hold_s=claim_hold_s, claim_order_s=claim_order_s)  # fmt: skip
    return get_decider(name)


def get_decider(name: str) -> ChaserDecider:
    """The decider registered as ``name``; KeyError naming the known ones otherwise."""
    try:
        return DECIDERS[name]
    except KeyError:
        raise KeyError(f"unknown decider {name!r}; known: {', '.join(DECIDERS)}") from None
