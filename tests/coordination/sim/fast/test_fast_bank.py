"""``TeamBank.decide`` (a team's compiled brains in one call, its packets decoded and encoded
by ``coordination.fast.codec``) against the reference controllers, frame by frame, and
``Decisions`` (``Match.decisions`` made only when read)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from coordination.sim.controller import TeamDecoder

ROOT = Path(__file__).resolve().parents[4]


class _Batched:
    """The reference controller; its inputs and outputs kept for a team's batched step."""

    def __init__(self, ref, frame: list, index: int) -> None:
        self.ref, self.frame, self.index = ref, frame, index

    def step(self, inputs):
        out = self.ref.step(inputs)
        self.frame.append((self.index, inputs, out))
        return out


def _scenario(name: str):
    from coordination.sim.scenario import load

    return load(str(ROOT / "scenarios" / f"{name}.yaml"))


def _bank_check(bank, arrays, n: int, got: list) -> int:
    """One frame of ``bank`` on the inputs the reference controllers got; returns packets."""
    from coordination.sim.fast.world import STILL, TARGET

    views, frames, fallen, on, mode, asked, decisions = arrays
    on[:], mode[:] = 0, -1
    inbox, due = {}, np.zeros(16, dtype=np.bool_)
    for i, inputs, _ in got:
        p = inputs.perceived
        views[i] = (*p.pose, *p.ball, p.ball_age)
        frames[i], fallen[i], on[i] = p.ball_frames, p.fallen, 1
        inbox[i] = list(inputs.heard)
        due[i] = inputs.may_send
    g = got[0][1].game
    fields = (g.now, g.state, g.since_kickoff, g.kickoff_ours, g.active, g.unexpected,
              g.budget_left, g.seconds_left)  # fmt: skip
    left, sent, kicks = bank.decide(fields, inbox, on.tolist(), due, 1000.0, True)
    outs = {i: out for i, _, out in got}
    for i in range(n):
        if i in outs:
            assert decisions[i] == outs[i].decision
            assert mode[i] == TARGET and tuple(asked[i].tolist()) == outs[i].target
        elif bank._row_of.get(i) is not None:
            assert decisions[i] is None and mode[i] == STILL
    assert kicks == [i for i, o in outs.items() if o.kick]
    assert sent == [(i, o.message) for i, o in outs.items() if o.message is not None]
    assert left == 1000.0 - len(sent)
    return len(sent)


@pytest.mark.parametrize("name", ["spl-message-budget", "total-breakdown", "loss-30"])
def test_a_team_stepped_in_one_compiled_call_as_the_reference(name):
    """Every frame of a reference match, each playbook team also stepped by a ``TeamBank``
    on the same inputs (a robot's network slot is its index, due when it may send): the
    same decisions, walk targets, kicks and packet bytes, the budget less one a packet,
    the decoder counting what the reference's counted."""
    from coordination.sim.fast.brains import Decisions, FastBrainController
    from coordination.sim.match import Match, team_brain_config
    from coordination.sim.reference import reference_path

    sc = _scenario(name).with_minutes(0.5)
    with reference_path():
        match = Match(sc)
        match.reset()
    n = match.n
    arrays = (np.zeros((n, 6)), np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.bool_),
              np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64), np.zeros((n, 3)),
              Decisions(n))  # fmt: skip
    frames, banks, decoders, refs = [[], []], {}, [TeamDecoder(0), TeamDecoder(1)], {}
    for i, s in enumerate(match.robots):
        team = sc.teams[s.team]
        if team.policy == "playbook":
            c = FastBrainController(s.team, s.number, team.playbook, team_brain_config(team),
                                    decoders[s.team])  # fmt: skip
            banks.setdefault(s.team, []).append((i, c.slot, i))
            refs[s.team] = match.controllers[i]._decoder.decoder
            match.controllers[i] = _Batched(match.controllers[i], frames[s.team], i)
    for team, members in banks.items():
        _bank_of(decoders[team]).attach(members, *arrays)
    sent = 0
    with reference_path():
        while not match.step():
            for team in banks:
                if frames[team]:
                    sent += _bank_check(_bank_of(decoders[team]), arrays, n,
                                        frames[team])  # fmt: skip
                    frames[team].clear()
    assert sent > 0
    for team in banks:
        assert decoders[team].decoder.stats == refs[team].stats


def _bank_of(decoder):
    (bank,) = decoder.shared["banks"]
    return bank


def test_decisions_are_made_when_read_and_stored_otherwise():
    from coordination.brain import Decision
    from coordination.fast import brain as fb
    from coordination.sim.fast.brains import K_BANK, NAMES, Decisions

    d = Decisions(3)
    assert list(d) == [None, None, None] and len(d) == 3
    out = np.zeros((2, fb.N_OUT))
    out[1, : fb.O_TH + 1] = (1.0, -2.0, 0.5)
    out[1, fb.O_ROLE], out[1, fb.O_FORM] = NAMES.code("CHASER"), NAMES.code("Normal")
    out[1, fb.O_CHASING], out[1, fb.O_CT] = 1.0, math.inf
    d.bank(2, out, 1)
    d.kinds[2] = K_BANK
    mine = Decision((0.0, 0.0, 0.0), "GOALIE", "", "Normal", False, False, True, (0.0, 0.0), 1.0)
    d[0] = mine
    assert d[0] is mine and d[1] is None and d[-1] == d[2]
    assert d[2].role == "CHASER" and d[2].formation == "Normal" and d[2].chasing
    assert d[2].target == (1.0, -2.0, 0.5) and d[2].chase_time == math.inf
    assert d == [mine, None, d[2]] and d[:2] == [mine, None]
    kinds, codes = d.counted()
    assert tuple(codes[0].tolist()) == (NAMES.code("GOALIE"), NAMES.code("Normal"), 0.0, 1.0)
    assert kinds.tolist() == [0, 2, 1]  # K_STORED, K_NONE, K_BANK
    d[0] = None
    assert d[0] is None


@pytest.mark.skipif(not __import__("coordination.fast").fast.JIT_ENABLED, reason="JIT off")
def test_a_team_bank_does_not_outlive_its_match():
    """A sweep worker plays match after match: each match's banks (half a megabyte of
    arrays each) must go with it, not stay in a registry keyed on their own decoder."""
    import gc
    import weakref

    from coordination.sim.fast.brains import FastBrainController, TeamRows
    from coordination.sim.match import Match

    match = Match(_scenario("five-a-side").with_minutes(0.05))
    match.reset()
    match.run()
    banks = {id(c.bank): c.bank for c in match.controllers if isinstance(c, FastBrainController)}
    assert len(banks) == 2
    gone = [weakref.ref(b) for b in banks.values()]
    gone += [weakref.ref(b.rows) for b in banks.values()]
    assert all(isinstance(r(), TeamRows) for r in gone[2:])
    del match, banks
    gc.collect()
    assert [r() for r in gone] == [None] * 4
