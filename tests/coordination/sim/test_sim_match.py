"""Whole matches: determinism, the seed's "one chaser" with perfect communication, the
fail-safe in a total breakdown, and the step / snapshot contract a live view relies on."""

import json
import math
from dataclasses import replace
from pathlib import Path

import pytest

from coordination.sim import scenario as scenarios
from coordination.sim.match import Match, report_json
from coordination.situational import backup_position
from playbook.evaluate import LazyPlan, evaluate
from playbook.io import load as load_playbook
from playbook.situation import Situation

ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"


def scenario(name: str, minutes: float, seed: int | None = None):
    sc = scenarios.load(SCENARIOS / f"{name}.yaml").with_minutes(minutes)
    return sc if seed is None else sc.with_seed(seed)


def play(sc, **kw) -> dict:
    m = Match(sc, **kw)
    m.reset()
    return m.run()


def without_wall(report: dict) -> dict:
    return {k: v for k, v in report.items() if k not in ("wall_seconds", "realtime_factor")}


@pytest.fixture(scope="module")
def perfect_comm_report():
    return play(scenario("perfect-comm", 1.5))


def test_same_seed_same_report_byte_for_byte():
    sc = scenario("loss-30", 0.5)
    a, b = play(sc), play(sc)
    assert report_json(without_wall(a)) == report_json(without_wall(b))
    assert a["sim_seconds"] == pytest.approx(30.0)


def test_a_different_seed_gives_a_different_match():
    a = play(scenario("loss-30", 0.5, seed=1))
    b = play(scenario("loss-30", 0.5, seed=2))
    assert without_wall(a) != without_wall(b)


def test_the_report_has_the_documented_keys(perfect_comm_report):
    r = perfect_comm_report
    for key in ("sim_seconds", "wall_seconds", "realtime_factor", "chasers",
                "role_switches_per_minute", "goals", "illegal_defender_seconds", "messages",
                "backup_position_seconds"):  # fmt: skip
        assert key in r
    for team in ("home", "away"):
        assert set(r["chasers"][team]) == {"0", "1", "2+", "ball_unknown"}
        assert sum(r["chasers"][team].values()) == pytest.approx(1.0, abs=1e-5)
    assert {"sent", "delivered", "dropped"} <= set(r["messages"])
    json.dumps(r)  # JSON-ready


def test_perfect_comm_has_one_chaser_nearly_all_the_time(perfect_comm_report):
    home = perfect_comm_report["chasers"]["home"]
    assert home["2+"] < 0.02
    assert home["0"] < 0.02
    assert home["1"] > 0.9
    m = perfect_comm_report["messages"]["home"]
    assert m["dropped"] == 0 and m["delivered"] + m["in_flight"] == 3 * m["sent"]


def with_fail_safe(sc, kind: str):
    return replace(sc, home=replace(sc.home, brain=replace(sc.home.brain, fail_safe=kind)))


def test_total_breakdown_every_field_robot_reaches_a_distinct_backup_position():
    # The seed's fail-safe, the reference: everyone stands on its own backup position.
    sc = with_fail_safe(scenario("total-breakdown", 1.2), "seed")
    r = play(sc)
    players = sc.home.players
    field_players = [n for n in players if n != 1]
    assert r["backup_reached"]["home"] == field_players
    spots = {backup_position(n, sc.field) for n in field_players}
    assert len(spots) == len(field_players)
    assert r["backup_position_seconds"]["home"] > 0
    assert r["messages"]["home"]["dropped"] > 0


def test_step_snapshot_and_knobs():
    sc = scenario("perfect-comm", 2.0)
    m = Match(sc)
    snap = m.reset(seed=5)
    assert snap.state == "INITIAL" and snap.time == 0.0
    assert {(r.team, r.number) for r in snap.robots} == {(0, n) for n in sc.home.players} | {
        (1, n) for n in sc.away.players
    }
    # A live view breaks the network: once play is on, the field players fall back to the
    # fail-safe after its timeout, and the snapshot shows it.
    m.set_breakdown(True)
    while not any(r.backup for r in m.snapshot().robots):
        assert not m.step()
        assert m.time < 60.0
    # Nothing was ever heard, so the fail-safe starts with play.
    assert m.time >= sc.match.initial_seconds + sc.match.ready_seconds + sc.match.set_seconds
    snap = m.snapshot()
    assert all(r.number != 1 and r.team == 0 for r in snap.robots if r.backup)
    assert snap.delivered == ()  # robots still send, but nothing gets through
    m.set_breakdown(False)
    m.set_loss(0.5)
    m.set_deaf(2, True)
    m.set_mute(3, True)
    with pytest.raises(ValueError):
        m.set_loss(0.5, team=1)  # the simple opponent has no network
    while not m.step():
        pass
    assert m.done and m.snapshot().state == "FINISHED"
    assert m.step()  # stays finished


def test_real_time_mode_paces_frames_by_the_clock():
    sc = scenario("perfect-comm", 0.5)
    m = Match(sc)
    now = [0.0]
    naps = []
    frames = []

    def sleep(s):
        naps.append(s)
        now[0] += s

    report = m.play(frames.append, speed=2.0, clock=lambda: now[0], sleep=sleep,
                    should_stop=lambda: len(frames) >= 60)  # fmt: skip
    assert len(frames) == 60 and frames[-1].frame == 60
    # 60 frames of 1/30 s at twice real time: one simulated second in half a wall second.
    assert now[0] == pytest.approx(60 / 30 / 2.0)
    assert report["sim_seconds"] == pytest.approx(2.0)


def test_replay_records_every_decision_frame():
    sc = scenario("perfect-comm", 0.5)
    m = Match(sc, record=True)
    m.reset()
    m.run()
    frames = m.replay.frames
    assert len(frames) == m.frame
    playing = [f for f in frames if f["state"] == "PLAYING"]
    assert playing and all("robots" in f and "ball" in f for f in frames)
    assert any(f["sent"] for f in playing) and any(f["delivered"] for f in playing)
    robot = playing[-1]["robots"][0]
    assert {"pose", "role", "chase", "target", "est"} <= set(robot)


def test_scheduled_penalty_takes_a_robot_off_for_its_time():
    text = (SCENARIOS / "perfect-comm.yaml").read_text()
    text += "penalties:\n  - {team: home, player: 3, at: 15, seconds: 10}\n"
    sc = scenarios.loads(text, "pen.yaml", base=SCENARIOS).with_minutes(0.6)
    m = Match(sc)
    m.reset()
    seen = []
    while not m.step():
        r = next(r for r in m.snapshot().robots if r.team == 0 and r.number == 3)
        seen.append((m.time, r.penalized))
    off = [t for t, p in seen if p]
    assert off[0] == pytest.approx(15.0, abs=0.05)
    assert off[-1] - off[0] == pytest.approx(10.0, abs=0.1)


@pytest.mark.parametrize(
    "situation",
    [
        Situation(0.5, 0.3),
        Situation(-2.7, 0.2),  # in the own goal box: Goalbox
        Situation(1.0, -1.0, ball_lost_for=7.0, game_time=33.0),  # Finder, roaming
        Situation(0.0, 0.0, game_state="READY", since_kickoff=0.0),
        Situation(0.2, 0.1, since_kickoff=3.0, field_players=2, goalie_active=False),
    ],
)
def test_plan_view_answers_as_evaluate_does(situation):
    pb = load_playbook(ROOT / "strategies" / "nbites2008.yaml")
    plan = evaluate(pb, situation)
    view = LazyPlan(pb, situation)
    assert view.name == plan.formation and view.strategy == plan.strategy
    targets = [view.target(i) for i in range(len(view.slots))]
    if view.goalie_target() is not None:
        targets.append(view.goalie_target())
    assert tuple(targets) == plan.targets


def test_realtime_factor_is_reported():
    r = play(scenario("perfect-comm", 0.3))
    assert r["wall_seconds"] > 0 and math.isfinite(r["realtime_factor"])
    assert r["realtime_factor"] == pytest.approx(r["sim_seconds"] / r["wall_seconds"], rel=1e-3)


def test_zone_fail_safe_sends_one_robot_to_the_ball_more_often_than_the_seeds():
    sc = scenario("total-breakdown", 1.5)
    seed, zones = play(with_fail_safe(sc, "seed")), play(with_fail_safe(sc, "zones"))
    assert zones["backup_position_seconds"]["home"] > 0
    assert zones["one_chaser_ball_known"]["home"] > seed["one_chaser_ball_known"]["home"] + 0.2
