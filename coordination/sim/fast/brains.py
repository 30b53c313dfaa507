"""The compiled team brain as the simulator's ``Controller`` (issue #16): ``FastBrainController``
does for one robot what ``BrainController`` over ``PlaybookBrain`` does, with the brain's state
in arrays and its work in compiled code (``coordination.fast.brain``), and gives the same
decisions and the same packets.

Packets stay bytes on the wire: they are decoded by the team's shared ``TeamDecoder`` (so the
decoder counts what it counted) and each decoded message becomes one row of numbers, once per
frame for the whole team (``TeamRows``). What the robot sends is made into a ``TeamMessage``
and encoded by ``coordination.messages.encode``, so the bytes are the reference's.

``ENABLED`` switches the path on for ``Match`` (only with the JIT on: uncompiled, it is slower
than the reference); ``coordination.sim.reference.reference_path`` turns it off.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable, Sequence

import numpy as np

from coordination.brain import Decision
from coordination.brain.config import BrainConfig
from coordination.fast import JIT_ENABLED, jit, plan
from coordination.fast import brain as fb
from coordination.messages import TeamMessage, encode
from coordination.roles import DEFENDER as DEFENDER_ROLE
from coordination.sim.controller import Controller, Inputs, Output, TeamDecoder
from coordination.sim.fast.skills import approach, ready_to_kick, search_turn
from playbook.model import Playbook

ENABLED = JIT_ENABLED
NAMES = fb.NAMES


def fast_brain(team: int, number: int, playbook: Playbook, config: BrainConfig,
               decoder: TeamDecoder, numbers: Iterable[int]) -> Controller | None:  # fmt: skip
    """The compiled brain of robot ``number`` of ``team`` (``numbers``: its team's player
    numbers), or None when the path is off or the brain has no compiled copy
    (``coordination.fast.brain.unsupported``): the caller then plays ``PlaybookBrain``."""
    if not ENABLED or not isinstance(playbook, Playbook) or fb.unsupported(config, numbers):
        return None
    if compiled(playbook) is None:
        return None
    return FastBrainController(team, number, playbook, config, decoder)


class TeamRows:
    """Each distinct packet a team's robots hear in one frame, decoded once by the team's
    ``TeamDecoder`` and made into one message row (``coordination.fast.brain.M_*``)."""

    def __init__(self, decoder: TeamDecoder) -> None:
        self.decoder = decoder
        self._now = -1.0
        self._rows: dict[bytes, tuple[float, ...]] = {}

    def row(self, payload: bytes, now: float) -> tuple[float, ...]:
        if now != self._now:
            self._now = now
            self._rows.clear()
        got = self._rows.get(payload)
        if got is None:
            got = self._rows[payload] = message_row(self.decoder.decode(payload, now))
        return got


_TEAM_ROWS: weakref.WeakKeyDictionary[TeamDecoder, TeamRows] = weakref.WeakKeyDictionary()


def team_rows(decoder: TeamDecoder) -> TeamRows:
    got = _TEAM_ROWS.get(decoder)
    if got is None:
        got = _TEAM_ROWS[decoder] = TeamRows(decoder)
    return got


_INVALID = (0.0,) * fb.N_ROW


def message_row(msg: TeamMessage | None) -> tuple[float, ...]:
    """A decoded message as a row of ``coordination.fast.brain.M_*`` (all zero: refused)."""
    if msg is None:
        return _INVALID
    t = msg.target_field
    return (
        1.0, msg.player_number, msg.team, *msg.pose_field, *msg.ball_relative, msg.ball_age_s,
        msg.ball_seen, msg.chase_time_s, msg.distance_to_own_goal_m, msg.role == DEFENDER_ROLE,
        msg.calling, msg.fallen, msg.sequence, t is not None, *(t if t is not None else (0, 0)),
        msg.walk_speed_mps, msg.lined_up, msg.slot, 0.0,
    )  # fmt: skip


@jit
def _pre(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
         pm: np.ndarray, mates: np.ndarray, inp: np.ndarray, active: np.ndarray,
         rows: np.ndarray, n_rows: int, skill: np.ndarray) -> None:  # fmt: skip
    """Hear this frame's messages, decide up to the playbook's question, and work out the ball
    skills' answers for the ball believed."""
    if n_rows:
        fb.hear(cfg, sf, hf, hi, rows, n_rows, inp[fb.X_NOW])
    fb.decide_pre(cfg, sf, si, hf, hi, pm, mates, inp, active)
    x, y, th = inp[fb.X_X], inp[fb.X_Y], inp[fb.X_TH]
    bx, by, gx = sf[fb.F_BALL_X], sf[fb.F_BALL_Y], cfg[fb.C_HL]
    skill[fb.K_AX], skill[fb.K_AY], skill[fb.K_AH] = approach(x, y, th, bx, by, gx, 0.0)
    skill[fb.K_KICK] = ready_to_kick(x, y, th, bx, by, gx, 0.0)
    skill[fb.K_SX], skill[fb.K_SY], skill[fb.K_SH] = search_turn(x, y, th)


@jit
def _plan(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, inp: np.ndarray, ti: np.ndarray,
          tf: np.ndarray, codes: np.ndarray, plan_i: np.ndarray, plan_f: np.ndarray,
          roles: np.ndarray, targets: np.ndarray, gt: np.ndarray) -> None:  # fmt: skip
    """The playbook's answer (``coordination.fast.plan``) to the frame's ``Situation`` as
    ``PlaybookBrain.decide`` asks it (the formation debounced in PLAYING), into the plan
    arrays, names as ``Names`` codes (``codes``: the playbook's formation, role and sub-role
    codes to them, from offsets ``codes[0..2]``)."""
    state = int(inp[fb.X_STATE])
    playing = state == fb.S_PLAYING
    fp, ga = si[fb.I_FIELD_PLAYERS], si[fb.I_GOALIE_ACTIVE] != 0
    now, since = inp[fb.X_NOW], inp[fb.X_SINCE_KO]
    bx, by, lost = (sf[fb.F_BALL_X], sf[fb.F_BALL_Y], sf[fb.F_LOST_FOR]) if playing else (
        0.0, 0.0, 0.0)  # fmt: skip
    of, orl, osb = codes[0], codes[1], codes[2]
    f = plan.plan_formation(ti, tf, bx, by, state, fp, ga, since, lost, now, -1)
    plan_i[fb.Q_CHOSEN] = codes[of + f]
    if playing:
        forced = fb.debounce(cfg, sf, si, codes[of + f], now)
        if forced >= 0:
            for k in range(orl - of):
                if codes[of + k] == forced:
                    f = k
    n = plan.slot_count(ti, tf, f, fp)
    plan_i[fb.Q_NAME], plan_i[fb.Q_N] = codes[of + f], n
    plan_i[fb.Q_CHASE] = plan.formation_chase_time(ti, tf, f)
    plan_f[0] = plan.formation_hold(ti, tf, f)
    role, sub, x, y, h = plan.goalie_target(ti, tf, f, bx, by, state, fp, ga, since, lost, now)
    plan_i[fb.Q_HAS_GOALIE] = role >= 0
    if role >= 0:
        gt[fb.T_ROLE], gt[fb.T_SUB] = codes[orl + role], codes[osb + sub]
        gt[fb.T_X], gt[fb.T_Y], gt[fb.T_H] = x, y, h
    if not (state == fb.S_READY or (playing and cfg[fb.C_IS_GOALIE] == 0.0)):
        return
    for i in range(n):
        roles[i] = codes[orl + plan.slot_role(ti, tf, f, fp, i)]
        role, sub, x, y, h = plan.slot_target(ti, tf, f, i, bx, by, state, fp, ga, since, lost,
                                              now)  # fmt: skip
        targets[i, fb.T_ROLE], targets[i, fb.T_SUB] = codes[orl + role], codes[osb + sub]
        targets[i, fb.T_X], targets[i, fb.T_Y], targets[i, fb.T_H] = x, y, h


@jit
def step(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
         pm: np.ndarray, mates: np.ndarray, inp: np.ndarray, active: np.ndarray,
         rows: np.ndarray, n_rows: int, ti: np.ndarray, tf: np.ndarray, codes: np.ndarray,
         plan_i: np.ndarray, plan_f: np.ndarray, roles: np.ndarray, targets: np.ndarray,
         gt: np.ndarray, skill: np.ndarray, ws: np.ndarray, out: np.ndarray, may_send: bool,
         said: np.ndarray) -> bool:  # fmt: skip
    """One robot's frame, as ``BrainController.step``: hear, decide (the Decision into
    ``out``), and (``may_send``) ask the send policy; when it says so the message is written
    into ``said`` and counted sent. Returns whether it sends."""
    _pre(cfg, sf, si, hf, hi, pm, mates, inp, active, rows, n_rows, skill)
    _plan(cfg, sf, si, inp, ti, tf, codes, plan_i, plan_f, roles, targets, gt)
    fb.decide_post(cfg, sf, si, hf, hi, pm, mates, inp, active, plan_i, plan_f, roles,
                   targets, gt, skill, ws, out)  # fmt: skip
    if may_send and fb.should_send(cfg, sf, si, hf, hi, inp, active, mates):
        fb.message(cfg, sf, si, inp, said)
        fb.sent(cfg, sf, si, said, inp[fb.X_NOW])
        return True
    return False


_COMPILED: dict[int, tuple[weakref.ref, plan.PlanTables, np.ndarray, int]] = {}


def compiled(pb: Playbook) -> tuple[plan.PlanTables, np.ndarray, int] | None:
    """``pb``'s compiled plan, its codes in ``NAMES`` (as ``_plan`` reads them) and its most
    field slots; None when it does not compile (``PlanCompileError``). Kept while ``pb``
    lives."""
    got = _COMPILED.get(id(pb))
    if got is not None and got[0]() is pb:
        return got[1:]
    try:
        tables = plan.compile_playbook(pb)
    except plan.PlanCompileError:
        return None
    groups = (tables.formations, tables.roles, tables.sub_roles)
    codes = [3, 3 + len(groups[0]), 3 + len(groups[0]) + len(groups[1])]
    for g in groups:
        codes += [NAMES.code(n) for n in g]
    most = max(
        (len(f.slots_for(n)) for f in pb.formations.values()
         for n in range(pb.max_field_players + 2)),
        default=0,
    )  # fmt: skip
    entry = (tables, np.array(codes, dtype=np.int64), max(most, 1))
    key = id(pb)
    _COMPILED[key] = (weakref.ref(pb, lambda _, key=key: _COMPILED.pop(key, None)), *entry)
    return entry


class FastBrainController:
    """``BrainController(PlaybookBrain(team, number, playbook, config, skills=SIM_SKILLS))``,
    compiled."""

    def __init__(self, team: int, number: int, playbook: Playbook, config: BrainConfig,
                 decoder: TeamDecoder) -> None:  # fmt: skip
        self.team, self.number = team, number
        self.playbook = playbook
        self.goalie = playbook.goalie_number if playbook.goalie is not None else None
        got = compiled(playbook)
        assert got is not None, "fast_brain checks that the playbook compiles"
        self.tables, self.codes, most = got
        self.cfg = fb.pack_config(config, playbook.field, team, number, self.goalie)
        self.sf, self.si, self.hf, self.hi = fb.new_state(config.send.window)
        self.pm = np.zeros((fb.MAX_PLAYERS, 8))
        self.mates = np.zeros(fb.MAX_PLAYERS + 1, dtype=np.int64)
        self.ws = np.zeros((fb.N_WS, fb.MAX_PLAYERS + 1))
        self.inp = np.zeros(fb.N_INPUT)
        self.out = np.zeros(fb.N_OUT)
        self.said = np.zeros(fb.N_ROW)
        self.skill = np.zeros(7)
        self.plan_i = np.zeros(5, dtype=np.int64)
        self.plan_f = np.zeros(1)
        self.roles = np.zeros(most, dtype=np.int64)
        self.targets = np.zeros((most, 5))
        self.gt = np.zeros(5)
        self.rows = np.zeros((16, fb.N_ROW))
        self._team_rows = team_rows(decoder)
        self._active: frozenset[int] | None = None
        self._active_mask = np.zeros(fb.MAX_PLAYERS, dtype=np.bool_)
        self._is_goalie = number == self.goalie

    def _inputs(self, inputs: Inputs) -> int:
        """Copy the frame's inputs into the arrays; returns how many packets it heard."""
        p, g = inputs.perceived, inputs.game
        x, y, th = p.pose
        self.inp[:] = (
            x, y, th, p.ball[0], p.ball[1], p.ball_age, p.ball_frames, p.fallen, g.now,
            fb.STATE_CODES[g.state], g.since_kickoff, g.kickoff_ours, g.unexpected,
            g.budget_left, g.seconds_left, len(g.active),
        )  # fmt: skip
        if g.active is not self._active:
            self._active = g.active
            self._active_mask[:] = False
            self._active_mask[[n for n in g.active if 0 <= n < fb.MAX_PLAYERS]] = True
        heard = inputs.heard
        if len(heard) > len(self.rows):
            self.rows = np.zeros((len(heard), fb.N_ROW))
        row = self._team_rows.row
        for i, b in enumerate(heard):
            self.rows[i] = row(b, g.now)
        return len(heard)

    def step(self, inputs: Inputs) -> Output:
        n = self._inputs(inputs)
        t = self.tables
        sends = step(self.cfg, self.sf, self.si, self.hf, self.hi, self.pm, self.mates,
                     self.inp, self._active_mask, self.rows, n, t.ints, t.floats, self.codes,
                     self.plan_i, self.plan_f, self.roles, self.targets, self.gt, self.skill,
                     self.ws, self.out, inputs.may_send, self.said)  # fmt: skip
        o = self.out.tolist()
        names = NAMES.names
        d = Decision((o[0], o[1], o[2]), names[int(o[3])], names[int(o[4])], names[int(o[5])],
                     o[6] != 0.0, o[7] != 0.0, o[8] != 0.0, (o[9], o[10]), o[11], o[12])  # fmt: skip
        packet = encode(said_message(self.said.tolist())) if sends else None
        return Output(target=d.target, kick=d.kick, message=packet, decision=d)


def said_message(r: Sequence[float]) -> TeamMessage:
    """The ``TeamMessage`` of a row ``coordination.fast.brain.message`` wrote."""
    return TeamMessage(
        player_number=int(r[fb.M_NUM]), team=int(r[fb.M_TEAM]),
        pose_field=(r[fb.M_PX], r[fb.M_PY], r[fb.M_PT]), ball_relative=(r[fb.M_BRX], r[fb.M_BRY]),
        ball_age_s=r[fb.M_BAGE], ball_seen=r[fb.M_SEEN] != 0.0, chase_time_s=r[fb.M_CT],
        distance_to_own_goal_m=r[fb.M_DOG], role=NAMES.names[int(r[fb.M_ROLE])],
        calling=r[fb.M_CALLING] != 0.0, fallen=r[fb.M_FALLEN] != 0.0, sequence=int(r[fb.M_SEQ]),
        target_field=(r[fb.M_TX], r[fb.M_TY]) if r[fb.M_HAS_TARGET] != 0.0 else None,
        walk_speed_mps=r[fb.M_SPEED], lined_up=r[fb.M_LINED] != 0.0, slot=int(r[fb.M_SLOT]),
    )  # fmt: skip
