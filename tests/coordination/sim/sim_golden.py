"""Golden reports: every shipped scenario played for 30 s of game with a fixed seed, recorded
once and compared bit for bit afterwards, so that a refactor that should not change
behaviour provably does not.

Work that changes behaviour on purpose records them again, and says so in its commit:

    .venv/bin/python tests/coordination/sim/sim_golden.py
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"
DATA = Path(__file__).resolve().parent / "data" / "golden"
SECONDS = 30.0
SEED = 8  # one fixed seed for every scenario, whatever its file says
WALL_KEYS = ("wall_seconds", "realtime_factor")  # the only measures that depend on the machine


def shipped() -> list[Path]:
    return sorted(SCENARIOS.glob("*.yaml"))


def play(path: Path) -> dict:
    """The report of ``path`` played for ``SECONDS`` with ``SEED``, without the wall-clock
    measures, plus every robot's and the ball's final pose at full precision (the report
    rounds to 6 decimals, which could hide a drift)."""
    from coordination.sim.match import Match
    from coordination.sim.scenario import load

    sc = load(path).with_minutes(SECONDS / 60.0).with_seed(SEED)
    match = Match(sc)
    match.reset()
    report = {k: v for k, v in match.run().items() if k not in WALL_KEYS}
    snap = match.snapshot()
    report["final"] = {
        "ball": [repr(v) for v in snap.ball],
        "robots": [[r.team, r.number, [repr(v) for v in r.pose]] for r in snap.robots],
    }
    return report


def as_text(report: dict) -> str:
    # Floats written by repr (json's own): equal text means equal bits.
    return json.dumps(report, indent=1, sort_keys=True) + "\n"


def golden_path(path: Path) -> Path:
    return DATA / f"{path.stem}.json"


def record() -> int:
    from playbook.io import write_atomic

    DATA.mkdir(parents=True, exist_ok=True)
    for path in shipped():
        write_atomic(golden_path(path), as_text(play(path)), backup=False)
        print(f"recorded {golden_path(path).relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(record())
