"""The world model end to end on the localization trial: deterministic for a seed."""

from agent.localization.evaluation import TrialConfig, recovery_time, run_trial


def strip_timings(report):
    return {
        k: {n: v for n, v in sub.items() if not n.startswith("update_")}
        for k, sub in report.items()
    }


def test_a_short_trial_is_deterministic_and_reports_every_key():
    cfg = TrialConfig(seconds=12.0, kidnap_at_s=6.0)
    a, b = run_trial(5, cfg), run_trial(5, cfg)
    assert strip_timings(a) == strip_timings(b)
    for f in ("mcl", "ekf"):
        for key in (
            "mean_error_m",
            "p95_error_m",
            "heading_error_mean_rad",
            "kidnap_recovery_s",
            "update_ms",
        ):
            assert key in a[f]
    assert "mean_error_m" in a["opponents"]
    assert a["mcl"]["mean_error_m"] < 0.3
    assert strip_timings(run_trial(6, cfg)) != strip_timings(a)


def test_recovery_time_needs_the_hold():
    cfg = TrialConfig(recovery_hold_s=2.0)
    t = [k * 0.5 for k in range(20)]  # 0 .. 9.5 s
    xy = [1.0] * 6 + [0.1] * 14  # good from 3.0 s on
    rad = [0.0] * 20
    assert recovery_time(t, xy, rad, since=1.0, config=cfg) == 2.0
    xy2 = [1.0] * 6 + [0.1] * 3 + [1.0] + [0.1] * 10  # a relapse at 4.5 s
    assert recovery_time(t, xy2, rad, since=1.0, config=cfg) == 4.0
    assert recovery_time(t, [1.0] * 20, rad, since=1.0, config=cfg) is None


def test_the_trial_runs_on_rendered_vision():
    cfg = TrialConfig(seconds=3.0, kidnap_at_s=1.5, vision_hz=10.0)
    r = run_trial(2, cfg, observations="rendered")
    assert r["run"]["observations"] == "rendered"
    # Before the kidnapping the filter starts at the true pose and vision keeps it there.
    assert r["mcl"]["mean_error_m"] < 0.3
