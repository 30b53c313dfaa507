"""Ranking, the one-standard-error recommendation and the figures, on rows made by hand."""

import math

import pytest

from coordination.sim.sweep import plots
from coordination.sim.sweep.recommend import rank, recommend, settings, stat, varying
from coordination.sim.sweep.spec import PARAMETERS

BASE = {k: None for k in PARAMETERS} | {"decider": "seed", "lambda": 1.0, "send_rate_hz": 6.0}


def row(eps, delta, loss, one, switches, *, decider="seed", scenario="s"):
    r = dict(BASE, scenario=scenario, decider=decider, epsilon=eps, delta=delta, loss=loss)
    return r | {
        "one_chaser": one, "no_chaser": 1 - one, "multi_chaser": 0.0, "ball_unknown": 0.0,
        "role_switches_per_minute": switches, "goals_for": 0, "goals_against": 0,
        "illegal_defender_seconds": 0.0, "messages_sent": 1, "messages_dropped": 0,
        "backup_position_seconds": 0.0,
    }  # fmt: skip


def test_stat_by_hand():
    s = stat([1.0, 2.0, 3.0])
    assert s.mean == 2.0 and s.se == pytest.approx(math.sqrt(1.0 / 3.0))
    assert stat([5.0]).se == 0.0 and math.isnan(stat([]).mean)


def test_settings_group_replicates_and_rank_by_one_chaser_then_switches():
    rows = [row(0.5, 1.0, 0.0, 0.8, 5), row(0.5, 1.0, 0.0, 0.6, 7),
            row(0.2, 1.0, 0.0, 0.7, 2), row(0.3, 1.0, 0.0, 0.7, 9)]  # fmt: skip
    ranked = rank(settings(rows))
    assert [(s.param("epsilon"), s.n) for s in ranked] == [(0.2, 1), (0.5, 2), (0.3, 1)]
    assert ranked[1].get("one_chaser").mean == pytest.approx(0.7)
    assert varying(ranked) == ["epsilon"]


def test_recommendation_takes_the_calmest_setting_within_one_standard_error():
    rows = [
        # at 30 % loss: the best mean (0.90 ± 0.05) switches a lot; 0.86 is within one SE
        row(0.5, 1.0, 0.3, 0.95, 20),
        row(0.5, 1.0, 0.3, 0.85, 20),
        row(0.2, 2.0, 0.3, 0.86, 4),
        row(0.2, 2.0, 0.3, 0.86, 4),
        row(0.1, 0.5, 0.3, 0.50, 1),
        row(0.1, 0.5, 0.3, 0.52, 1),
        # another loss level and another decider must not count
        row(0.1, 0.5, 0.0, 1.00, 0),
        row(0.1, 0.5, 0.3, 1.0, 0, decider="nearest"),
    ]
    rec = recommend(rows, 0.25)
    assert rec is not None and rec.measured_loss == 0.3
    assert rec.thresholds() == {"epsilon": 0.2, "delta": 2.0, "lambda": 1.0}
    assert rec.best.param("epsilon") == 0.5 and (rec.candidates, rec.considered) == (2, 3)
    assert "epsilon=0.2 s, delta=2.0 s" in rec.text()
    assert recommend(rows, 0.3, decider="stay_bonus") is None


def test_plots_are_written_as_png(tmp_path):
    rows = [row(e, d, loss, 0.5 + e / 4, 10 * d) for e in (0.1, 0.5) for d in (0.5, 1.0, 2.0)
            for loss in (0.0, 0.5) if e < d]  # fmt: skip
    rows += [row(None, None, loss, 0.9 - loss / 2, 3, decider=dec)
             for dec in ("nearest", "stay_bonus") for loss in (0.0, 0.5)]  # fmt: skip
    written = plots.heatmaps(rows, tmp_path, "t")
    assert [p.name for p in written] == ["heatmap-one_chaser.png", "heatmap-role_switches.png"]
    head = plots.headline(rows, tmp_path, "t")
    assert head is not None and head.name == "headline.png"
    for p in (*written, head):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert plots.headline([r for r in rows if r["loss"] == 0.0], tmp_path) is None
