"""Compile the fast path's kernels once, ahead of use: ``python -m coordination.sim.fast.warm``.

numba compiles a kernel at its first call and caches the machine code on disk
(``coordination.fast.cache_dir``). Cold, that takes tens of seconds of CPU, which the first
match a user plays (the editor's live view, ``playbook simulate``) would otherwise spend
frozen. ``scripts/setup.sh`` runs this, so a fresh clone compiles while it installs; with
the cache already on disk it takes about a second. It then deletes the caches of older
sources (``coordination.fast.prune_caches``).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

WARM_SCENARIOS = ("five-a-side.yaml", "burst-loss-60.yaml")
WARM_SECONDS = 3.0


def warm(scenarios_dir: Path, seconds: float = WARM_SECONDS) -> float:
    """Play a few seconds of shipped scenarios whose teams run every kind of fast-path
    kernel (the compiled brain and plan, the frame, the loss models); CPU seconds taken."""
    from coordination.sim import scenario
    from coordination.sim.match import Match

    t0 = time.process_time()
    for name in WARM_SCENARIOS:
        match = Match(scenario.load(scenarios_dir / name).with_minutes(seconds / 60.0))
        match.reset()
        match.run()
    return time.process_time() - t0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = Path(__file__).resolve().parents[3]
    p.add_argument("--scenarios", type=Path, default=root / "scenarios")
    args = p.parse_args(argv)
    from coordination.fast import JIT_ENABLED, cache_dir, prune_caches

    if not JIT_ENABLED:
        print("fast path: NBPLAYBOOK_NO_JIT=1, nothing to compile")
        return 0
    cpu = warm(args.scenarios)
    print(f"fast path compiled and cached in {cache_dir()} ({cpu:.1f} s CPU)")
    gone = prune_caches()
    if gone:
        print(f"deleted {len(gone)} cache folder(s) of older sources")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
