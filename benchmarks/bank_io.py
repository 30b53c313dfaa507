"""What the Python around a team's compiled brains costs per decision frame: the robots phase
of the fast frame (``FastFrame._decide``) against the compiled brains' own ``step_team``.

    python benchmarks/bank_io.py [--scenario PATH] [--minutes M]

Plays the match (``scenarios/five-a-side.yaml``, 10 minutes) twice with CPU timers around the
phases of the robots' frame (as ``sim_realtime.py --phases`` does; the timers add their own
cost), after a short match untimed (the compiled code loads from the cache on first use). First as it runs: the
robots phase, the team call (``TeamBank.decide``) and within it the one compiled call
(``team_frame``: decode, gather, ``step_team``, act and encode), the game information, the
network's due slots and sends, the metrics. Then with the team call made as its four compiled
parts from Python (``TeamBank.split``), so that ``step_team`` is timed alone (with its own
dispatch, which the one call does not pay). Prints each phase, then the robots phase less
``step_team``, per frame, each timed in a run of its own (no other timer's cost in it): what
the Python around the brains costs.
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

FAST = "coordination.sim.fast.frame"
BRAINS = "coordination.sim.fast.brains"
NET = "coordination.sim.fast.network"
# (label, module, class or None for a module function, name), as sim_realtime's phases.
ONE_CALL = (
    ("robots (FastFrame._decide)", FAST, "FastFrame", "_decide"),
    ("  game information (Match._game_fields)", "coordination.sim.match", "Match", "_game_fields"),
    ("  team call (TeamBank.decide)", BRAINS, "TeamBank", "decide"),
    ("    packets as Python gives them", BRAINS, "TeamBank", "_packets"),
    ("    compiled: team_frame", BRAINS, None, "team_frame"),
    ("  network: due slots", NET, "FastNetwork", "due_now"),
    ("  network: send", NET, "FastNetwork", "transmit"),
    ("metrics (Metrics.frame)", "coordination.sim.metrics", "Metrics", "frame"),
    ("  compiled: _count", "coordination.sim.metrics", None, "_count"),
)  # fmt: skip
SPLIT = (
    ("robots (FastFrame._decide)", FAST, "FastFrame", "_decide"),
    ("  team call (TeamBank.decide)", BRAINS, "TeamBank", "decide"),
    ("    compiled: decode the packets", BRAINS, None, "_hear_all"),
    ("    compiled: gather the inputs", BRAINS, None, "_gather"),
    ("    compiled: step_team (the brains)", BRAINS, None, "step_team"),
    ("    compiled: act, encode the packets", BRAINS, None, "_scatter"),
)  # fmt: skip


def _timed(sc, phases) -> tuple[dict[str, float], int]:
    """CPU seconds per phase label of one match, and its frames."""
    import importlib

    from coordination.sim.match import Match

    spent: collections.Counter[str] = collections.Counter()
    saved = []
    for label, module, cls_name, name in phases:
        mod = importlib.import_module(module)
        owner = mod if cls_name is None else getattr(mod, cls_name)
        fn = owner.__dict__[name]
        saved.append((owner, name, fn))

        def timed(*a, _fn=fn, _label=label, **k):
            t0 = time.process_time()
            try:
                return _fn(*a, **k)
            finally:
                spent[_label] += time.process_time() - t0

        setattr(owner, name, timed)
    try:
        match = Match(sc)
        match.reset()
        match.run()
    finally:
        for owner, name, fn in saved:
            setattr(owner, name, fn)
    return dict(spent), match.frame


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(REPO / "scenarios" / "five-a-side.yaml"))
    p.add_argument("--minutes", type=float, default=10.0)
    args = p.parse_args(argv)

    from coordination.sim import scenario
    from coordination.sim.fast.brains import TeamBank

    sc = scenario.load(args.scenario).with_minutes(args.minutes)
    _timed(sc.with_minutes(0.5), ())  # the compiled code loaded from the cache, untimed
    robots_only, frames = _timed(sc, ONE_CALL[:1])
    one, _ = _timed(sc, ONE_CALL)
    TeamBank.split = True
    try:
        split, _ = _timed(sc, SPLIT)
        brains_only, _ = _timed(sc, SPLIT[4:5])
    finally:
        TeamBank.split = False
    for title, phases, spent in (("one compiled call", ONE_CALL, one),
                                 ("the call split in four", SPLIT, split)):  # fmt: skip
        print(f"{title} ({frames} frames), us per frame:")
        for label, *_ in phases:
            print(f"  {label:40s} {1e6 * spent.get(label, 0.0) / frames:7.1f}")
    robots, brains = robots_only[ONE_CALL[0][0]], brains_only[SPLIT[4][0]]
    print(f"robots phase less step_team: {1e6 * (robots - brains) / frames:.1f} us per frame "
          f"(robots {1e6 * robots / frames:.1f} timed alone, step_team "
          f"{1e6 * brains / frames:.1f} timed alone in the split call, with its dispatch)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
