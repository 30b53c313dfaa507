"""Conditions as Python boolean expressions over the names of a generated ``plan``.

One emitter per predicate of ``playbook.conditions``, keyed by class; ``expression`` raises on
any other type, so a predicate added to the library without an emitter cannot be exported
wrongly. Each expression computes exactly what the predicate's ``holds`` computes, with the
same ``playbook.runtime`` calls.
"""

from __future__ import annotations

from collections.abc import Callable

from playbook import conditions as c
from playbook.export.literals import boolean, number, tuple_literal
from playbook.field import REGION_NAMES, FieldGeometry
from playbook.situation import GAME_STATES

# The parameters every function that tests conditions takes, in this order.
SITUATION_PARAMS = (
    "bx", "by", "game_state", "field_players", "goalie_active", "since_kickoff", "ball_lost_for",
)  # fmt: skip


def region_constant(region: str) -> str:
    """Name of the generated constant holding a region's rectangle."""
    return "REGION_" + region.upper()


def _ball_in(cond: c.BallIn, field: FieldGeometry) -> str:
    if cond.region not in REGION_NAMES:
        raise ValueError(
            f"ball_in: unknown region {ascii(cond.region)}; known: {', '.join(REGION_NAMES)}"
        )
    # The canonical spelling is emitted, never the playbook's own string.
    region = REGION_NAMES[REGION_NAMES.index(cond.region)]
    margin = number(cond.margin, "ball_in.margin")
    return f"in_rect(bx, by, *{region_constant(region)}, {margin})"


def _ball_in_rect(cond: c.BallInRect, field: FieldGeometry) -> str:
    vals = ", ".join(
        number(v, "ball_in_rect") for v in (cond.x_min, cond.y_min, cond.x_max, cond.y_max)
    )
    return f"in_rect(bx, by, {vals}, 0.0)"


def _ball_side(cond: c.BallSide, field: FieldGeometry) -> str:
    if cond.side == "left":
        return "by >= 0.0"
    if cond.side == "right":
        return "not by >= 0.0"
    raise ValueError(f"ball_side: expected left or right, got {ascii(cond.side)}")


def _game_state(cond: c.GameStateIs, field: FieldGeometry) -> str:
    for s in cond.states:
        if not isinstance(s, str) or s not in GAME_STATES:
            raise ValueError(
                f"game_state: unknown state {ascii(s)}; known: {', '.join(GAME_STATES)}"
            )
    # Only members of GAME_STATES are emitted, as their own (identifier) literals.
    states = tuple_literal(repr(GAME_STATES[GAME_STATES.index(s)]) for s in cond.states)
    return f"game_state in {states}"


def _field_players(cond: c.FieldPlayers, field: FieldGeometry) -> str:
    lo = number(cond.minimum, "field_players.min")
    hi = number(cond.maximum, "field_players.max")
    return f"{lo} <= field_players <= {hi}"


def _all(cond: c.All, field: FieldGeometry) -> str:
    if not cond.items:
        return "True"  # all([]) holds
    return " and ".join(_operand(i, field) for i in cond.items)


def _any(cond: c.Any, field: FieldGeometry) -> str:
    if not cond.items:
        return "False"  # any([]) does not
    return " or ".join(_operand(i, field) for i in cond.items)


def _operand(cond: object, field: FieldGeometry) -> str:
    # Parenthesised, so that and / or / not compose without precedence surprises.
    return f"({expression(cond, field)})"


_EMITTERS: dict[type, Callable[..., str]] = {
    c.Always: lambda cond, field: "True",
    c.BallIn: _ball_in,
    c.BallInRect: _ball_in_rect,
    c.BallSide: _ball_side,
    c.BallLostFor: lambda cond, field: f"ball_lost_for >= {number(cond.seconds, 'ball_lost_for')}",
    c.SinceKickoffBelow: lambda cond, field: (
        f"since_kickoff < {number(cond.seconds, 'since_kickoff_below')}"
    ),
    c.GameStateIs: _game_state,
    c.FieldPlayers: _field_players,
    # ``==`` rather than truthiness: GoalieActive.holds compares with ==.
    c.GoalieActive: lambda cond, field: f"goalie_active == {boolean(cond.active, 'goalie_active')}",
    c.All: _all,
    c.Any: _any,
    c.Not: lambda cond, field: f"not {_operand(cond.item, field)}",
}

EXPORTED_CONDITIONS: frozenset[type] = frozenset(_EMITTERS)


def expression(cond: object, field: FieldGeometry) -> str:
    """``cond`` as a boolean expression over SITUATION_PARAMS."""
    emit = _EMITTERS.get(type(cond))
    if emit is None:
        known = ", ".join(sorted(k.key for k in _EMITTERS))
        raise ValueError(f"cannot export condition {type(cond).__name__}; known: {known}")
    return emit(cond, field)
