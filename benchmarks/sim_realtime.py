"""How fast the simulator runs: a 10-minute, 5-vs-5 match in fast (headless) mode on one
core, reported as wall seconds and real-time factor (simulated seconds per wall second).

    python benchmarks/sim_realtime.py [--scenario PATH] [--minutes M] [--seed S] [--repeat R]
                                      [--profile N]

The match is ``scenarios/five-a-side.yaml`` (SPL field, the spl7 playbook on both sides, five
robots each, 6 messages a second per robot with 10 % loss, decisions at 30 Hz, physics at
60 Hz). CPU seconds (``time.process_time``) are printed beside wall seconds: on a shared,
busy machine they are the steadier figure. ``--repeat R`` plays the match R times (afresh each
time, same seed) and reports the fastest. ``--profile N`` runs it under cProfile and prints the
N most expensive functions.

The same match is then played once more on the reference path (every teammate predicted whole
by ``coordination.teammates.predict`` every frame, ``predicted_by_reference``), in the same
process, and the ratio of the CPU times printed (``--no-reference`` skips it).
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(REPO / "scenarios" / "five-a-side.yaml"))
    p.add_argument("--minutes", type=float, default=10.0)
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--repeat", type=int, default=1, metavar="R")
    p.add_argument("--profile", type=int, default=0, metavar="N")
    p.add_argument("--no-reference", action="store_true", help="skip the reference run")
    args = p.parse_args(argv)

    from coordination.sim import scenario

    sc = scenario.load(args.scenario).with_minutes(args.minutes)
    if args.seed is not None:
        sc = sc.with_seed(args.seed)
    players = f"{len(sc.home.players)}-vs-{len(sc.away.players)}"
    print(f"{sc.name}: {players}, {args.minutes:g} min, decisions {sc.match.decision_hz} Hz, "
          f"physics {sc.match.physics_hz} Hz")  # fmt: skip
    best, report = _play(sc, args.repeat, args.profile)
    wall, cpu = best
    sim = report["sim_seconds"]
    print(f"simulated {sim:.0f} s in {wall:.2f} s wall ({cpu:.2f} s CPU): "
          f"real-time factor {sim / wall:.1f} (wall), {sim / cpu:.1f} (CPU)")  # fmt: skip
    print(f"goals {report['goals']}, chasers home {report['chasers']['home']}")
    if not args.no_reference:
        from coordination.brain.mates import Heard, predicted_by_reference

        fast = Heard.predicted
        Heard.predicted = predicted_by_reference
        try:
            (_, ref_cpu), ref_report = _play(sc, 1, 0)
        finally:
            Heard.predicted = fast
        same = "same report" if _comparable(ref_report) == _comparable(report) else "REPORTS DIFFER"
        print(f"reference path: {ref_cpu:.2f} s CPU, real-time factor {sim / ref_cpu:.1f} (CPU); "
              f"fast/reference speed-up {ref_cpu / cpu:.2f}x, {same}")  # fmt: skip
    return 0


def _comparable(report: dict) -> dict:
    return {k: v for k, v in report.items() if k not in ("wall_seconds", "realtime_factor")}


def _play(sc, repeat: int, profile: int) -> tuple[tuple[float, float], dict]:
    """((wall, CPU) seconds of the fastest of ``repeat`` plays, its report); with
    ``profile``, the profile of the last play printed."""
    from coordination.sim.match import Match

    best: tuple[float, float] | None = None
    for _ in range(max(1, repeat)):
        match = Match(sc)
        match.reset()
        cpu0, wall0 = time.process_time(), time.perf_counter()
        if profile:
            prof = cProfile.Profile()
            report = prof.runcall(match.run)
        else:
            report = match.run()
        wall = time.perf_counter() - wall0
        cpu = time.process_time() - cpu0
        if best is None or cpu < best[1]:
            best = (wall, cpu)
    if profile:
        pstats.Stats(prof, stream=sys.stdout).sort_stats("tottime").print_stats(profile)
    return best, report


if __name__ == "__main__":
    sys.exit(main())
