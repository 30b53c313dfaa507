"""The compiled team brain as the simulator's ``Controller`` (issue #16): ``FastBrainController``
does for one robot what ``BrainController`` over ``PlaybookBrain`` does, with the brain's state
in arrays and its work in compiled code (``coordination.fast.brain``), and gives the same
decisions and the same packets.

A team whose robots are all compiled brains plays a frame in one compiled call
(``TeamBank.decide`` over ``team_frame``): the packets its robots hear decoded by the compiled
codec (``coordination.fast.codec``: the rows ``message_row`` makes of what the team's
``TeamDecoder`` decodes, counted in its decoder), the inputs gathered from the fast frame's
arrays, ``step_team``, and the outputs acted on in the arrays (walk targets, kicks, the
packets sent encoded to the bytes ``coordination.messages.encode`` makes). ``Decisions`` is
``Match.decisions`` then: a bank robot's ``Decision`` is made from its out row only when read,
and the metrics count the name codes.

A robot stepped alone (``FastBrainController.step``, the generic ``Controller`` path) decodes
through the team's ``TeamDecoder`` (``TeamRows``) and encodes a ``TeamMessage`` by
``coordination.messages.encode``: the same bytes.

``ENABLED`` switches the path on for ``Match`` (only with the JIT on: uncompiled, it is slower
than the reference); ``coordination.sim.reference.reference_path`` turns it off.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterable, Sequence

import numpy as np

from coordination.brain import Decision, GameInfo
from coordination.brain.config import BrainConfig
from coordination.fast import JIT_ENABLED, borrowed, codec, jit, jit_inline, plan
from coordination.fast import brain as fb
from coordination.messages import PACKET_BYTES, TeamMessage, encode, role_code
from coordination.roles import DEFENDER as DEFENDER_ROLE
from coordination.sim.controller import Controller, Inputs, Output, TeamDecoder
from coordination.sim.fast.skills import approach, ready_to_kick, search_turn
from coordination.sim.fast.world import STILL, TARGET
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


def team_rows(decoder: TeamDecoder) -> TeamRows:
    """The team's ``TeamRows``, kept on its decoder (``TeamDecoder.shared``): a registry
    keyed on the decoder whose values hold it would keep every match's banks alive."""
    got = decoder.shared.get("rows")
    if got is None:
        got = decoder.shared["rows"] = TeamRows(decoder)
    return got  # type: ignore[return-value]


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


# A team call's ints (``TeamBank.io``): the bank rows stepped, where each one's packets
# start, the robots they are, the decoder's reasons, the robots that send and that kick.
IO_ORDER, IO_ROW_AT, IO_WHO, IO_TALLY, IO_SENT, IO_KICKS = 0, 8, 17, 25, 31, 39
N_IO = IO_KICKS + 8
# Its floats (``TeamBank.fl``): the frame's ``GameInfo`` (as ``inp[X_NOW:]``), the budget
# left, whether the team talks, the team.
FL_GAME, FL_LEFT, FL_TALKING, FL_TEAM = 0, fb.N_INPUT - fb.X_NOW, fb.N_INPUT - fb.X_NOW + 1, \
    fb.N_INPUT - fb.X_NOW + 2  # fmt: skip
N_FL = FL_TEAM + 1
# What ``Match.decisions[i]`` is (``Decisions.kinds``): a Decision stored, the bank's out row, None.
K_STORED, K_BANK, K_NONE = 0, 1, 2
# A decision's codes for the metrics (``Decisions.codes``).
D_ROLE, D_FORM, D_CHASING, D_BACKUP = range(4)


@jit
def _hear_all(members: np.ndarray, pk: np.ndarray, buf: np.ndarray, team: int,
              urows: np.ndarray, tally: np.ndarray) -> int:  # fmt: skip
    """Decode the frame's distinct packets (``pk``: their count, the receptions' count, each
    one's length, then (robot, packet) per reception; ``buf``: them end to end, bytes) into
    ``urows``, their reasons counted in ``tally``. Returns how many were refused."""
    tally[:] = 0
    a = 0
    for k in range(pk[0]):
        b = a + pk[2 + k]
        tally[codec.decode(buf, a, b, team, urows[k])] += 1
        a = b
    return pk[0] - tally[codec.R_OK]


@jit
def _gather(members: np.ndarray, io: np.ndarray, fl: np.ndarray, pk: np.ndarray,
            urows: np.ndarray, rows: np.ndarray, inp: np.ndarray, due: np.ndarray,
            views: np.ndarray, frames: np.ndarray, fallen: np.ndarray, on: np.ndarray,
            mode: np.ndarray, kinds: np.ndarray, net_due: np.ndarray) -> int:  # fmt: skip
    """The team's robots on the field (``members``: robot, bank row, network slot, in robot
    order) into ``io``'s order, their inputs into ``inp``, their packets' rows into ``rows``;
    those off the field stand still with no decision. Returns how many are on."""
    n_on = n_rows = 0
    talking = fl[FL_TALKING] != 0.0
    n_pairs = pk[1]
    pairs = pk[2 + pk[0] :]
    io[IO_ROW_AT] = 0
    for j in range(members.shape[0]):
        i, r = members[j, 0], members[j, 1]
        if on[i] == 0:
            mode[i] = STILL
            kinds[i] = K_NONE
            continue
        io[IO_ORDER + n_on], io[IO_WHO + n_on] = r, i
        x = inp[r]
        for k in range(6):
            x[k] = views[i, k]
        x[fb.X_FRAMES], x[fb.X_FALLEN] = frames[i], fallen[i]
        for k in range(fb.N_INPUT - fb.X_NOW):
            x[fb.X_NOW + k] = fl[FL_GAME + k]
        due[r] = talking and net_due[members[j, 2]]
        for p in range(n_pairs):
            if pairs[2 * p] == i:
                rows[n_rows] = urows[pairs[2 * p + 1]]
                n_rows += 1
        n_on += 1
        io[IO_ROW_AT + n_on] = n_rows
    return n_on


@jit
def _scatter(n_on: int, io: np.ndarray, out: np.ndarray, sends: np.ndarray, said: np.ndarray,
             wire_roles: np.ndarray, wire: np.ndarray, mode: np.ndarray, asked: np.ndarray,
             kinds: np.ndarray, dec: np.ndarray) -> tuple[int, int]:  # fmt: skip
    """What ``FastFrame._act`` does with each stepped robot's Output: its walk target, its
    decision (read from ``out`` when asked), its kick and its packet, encoded into ``wire``
    (``io[IO_SENT + k]``: who sent packet k, ``-1 - robot`` where the reference raises).
    Returns (packets, kicks)."""
    n_sent = n_kick = 0
    for j in range(n_on):
        r, i = io[IO_ORDER + j], io[IO_WHO + j]
        o = out[r]
        mode[i] = TARGET
        asked[i, 0], asked[i, 1], asked[i, 2] = o[fb.O_TX], o[fb.O_TY], o[fb.O_TH]
        kinds[i] = K_BANK
        dec[i, D_ROLE], dec[i, D_FORM] = o[fb.O_ROLE], o[fb.O_FORM]
        dec[i, D_CHASING], dec[i, D_BACKUP] = o[fb.O_CHASING], o[fb.O_BACKUP]
        if o[fb.O_KICK] != 0.0:
            io[IO_KICKS + n_kick] = i
            n_kick += 1
        if sends[r]:
            ok = codec.encode(said[r], wire_roles, wire[n_sent])
            io[IO_SENT + n_sent] = i if ok else -1 - i
            n_sent += 1
    return n_sent, n_kick


@jit
def team_frame(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray,
               hi: np.ndarray, pm: np.ndarray, mates: np.ndarray, inp: np.ndarray,
               active: np.ndarray, ti: np.ndarray, tf: np.ndarray, codes: np.ndarray,
               plan_i: np.ndarray, plan_f: np.ndarray, roles: np.ndarray, targets: np.ndarray,
               gt: np.ndarray, skill: np.ndarray, ws: np.ndarray, out: np.ndarray,
               due: np.ndarray, said: np.ndarray, sends: np.ndarray, members: np.ndarray,
               io: np.ndarray, fl: np.ndarray, urows: np.ndarray, rows: np.ndarray,
               wire_roles: np.ndarray, wire: np.ndarray, views: np.ndarray,
               frames: np.ndarray, fallen: np.ndarray, on: np.ndarray, mode: np.ndarray,
               asked: np.ndarray, kinds: np.ndarray, dec: np.ndarray, pk: np.ndarray,
               buf: np.ndarray, net_due: np.ndarray) -> tuple[float, int, int, int]:  # fmt: skip
    """One team's frame of ``FastFrame._decide`` in one call: its packets decoded
    (``_hear_all``), its robots' inputs gathered (``_gather``), ``step_team``, and their
    outputs acted on (``_scatter``). Returns (budget left, packets, kicks, packets refused)."""
    bad = _hear_all(members, pk, buf, int(fl[FL_TEAM]), urows, io[IO_TALLY : IO_TALLY + 6])
    n_on = _gather(members, io, fl, pk, urows, rows, inp, due, views, frames, fallen, on, mode,
                   kinds, net_due)  # fmt: skip
    left = step_team(cfg, sf, si, hf, hi, pm, mates, inp, active, rows,
                     io[IO_ROW_AT : IO_ROW_AT + n_on + 1], io[IO_ORDER : IO_ORDER + n_on], ti,
                     tf, codes, plan_i, plan_f, roles, targets, gt, skill, ws, out, due,
                     fl[FL_LEFT], fl[FL_TALKING] != 0.0, said, sends)  # fmt: skip
    n_sent, n_kick = _scatter(n_on, io, out, sends, said, wire_roles, wire, mode, asked, kinds,
                              dec)  # fmt: skip
    return left, n_sent, n_kick, bad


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


# ``team_frame``'s own body run by Python: its four parts each a compiled call, so that
# ``step_team`` can be timed alone (``benchmarks/bank_io.py``; ``TeamBank.split``).
_split = getattr(team_frame, "py_func", team_frame)


class TeamBank:
    """The compiled brains of one team in one match, their arrays stacked with one row per
    player number (``FastBrainController`` works on its row), so that ``decide`` can step
    several of them in one compiled call; with one playbook and one brain config."""

    split = False  # ``decide`` as four compiled calls (to time ``step_team`` alone)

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
        # The team call's own (``decide``): see ``team_frame``.
        self.team = decoder.team
        self._counts = decoder.decoder._counts  # the team decoder's: it counts what it decodes
        self.io = np.zeros(N_IO, dtype=np.int64)
        self.fl = np.zeros(N_FL)
        self.wire = np.zeros((n, PACKET_BYTES), dtype=np.uint8)
        self._rows = np.zeros((16, fb.N_ROW))
        self._urows = np.zeros((16, fb.N_ROW))
        self._no_pk = np.zeros(2, dtype=np.int64)
        self._no_buf = b""
        self._no_due = np.zeros(n, dtype=np.bool_)
        self._n_names = -1
        self._wire_roles = np.zeros(0, dtype=np.int64)
        self.members = np.zeros((0, 3), dtype=np.int64)
        self._fixed = None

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

    def attach(self, members: Sequence[tuple[int, int, int]], views: np.ndarray,
               frames: np.ndarray, fallen: np.ndarray, on: np.ndarray, mode: np.ndarray,
               asked: np.ndarray, decisions: Decisions) -> None:  # fmt: skip
        """Bind a fast frame's arrays (``coordination.sim.fast.frame.FastFrame``): the team's
        robots (robot index, bank row, network slot; in robot order), their views (x, y,
        heading, ball x, ball y, ball age; team frame), ball frames, fallen and on-field
        flags, walk modes and targets, and the match's decisions."""
        self.members = np.array(members, dtype=np.int64).reshape(-1, 3)
        self._robots = [int(i) for i, _, _ in members]
        self._row_of = {int(i): int(r) for i, r, _ in members}
        self._arrays = (views, frames, fallen, on, mode, asked, decisions.kinds, decisions.codes)
        self._fixed: tuple | None = None  # team_frame's arguments but the frame's packets
        for i, r, _ in members:
            decisions.bank(int(i), self.out, int(r))

    def decide(self, game: tuple, inbox: dict[int, list[bytes]], on_field: Sequence[bool],
               net_due: np.ndarray | None, left: float,
               talking: bool) -> tuple[float, list[tuple[int, bytes]], list[int]]:  # fmt: skip
        """The attached team's robots on the field step as their ``FastBrainController.step``
        would, in robot order, in one compiled call (``team_frame``): each hears its packets of
        ``inbox`` (robot -> payloads) and may send when ``talking``, its slot of ``net_due``
        is due and the budget has some of ``left``; their walk targets, decisions and kicks
        go into the attached arrays. ``game``: the fields of the frame's ``GameInfo``, in its
        order. Returns the budget left, the packets sent (robot, bytes) and the robots that
        kick, in robot order."""
        now, state, since, ours, active, unexpected, budget, seconds = game
        self.set_active(active)
        self.fl[:] = (now, fb.STATE_CODES[state], since, ours, unexpected, budget, seconds,
                      len(active), left, talking, self.team)  # fmt: skip
        pk, buf, n_uniq = self._packets(inbox, on_field)
        if len(NAMES.names) != self._n_names:
            self._wire_roles = np.array([role_code(n) for n in NAMES.names], dtype=np.int64)
            self._n_names = len(NAMES.names)
            self._fixed = None
        fixed = self._fixed
        if fixed is None:
            t = self.tables
            fixed = self._fixed = (
                self.cfg, self.sf, self.si, self.hf, self.hi, self.pm, self.mates, self.inp,
                self.active_mask, t.ints, t.floats, self.codes, self.plan_i, self.plan_f,
                self.roles, self.targets, self.gt, self.skill, self.ws, self.out, self.due,
                self.said, self.sends, self.members, self.io, self.fl, self._urows, self._rows,
                self._wire_roles, self.wire, *self._arrays,
            )  # fmt: skip
        due = self._no_due if net_due is None else net_due
        if self.split:
            left, n_sent, n_kick, bad = _split(*fixed, pk, buf, due)
        else:
            left, n_sent, n_kick, bad = team_frame(*fixed, pk, buf, due)
        if n_uniq:
            counts = self._counts
            counts["ok"] += n_uniq - bad
            if bad:
                tally = self.io[IO_TALLY : IO_TALLY + len(codec.REASONS)].tolist()
                for k, reason in enumerate(codec.REASONS[1:], 1):
                    counts[reason] += tally[k]
        sent: list[tuple[int, bytes]] = []
        if n_sent:
            wire = self.wire
            for k, i in enumerate(self.io[IO_SENT : IO_SENT + n_sent].tolist()):
                if i < 0:  # the reference's own error
                    encode(said_message(self.said[self._row_of[-1 - i]].tolist()))
                    raise AssertionError("codec.encode refused what encode takes")
                sent.append((i, wire[k].tobytes()))
        kicks = self.io[IO_KICKS : IO_KICKS + n_kick].tolist() if n_kick else []
        return left, sent, kicks

    def _packets(self, inbox: dict[int, list[bytes]],
                 on_field: Sequence[bool]) -> tuple[np.ndarray, bytes, int]:  # fmt: skip
        """The packets the team's robots on the field hear, as ``_hear_all`` reads them, and
        how many distinct ones (each decoded once a frame, as ``TeamDecoder`` does)."""
        uniq: dict[bytes, int] = {}
        pairs: list[int] = []
        for i in self._robots:
            got = inbox.get(i)
            if got and on_field[i]:
                for p in got:
                    k = uniq.get(p)
                    if k is None:
                        k = uniq[p] = len(uniq)
                    pairs += (i, k)
        if not uniq:
            return self._no_pk, self._no_buf, 0
        n = len(pairs) // 2
        if n > len(self._rows):
            self._rows = np.zeros((2 * n, fb.N_ROW))
            self._urows = np.zeros((2 * n, fb.N_ROW))
            self._fixed = None
        pk = np.array([len(uniq), n, *map(len, uniq), *pairs], dtype=np.int64)
        return pk, b"".join(uniq), len(uniq)


def team_bank(decoder: TeamDecoder, playbook: Playbook, config: BrainConfig,
              number: int) -> TeamBank:  # fmt: skip
    """The bank of ``decoder``'s team with a free row for ``number`` (kept on the decoder,
    as ``team_rows``)."""
    banks: list[TeamBank] = decoder.shared.setdefault("banks", [])  # type: ignore[assignment]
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
    d = _decision(o)
    packet = encode(said_message(said)) if said is not None else None
    return Output(target=d.target, kick=d.kick, message=packet, decision=d)


def _decision(o: list[float]) -> Decision:
    """The ``Decision`` of a decision row (``coordination.fast.brain.O_*``)."""
    names = NAMES.names
    return Decision((o[0], o[1], o[2]), names[int(o[3])], names[int(o[4])], names[int(o[5])],
                    o[6] != 0.0, o[7] != 0.0, o[8] != 0.0, (o[9], o[10]), o[11],
                    o[12])  # fmt: skip


def decision_codes(d: Decision) -> tuple[int, int, bool, bool]:
    """What the metrics count of ``d`` (``D_*``): its role and formation as ``NAMES``
    codes, whether it chases and whether it is in the fail-safe."""
    return NAMES.code(d.role), NAMES.code(d.formation), d.chasing, d.backup


class Decisions(Sequence):
    """``Match.decisions`` on the fast path: robot i's ``Decision`` or None. A robot of a
    ``TeamBank`` has its decision in the bank's ``out`` row, made into a ``Decision`` only
    when read (``kinds[i]`` says which: ``K_BANK``); any other is stored as it is given.
    ``codes`` holds what the metrics count of every robot's decision (``D_*``; ``counted``)."""

    def __init__(self, n: int) -> None:
        self.kinds = np.full(n, K_NONE, dtype=np.int64)
        self.codes = np.zeros((n, 4))
        self._stored: list[Decision | None] = [None] * n
        self._banked: list[tuple[np.ndarray, int] | None] = [None] * n
        self._stale: list[int] = []

    def bank(self, i: int, out: np.ndarray, row: int) -> None:
        """Robot ``i``'s decisions come from ``out[row]`` while ``kinds[i]`` is K_BANK."""
        self._banked[i] = (out, row)

    def __len__(self) -> int:
        return len(self._stored)

    def __getitem__(self, i):  # type: ignore[no-untyped-def, override]
        if isinstance(i, slice):
            return [self[k] for k in range(*i.indices(len(self)))]
        kind = self.kinds[i]
        if kind == K_BANK:
            out, row = self._banked[i]  # type: ignore[misc]
            return _decision(out[row].tolist())
        return self._stored[i] if kind == K_STORED else None

    def __setitem__(self, i: int, d: Decision | None) -> None:
        self._stored[i] = d
        if d is None:
            self.kinds[i] = K_NONE
        else:
            self.kinds[i] = K_STORED
            self._stale.append(i)  # its codes are worked out when counted

    def counted(self) -> tuple[np.ndarray, np.ndarray]:
        """``kinds`` and ``codes``, the codes of the decisions stored since the last call
        worked out now."""
        for i in self._stale:
            d = self._stored[i]
            if self.kinds[i] == K_STORED and d is not None:
                self.codes[i] = decision_codes(d)
        self._stale.clear()
        return self.kinds, self.codes

    def __iter__(self):  # type: ignore[no-untyped-def]
        return (self[i] for i in range(len(self)))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Sequence) and list(self) == list(other)

    __hash__ = None  # type: ignore[assignment]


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
