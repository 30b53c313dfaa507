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
    args = p.parse_args(argv)

    from coordination.sim import scenario
    from coordination.sim.match import Match

    sc = scenario.load(args.scenario).with_minutes(args.minutes)
    if args.seed is not None:
        sc = sc.with_seed(args.seed)
    players = f"{len(sc.home.players)}-vs-{len(sc.away.players)}"
    print(f"{sc.name}: {players}, {args.minutes:g} min, decisions {sc.match.decision_hz} Hz, "
          f"physics {sc.match.physics_hz} Hz")  # fmt: skip
    best: tuple[float, float] | None = None
    for _ in range(max(1, args.repeat)):
        match = Match(sc)
        match.reset()
        cpu0, wall0 = time.process_time(), time.perf_counter()
        if args.profile:
            prof = cProfile.Profile()
            report = prof.runcall(match.run)
        else:
            report = match.run()
        wall = time.perf_counter() - wall0
        cpu = time.process_time() - cpu0
        if best is None or cpu < best[1]:
            best = (wall, cpu)
    wall, cpu = best
    sim = report["sim_seconds"]
    print(f"simulated {sim:.0f} s in {wall:.2f} s wall ({cpu:.2f} s CPU): "
          f"real-time factor {sim / wall:.1f} (wall), {sim / cpu:.1f} (CPU)")  # fmt: skip
    print(f"goals {report['goals']}, chasers home {report['chasers']['home']}")
    if args.profile:
        pstats.Stats(prof, stream=sys.stdout).sort_stats("tottime").print_stats(args.profile)
    return 0


if __name__ == "__main__":
    sys.exit(main())
