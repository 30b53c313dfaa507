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

from coordination.brain import Decision, GameInfo
from coordination.brain.config import BrainConfig
from coordination.fast import JIT_ENABLED, borrowed, jit, jit_inline, plan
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
def _skills(cfg: np.ndarray, sf: np.ndarray, inp: np.ndarray, skill: np.ndarray) -> None:
    """The ball skills' answers for the ball believed (asked only by a robot that chases)."""
    x, y, th = inp[fb.X_X], inp[fb.X_Y], inp[fb.X_TH]
    bx, by, gx = sf[fb.F_BALL_X], sf[fb.F_BALL_Y], cfg[fb.C_HL]
    skill[fb.K_AX], skill[fb.K_AY], skill[fb.K_AH] = approach(x, y, th, bx, by, gx, 0.0)
    skill[fb.K_KICK] = ready_to_kick(x, y, th, bx, by, gx, 0.0)
    skill[fb.K_SX], skill[fb.K_SY], skill[fb.K_SH] = search_turn(x, y, th)


@jit_inline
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
    plan_i[fb.Q_F], plan_i[fb.Q_STATE], plan_i[fb.Q_FP], plan_i[fb.Q_GA] = f, state, fp, ga
    plan_f[fb.QF_HOLD] = plan.formation_hold(ti, tf, f)
    plan_f[fb.QF_BX], plan_f[fb.QF_BY], plan_f[fb.QF_SINCE] = bx, by, since
    plan_f[fb.QF_LOST], plan_f[fb.QF_NOW] = lost, now
    plan_i[fb.Q_HAS_GOALIE] = 0  # the goalie's target is read by the goalie alone
    if cfg[fb.C_IS_GOALIE] != 0.0:
        role, sub, x, y, h = plan.goalie_target(ti, tf, f, bx, by, state, fp, ga, since, lost,
                                                now)  # fmt: skip
        plan_i[fb.Q_HAS_GOALIE] = role >= 0
        if role >= 0:
            gt[fb.T_ROLE], gt[fb.T_SUB] = codes[orl + role], codes[osb + sub]
            gt[fb.T_X], gt[fb.T_Y], gt[fb.T_H] = x, y, h
    for i in range(n):
        roles[i] = codes[orl + plan.slot_role(ti, tf, f, fp, i)]
        targets[i, fb.T_ROLE] = -1.0  # worked out when read (coordination.fast.brain._target)


@jit_inline  # into step_team's loop (FastBrainController calls it from Python)
def step(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
         pm: np.ndarray, mates: np.ndarray, inp: np.ndarray, active: np.ndarray,
         rows: np.ndarray, n_rows: int, ti: np.ndarray, tf: np.ndarray, codes: np.ndarray,
         plan_i: np.ndarray, plan_f: np.ndarray, roles: np.ndarray, targets: np.ndarray,
         gt: np.ndarray, skill: np.ndarray, ws: np.ndarray, out: np.ndarray, may_send: bool,
         said: np.ndarray) -> bool:  # fmt: skip
    """One robot's frame, as ``BrainController.step``: hear, decide (the Decision into
    ``out``), and (``may_send``) ask the send policy; when it says so the message is written
    into ``said`` and counted sent. Returns whether it sends. (A numba function pays two
    reference counts per array it is passed: the parts are called from here, not through
    helpers of their own, on the arrays ``borrowed``, whose counts are no-ops.)"""
    cfg, sf, si, hf, hi = borrowed(cfg), borrowed(sf), borrowed(si), borrowed(hf), borrowed(hi)
    pm, mates, inp, active = borrowed(pm), borrowed(mates), borrowed(inp), borrowed(active)
    rows, ti, tf, codes = borrowed(rows), borrowed(ti), borrowed(tf), borrowed(codes)
    plan_i, plan_f, roles = borrowed(plan_i), borrowed(plan_f), borrowed(roles)
    targets, gt, skill, ws = borrowed(targets), borrowed(gt), borrowed(skill), borrowed(ws)
    out, said = borrowed(out), borrowed(said)
    if n_rows:
        fb.hear(cfg, sf, si, hf, hi, rows, n_rows, inp[fb.X_NOW])
    fb.decide_pre(cfg, sf, si, hf, hi, pm, mates, inp, active, ws)
    _plan(cfg, sf, si, inp, ti, tf, codes, plan_i, plan_f, roles, targets, gt)
    fb.decide_post(cfg, sf, si, hf, hi, pm, mates, inp, active, ti, tf, codes, plan_i, plan_f,
                   roles, targets, gt, ws, out)  # fmt: skip
    if fb.chases(inp, out):
        _skills(cfg, sf, inp, skill)
    fb.decide_end(cfg, sf, si, inp, skill, out)
    if may_send and fb.should_send(cfg, sf, si, hf, hi, inp, active, mates):
        fb.message(cfg, sf, si, inp, said)
        fb.sent(cfg, sf, si, said, inp[fb.X_NOW])
        return True
    return False


@jit
def step_team(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray,
              hi: np.ndarray, pm: np.ndarray, mates: np.ndarray, inp: np.ndarray,
              active: np.ndarray, rows: np.ndarray, row_at: np.ndarray, order: np.ndarray,
              ti: np.ndarray, tf: np.ndarray, codes: np.ndarray, plan_i: np.ndarray,
              plan_f: np.ndarray, roles: np.ndarray, targets: np.ndarray, gt: np.ndarray,
              skill: np.ndarray, ws: np.ndarray, out: np.ndarray, due: np.ndarray,
              left: float, talking: bool, said: np.ndarray,
              sends: np.ndarray) -> float:  # fmt: skip
    """``step`` for the robots (bank rows) ``order`` of one team in that order, as
    ``Match._decide`` steps them: robot ``order[j]`` hears ``rows[row_at[j]:row_at[j + 1]]``
    and may send when ``talking``, its network's slot is ``due`` and the team's budget has
    ``left`` (each message sent takes one). Returns what is left."""
    for j in range(order.size):
        r = order[j]
        a, b = row_at[j], row_at[j + 1]
        may = talking and due[r] and left > 0
        # The rows taken of arrays borrowed (see step): views without reference counts.
        sent = step(borrowed(cfg)[r], borrowed(sf)[r], borrowed(si)[r], borrowed(hf)[r],
                    borrowed(hi)[r], borrowed(pm)[r], borrowed(mates)[r], borrowed(inp)[r],
                    active, borrowed(rows)[a:b], b - a, ti, tf, codes, plan_i, plan_f, roles,
                    targets, gt, skill, ws, borrowed(out)[r], may, borrowed(said)[r])  # fmt: skip
        sends[r] = sent
        if sent:
            left -= 1
    return left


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


TEAM_SLOTS = 8  # row = player number: a compiled brain has backup positions for 1..7 only


class TeamBank:
    """The compiled brains of one team in one match, their arrays stacked with one row per
    player number (``FastBrainController`` works on its row), so that ``decide`` can step
    several of them in one compiled call; with one playbook and one brain config."""

    def __init__(self, decoder: TeamDecoder, playbook: Playbook, config: BrainConfig) -> None:
        got = compiled(playbook)
        assert got is not None, "fast_brain checks that the playbook compiles"
        self.tables, self.codes, most = got
        self.playbook, self.config = playbook, config
        self.goalie = playbook.goalie_number if playbook.goalie is not None else None
        n = TEAM_SLOTS
        one = fb.new_state(config.send.window)
        self.sf, self.si, self.hf, self.hi = (np.stack([a] * n) for a in one)
        self.cfg = np.zeros((n, fb.N_CONFIG))
        self.pm = np.zeros((n, fb.MAX_PLAYERS, 8))
        self.mates = np.zeros((n, fb.MAX_PLAYERS + 1), dtype=np.int64)
        self.inp = np.zeros((n, fb.N_INPUT))
        self.out = np.zeros((n, fb.N_OUT))
        self.said = np.zeros((n, fb.N_ROW))
        self.sends = np.zeros(n, dtype=np.bool_)
        self.due = np.zeros(n, dtype=np.bool_)
        # Scratch, shared: the robots step one after the other.
        self.ws = np.zeros((fb.N_WS, fb.MAX_PLAYERS + 1))
        self.skill = np.zeros(7)
        self.plan_i = np.zeros(9, dtype=np.int64)
        self.plan_f = np.zeros(6)
        self.roles = np.zeros(most, dtype=np.int64)
        self.targets = np.zeros((most, 5))
        self.gt = np.zeros(5)
        self.rows = team_rows(decoder)
        self.active: frozenset[int] | None = None
        self.active_mask = np.zeros(fb.MAX_PLAYERS, dtype=np.bool_)
        self.taken: set[int] = set()
        self._game: GameInfo | None = None
        self._game_row = np.zeros(fb.N_INPUT - fb.X_NOW)

    def take(self, team: int, number: int) -> int:
        """Robot ``number``'s row, set up as ``PlaybookBrain.__init__`` does."""
        assert 0 < number < TEAM_SLOTS and number not in self.taken
        self.taken.add(number)
        self.cfg[number] = fb.pack_config(self.config, self.playbook.field, team, number,
                                          self.goalie)  # fmt: skip
        return number

    def game_row(self, game: GameInfo) -> np.ndarray:
        """``game`` as ``inp[8:]`` (``coordination.fast.brain.X_NOW`` on), made once per
        frame for the team (its robots get the same ``GameInfo``)."""
        if game is not self._game:
            self._game = game
            self.set_active(game.active)
            self._game_row[:] = (
                game.now, fb.STATE_CODES[game.state], game.since_kickoff, game.kickoff_ours,
                game.unexpected, game.budget_left, game.seconds_left, len(game.active),
            )  # fmt: skip
        return self._game_row

    def set_active(self, active: frozenset[int]) -> None:
        if active is not self.active:
            self.active = active
            self.active_mask[:] = False
            self.active_mask[[n for n in active if 0 <= n < fb.MAX_PLAYERS]] = True

    def decide(self, slots: Sequence[int], views: Sequence[Sequence[float]],
               frames: Sequence[int], fallen: Sequence[bool], game: GameInfo,
               inbox: Sequence[Sequence[bytes]], due: Sequence[bool], left: float,
               talking: bool) -> tuple[list[Output], float]:  # fmt: skip
        """Every robot of ``slots`` (its row: its player number) steps as its
        ``FastBrainController.step`` would, in that order, in one compiled call: robot
        ``slots[k]`` perceives ``views[k]`` (x, y, heading, ball x, ball y, ball age; team
        frame), ``frames[k]`` and ``fallen[k]``, hears ``inbox[k]`` and may send when
        ``talking`` and ``due[k]`` while the team's budget has some of ``left``. Returns the
        Outputs in that order and what is left of the budget."""
        now = game.now
        self.set_active(game.active)
        order = np.asarray(slots, dtype=np.int64)
        flat: list[tuple[float, ...]] = []
        at = [0]
        row = self.rows.row
        for packets in inbox:
            flat += [row(b, now) for b in packets]
            at.append(len(flat))
        rows = np.array(flat) if flat else np.zeros((1, fb.N_ROW))
        inp = self.inp
        inp[order, :6] = views
        inp[order, 6] = frames
        inp[order, 7] = fallen
        inp[order, 8:] = (
            now, fb.STATE_CODES[game.state], game.since_kickoff, game.kickoff_ours,
            game.unexpected, game.budget_left, game.seconds_left, len(game.active),
        )  # fmt: skip
        self.due[order] = due
        t = self.tables
        left = step_team(self.cfg, self.sf, self.si, self.hf, self.hi, self.pm, self.mates, inp,
                         self.active_mask, rows, np.array(at, dtype=np.int64), order, t.ints,
                         t.floats, self.codes, self.plan_i, self.plan_f, self.roles,
                         self.targets, self.gt, self.skill, self.ws, self.out, self.due,
                         float(left), talking, self.said, self.sends)  # fmt: skip
        outs, said, sends = self.out.tolist(), self.said.tolist(), self.sends.tolist()
        return [_output(outs[r], said[r] if sends[r] else None) for r in slots], left


_BANKS: weakref.WeakKeyDictionary[TeamDecoder, list[TeamBank]] = weakref.WeakKeyDictionary()


def team_bank(decoder: TeamDecoder, playbook: Playbook, config: BrainConfig,
              number: int) -> TeamBank:  # fmt: skip
    """The bank of ``decoder``'s team with a free row for ``number``."""
    banks = _BANKS.setdefault(decoder, [])
    for bank in banks:
        if bank.playbook is playbook and bank.config == config and number not in bank.taken:
            return bank
    banks.append(TeamBank(decoder, playbook, config))
    return banks[-1]


class FastBrainController:
    """``BrainController(PlaybookBrain(team, number, playbook, config, skills=SIM_SKILLS))``,
    compiled. ``bank`` and ``slot``: its team's arrays and its row in them."""

    def __init__(self, team: int, number: int, playbook: Playbook, config: BrainConfig,
                 decoder: TeamDecoder) -> None:  # fmt: skip
        self.team, self.number = team, number
        bank = self.bank = team_bank(decoder, playbook, config, number)
        r = self.slot = bank.take(team, number)
        self.tables, self.codes = bank.tables, bank.codes
        self.cfg, self.sf, self.si, self.hf, self.hi = (
            bank.cfg[r], bank.sf[r], bank.si[r], bank.hf[r], bank.hi[r]
        )  # fmt: skip
        self.pm, self.mates, self.inp = bank.pm[r], bank.mates[r], bank.inp[r]
        self.out, self.said = bank.out[r], bank.said[r]
        self.ws, self.skill, self.gt = bank.ws, bank.skill, bank.gt
        self.plan_i, self.plan_f = bank.plan_i, bank.plan_f
        self.roles, self.targets = bank.roles, bank.targets
        self.rows = np.zeros((16, fb.N_ROW))
        self._team_rows = bank.rows
        self._active_mask = bank.active_mask

    def _inputs(self, inputs: Inputs) -> int:
        """Copy the frame's inputs into the arrays; returns how many packets it heard."""
        p, g = inputs.perceived, inputs.game
        x, y, th = p.pose
        b = p.ball
        inp = self.inp
        inp[:8] = (x, y, th, b[0], b[1], p.ball_age, p.ball_frames, p.fallen)
        inp[8:] = self.bank.game_row(g)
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
        return _output(self.out.tolist(), self.said.tolist() if sends else None)


def _output(o: list[float], said: list[float] | None) -> Output:
    """The ``Output`` of a decision row (``coordination.fast.brain.O_*``) and the message row
    sent, if any."""
    names = NAMES.names
    d = Decision((o[0], o[1], o[2]), names[int(o[3])], names[int(o[4])], names[int(o[5])],
                 o[6] != 0.0, o[7] != 0.0, o[8] != 0.0, (o[9], o[10]), o[11], o[12])  # fmt: skip
    packet = encode(said_message(said)) if said is not None else None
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
