"""One sweep, start to finish: expand the file into points, leave out the invalid ones and
those the results file already has, run the rest on a backend and append each row as it
comes. The simulator is reached only through ``compute`` (``adapter.compute`` unless a caller
hands in another), so this module knows points and rows, not matches.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from coordination.sim.sweep.adapter import InvalidPoint, Outcome, compute, configure, warm
from coordination.sim.sweep.backends import DEFAULT_RETRIES, Backend
from coordination.sim.sweep.points import Point, Skipped, expand
from coordination.sim.sweep.spec import SweepSpec
from coordination.sim.sweep.store import Failure, ResultsFile, row_for, typed, write_failures

Progress = Callable[[int, int], None]  # (points finished, points to run) of this run


@dataclass(frozen=True)
class SweepRun:
    """What a run did. ``rows`` are the typed results of this sweep's points (computed now or
    read back), in point order; ``failures`` the points given up this run."""

    spec: SweepSpec
    out: Path
    points: tuple[Point, ...]
    rows: tuple[dict, ...]
    failures: tuple[Failure, ...]
    skipped: tuple[Skipped, ...]
    computed: int
    reused: int
    backend: str
    match_minutes: float  # simulated minutes of the points computed in this run
    wall_seconds: float  # summed match wall time of those points (over all workers)


def check_points(points: Iterable[Point]) -> tuple[list[Point], list[Skipped]]:
    """Splits points into those that make a valid configuration and those that do not (a
    threshold that crosses the scenario's own, say), before any worker sees them."""
    good: list[Point] = []
    bad: dict[tuple[str, tuple], Skipped] = {}
    for p in points:
        try:
            configure(p)
        except InvalidPoint as exc:
            bad.setdefault((p.scenario, p.params), Skipped(p.scenario, p.params, str(exc)))
            continue
        good.append(p)
    return good, list(bad.values())


def run_sweep(
    spec: SweepSpec,
    backend: Backend,
    out: Path,
    *,
    retries: int = DEFAULT_RETRIES,
    fresh: bool = False,
    progress: Progress | None = None,
    compute_fn: Callable[[Point], Outcome] = compute,
) -> SweepRun:
    """Run every point of ``spec`` not yet in ``out/results.csv``. Safe to interrupt: what
    finished is on disk, and the next run picks up from there. With the default
    ``compute_fn`` the backend's workers warm up on the sweep's scenarios first, while the
    points are checked here (not when every point is done already)."""
    points, skipped = expand(spec)
    failures: list[Failure] = []
    minutes = wall = 0.0
    with ResultsFile.open(out, fresh=fresh) as store:
        done = store.done()
        if compute_fn is compute and any(p.point_id not in done for p in points):
            backend.prepare(warm, tuple(dict.fromkeys(ref.path for ref in spec.scenarios)))
        points, invalid = check_points(points)
        skipped += invalid
        order = {p.point_id: i for i, p in enumerate(points)}
        todo = [p for p in points if p.point_id not in done]
        reused = len(points) - len(todo)
        computed = 0
        if progress is not None:
            progress(0, len(todo))
        for i, d in enumerate(
            backend.run(compute_fn, todo, key=lambda p: p.point_id, retries=retries), 1
        ):
            if d.ok:
                outcome: Outcome = d.value
                store.append(row_for(d.item, outcome))
                computed += 1
                minutes += dict(outcome.metrics).get("sim_seconds", 0.0) / 60.0
                wall += outcome.wall_seconds
            else:
                failures.append(Failure(d.item, d.attempts, d.error or "unknown error"))
            if progress is not None:
                progress(i, len(todo))
        store.compact([p.point_id for p in points])
        rows = tuple(typed(store.rows[p.point_id]) for p in points if p.point_id in store.rows)
    failures.sort(key=lambda f: order[f.point.point_id])
    write_failures(out, failures)
    return SweepRun(
        spec=spec, out=out, points=tuple(points), rows=rows, failures=tuple(failures),
        skipped=tuple(skipped), computed=computed, reused=reused, backend=backend.description,
        match_minutes=minutes, wall_seconds=wall,
    )  # fmt: skip
