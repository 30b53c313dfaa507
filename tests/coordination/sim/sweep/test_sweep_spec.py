"""Sweep files: what a good file reads as, and where each kind of mistake is reported."""

from pathlib import Path

import pytest

from coordination.sim.sweep.spec import Choice, Uniform, load, loads
from playbook.io.errors import PlaybookError

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[4]

GOOD = """\
format: 1
name: demo
seed: 5
seeds: 3
minutes: 0.5
scenarios: [tiny.yaml]
grid:
  delta: [1.0, 2]
  epsilon: [0.5]
  lambda: [delta]
  budget: [null, 600]
random:
  samples: 4
  send_rate_hz: {uniform: [2, 8]}
  mate_timeout_s: {log_uniform: [1, 8]}
  decider: {choice: [seed, nearest]}
plots: [headline]
recommend: {target_loss: 0.3}
"""


def test_a_good_file_reads_as_written():
    spec = loads(GOOD, "good.yaml", base=DATA)
    assert spec.name == "demo" and spec.seed == 5 and spec.seeds == 3 and spec.minutes == 0.5
    assert [s.name for s in spec.scenarios] == ["tiny.yaml"]
    assert Path(spec.scenarios[0].path) == (DATA / "tiny.yaml").resolve()
    # Axes come in the fixed parameter order, values canonical (2 -> 2.0).
    assert spec.grid == (
        ("epsilon", (0.5,)), ("delta", (1.0, 2.0)), ("lambda", ("delta",)), ("budget", (None, 600)),
    )  # fmt: skip
    assert spec.random is not None and spec.random.samples == 4
    assert dict(spec.random.draws) == {
        "decider": Choice(("seed", "nearest")),
        "send_rate_hz": Uniform(2.0, 8.0),
        "mate_timeout_s": Uniform(1.0, 8.0, log=True),
    }
    assert spec.plots == ("headline",) and spec.recommend.target_loss == 0.3


def test_the_name_defaults_to_the_file_stem(tmp_path):
    f = tmp_path / "my-sweep.yaml"
    f.write_text(f"format: 1\nscenarios: [{DATA / 'tiny.yaml'}]\n")
    spec = load(f)
    assert spec.name == "my-sweep" and spec.grid == () and spec.random is None


@pytest.mark.parametrize("name", sorted(p.name for p in (ROOT / "sweeps").glob("*.yaml")))
def test_shipped_sweep_files_are_valid(name):
    spec = load(ROOT / "sweeps" / name)
    assert spec.name == Path(name).stem


def problems(text: str) -> list[tuple[int, int, str, str]]:
    with pytest.raises(PlaybookError) as info:
        loads(text, "bad.yaml", base=DATA)
    return [(p.line, p.column, p.path, p.message) for p in info.value.problems]


def one(text: str) -> tuple[int, int, str, str]:
    found = problems(text)
    assert len(found) == 1, found
    return found[0]


HEAD = "format: 1\nscenarios: [tiny.yaml]\n"


@pytest.mark.parametrize(
    "text, where, path, words",
    [
        ("scenarios: [tiny.yaml]\n", (1, 1), "", "missing required key 'format'"),
        ("format: 2\nscenarios: [tiny.yaml]\n", (1, 9), "format", "unsupported sweep format 2"),
        (HEAD + "seeds: 0\n", (3, 8), "seeds", ">= 1"),
        (HEAD + "sed: 3\n", (3, 1), "sed", "did you mean 'seed'"),
        (HEAD + "minutes: -1\n", (3, 10), "minutes", "minutes > 0"),
        (HEAD + "name: a/b\n", (3, 7), "name", "path separators"),
        ("format: 1\nscenarios: [tiny.yaml, nowhere]\n", (2, 24), "scenarios[1]", "no scenario 'nowhere'"),
        ("format: 1\nscenarios: []\n", (2, 12), "scenarios", "at least one"),
        (HEAD + "grid:\n  epsilon: [0.1, x]\n", (4, 18), "grid.epsilon[1]", "expected a number (s) or one of"),
        (HEAD + "grid:\n  epsilon: 0.1\n", (4, 12), "grid.epsilon", "expected a list"),
        (HEAD + "grid:\n  epsilon: [0.1, 0.1]\n", (4, 18), "grid.epsilon[1]", "listed twice"),
        (HEAD + "grid:\n  lambda: [lambda]\n", (4, 12), "grid.lambda[0]", "itself"),
        (HEAD + "grid:\n  epsilom: [0.1]\n", (4, 3), "grid.epsilom", "did you mean 'epsilon'"),
        (HEAD + "grid:\n  decider: [seed, nearst]\n", (4, 19), "grid.decider[1]", "did you mean 'nearest'"),
        (HEAD + "grid:\n  loss: [1.5]\n", (4, 10), "grid.loss[0]", "<= 1.0"),
        (HEAD + "grid:\n  budget: [1.5]\n", (4, 12), "grid.budget[0]", "whole number of messages"),
        (HEAD + "grid:\n  send_rate_hz: [0]\n", (4, 18), "grid.send_rate_hz[0]", "> 0.0"),
        (HEAD + "grid:\n  pacing: [even, evnt]\n", (4, 18), "grid.pacing[1]", "did you mean 'event'"),
        (HEAD + "grid:\n  fail_safe: [zone]\n", (4, 15), "grid.fail_safe[0]", "did you mean 'zones'"),
        (HEAD + "grid:\n  decider: [forcast]\n", (4, 13), "grid.decider[0]", "did you mean 'forecast'"),
        (HEAD + "plots: [budgets]\n", (3, 9), "plots[0]", "did you mean 'budget'"),
        (HEAD + "random:\n  epsilon: {uniform: [0.1, 1]}\n", (4, 3), "random", "missing required key 'samples'"),
        (HEAD + "random:\n  samples: 2\n", (4, 3), "random", "at least one parameter"),
        (HEAD + "random:\n  samples: 2\n  epsilon: {uniform: [1, 0.1]}\n", (5, 22), "random.epsilon.uniform", "low must be below high"),
        (HEAD + "random:\n  samples: 2\n  epsilon: {gauss: [1, 2]}\n", (5, 13), "random.epsilon.gauss", "unknown key"),
        (HEAD + "random:\n  samples: 2\n  decider: {uniform: [seed, nearest]}\n", (5, 22), "random.decider.uniform", "no continuous range"),
        (HEAD + "grid: {loss: [0.1]}\nrandom:\n  samples: 2\n  loss: {uniform: [0, 1]}\n", (6, 3), "random.loss", "already a grid axis"),
        (HEAD + "plots: [heatmap]\n", (3, 9), "plots[0]", "did you mean 'heatmaps'"),
        (HEAD + "recommend: {target_loss: 2}\n", (3, 26), "recommend.target_loss", "<= 1.0"),
        (HEAD + "seed: &a 3\nseeds: *a\n", (3, 7), "", "anchor &a is not allowed"),
    ],
)  # fmt: skip
def test_mistakes_are_located(text, where, path, words):
    line, col, got_path, message = problems(text)[0]
    assert (line, col) == where, message
    assert got_path == path
    assert words in message


def test_every_problem_is_reported_at_once():
    found = problems(HEAD + "seeds: 0\ngrid:\n  loss: [2]\nplots: [x]\n")
    assert [p[2] for p in found] == ["seeds", "grid.loss[0]", "plots[0]"]


def test_problems_print_as_file_line_col():
    with pytest.raises(PlaybookError) as info:
        loads(HEAD + "seeds: 0\n", "bad.yaml", base=DATA)
    assert str(info.value.problems[0]).startswith("bad.yaml:3:8: seeds: ")


def test_yaml_syntax_errors_are_located():
    line, col, _, message = one("format: 1\nscenarios: [tiny.yaml\n")
    assert line >= 2 and "invalid YAML" in message


def test_sweep_modules_import_no_simulator_dask_or_matplotlib():
    import subprocess
    import sys

    code = (
        "import sys\n"
        "import coordination.commands.sweep, coordination.sim.sweep.spec, coordination.sim.sweep.points\n"
        "import coordination.sim.sweep.backends, coordination.sim.sweep.store, coordination.sim.sweep.plots\n"
        "import coordination.sim.sweep.recommend, coordination.sim.sweep.runner, coordination.sim.sweep.summary\n"
        "heavy = ('dask', 'distributed', 'matplotlib', 'pymunk', 'coordination.sim.match',\n"
        "         'coordination.sim.world')\n"
        "print(sorted(m for m in sys.modules if m.startswith(heavy)))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


@pytest.mark.parametrize(
    "text, where, path",
    [
        (HEAD + "grid:\n  dead_teammate_timeout_s: [1, 2]\n", (4, 3), "grid.dead_teammate_timeout_s"),
        (HEAD + "random:\n  samples: 2\n  dead_teammate_timeout_s: {uniform: [1, 2]}\n", (5, 3),
         "random.dead_teammate_timeout_s"),
    ],
)  # fmt: skip
def test_a_retired_parameter_name_is_located_and_names_the_new_one(text, where, path):
    found = [(line, col, p) for line, col, p, m in problems(text) if "retired" in m]
    assert found == [(*where, path)]
    assert any("'mate_timeout_s'" in m for *_, m in problems(text))


def test_the_sweep_varies_exactly_the_sweepable_rows_of_the_parameter_table():
    from coordination.params import PARAMS
    from coordination.sim.sweep.spec import PARAMETERS

    assert list(PARAMETERS) == [p.name for p in PARAMS if p.sweep]
    assert {"mate_timeout_s", "comm_timeout_s", "epsilon", "loss"} <= PARAMETERS.keys()
