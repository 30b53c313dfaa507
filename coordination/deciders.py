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


DECIDERS: Mapping[str, ChaserDecider] = MappingProxyType(
    {
        "seed": decide_chaser,
        "nearest": nearest_chases,
        "stay_bonus": make_stay_bonus(),
        "forecast": make_forecast(),
    }
)


# Deciders whose team applies the same respect for the current holder to the DEFENDER
# decision (``roles.incumbent_claim`` on distance to own goal) instead of the seed's rule.
INCUMBENT_DEFENDER = frozenset({"forecast"})


def get_decider(name: str) -> ChaserDecider:
    """The decider registered as ``name``; KeyError naming the known ones otherwise."""
    try:
        return DECIDERS[name]
    except KeyError:
        raise KeyError(f"unknown decider {name!r}; known: {', '.join(DECIDERS)}") from None
