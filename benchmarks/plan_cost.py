"""What one question to the playbook costs: the library's ``evaluate`` against the exported
module's ``plan``, on the same random situations.

    python benchmarks/plan_cost.py [PLAYBOOK.yaml] [-n CALLS] [--repeat R]

Without a file it takes the first ``strategies/*.yaml`` (read with ``playbook.io``), or the
rich test playbook of ``tests/playbook/export`` when there is none (or no loader yet).
Prints microseconds per call for each (best of R runs) and their ratio.
"""

from __future__ import annotations

import argparse
import glob
import os
import sys
import timeit

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIXTURES = os.path.join(REPO, "tests", "playbook", "export")


def _playbook(path: str | None):
    """(playbook, the name it is shown under)."""
    if path is None:
        shipped = sorted(glob.glob(os.path.join(REPO, "strategies", "*.yaml")))
        try:
            from playbook.io import load
        except ImportError:
            shipped = []
        if shipped:
            return load(shipped[0]), os.path.relpath(shipped[0], REPO)
        sys.path.insert(0, FIXTURES)
        from export_fixture_playbooks import rich_playbook

        return rich_playbook(), "rich test playbook"
    from playbook.io import load

    return load(path), path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="time library evaluate vs exported plan")
    p.add_argument("file", nargs="?", help="playbook YAML (default: see module doc)")
    p.add_argument("-n", "--calls", type=int, default=20000, help="calls per run")
    p.add_argument("--repeat", type=int, default=5, help="runs; the best is reported")
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args(argv)

    sys.path.insert(0, FIXTURES)
    from export_helpers import load_exported, random_situations

    from playbook.evaluate import evaluate
    from playbook.export import export_source
    from playbook.situation import Situation

    pb, shown = _playbook(args.file)
    module = load_exported(export_source(pb, shown))
    cases = random_situations(pb, args.calls, args.seed)
    forced = [{k: exp[k] for k in ("strategy", "formation") if k in exp} for _, _, exp in cases]

    # Both sides build and check the situation inside the timed loop, as a robot would.
    def run_library() -> None:
        for ((bx, by), lib, _), force in zip(cases, forced, strict=True):
            evaluate(pb, Situation(bx, by, **lib), **force).as_dicts()

    def run_export() -> None:
        plan = module.plan
        for (bx, by), _, exp in cases:
            plan(bx, by, **exp)

    lib = min(timeit.repeat(run_library, number=1, repeat=args.repeat)) / args.calls * 1e6
    exp = min(timeit.repeat(run_export, number=1, repeat=args.repeat)) / args.calls * 1e6
    print(f"playbook: {shown}; {args.calls} random situations, best of {args.repeat}")
    print(f"library evaluate(...).as_dicts(): {lib:8.2f} us per call")
    print(f"exported plan(...):               {exp:8.2f} us per call")
    print(f"ratio library / export:           {lib / exp:8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
