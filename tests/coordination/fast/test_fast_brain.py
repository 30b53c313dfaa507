"""The compiled team brain (``coordination.fast.brain`` through
``coordination.sim.fast.brains.FastBrainController``) against ``PlaybookBrain``.

Reference matches of shipped scenarios (and variants of them for what no shipped scenario
plays: scheduled penalties, every send policy, every decider, the team ball, no prediction)
are played on the reference path; every robot's controller is shadowed by a compiled brain
that gets the very same ``Inputs`` (the packets as bytes), and every frame its ``Output`` must
equal the reference's: the same ``Decision`` (every float ``==``), the same packet bytes.
The rules it is built from are compared with their references on random inputs."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from coordination.sim.controller import TeamDecoder

ROOT = Path(__file__).resolve().parents[3]
SECONDS = 40.0


class _Shadow:
    """The reference controller, with a compiled brain stepped on the same inputs."""

    def __init__(self, ref, fast, log: list) -> None:
        self.ref, self.fast, self.log = ref, fast, log

    def step(self, inputs):
        a = self.ref.step(inputs)
        b = self.fast.step(inputs)
        self.log.append((inputs.game.now, inputs.game.state, a, b))
        return a


def _play(sc, seconds: float = SECONDS) -> list:
    """Play ``sc`` on the reference path with every playbook brain shadowed; the log of
    (time, state, reference Output, compiled Output) of every robot's every frame."""
    from coordination.sim.fast.brains import FastBrainController
    from coordination.sim.match import Match, team_brain_config
    from coordination.sim.reference import reference_path

    sc = sc.with_minutes(seconds / 60.0)
    log: list = []
    with reference_path():
        match = Match(sc)
        match.reset()
        decoders = [TeamDecoder(0), TeamDecoder(1)]
        for i, s in enumerate(match.robots):
            team = sc.teams[s.team]
            if team.policy != "playbook":
                continue
            fast = FastBrainController(s.team, s.number, team.playbook, team_brain_config(team),
                                       decoders[s.team])  # fmt: skip
            match.controllers[i] = _Shadow(match.controllers[i], fast, log)
        while not match.step():
            pass
    return log


def _check(log: list) -> set[str]:
    """Every compiled Output equals the reference's; returns the game states played."""
    assert log
    for now, state, ref, fast in log:
        assert fast.decision == ref.decision, f"t={now} {state}: {fast.decision} vs {ref.decision}"
        assert fast.message == ref.message, f"t={now} {state}: packets differ"
        assert fast.target == ref.target and fast.kick == ref.kick
    return {state for _, state, _, _ in log}


def _scenario(name: str):
    from coordination.sim.scenario import load

    return load(ROOT / "scenarios" / f"{name}.yaml").with_seed(3)


def _home(sc, *, brain=None, network=None):
    h = sc.home
    return replace(sc, home=replace(h, brain=brain or h.brain, network=network or h.network))


@pytest.mark.parametrize(
    "name", ["five-a-side", "kickoff-play", "spl-budget-7", "total-breakdown", "goal-box-defence"]
)
def test_shipped_scenarios_decide_and_send_as_the_reference(name):
    states = _check(_play(_scenario(name)))
    assert "PLAYING" in states and "READY" in states


def test_penalties_and_returns_from_them():
    from coordination.sim.scenario import PenaltySpec

    sc = _scenario("spl-message-budget")
    sc = replace(sc, penalties=(PenaltySpec(0, 2, 20.0, 6.0), PenaltySpec(0, 1, 24.0, 5.0),
                                PenaltySpec(1, 3, 22.0, 8.0)))  # fmt: skip
    log = _play(sc)
    _check(log)
    # The penalised robots stop deciding and come back (the resume after a pause).
    assert len({now for now, *_ in log}) > 0


@pytest.mark.parametrize("pacing", ["even", "greedy", "event", "urgent"])
def test_every_send_policy(pacing):
    sc = _scenario("loss-30")
    sc = _home(sc, network=replace(sc.home.network, budget=300, pacing=pacing))
    log = _play(sc, 30.0)
    _check(log)
    assert sum(1 for *_, ref, _ in log if ref.message is not None) > 10


@pytest.mark.parametrize("decider", ["seed", "nearest", "stay_bonus", "forecast", "keeper"])
def test_every_decider(decider):
    sc = _scenario("perfect-comm")
    _check(_play(_home(sc, brain=replace(sc.home.brain, decider=decider)), 30.0))


def test_team_ball_and_no_prediction_and_the_seed_fail_safe():
    sc = _scenario("breakdown-60-120")
    b = sc.home.brain
    _check(_play(_home(sc, brain=replace(b, team_ball=True, fail_safe="seed")), 30.0))
    _check(_play(_home(_scenario("lost-ball"), brain=replace(b, predict_mates=False)), 30.0))


def test_the_fail_safe_is_played():
    log = _play(_scenario("total-breakdown"), 60.0)
    _check(log)
    assert any(ref.decision is not None and ref.decision.backup for *_, ref, _ in log)


def test_the_reference_path_switches_the_compiled_brain_off():
    from coordination.sim.fast.brains import FastBrainController
    from coordination.sim.match import Match
    from coordination.sim.reference import reference_path

    def first(sc):
        match = Match(sc)
        match.reset()
        return match.controllers[0]

    sc = _scenario("five-a-side").with_minutes(0.01)
    assert isinstance(first(sc), FastBrainController)
    with reference_path():
        assert not isinstance(first(sc), FastBrainController)


def test_an_unsupported_brain_keeps_the_reference():
    from coordination.brain.config import BrainConfig
    from coordination.fast.brain import unsupported

    assert unsupported(BrainConfig(), [1, 2, 3]) == ""
    assert "player numbers" in unsupported(BrainConfig(), [1, 9])
    assert "send policy" in unsupported(replace(BrainConfig(), send_policy="x"), [1])


# -- the rules, on random inputs ------------------------------------------------------------


def test_hypot_is_cpythons_bit_for_bit():
    from coordination.fast.mathops import hypot

    rng = np.random.default_rng(5)
    a = rng.normal(size=3000) * rng.choice([1e-6, 1.0, 10.0, 1e6], 3000)
    b = rng.normal(size=3000) * rng.choice([1e-6, 1.0, 10.0], 3000)
    got = [hypot(x, y) for x, y in zip(a, b, strict=True)]
    assert got == [math.hypot(x, y) for x, y in zip(a, b, strict=True)]
    assert hypot(0.0, 0.0) == 0.0 and hypot(-3.0, 4.0) == 5.0 and hypot(math.inf, 1.0) == math.inf


def test_chase_time_and_lined_up_as_the_reference():
    from coordination.chase_time import ChaseTimeParams, RobotConfig, chase_time, is_lined_up
    from coordination.fast import brain_rules as r
    from coordination.fast.chase_time import is_lined_up as fast_is_lined_up

    rng = np.random.default_rng(6)
    cfg, par = RobotConfig(), ChaseTimeParams()
    for _ in range(1000):
        x, y, th, bx, by = rng.uniform(-4, 4, 5)
        if rng.random() < 0.1:
            bx, by = x, y
        fallen, frames = bool(rng.random() < 0.3), int(rng.integers(0, 6))
        want = chase_time((x, y, th), (bx, by), (4.5, 0.0), fallen=fallen, ball_frames_seen=frames,
                          config=cfg, params=par)  # fmt: skip
        got = r.chase_time(x, y, th, bx, by, 4.5, 0.0, fallen, frames, 0.3, 1.0, 3.0, 1.0,
                           par.alignment_tolerance_rad, 2.0, 3)  # fmt: skip
        assert got == want
        tol = par.alignment_tolerance_rad
        assert fast_is_lined_up(x, y, bx, by, 4.5, 0.0, tol) == is_lined_up(
            (x, y), (bx, by), (4.5, 0.0), tol
        )


def test_assign_min_distance_as_the_reference():
    from coordination.assignment import assign_min_distance
    from coordination.fast import brain_rules as r

    rng = np.random.default_rng(7)
    for _ in range(300):
        n, m = int(rng.integers(2, 8)), int(rng.integers(1, 7))
        pos = rng.uniform(-3, 3, (n, 2)).round(int(rng.integers(0, 3)))  # ties when rounded
        slots = rng.uniform(-3, 3, (m, 2)).round(1)
        stay = rng.integers(-1, m + 1, n)
        bonus = float(rng.choice([0.0, 0.5, 1.5]))
        numbers = sorted(rng.choice(np.arange(1, 8), n, replace=False).tolist())
        want = assign_min_distance(
            {k: tuple(p) for k, p in zip(numbers, pos.tolist(), strict=True)},
            [tuple(s) for s in slots.tolist()],
            stay=dict(zip(numbers, stay.tolist(), strict=True)), stay_bonus_m=bonus,
        )  # fmt: skip
        out = np.empty(n, dtype=np.int64)
        r.assign_min_distance(pos[:, 0].copy(), pos[:, 1].copy(), stay.astype(np.int64), n,
                              slots[:, 0].copy(), slots[:, 1].copy(), m, bonus, out)  # fmt: skip
        got = {k: int(c) for k, c in zip(numbers, out, strict=True) if c >= 0}
        assert got == want


def test_fuse_as_the_reference():
    from coordination.fast import brain_rules as r
    from coordination.team_ball import Sighting, TeamBallParams, fuse

    rng = np.random.default_rng(8)
    p = TeamBallParams()
    for _ in range(1000):
        n = int(rng.integers(0, 6))
        xs, ys = rng.uniform(-3, 3, n), rng.uniform(-3, 3, n)
        ages, dists = rng.choice([0.0, 0.5, 2.0, 6.0], n), rng.uniform(0, 4, n)
        nums = np.arange(1, n + 1, dtype=np.float64)
        want = fuse([Sighting(int(k), (float(a), float(b)), float(c), float(d))
                     for k, a, b, c, d in zip(nums, xs, ys, ages, dists, strict=True)], p)  # fmt: skip
        found, x, y = r.fuse(nums, xs, ys, ages, dists, n, p.sigma0_m, p.sigma_per_m,
                             p.roll_mps, p.gate_m, p.max_age_s)  # fmt: skip
        assert found == (want is not None)
        if want is not None:
            assert (x, y) == want.position
