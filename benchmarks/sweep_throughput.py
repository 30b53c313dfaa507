"""Sweep throughput: simulated match-minutes per wall second on the local process pool, with
1 and with 2 workers, and their ratio.

    python benchmarks/sweep_throughput.py [--scenario NAME] [--points N] [--minutes M]
                                          [--breakdown]

Each run plays the same N points (a grid over epsilon and loss on the shipped scenario
``loss-30`` by default) into a fresh temporary folder. The wall time is the whole sweep as
a user waits for it: pool start-up, scenario loading and writing rows included. Beside it:
match-minutes per CPU second of the workers (steadier than wall time on a busy machine) and
the peak memory (resident set) of the largest worker, both from the operating system's
accounting of the finished worker processes (``getrusage(RUSAGE_CHILDREN)``), so the first
run (1 worker) gives them per worker.

``--breakdown`` instead plays the points in one fresh worker of the local pool, timing each
step: the process start, each import, the kernels' cache keys, and per point its
configuration, ``Match`` set-up, play (with the numba cache loads in it) and flattening; and
in the parent, expanding the sweep file and writing the rows.
"""

from __future__ import annotations

import argparse
import multiprocessing
import resource
import tempfile
import time
from pathlib import Path


def _sweep_text(scenario: str, points: int, minutes: float) -> str:
    # Distinct epsilon values make distinct points; two loss levels keep both regimes in.
    half = max(1, (points + 1) // 2)
    eps = ", ".join(f"{0.05 + 0.9 * i / half:.3f}" for i in range(half))
    return (
        f"format: 1\nname: throughput\nseed: 1\nminutes: {minutes}\nscenarios: [{scenario}]\n"
        f"grid:\n  epsilon: [{eps}]\n  delta: [1.0]\n  lambda: [delta]\n  loss: [0.0, 0.5]\n"
        "plots: []\n"
    )


def _reap_workers(timeout_s: float = 30.0) -> None:
    """Wait (bounded) until the pool's worker processes have exited and been reaped, so that
    the operating system's accounting of children includes them."""
    deadline = time.monotonic() + timeout_s
    while multiprocessing.active_children() and time.monotonic() < deadline:
        time.sleep(0.05)


def _children() -> tuple[float, float]:
    """(CPU seconds, peak resident MB of the largest) of the finished children so far."""
    use = resource.getrusage(resource.RUSAGE_CHILDREN)
    return use.ru_utime + use.ru_stime, use.ru_maxrss / 1024.0  # ru_maxrss is in KiB


def measure(workers: int, text: str) -> tuple[float, float, int]:
    """(simulated match-minutes, wall seconds, points) of one sweep on ``workers``."""
    from coordination.sim.sweep.backends import LocalPool
    from coordination.sim.sweep.runner import run_sweep
    from coordination.sim.sweep.spec import loads

    spec = loads(text, "throughput.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        with LocalPool(workers) as pool:
            run = run_sweep(spec, pool, Path(tmp))
        wall = time.perf_counter() - t0
    if run.failures:
        raise SystemExit(f"{len(run.failures)} points failed: {run.failures[0].error}")
    return run.match_minutes, wall, run.computed


# -- --breakdown: where a sweep worker's time goes ---------------------------------------------


def _timed(acc: dict, name: str, fn):
    """``fn`` wrapped to add its CPU seconds to ``acc[name]`` (the outermost call only)."""
    depth = [0]

    def wrapper(*args, **kwargs):
        depth[0] += 1
        t0 = time.process_time()
        try:
            return fn(*args, **kwargs)
        finally:
            depth[0] -= 1
            if depth[0] == 0:
                acc[name] = acc.get(name, 0.0) + time.process_time() - t0

    return wrapper


def _worker_breakdown(job: tuple[tuple, float]) -> tuple[list, list]:
    """Run in a fresh worker: the CPU of each start-up step, then of each point's steps, as
    ``adapter.compute`` takes them (configure, Match and reset, play)."""
    started = time.time()
    points, submitted = job
    steps: list[tuple[str, float]] = [("process start to first call (wall)", started - submitted)]
    acc: dict[str, float] = {}

    def step(name: str, fn) -> None:
        t0 = time.process_time()
        fn()
        steps.append((name, time.process_time() - t0))

    step("import numba, llvmlite", lambda: __import__("numba"))
    step("import pymunk", lambda: __import__("pymunk"))
    import importlib

    cache = importlib.import_module("coordination.fast.cache")
    cache.closure_stamp = _timed(acc, "stamps", cache.closure_stamp)
    step("import the simulator (coordination.sim.match, sweep adapter)",
         lambda: (__import__("coordination.sim.match"), __import__("coordination.sim.sweep.adapter")))  # fmt: skip
    steps.append(("  of which cache keys of the kernels (coordination.fast.cache)",
                  acc.pop("stamps", 0.0)))  # fmt: skip
    from numba.core import caching

    caching.Cache.load_overload = _timed(acc, "load", caching.Cache.load_overload)
    from coordination.sim.match import Match
    from coordination.sim.sweep import adapter

    rows = []
    for p in points:
        t0 = time.process_time()
        scenario = adapter.configure(p)
        t1 = time.process_time()
        match = Match(scenario)
        match.reset(p.seed)
        t2 = time.process_time()
        report = match.run()
        t3 = time.process_time()
        adapter.flatten(report), adapter.effective(scenario)
        t4 = time.process_time()
        rows.append((t1 - t0, t2 - t1, t3 - t2, acc.pop("load", 0.0), t4 - t3))
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    steps.append(("peak memory, MB (not seconds)", peak))
    return steps, rows


def breakdown(text: str) -> None:
    """Print where one worker's time goes on the points of ``text``, and the parent's share."""
    from coordination.sim.sweep.backends import LocalPool
    from coordination.sim.sweep.points import expand
    from coordination.sim.sweep.runner import check_points
    from coordination.sim.sweep.spec import loads
    from coordination.sim.sweep.store import ResultsFile, row_for

    t0 = time.process_time()
    points, _ = expand(loads(text, "throughput.yaml"))
    points, _ = check_points(points)
    t1 = time.process_time()
    with LocalPool(1) as pool:
        (done,) = pool.run(_worker_breakdown, [(tuple(points), time.time())],
                           key=lambda _: "breakdown", retries=0)  # fmt: skip
    if not done.ok:
        raise SystemExit(f"the breakdown failed: {done.error}")
    steps, rows = done.value
    print("parent (CPU s):")
    print(f"  {'read the sweep file, expand and check the points':62} {t1 - t0:7.3f}")
    print("worker start-up (CPU s unless marked):")
    for name, seconds in steps:
        print(f"  {name:62} {seconds:7.3f}")
    print(
        "worker, per point (CPU s): configure  Match+reset  play  (of which kernel loads)  flatten"
    )
    for i, (c, r, play, load, f) in enumerate(rows, 1):
        print(f"  point {i:2}: {c:9.3f} {r:12.3f} {play:6.3f} {load:22.3f} {f:9.4f}")
    with tempfile.TemporaryDirectory() as tmp:
        from coordination.sim.sweep.adapter import Outcome

        t2 = time.perf_counter()
        with ResultsFile.open(Path(tmp)) as store:
            for p in points:
                store.append(row_for(p, Outcome(p.point_id, (), (), 0.0)))
            store.compact([p.point_id for p in points])
        t3 = time.perf_counter()
    print(f"parent, writing the {len(points)} rows (wall s): {t3 - t2:.3f}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="loss-30", help="shipped scenario name or path")
    p.add_argument("--points", type=int, default=16, help="points per run (default 16)")
    p.add_argument(
        "--minutes", type=float, default=1.0, help="simulated minutes per match (default 1)"
    )
    p.add_argument("--breakdown", action="store_true",
                   help="instead: where one worker's time goes, step by step")  # fmt: skip
    args = p.parse_args(argv)
    text = _sweep_text(args.scenario, args.points, args.minutes)
    if args.breakdown:
        breakdown(text)
        return 0
    rates = {}
    for workers in (1, 2):
        cpu0, _ = _children()
        minutes, wall, n = measure(workers, text)
        _reap_workers()
        cpu1, peak_mb = _children()
        rates[workers] = minutes / wall
        print(f"{workers} worker{'s' * (workers > 1)}: {n} points, {minutes:.1f} match-minutes "
              f"in {wall:.1f} s wall = {rates[workers]:.2f} match-minutes per wall second; "
              f"{minutes / (cpu1 - cpu0):.2f} per worker CPU second; "
              f"peak worker memory {peak_mb:.0f} MB")  # fmt: skip
    print(f"speed-up with 2 workers: {rates[2] / rates[1]:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
