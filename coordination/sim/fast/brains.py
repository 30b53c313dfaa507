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
from coordination.fast import JIT_ENABLED, jit
from coordination.fast import brain as fb
from coordination.messages import TeamMessage, encode
from coordination.roles import DEFENDER as DEFENDER_ROLE
from coordination.sim.controller import Controller, Inputs, Output, TeamDecoder
from coordination.sim.fast.skills import approach, ready_to_kick, search_turn
from playbook.evaluate import LazyPlan
from playbook.model import Playbook
from playbook.situation import Situation

ENABLED = JIT_ENABLED
NAMES = fb.NAMES


def fast_brain(team: int, number: int, playbook: Playbook, config: BrainConfig,
               decoder: TeamDecoder, numbers: Iterable[int]) -> Controller | None:  # fmt: skip
    """The compiled brain of robot ``number`` of ``team`` (``numbers``: its team's player
    numbers), or None when the path is off or the brain has no compiled copy
    (``coordination.fast.brain.unsupported``): the caller then plays ``PlaybookBrain``."""
    if not ENABLED or not isinstance(playbook, Playbook) or fb.unsupported(config, numbers):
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
def _post(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
          pm: np.ndarray, mates: np.ndarray, inp: np.ndarray, active: np.ndarray,
          plan_i: np.ndarray, plan_f: np.ndarray, roles: np.ndarray, targets: np.ndarray,
          gt: np.ndarray, skill: np.ndarray, ws: np.ndarray, out: np.ndarray,
          may_send: bool, said: np.ndarray) -> bool:  # fmt: skip
    """Decide with the playbook's answer, then (``may_send``) ask the send policy and, when it
    says so, write the message into ``said`` and count it sent. Returns whether it sends."""
    fb.decide_post(cfg, sf, si, hf, hi, pm, mates, inp, active, plan_i, plan_f, roles,
                   targets, gt, skill, ws, out)  # fmt: skip
    if may_send and fb.should_send(cfg, sf, si, hf, hi, inp, active, mates):
        fb.message(cfg, sf, si, inp, said)
        fb.sent(cfg, sf, si, said, inp[fb.X_NOW])
        return True
    return False


class FastBrainController:
    """``BrainController(PlaybookBrain(team, number, playbook, config, skills=SIM_SKILLS))``,
    compiled."""

    def __init__(self, team: int, number: int, playbook: Playbook, config: BrainConfig,
                 decoder: TeamDecoder) -> None:  # fmt: skip
        self.team, self.number = team, number
        self.playbook = playbook
        self.goalie = playbook.goalie_number if playbook.goalie is not None else None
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
        self.roles = np.zeros(16, dtype=np.int64)
        self.targets = np.zeros((16, 5))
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
        g = inputs.game
        _pre(self.cfg, self.sf, self.si, self.hf, self.hi, self.pm, self.mates, self.inp,
             self._active_mask, self.rows, n, self.skill)  # fmt: skip
        self._plan(g.state, g.since_kickoff, g.now)
        sends = _post(self.cfg, self.sf, self.si, self.hf, self.hi, self.pm, self.mates,
                      self.inp, self._active_mask, self.plan_i, self.plan_f, self.roles,
                      self.targets, self.gt, self.skill, self.ws, self.out, inputs.may_send,
                      self.said)  # fmt: skip
        o = self.out.tolist()
        names = NAMES.names
        d = Decision((o[0], o[1], o[2]), names[int(o[3])], names[int(o[4])], names[int(o[5])],
                     o[6] != 0.0, o[7] != 0.0, o[8] != 0.0, (o[9], o[10]), o[11], o[12])  # fmt: skip
        packet = encode(said_message(self.said.tolist())) if sends else None
        return Output(target=d.target, kick=d.kick, message=packet, decision=d)

    def _plan(self, state: str, since_kickoff: float, now: float) -> None:
        """The playbook's answer to this frame's situation, into the plan arrays (the formation
        debounced in PLAYING)."""
        sf, si = self.sf, self.si
        playing = state == "PLAYING"
        fp, ga = int(si[fb.I_FIELD_PLAYERS]), bool(si[fb.I_GOALIE_ACTIVE])
        if playing:
            situation = Situation(float(sf[fb.F_BALL_X]), float(sf[fb.F_BALL_Y]), state, fp, ga,
                                  since_kickoff, float(sf[fb.F_LOST_FOR]), now)  # fmt: skip
        else:
            situation = Situation(0.0, 0.0, state, fp, ga, since_kickoff, 0.0, now)
        plan = LazyPlan(self.playbook, situation)
        code = NAMES.code
        if playing:
            forced = fb.debounce(self.cfg, sf, si, code(plan.chosen), now)
            if forced >= 0:
                plan = LazyPlan(self.playbook, situation, formation=NAMES.names[forced])
        goalie = plan.goalie_target()
        n = len(plan.roles)
        self.plan_i[:] = (code(plan.name), code(plan.chosen), plan.assign == "chase_time", n,
                          goalie is not None)  # fmt: skip
        self.plan_f[0] = plan.hold
        if goalie is not None:
            self.gt[:] = (code(goalie.role), code(goalie.sub_role), goalie.x, goalie.y,
                          goalie.heading)  # fmt: skip
        if state not in ("READY", "PLAYING") or (playing and self._is_goalie):
            return
        if n > len(self.roles):
            self.roles = np.zeros(n, dtype=np.int64)
            self.targets = np.zeros((n, 5))
        for i in range(n):
            self.roles[i] = code(plan.roles[i])
            t = plan.target(i)
            self.targets[i] = (code(t.role), code(t.sub_role), t.x, t.y, t.heading)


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
