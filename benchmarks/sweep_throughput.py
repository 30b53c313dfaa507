"""Sweep throughput: simulated match-minutes per wall second on the local process pool, with
1 and with 2 workers, and their ratio.

    python benchmarks/sweep_throughput.py [--scenario NAME] [--points N] [--minutes M]

Each run plays the same N points (a grid over epsilon and loss on the shipped scenario
``loss-30`` by default) into a fresh temporary folder. The wall time is the whole sweep as
a user waits for it: pool start-up, scenario loading and writing rows included. Beside it:
match-minutes per CPU second of the workers (steadier than wall time on a busy machine) and
the peak memory (resident set) of the largest worker, both from the operating system's
accounting of the finished worker processes (``getrusage(RUSAGE_CHILDREN)``), so the first
run (1 worker) gives them per worker.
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


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="loss-30", help="shipped scenario name or path")
    p.add_argument("--points", type=int, default=16, help="points per run (default 16)")
    p.add_argument(
        "--minutes", type=float, default=1.0, help="simulated minutes per match (default 1)"
    )
    args = p.parse_args(argv)
    text = _sweep_text(args.scenario, args.points, args.minutes)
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
