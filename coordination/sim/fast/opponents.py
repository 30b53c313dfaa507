"""The all-chase opponent (``coordination.sim.opponents.SimpleBrain``) as a compiled
``Controller`` for the simulator's fast path (issue #16): the same decisions, bit for bit.

The away team of many scenarios and sweeps is this opponent; on the reference path each of its
robots costs a ``BrainController`` step and a Python ``decide`` every frame. Here the PLAYING
frame's rules are one kernel (``playing``, the arithmetic of ``SimpleBrain.decide`` in the
same order, through the compiled copies of the skills and the situational rules), READY
reads the brain's own ``ready_target`` and every other state keeps the pose, as the reference
does. ``fast_simple`` hands ``Match`` the controller when the fast path is on
(``coordination.sim.fast.ENABLED``; ``coordination.sim.reference.reference_path`` turns it
off). A team of them decides in one compiled call (``SimpleBank.decide`` over
``team_frame``, as ``coordination.sim.fast.brains.TeamBank`` does for compiled brains): the
views read from the fast frame's arrays, the walk targets, kicks and the ``Decision`` rows
(``Decisions``) written there. Held to the reference, and the team call to the robots
stepped one by one, by tests/coordination/sim/fast/test_fast_opponents.py.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence

import numpy as np

import coordination.sim.fast as sim_fast
from coordination.brain import GOALIE, Decision
from coordination.fast import brain as fb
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
from coordination.sim.fast.brains import (
    D_BACKUP,
    D_CHASING,
    D_FORM,
    D_ROLE,
    K_BANK,
    K_NONE,
    NAMES,
    Decisions,
)
from coordination.sim.fast.skills import approach, ready_to_kick, search_turn
from coordination.sim.fast.world import STILL, TARGET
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


# The frame's state as ``team_frame`` reads it (``SimpleBank.fl``: state, kick-off ours,
# since kick-off).
G_OTHER, G_READY, G_PLAYING = range(3)
FL_STATE, FL_OURS, FL_SINCE = range(3)


@jit
def team_frame(members: np.ndarray, goalie: np.ndarray, ready: np.ndarray, fields: np.ndarray,
               consts: np.ndarray, codes: np.ndarray, fl: np.ndarray, views: np.ndarray,
               on: np.ndarray, mode: np.ndarray, asked: np.ndarray, kinds: np.ndarray,
               dec: np.ndarray, out: np.ndarray, kicks: np.ndarray) -> int:  # fmt: skip
    """``FastSimpleController.step`` and ``FastFrame._act`` for a team of them in one call
    (``members``: robot, bank row, in robot order): each robot on the field decides from its
    view (``FastFrame.views``) into its walk target, its ``Decision`` row (as
    ``coordination.fast.brain.O_*``, read by ``Decisions``) and the metrics' codes; one off
    the field stands still with no decision. ``codes``: its role's name code by bank row,
    then the sub-role's and the formation's. Returns how many kick (their robots in
    ``kicks``)."""
    state = int(fl[FL_STATE])
    ours, since = fl[FL_OURS] != 0.0, fl[FL_SINCE]
    n_kick = 0
    sub = codes.size - 2
    for j in range(members.shape[0]):
        i, r = members[j, 0], members[j, 1]
        if on[i] == 0:
            mode[i] = STILL
            kinds[i] = K_NONE
            continue
        x, y, th, bx, by, age = views[i, 0], views[i, 1], views[i, 2], views[i, 3], \
            views[i, 4], views[i, 5]  # fmt: skip
        chasing = kick = False
        if state == G_PLAYING:
            tx, ty, tth, chasing, kick = playing(goalie[r], x, y, th, bx, by, age, ours, since,
                                                 fields[r], consts[r])  # fmt: skip
        elif state == G_READY:
            tx, ty, tth = ready[r, 0], ready[r, 1], ready[r, 2]
        else:
            tx, ty, tth = x, y, th
        mode[i] = TARGET
        asked[i, 0], asked[i, 1], asked[i, 2] = tx, ty, tth
        o = out[r]
        o[fb.O_TX], o[fb.O_TY], o[fb.O_TH] = tx, ty, tth
        o[fb.O_ROLE], o[fb.O_SUB], o[fb.O_FORM] = codes[r], codes[sub], codes[sub + 1]
        o[fb.O_CHASING] = 1.0 if chasing else 0.0
        o[fb.O_KICK] = 1.0 if kick else 0.0
        o[fb.O_BACKUP] = 0.0
        o[fb.O_BX], o[fb.O_BY], o[fb.O_LOST], o[fb.O_CT] = bx, by, age, math.inf
        kinds[i] = K_BANK
        dec[i, D_ROLE], dec[i, D_FORM] = codes[r], codes[sub + 1]
        dec[i, D_CHASING], dec[i, D_BACKUP] = o[fb.O_CHASING], 0.0
        if kick:
            kicks[n_kick] = i
            n_kick += 1
    return n_kick


class FastSimpleController:
    """``BrainController`` over ``SimpleBrain`` on the fast path: the same outputs. ``bank``
    and ``slot``: its team's ``SimpleBank`` and its row there (``FastFrame`` steps a team of
    them in one call)."""

    def __init__(self, brain: SimpleBrain, decoder: TeamDecoder) -> None:
        self.brain = brain
        self._decoder = decoder
        self._goalie = brain.is_goalie
        self._role = GOALIE if brain.is_goalie else CHASER
        self._ready = brain.ready_target()
        self._field = pack_field(brain.field)
        self._consts = pack_simple(brain)
        self.bank = simple_bank(decoder)
        self.slot = self.bank.take(self)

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


class SimpleBank:
    """The ``FastSimpleController``s of one team's decoder, one row each, decided in one
    compiled call (``team_frame``) by ``FastFrame`` when a team's robots are all of them;
    the interface of ``coordination.sim.fast.brains.TeamBank`` (``attach``, ``decide``)."""

    def __init__(self, decoder: TeamDecoder) -> None:
        self._decoder = decoder
        self.controllers: list[FastSimpleController] = []
        self._args: tuple | None = None

    def take(self, c: FastSimpleController) -> int:
        self.controllers.append(c)
        self._args = None
        return len(self.controllers) - 1

    def attach(self, members: Sequence[tuple[int, int, int]], views: np.ndarray,
               frames: np.ndarray, fallen: np.ndarray, on: np.ndarray, mode: np.ndarray,
               asked: np.ndarray, decisions: Decisions) -> None:  # fmt: skip
        """Bind a fast frame's arrays, as ``TeamBank.attach`` (the simple opponent reads
        neither its ball frames nor whether it is fallen)."""
        cs = self.controllers
        rows = np.array([r for _, r, _ in members], dtype=np.int64)
        self._robots = [int(i) for i, _, _ in members]
        self.out = np.zeros((len(cs), fb.N_OUT))
        codes = [NAMES.code(c._role) for c in cs] + [NAMES.code(""), NAMES.code("simple")]
        self.fl = np.zeros(3)
        self.kicks = np.zeros(max(len(members), 1), dtype=np.int64)
        self._args = (
            np.stack([np.array(members, dtype=np.int64).reshape(-1, 3)[:, 0], rows], axis=1),
            np.array([c._goalie for c in cs], dtype=np.bool_),
            np.array([c._ready for c in cs], dtype=np.float64).reshape(-1, 3),
            np.stack([c._field for c in cs]), np.stack([c._consts for c in cs]),
            np.array(codes, dtype=np.int64), self.fl, views, on, mode, asked, decisions.kinds,
            decisions.codes, self.out, self.kicks,
        )  # fmt: skip
        for i, r, _ in members:
            decisions.bank(int(i), self.out, int(r))

    def decide(self, game: tuple, inbox: dict[int, list[bytes]], on_field: Sequence[bool],
               net_due: np.ndarray | None, left: float,
               talking: bool) -> tuple[float, list[tuple[int, bytes]], list[int]]:  # fmt: skip
        """The attached robots on the field step as their ``FastSimpleController.step``
        would, in robot order, in one call: what they hear is decoded by the team's decoder
        (which counts it) and they never send. ``game``: the ``GameInfo`` fields. Returns
        the budget left (``left``), no packets and the robots that kick, in robot order."""
        now, state, since, ours = game[0], game[1], game[2], game[3]
        if inbox:
            decode = self._decoder.decode
            for i in self._robots:
                got = inbox.get(i)
                if got and on_field[i]:
                    for b in got:
                        decode(b, now)
        fl = self.fl
        fl[FL_STATE] = G_PLAYING if state == "PLAYING" else G_READY if state == "READY" else (
            G_OTHER)  # fmt: skip
        fl[FL_OURS], fl[FL_SINCE] = ours, since
        assert self._args is not None, "attach binds the frame's arrays first"
        n_kick = team_frame(*self._args)
        return left, [], self.kicks[:n_kick].tolist() if n_kick else []


# By the decoder's id, kept while the bank lives: its controllers hold the decoder (so the
# id is not reused), and a bank held by its key would outlive its match.
_BANKS: weakref.WeakValueDictionary[int, SimpleBank] = weakref.WeakValueDictionary()


def simple_bank(decoder: TeamDecoder) -> SimpleBank:
    """The ``SimpleBank`` of ``decoder``'s team."""
    got = _BANKS.get(id(decoder))
    if got is None:
        got = _BANKS[id(decoder)] = SimpleBank(decoder)
    return got


def fast_simple(brain: SimpleBrain, decoder: TeamDecoder) -> Controller | None:
    """The compiled controller of ``brain``, or None when the fast path is off (the caller
    then wraps ``brain`` in a ``BrainController``)."""
    return FastSimpleController(brain, decoder) if sim_fast.ENABLED else None
