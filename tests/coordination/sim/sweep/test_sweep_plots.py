"""Figures are replaced atomically: a failed drawing leaves the old PNG and no temporary."""

import pytest

from coordination.sim.sweep import plots


def test_a_failing_savefig_leaves_the_old_figure_and_no_temporary(tmp_path):
    plt = plots._pyplot()
    path = tmp_path / "headline.png"
    fig, _ = plt.subplots()
    plots.save(fig, path, dpi=20)
    old = path.read_bytes()
    assert old.startswith(b"\x89PNG")

    def broken(fh, **kwargs):
        fh.write(b"half a png")
        raise OSError(28, "No space left on device")

    fig.savefig = broken
    with pytest.raises(OSError, match="No space"):
        plots.save(fig, path, dpi=20)
    plt.close(fig)
    assert path.read_bytes() == old
    assert [p.name for p in tmp_path.iterdir()] == ["headline.png"]


def test_budget_figure_curves_per_decider_and_policy(tmp_path):
    rows = [
        {"decider": d, "pacing": p, "budget": b, "one_chaser_ball_known": 0.9,
         "role_switches_per_minute": 3.0}
        for d in ("seed", "forecast") for p in ("even", "event") for b in (300, 1200, None)
    ]  # fmt: skip
    curves = plots._budget_curves(rows, "one_chaser_ball_known")
    assert len(curves) == 4 and all(
        set(c) == {300.0, 1200.0, float("inf")} for c in curves.values()
    )
    path = plots.budget(rows, tmp_path, "t")
    assert path is not None and path.read_bytes().startswith(b"\x89PNG")
    assert plots.budget([r for r in rows if r["budget"] == 300], tmp_path) is None
