"""A sweep is counted before it is expanded: one over the limit is refused with a located
error (the limit can be raised), and expansion builds one point at a time, so a 20^7 grid
is refused, or yields its first point, at once instead of filling memory."""

from itertools import islice
from pathlib import Path

import pytest

from coordination.commands import sweep as sweep_cli
from coordination.sim.sweep.points import Point, walk
from coordination.sim.sweep.spec import DEFAULT_MAX_POINTS, loads
from playbook.io.errors import PlaybookError

DATA = Path(__file__).parent / "data"
AXES = ("epsilon", "delta", "loss", "send_rate_hz", "budget", "latency_s", "comm_timeout_s")


def _values(name: str) -> str:
    # 20 distinct values inside every axis' range (budgets are whole numbers).
    scale = {"loss": 0.05, "send_rate_hz": 1, "budget": 1}.get(name, 0.1)
    vals = [round((i + 1) * scale, 3) for i in range(20)]
    if name == "loss":
        vals = [round(i * 0.05, 2) for i in range(20)]
    if name == "delta":  # every epsilon below every delta: no combination is skipped
        vals = [v + 10 for v in vals]
    return "[" + ", ".join(str(int(v) if name == "budget" else v) for v in vals) + "]"


HUGE = "format: 1\nseeds: 2\nscenarios: [tiny.yaml]\ngrid:\n" + "".join(
    f"  {a}: {_values(a)}\n" for a in AXES
)


def test_a_20_to_the_7_grid_is_refused_at_the_grid_key():
    with pytest.raises(PlaybookError) as err:
        loads(HUGE, "huge.yaml", base=DATA)
    (problem,) = err.value.problems
    assert (problem.file, problem.line, problem.column) == ("huge.yaml", 4, 1)  # `grid:`
    assert "2,560,000,000 points" in problem.message
    assert "1,280,000,000 grid x 1 random x 2 seeds x 1 scenarios" in problem.message
    assert (
        f"limit of {DEFAULT_MAX_POINTS:,}" in problem.message and "--max-points" in problem.message
    )


def test_seeds_that_multiply_most_are_named():
    text = f"format: 1\nseeds: 10000\nscenarios: [tiny.yaml]\ngrid:\n  loss: {_values('loss')}\n"
    with pytest.raises(PlaybookError) as err:
        loads(text, "s.yaml", base=DATA)
    (problem,) = err.value.problems
    assert (problem.line, problem.path) == (2, "seeds") and "200,000 points" in problem.message
    assert loads(text, "s.yaml", base=DATA, max_points=200_000).size == 200_000


def test_random_samples_count_too():
    text = (
        "format: 1\nseeds: 3\nscenarios: [tiny.yaml]\ngrid:\n  loss: [0.0, 0.5]\n"
        "random:\n  samples: 1000000\n  latency_s: {uniform: [0, 1]}\n"
    )
    with pytest.raises(PlaybookError) as err:
        loads(text, "s.yaml", base=DATA)
    assert err.value.problems[0].path == "random"
    assert "6,000,000 points" in err.value.problems[0].message


def test_expansion_is_lazy():
    spec = loads(HUGE, "huge.yaml", base=DATA, max_points=None)
    assert spec.size == 20**7 * 2
    first = list(islice(walk(spec), 5))
    assert all(isinstance(p, Point) for p in first) and len(first) == 5
    assert [p.replicate for p in first[:2]] == [0, 1]


def test_cli_dry_run_refuses_with_the_location_and_exit_1(tmp_path, capsys):
    path = tmp_path / "huge.yaml"
    path.write_text(HUGE.replace("[tiny.yaml]", f"[{DATA / 'tiny.yaml'}]"))
    assert sweep_cli.main([str(path), "--dry-run"]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"{path}:4:1: grid: the sweep has 2,560,000,000 points")
    assert "Traceback" not in err


def test_cli_max_points_raises_the_limit(tmp_path, capsys):
    text = "format: 1\nseeds: 3\nscenarios: [tiny.yaml]\ngrid:\n  loss: [0.0, 0.5]\n"
    path = tmp_path / "s.yaml"
    path.write_text(text.replace("[tiny.yaml]", f"[{DATA / 'tiny.yaml'}]"))
    assert sweep_cli.main([str(path), "--dry-run", "--max-points", "5"]) == 1
    assert "6 points" in capsys.readouterr().err
    assert sweep_cli.main([str(path), "--dry-run", "--max-points", "6"]) == 0
    assert "6 points" in capsys.readouterr().out
