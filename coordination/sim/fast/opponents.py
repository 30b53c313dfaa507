"""The all-chase opponent (``coordination.sim.opponents.SimpleBrain``) as a compiled
``Controller`` for the simulator's fast path (issue #16): the same decisions, bit for bit.

The away team of many scenarios and sweeps is this opponent; on the reference path each of its
robots costs a ``BrainController`` step and a Python ``decide`` every frame. Here the PLAYING
frame's rules are one kernel (``playing``, the arithmetic of ``SimpleBrain.decide`` in the
same order, through the compiled copies of the skills and the situational rules), READY
reads the brain's own ``ready_target`` and every other state keeps the pose, as the reference
does. ``fast_simple`` hands ``Match`` the controller when the fast path is on
(``coordination.sim.fast.ENABLED``; ``coordination.sim.reference.reference_path`` turns it
off). Held to the reference by tests/coordination/sim/fast/test_fast_opponents.py.
"""

from __future__ import annotations

import math

import numpy as np

import coordination.sim.fast as sim_fast
from coordination.brain import GOALIE, Decision
from coordination.fast import jit
from coordination.fast.mathops import hypot
from coordination.fast.situational import (
    field_player_may_chase,
    goalie_should_chase,
    outside_circle,
    pack_field,
)
from coordination.roles import CHASER
from coordination.sim.controller import Controller, Inputs, Output, TeamDecoder
from coordination.sim.fast.skills import approach, ready_to_kick, search_turn
from coordination.sim.opponents import (
    BALL_AT_CENTRE_M,
    CIRCLE_MARGIN_M,
    GOALIE_LINE_M,
    KICKOFF_HOLD_S,
    SEARCH_AFTER_S,
    SimpleBrain,
)

# The opponent's constants of its field, packed: ``pack_simple``.
S_GOALIE_X, S_GOAL_LO, S_GOAL_HI, S_CIRCLE_R, S_OPP_GOAL_X = range(5)


def pack_simple(brain: SimpleBrain) -> np.ndarray:
    """The numbers ``SimpleBrain.decide`` computes from its field, by its expressions."""
    f = brain.field
    return np.array([
        -f.half_length + GOALIE_LINE_M, -f.goal_width / 2.0, f.goal_width / 2.0,
        f.centre_circle_diameter / 2.0 + CIRCLE_MARGIN_M, brain._opp_goal[0],
    ])  # fmt: skip


@jit
def playing(goalie: bool, x: float, y: float, th: float, bx: float, by: float,
            ball_age: float, kickoff_ours: bool, since_kickoff: float, field: np.ndarray,
            consts: np.ndarray) -> tuple[float, float, float, bool, bool]:  # fmt: skip
    """``coordination.sim.opponents.SimpleBrain.decide`` in PLAYING: (target x, y, heading,
    chasing, kick); ``field`` is ``coordination.fast.situational.pack_field``."""
    known = math.isfinite(ball_age)
    gx, gy = consts[S_OPP_GOAL_X], 0.0
    kick = False
    if goalie:
        lo, hi = consts[S_GOAL_LO], consts[S_GOAL_HI]
        ty = lo if lo > by else by  # min(max(by, lo), hi), as Python picks
        ty = hi if hi < ty else ty
        tx, tth = consts[S_GOALIE_X], 0.0
        chasing = known and goalie_should_chase(bx, by, field, True)
    else:
        chasing = known and field_player_may_chase(bx, by, field)
        tx, ty, tth = x, y, th
    if chasing:
        tx, ty, tth = approach(x, y, th, bx, by, gx, gy)
        kick = ready_to_kick(x, y, th, bx, by, gx, gy)
    if not goalie and ball_age > SEARCH_AFTER_S:
        tx, ty, tth = search_turn(x, y, th)
        kick = False
    if not kickoff_ours and since_kickoff < KICKOFF_HOLD_S:
        if hypot(bx, by) < BALL_AT_CENTRE_M:
            tx, ty = outside_circle(tx, ty, consts[S_CIRCLE_R])
            kick = False
    return (tx, ty, tth, chasing, kick)


class FastSimpleController:
    """``BrainController`` over ``SimpleBrain`` on the fast path: the same outputs."""

    def __init__(self, brain: SimpleBrain, decoder: TeamDecoder) -> None:
        self.brain = brain
        self._decoder = decoder
        self._goalie = brain.is_goalie
        self._role = GOALIE if brain.is_goalie else CHASER
        self._ready = brain.ready_target()
        self._field = pack_field(brain.field)
        self._consts = pack_simple(brain)

    def step(self, inputs: Inputs) -> Output:
        if inputs.heard:  # deaf, but its team's decoder counts what arrives, as on the reference
            now = inputs.game.now
            for b in inputs.heard:
                self._decoder.decode(b, now)
        p, g = inputs.perceived, inputs.game
        state = g.state
        chasing = kick = False
        if state == "PLAYING":
            (x, y, th), (bx, by) = p.pose, p.ball
            tx, ty, tth, chasing, kick = playing(self._goalie, x, y, th, bx, by, p.ball_age,
                                                 g.kickoff_ours, g.since_kickoff, self._field,
                                                 self._consts)  # fmt: skip
            target = (tx, ty, tth)
        elif state == "READY":
            target = self._ready
        else:
            target = p.pose
        d = Decision(target, self._role, "", "simple", chasing, kick, False, p.ball, p.ball_age)
        self.brain.last = d
        # Output(target=, velocity=, kick=, message=, decision=), by position: a third of
        # the cost of the keywords, once per robot per frame.
        return Output(target, None, kick, None, d)


def fast_simple(brain: SimpleBrain, decoder: TeamDecoder) -> Controller | None:
    """The compiled controller of ``brain``, or None when the fast path is off (the caller
    then wraps ``brain`` in a ``BrainController``)."""
    return FastSimpleController(brain, decoder) if sim_fast.ENABLED else None
