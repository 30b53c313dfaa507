"""Scenario files: the shipped ones load, and bad ones fail at their line and column."""

import math
from pathlib import Path

import pytest

from coordination.sim import scenario as scenarios
from playbook.io.errors import PlaybookError

ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"

GOOD = """\
format: 1
name: t
seed: 3
match: {minutes: 2, physics_hz: 60, decision_hz: 30}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    thresholds:
      chaser: {epsilon: 0.4, delta: 1.2, lambda: 1.2}
    network:
      send_rate_hz: 6
      loss: 0.1
      burst: {p_good_to_bad: 0.1, p_bad_to_good: 0.3}
      budget: 600
      timeline:
        - {from: 60, to: 120, breakdown: true}
        - {from: 30, deaf: 3}
        - {from: 10, to: 20, mute: 2}
        - {from: 40, to: 50, loss: 0.8}
  away: {policy: simple, players: 3}
penalties:
  - {team: home, player: 3, at: 40, seconds: 30}
ball:
  - {at: 20, place: [2.5, 1.7]}
perception: {max_range_m: 3.0}
"""


def load(text: str):
    return scenarios.loads(text, "s.yaml", base=SCENARIOS)


def problems(text: str) -> list[tuple[int, int, str]]:
    with pytest.raises(PlaybookError) as exc:
        load(text)
    return [(p.line, p.column, p.message) for p in exc.value.problems]


@pytest.mark.parametrize("path", sorted(SCENARIOS.glob("*.yaml")), ids=lambda p: p.name)
def test_every_shipped_scenario_loads(path):
    sc = scenarios.load(path)
    assert sc.name == path.stem
    assert sc.home.players and sc.away.players


def test_required_scenarios_are_shipped():
    names = {p.stem for p in SCENARIOS.glob("*.yaml")}
    assert {"perfect-comm", "loss-30", "burst-loss-60", "total-breakdown", "deaf-robot",
            "spl-message-budget", "kickoff-play", "goal-box-defence", "lost-ball"} <= names  # fmt: skip


def test_a_good_scenario_becomes_the_model():
    sc = load(GOOD)
    assert sc.seed == 3 and sc.match.seconds == 120.0
    assert sc.field.name == "nao2008"
    assert sc.home.players == (1, 2, 3, 4) and sc.away.players == (1, 2, 3)
    assert sc.away.policy == "simple" and sc.away.playbook is None
    assert sc.home.brain.chaser_thresholds.lambda_ == 1.2
    net = sc.home.network
    assert net.loss == 0.1 and net.budget == 600 and net.burst.p_bad_to_good == 0.3
    assert [(w.start_s, w.end_s) for w in net.breakdowns] == [(60.0, 120.0)]
    assert net.deaf[0].player == 3 and net.deaf[0].window.end_s == math.inf
    assert net.mute[0].player == 2
    assert [(c.start_s, c.end_s, c.loss) for c in sc.home.loss_changes] == [(40.0, 50.0, 0.8)]
    assert sc.penalties[0].team == 0 and sc.penalties[0].player == 3
    assert sc.ball_placements[0].x == 2.5
    assert dict(sc.perception) == {"max_range_m": 3.0}


@pytest.mark.parametrize(
    ("old", "new", "where", "words"),
    [
        # unknown keys, with a suggestion
        ("seed: 3", "sed: 3", (3, 1), "unknown key 'sed' (did you mean 'seed'?)"),
        (
            "    players: [1, 2, 3, 4]",
            "    players: [1, 2, 3, 4]\n    decidr: seed",
            (9, 5),
            "unknown key 'decidr' (did you mean 'decider'?)",
        ),
        # bad numbers
        ("minutes: 2,", "minutes: two,", (4, 18), "expected a number"),
        ("minutes: 2,", "minutes: -1,", (4, 18), "must be > 0.0"),
        ("loss: 0.1", "loss: 1.5", (13, 13), "must be >= 0.0 and <= 1.0"),
        ("epsilon: 0.4", "epsilon: 2.0", (10, 15), "epsilon < delta"),
        ("physics_hz: 60", "physics_hz: 50", (4, 33), "whole multiple of decision_hz"),
        # bad robot numbers
        ("players: [1, 2, 3, 4]", "players: [1, 2, 9]", (8, 21), "must be >= 1 and <= 4"),
        ("players: [1, 2, 3, 4]", "players: [1, 2, 2]", (8, 21), "listed twice"),
        ("{from: 30, deaf: 3}", "{from: 30, deaf: 5}", (18, 28), "player 5 is not in the team"),
        ("player: 3, at: 40", "player: 7, at: 40", (23, 26), "player 7 is not in the home team"),
        # other mistakes
        (
            "{from: 60, to: 120, breakdown: true}",
            "{from: 60, to: 50, breakdown: true}",
            (17, 26),
            "must be after 'from'",
        ),
        ("playbook: nbites2008", "playbook: nbites2009", (7, 15), "no playbook 'nbites2009'"),
        ("policy: simple", "policy: smart", (21, 18), "unknown 'smart'"),
        ("place: [2.5, 1.7]", "place: [9.5, 1.7]", (25, 22), "must be >= -3.0 and <= 3.0"),
        # issue #10: the send policy the network names, the fail-safe and hysteresis settings
        ("budget: 600", "budget: 600\n      pacing: psychic", (16, 15), "unknown pacing 'psychic'"),
        (
            "    players: [1, 2, 3, 4]",
            "    players: [1, 2, 3, 4]\n    brain: {fail_safe: panic}",
            (9, 24),
            "unknown fail_safe 'panic'",
        ),
        (
            "    players: [1, 2, 3, 4]",
            "    players: [1, 2, 3, 4]\n    brain: {role_debounce_s: -1}",
            (9, 30),
            "must be >= 0.0",
        ),
        (
            "    players: [1, 2, 3, 4]",
            "    players: [1, 2, 3, 4]\n    brain: {predict_mates: maybe}",
            (9, 28),
            "expected true or false",
        ),
    ],
)
def test_problems_are_located(old, new, where, words):
    assert old in GOOD
    found = problems(GOOD.replace(old, new, 1))
    assert any((ln, col) == where and words in msg for ln, col, msg in found), found


def test_an_unknown_policy_is_the_only_problem_reported():
    found = problems(GOOD.replace("policy: simple", "policy: smart"))
    assert len(found) == 1


def test_missing_required_keys_are_named():
    found = problems("format: 1\nname: x\n")
    assert any("missing required key 'teams'" in msg for _, _, msg in found)


def test_problems_name_the_file_line_and_column():
    with pytest.raises(PlaybookError) as exc:
        scenarios.loads(GOOD.replace("seed: 3", "seed: -3"), "bad.yaml", base=SCENARIOS)
    assert str(exc.value.problems[0]).startswith("bad.yaml:3:7: seed: must be >= 0")


def test_a_broken_playbook_is_reported_in_its_own_file(tmp_path):
    (tmp_path / "broken.yaml").write_text("format: 1\nname: broken\n")
    text = GOOD.replace("playbook: nbites2008", "playbook: broken.yaml")
    with pytest.raises(PlaybookError) as exc:
        scenarios.loads(text, "s.yaml", base=tmp_path)
    files = {p.file for p in exc.value.problems}
    assert "s.yaml" in files and any(f.endswith("broken.yaml") for f in files)


def test_hostile_yaml_is_refused_not_executed():
    found = problems("format: 1\nname: !!python/object/apply:os.system ['echo hi']\n")
    assert found and found[0][0] == 2


def test_cannot_read_is_a_problem_too(tmp_path):
    with pytest.raises(PlaybookError) as exc:
        scenarios.load(tmp_path / "missing.yaml")
    assert "cannot read" in str(exc.value)


def test_a_retired_brain_key_is_located_and_names_the_new_one(tmp_path):
    text = (
        "format: 1\nname: x\nteams:\n  home:\n    playbook: nbites2008\n    players: 2\n"
        "    brain: {dead_teammate_timeout_s: 3}\n  away: {policy: simple, players: 2}\n"
    )
    with pytest.raises(PlaybookError) as exc:
        scenarios.loads(text, "old.yaml")
    (p,) = exc.value.problems
    assert (p.file, p.line, p.column) == ("old.yaml", 7, 13)
    assert "retired" in p.message and "'mate_timeout_s'" in p.message


def test_every_brain_parameter_of_the_table_is_a_scenario_key():
    from coordination.params import section

    rows = [p for p in section("brain") if p.name != "decider"]
    brain = ", ".join(f"{p.name}: {p.range[1]}" for p in rows)
    text = (
        "format: 1\nname: x\nteams:\n  home:\n    playbook: nbites2008\n    players: 2\n"
        f"    brain: {{{brain}}}\n  away: {{policy: simple, players: 2}}\n"
    )
    config = scenarios.loads(text, "all.yaml").home.brain
    assert [getattr(config, p.name) for p in rows] == [p.range[1] for p in rows]


def test_send_policy_and_fail_safe_keys_reach_the_model():
    sc = load(GOOD.replace("budget: 600", "budget: 600\n      pacing: even", 1).replace(
        "    players: [1, 2, 3, 4]", "    players: [1, 2, 3, 4]\n    decider: forecast\n"
        "    brain: {fail_safe: seed, assign_stay_bonus_m: 0.2, predict_mates: false}", 1))  # fmt: skip
    assert sc.home.network.policy == "even"
    b = sc.home.brain
    assert (b.fail_safe, b.decider, b.assign_stay_bonus_m, b.predict_mates) == (
        "seed", "forecast", 0.2, False)  # fmt: skip
    default = load(GOOD)
    # No policy named and a budget set: the best one; no fail-safe named: zones.
    assert default.home.network.policy == "urgent" and default.home.brain.fail_safe == "zones"


def test_a_shorter_match_gets_its_share_of_the_budget():
    sc = load(GOOD)  # 2 minutes, 600 messages
    assert sc.with_minutes(1.0).home.network.budget == 300
    assert sc.with_minutes(0.5).home.network.budget == 150
    assert sc.with_minutes(1.0).away.network.budget is None
