"""A short match of agent processes on their own vision and Monte Carlo localization: it
plays to the end, its report has every key of a match plus the perception's, and the
localization errors are those of robots that estimate their poses (neither the truth copied
nor a guess)."""

import math

import pytest

from coordination.commands import simulate
from coordination.sim import scenario as scenarios
from coordination.sim.match import Match
from coordination.sim.process_match import ProcessMatch, ProcessMatchConfig

SHORT = """\
format: 1
name: vision-mcl-short
seed: 3
match: {minutes: 0.25, initial_seconds: 1.0, ready_seconds: 5.0, set_seconds: 1.0}
teams:
  home: {playbook: nbites2008, players: [1, 2]}
  away: {policy: simple, players: 2}
"""
FIELD_DIAGONAL_M = math.hypot(6.0, 4.0)  # the 2008 field


@pytest.fixture(scope="module")
def vision_match():
    sc = scenarios.loads(SHORT, "<vision-mcl-short>")
    pm = ProcessMatch(sc, ProcessMatchConfig(agent_wait_s=60.0, perception="vision"))
    report = pm.run()
    return sc, pm, report


def test_the_match_plays_to_the_end_with_every_key_of_a_match(vision_match):
    sc, pm, report = vision_match
    assert pm.crashed == [] and report["sim_seconds"] >= 15.0
    plain = Match(sc)
    plain.reset()
    assert set(report) == set(plain.report()) | {"perception", "localization", "ball_seen"}
    assert report["perception"] == "vision"
    assert set(report["localization"]) == {"home 1", "home 2", "home"}


def test_localization_errors_are_estimates_within_an_independent_bound(vision_match):
    _, _, report = vision_match
    frames = report["sim_seconds"] * 30
    for name in ("home 1", "home 2"):
        loc = report["localization"][name]
        assert loc["frames"] > 0.9 * frames  # every frame on the field measured
        # Bounds from the field, not from a run: a robot that knows nothing is off by
        # about a third of the diagonal on average (two random points); a localized one by
        # far less. Zero would mean the truth leaked into the estimate.
        assert 0.005 < loc["mean_error_m"] < FIELD_DIAGONAL_M / 8
        assert 0.0 < loc["heading_error_mean_rad"] < math.pi / 8
        assert loc["p95_error_m"] >= loc["mean_error_m"] / 2


def test_ball_sightings_are_counted_per_camera_frame(vision_match):
    _, _, report = vision_match
    cameras = report["sim_seconds"] * 10  # the default 10 Hz camera
    for name in ("home 1", "home 2"):
        b = report["ball_seen"][name]
        assert 0.8 * cameras < b["frames"] <= cameras + 1
        assert b["seen"] <= b["frames"] and b["seen_fraction"] == b["seen"] / b["frames"]
    team = report["ball_seen"]["home"]
    assert team["frames"] == sum(report["ball_seen"][n]["frames"] for n in ("home 1", "home 2"))
    assert team["visible"] > 0 and team["recall"] > 0.5  # vision finds a ball it is shown


def test_vision_needs_agent_processes(capsys):
    code = simulate.main(["scenarios/perfect-comm.yaml", "--perception", "vision", "-q"])
    assert code == 2 and "--agents processes" in capsys.readouterr().err


def test_each_agents_last_belief_is_kept_for_the_live_view(vision_match):
    _, pm, _ = vision_match
    beliefs = pm.beliefs()
    assert sorted(beliefs) == [0, 1]  # the home robots' indices
    for b in beliefs.values():
        assert b.particles.shape == (50, 3)
        assert abs(b.pose[0]) < 3.7 and abs(b.pose[1]) < 2.7  # on the carpet
        assert b.covariance_xy[0][0] >= 0.0 and b.covariance_xy[1][1] >= 0.0


def test_an_agent_on_a_nao_refuses_vision_perception(tmp_path, capsys):
    from agent.commands import agent
    from playbook.export import export_source

    module = tmp_path / "team.py"
    module.write_text(export_source(scenarios.loads(SHORT).teams[0].playbook, "t"), "utf-8")
    argv = ["--team", "1", "--player", "2", "--playbook", str(module), "--perception", "vision"]
    assert agent.main(argv) == 2
    assert "simulated world" in capsys.readouterr().err
