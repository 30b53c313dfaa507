"""Team play against the targets of issue #10: one chaser and stable roles under today's SPL
message budget, heavy loss, perfect comm and total breakdown, for the home team.

    python benchmarks/teamplay.py [--minutes M] [--seeds N] [--only NAME ...]
                                  [--decider D] [--pacing P] [--fail-safe F] [--json OUT]

Every condition is a shipped scenario played for M minutes (default 10, a game) with N seeds
(default 3: the scenario's seed and the next ones). A shorter match gets its share of the
message budget (1200 per 10 minutes). "one chaser" is the fraction of the playing time in
which the team knows where the ball is with exactly one robot chasing (the report's
``one_chaser_ball_known``); "switches" are decision-caused role switches per minute, with the
formation-caused ones beside them. ``--decider``, ``--pacing`` and ``--fail-safe`` override the
home team's choice in every condition (to compare with the seed's rule, say). Figures are
means over the seeds, with the worst seed in brackets.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Condition:
    """One row of the issue's target table."""

    name: str
    scenario: str
    one_chaser_at_least: float | None
    switches_at_most: float | None


CONDITIONS = (
    Condition("1200 budget, 5 robots", "spl-message-budget", 0.95, 3.0),
    Condition("1200 budget, 7 robots", "spl-budget-7", 0.95, 3.0),
    Condition("50 % Bernoulli loss", "loss-50", 0.95, 2.0),
    Condition("perfect comm", "perfect-comm", None, 2.0),
    Condition("total breakdown", "total-breakdown", 0.75, None),
)


def _configured(path: Path, minutes: float, args: argparse.Namespace):
    from coordination.sim.scenario import load

    sc = load(path).with_minutes(minutes)
    home = sc.home
    brain, net = home.brain, home.network
    if args.decider:
        brain = replace(brain, decider=args.decider)
    if args.fail_safe:
        brain = replace(brain, fail_safe=args.fail_safe)
    if args.pacing:
        net = replace(net, pacing=args.pacing)
    return replace(sc, home=replace(home, brain=brain, network=net))


def _play(sc, seed: int) -> dict:
    from coordination.sim.match import Match

    match = Match(sc.with_seed(seed))
    match.reset()
    return match.run()


def _verdict(value: float, bound: float | None, at_least: bool) -> str:
    if bound is None:
        return "  "
    ok = value >= bound if at_least else value <= bound
    return "ok" if ok else "NO"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--minutes", type=float, default=10.0)
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--only", nargs="*", default=None, metavar="SCENARIO")
    p.add_argument("--decider", default=None)
    p.add_argument("--pacing", default=None)
    p.add_argument("--fail-safe", dest="fail_safe", default=None)
    p.add_argument("--json", default=None, metavar="OUT")
    args = p.parse_args(argv)

    rows = []
    print(f"{args.minutes:g}-minute matches, {args.seeds} seeds, home team; mean [worst seed]")
    header = (f"{'condition':<24}{'scenario':<20}{'decider':<11}{'policy':<8}"
              f"{'one chaser':>19}{'2+':>8}{'switches/min':>20}{'formation':>10}")  # fmt: skip
    print(header)
    for cond in CONDITIONS:
        if args.only and cond.scenario not in args.only:
            continue
        sc = _configured(REPO / "scenarios" / f"{cond.scenario}.yaml", args.minutes, args)
        t0 = time.perf_counter()
        reports = [_play(sc, sc.seed + k) for k in range(args.seeds)]
        wall = time.perf_counter() - t0
        one = [r["one_chaser_ball_known"]["home"] for r in reports]
        two = [r["chasers"]["home"]["2+"] for r in reports]
        sw = [r["role_switches_per_minute"]["home"] for r in reports]
        form = [r["formation_role_switches_per_minute"]["home"] for r in reports]
        row = {
            "condition": cond.name, "scenario": cond.scenario, "decider": sc.home.brain.decider,
            "policy": sc.home.network.policy, "one_chaser": statistics.mean(one),
            "one_chaser_worst": min(one), "two_plus": statistics.mean(two),
            "switches": statistics.mean(sw), "switches_worst": max(sw),
            "formation_switches": statistics.mean(form), "seeds": args.seeds,
            "minutes": args.minutes, "wall_seconds": round(wall, 1),
        }  # fmt: skip
        rows.append(row)
        ok1 = _verdict(row["one_chaser"], cond.one_chaser_at_least, True)
        ok2 = _verdict(row["switches"], cond.switches_at_most, False)
        print(
            f"{cond.name:<24}{cond.scenario:<20}{row['decider']:<11}{row['policy']:<8}"
            f"{row['one_chaser']:>8.3f} [{min(one):.3f}] {ok1}{row['two_plus']:>8.3f}"
            f"{row['switches']:>9.2f} [{max(sw):6.2f}] {ok2}{row['formation_switches']:>10.2f}",
            flush=True,
        )  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
