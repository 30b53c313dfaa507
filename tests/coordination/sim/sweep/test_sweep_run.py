"""A small sweep of real simulated matches, end to end: the local pool and a two-worker Dask
cluster give the same rows bit for bit, a worker killed by a point is retried, a point that
always kills its worker is reported and never dropped, and an interrupted sweep resumes
without recomputing what it had finished."""

from __future__ import annotations

import csv
import io
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from coordination.commands.sweep import EXIT_FAILED_POINTS
from coordination.commands.sweep import main as sweep_main
from coordination.sim.sweep import adapter
from coordination.sim.sweep.adapter import CRASH_DIR_ENV, HOLD_FILE
from coordination.sim.sweep.backends import DaskBackend, LocalPool
from coordination.sim.sweep.points import expand
from coordination.sim.sweep.runner import run_sweep
from coordination.sim.sweep.spec import load
from coordination.sim.sweep.store import FAILURES, RESULTS, read_rows, row_for

DATA = Path(__file__).parent / "data"
ROOT = Path(__file__).resolve().parents[4]

SWEEP = """\
format: 1
name: e2e
seed: 4
seeds: 2
scenarios: [{scenario}]
grid:
  epsilon: [0.3, 0.6]
  delta: [1.2]
  lambda: [delta]
  loss: [0.0, 0.6]
plots: []
"""


def results_without_timing(out: Path) -> str:
    """results.csv without its one timing column: what must be equal bit for bit."""
    rows = list(csv.reader(io.StringIO((out / RESULTS).read_text())))
    assert rows[0][-1] == "wall_seconds"
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(r[:-1] for r in rows)
    return buf.getvalue()


def crash_plan(folder: Path, plan: dict[str, int]) -> None:
    """Make each point of ``plan`` kill its worker process that many times."""
    folder.mkdir(exist_ok=True)
    for pid, times in plan.items():
        (folder / pid).write_text(str(times))


class _Env:
    """Sets the crash hook for the worker processes started inside the block."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder

    def __enter__(self) -> None:
        os.environ[CRASH_DIR_ENV] = str(self.folder)

    def __exit__(self, *exc: object) -> None:
        os.environ.pop(CRASH_DIR_ENV, None)


@pytest.fixture(scope="module")
def sweep_file(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("sweep")
    f = folder / "e2e.yaml"
    f.write_text(SWEEP.format(scenario=DATA / "tiny.yaml"))
    return f


@pytest.fixture(scope="module")
def reference(sweep_file, tmp_path_factory):
    """The sweep on the local pool, one of its points killing its worker once."""
    spec = load(sweep_file)
    points, _ = expand(spec)
    out = tmp_path_factory.mktemp("local")
    crashes = tmp_path_factory.mktemp("crash-local")
    crash_plan(crashes, {points[1].point_id: 1})
    with _Env(crashes), LocalPool(2) as pool:
        run = run_sweep(spec, pool, out)
    assert (crashes / points[1].point_id).read_text() == "0"  # it did crash, then was retried
    return spec, points, out, run


def test_local_pool_computes_every_point_despite_a_dying_worker(reference):
    spec, points, out, run = reference
    assert len(points) == 8 and run.failures == () and run.computed == 8 and run.reused == 0
    assert [r["point_id"] for r in run.rows] == [p.point_id for p in points]
    assert all(r["sim_seconds"] > 0 and r["playing_seconds"] > 0 for r in run.rows)
    assert {r["loss"] for r in run.rows} == {0.0, 0.6}
    # Points that differ only in the threshold share seeds, and the loss level shows.
    dropped = {r["loss"]: r["messages_dropped"] for r in run.rows}
    assert dropped[0.0] == 0 and dropped[0.6] > 0
    assert (out / FAILURES).read_text().count("\n") == 1  # the header only


def test_warm_workers_give_the_rows_of_points_played_one_by_one(reference):
    """The pool's workers warmed up on the scenario and played several points each; played
    here one at a time, each from a freshly read scenario, every row is the same."""
    spec, points, out, _ = reference
    one_by_one = []
    for p in points:
        adapter._scenario.cache_clear()
        one_by_one.append(row_for(p, adapter.compute(p)))
    rows, _ = read_rows(out / RESULTS)
    assert [{**r, "wall_seconds": ""} for r in rows] == [
        {**r, "wall_seconds": ""} for r in one_by_one
    ]


def test_warm_reads_the_scenarios_and_leaves_a_bad_one_to_its_points(tmp_path):
    adapter._scenario.cache_clear()
    adapter.warm([str(tmp_path / "missing.yaml"), str(DATA / "tiny.yaml")])
    assert adapter._scenario.cache_info().currsize == 1  # the tiny scenario, kept


def test_prepare_runs_the_warm_up_before_the_items_and_survives_its_failure(tmp_path):
    made = tmp_path / "made"
    with LocalPool(2) as pool:
        # The first worker makes the folder, the second's os.mkdir fails: dropped, not fatal.
        pool.prepare(os.mkdir, str(made))
        done = list(pool.run(os.path.isdir, [str(made)] * 4, key=str, retries=0))
    assert [d.value for d in done] == [True] * 4 and all(d.ok for d in done)


class _InProcess:
    """A backend that runs each item here and notes every ``prepare``."""

    description = "in process"
    workers = 1

    def __init__(self) -> None:
        self.prepared: list[tuple] = []

    def prepare(self, warm, *args) -> None:
        self.prepared.append(args)

    def run(self, fn, items, *, key, retries):
        from coordination.sim.sweep.backends import Done

        for item in items:
            yield Done(item, fn(item), None, 1)

    def close(self) -> None:
        pass


def test_workers_warm_up_only_when_a_point_is_left_to_play(reference, tmp_path):
    spec, points, out, _ = reference
    done = tmp_path / "done"
    shutil.copytree(out, done)
    backend = _InProcess()
    assert run_sweep(spec, backend, done).computed == 0 and backend.prepared == []
    without(out, tmp_path / "one", points[0].point_id)
    assert run_sweep(spec, backend, tmp_path / "one").computed == 1
    assert backend.prepared == [((str(DATA / "tiny.yaml"),),)]
    assert results_without_timing(tmp_path / "one") == results_without_timing(out)


def without(out: Path, work: Path, *drop: str) -> None:
    """``work/results.csv``: the rows of ``out`` but those of the ``drop`` ids."""
    work.mkdir()
    lines = (out / RESULTS).read_text().splitlines(keepends=True)
    (work / RESULTS).write_text("".join(ln for ln in lines if not ln.startswith(drop)))


def test_dask_local_cluster_gives_the_same_rows_bit_for_bit(reference, tmp_path):
    spec, points, out, _ = reference
    crashes = tmp_path / "crash"
    crash_plan(crashes, {points[2].point_id: 1})
    with _Env(crashes), DaskBackend(local_workers=2, retries=1) as cluster:
        assert cluster.workers == 2
        run = run_sweep(spec, cluster, tmp_path / "dask")
        assert run.failures == () and run.computed == 8
        assert results_without_timing(tmp_path / "dask") == results_without_timing(out)
        # A point that kills every worker it lands on: Dask gives up after allowed-failures
        # (= retries) + 1 deaths, and the point is reported; its bystander is computed.
        victim, bystander = points[5], points[6]
        without(out, tmp_path / "again", victim.point_id, bystander.point_id)
        crash_plan(crashes, {victim.point_id: 99})
        again = run_sweep(spec, cluster, tmp_path / "again", retries=1)
    assert [f.point for f in again.failures] == [victim] and again.computed == 1
    assert "worker process died" in again.failures[0].error
    assert (crashes / victim.point_id).read_text() == "97"


def test_a_point_that_always_kills_its_worker_is_reported_not_lost(reference, tmp_path, capsys):
    spec, points, out, _ = reference
    victim, bystander = points[3], points[4]
    # Resume from the reference results minus two rows: only those two points run.
    work = tmp_path / "out"
    without(out, work, victim.point_id, bystander.point_id)
    crashes = tmp_path / "crash"
    crash_plan(crashes, {victim.point_id: 99})
    with _Env(crashes):
        code = sweep_main([str(sweep_file_of(spec)), "--out", str(work), "--workers", "2",
                           "--retries", "1", "--quiet", "--no-plots"])  # fmt: skip
    assert code == EXIT_FAILED_POINTS
    # Charged twice (first try + 1 retry) when it ran alone; a first death next to the
    # bystander is not charged, since the pool cannot tell which of the two died.
    assert int((crashes / victim.point_id).read_text()) in (96, 97)
    failures = (work / FAILURES).read_text()
    assert (
        victim.point_id in failures and "worker process died while running it (2 times)" in failures
    )
    rows, _ = read_rows(work / RESULTS)
    assert {r["point_id"] for r in rows} == {p.point_id for p in points} - {victim.point_id}
    summary = (work / "summary.md").read_text()
    assert "## Failures" in summary and victim.point_id in summary and "| FAILED |" in summary
    printed = capsys.readouterr()
    assert "1 point computed, 6 reused, 1 failed" in printed.out.replace("\n", " ")
    assert victim.point_id in printed.err


def sweep_file_of(spec) -> Path:
    return Path(spec.file)


def test_an_interrupted_sweep_resumes_without_recomputing(reference, tmp_path):
    spec, points, out, _ = reference
    work = tmp_path / "out"
    code = ("import sys; from coordination.commands.sweep import main; "
            "sys.exit(main(sys.argv[1:]))")  # fmt: skip
    cmd = [sys.executable, "-c", code, spec.file, "--out", str(work), "--workers", "1", "--quiet"]
    # The worker computes three points and then waits before the fourth (the crash hook's
    # hold), so the sweep cannot finish before it is cut: no race with its speed.
    hold = tmp_path / "hold"
    hold.mkdir()
    (hold / HOLD_FILE).write_text("3")
    env = dict(os.environ, **{CRASH_DIR_ENV: str(hold)})
    proc = subprocess.Popen(cmd, cwd=ROOT, start_new_session=True, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if (work / RESULTS).exists() and len(read_rows(work / RESULTS)[0]) >= 3:
                break
            time.sleep(0.1)
        assert proc.poll() is None, "the sweep stopped before it was interrupted"
        assert (hold / HOLD_FILE).read_text() == "0"  # held at the fourth point
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the sweep and its worker, as a power cut would
        proc.wait(timeout=30)
    before, _ = read_rows(work / RESULTS)
    assert len(before) == 3
    with LocalPool(2) as pool:
        run = run_sweep(spec, pool, work)
    assert run.reused == len(before) and run.computed == len(points) - len(before)
    after = {r["point_id"]: r for r in read_rows(work / RESULTS)[0]}
    assert len(after) == len(points)
    # A finished point was not run again: its row, timing included, is the one written then.
    for r in before:
        assert after[r["point_id"]] == r
    assert results_without_timing(work) == results_without_timing(out)


def test_the_command_writes_figures_and_summary(reference, tmp_path, capsys):
    spec, _, out, _ = reference
    work = tmp_path / "out"
    shutil.copytree(out, work)
    f = tmp_path / "again.yaml"
    f.write_text(Path(spec.file).read_text().replace("plots: []", "plots: [heatmaps, headline]")
                 + "recommend: {target_loss: 0.5}\n")  # fmt: skip
    assert sweep_main([str(f), "--out", str(work), "--workers", "1", "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "0 points computed, 8 reused" in printed.replace("\n", " ")
    assert "For 50% packet loss (measured at 60%)" in printed.replace("\n", " ")
    names = {p.name for p in work.glob("*.png")}
    assert names == {"heatmap-one_chaser.png", "heatmap-role_switches.png", "headline.png"}
    assert "## Recommendation" in (work / "summary.md").read_text()
    # Written by rename: no temporary file is left beside them, and no backup either.
    assert not [p.name for p in work.iterdir() if p.name.startswith(".") or ".bak" in p.name]


def test_a_bad_sweep_file_is_reported_with_its_location(tmp_path, capsys):
    f = tmp_path / "bad.yaml"
    f.write_text("format: 1\nscenarios: [nowhere]\n")
    assert sweep_main([str(f), "--quiet"]) == 1
    assert capsys.readouterr().err.startswith(f"{f}:2:13: scenarios[0]: no scenario 'nowhere'")


def test_dry_run_counts_points_and_runs_nothing(sweep_file, tmp_path, capsys):
    assert sweep_main([str(sweep_file), "--dry-run", "--out", str(tmp_path / "x")]) == 0
    assert "8 points (1 scenarios x 2 seeds), 0 combinations skipped" in capsys.readouterr().out
    assert not (tmp_path / "x").exists()


def test_an_output_folder_that_is_a_file_is_refused(sweep_file, tmp_path, capsys):
    taken = tmp_path / "taken"
    taken.write_text("x")
    assert sweep_main([str(sweep_file), "--out", str(taken), "--workers", "1", "--quiet"]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"{taken}: cannot use as output folder: ") and "Traceback" not in err
    assert taken.read_text() == "x"


@pytest.mark.parametrize("damage", ["metric", "bytes"])
def test_a_damaged_results_file_stops_the_resume_with_its_line(reference, tmp_path, capsys, damage):
    _, _, out, _ = reference
    work = tmp_path / "out"
    shutil.copytree(out, work)
    path = work / RESULTS
    lines = path.read_bytes().split(b"\n")
    if damage == "metric":
        fields = lines[3].split(b",")
        fields[list(csv.reader([lines[0].decode()]))[0].index("one_chaser")] = b"abc"
        lines[3] = b",".join(fields)
    else:
        lines[3] = lines[3][:4] + b"\xff" + lines[3][4:]
    path.write_bytes(b"\n".join(lines))
    args = [str(Path(reference[0].file)), "--out", str(work), "--workers", "1", "--quiet"]
    assert sweep_main(args) == 1
    err = capsys.readouterr().err
    assert f"{path}:4: " in err and "--fresh" in err and "Traceback" not in err
    assert sweep_main([*args, "--fresh", "--dry-run"]) == 0
