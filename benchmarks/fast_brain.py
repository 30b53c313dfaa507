"""What the compiled team brain costs: its cold compile, and one robot's frame
(``FastBrainController.step`` against ``BrainController`` over ``PlaybookBrain``).

    python benchmarks/fast_brain.py [--scenario PATH] [--seconds S]

The cold compile is measured in a fresh process with an empty numba cache (``NUMBA_CACHE_DIR``
a new temporary directory): the CPU seconds of the first frame of a match minus those of the
second. The per-frame cost: a match played on the reference path with every playbook robot's
controller shadowed by a compiled brain stepped on the same inputs; each side's CPU time over
all its steps, per step (the compiled side is warm: its code came from the cache).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
FIVE = REPO / "scenarios" / "five-a-side.yaml"


def _first_frames(scenario: str) -> float:
    """CPU seconds of a match's first frame beyond its second (the compile)."""
    from coordination.sim.match import Match
    from coordination.sim.scenario import load

    match = Match(load(scenario).with_minutes(1.0))
    match.reset()
    times = []
    for _ in range(2):
        t = time.process_time()
        match.step()
        times.append(time.process_time() - t)
    return times[0] - times[1]


def cold_compile(scenario: str) -> float:
    """The compile, in a fresh process with an empty numba cache."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        code = f"import sys; sys.path.insert(0, {str(REPO)!r}); import fast_brain; " \
               f"print(fast_brain._first_frames({scenario!r}))"  # fmt: skip
        out = subprocess.run([sys.executable, "-c", code], env=env, check=True, text=True,
                             capture_output=True, cwd=REPO / "benchmarks")  # fmt: skip
    return float(out.stdout.strip().splitlines()[-1])


class _Timed:
    def __init__(self, ref, fast, spent: list[float]) -> None:
        self.ref, self.fast, self.spent = ref, fast, spent

    def step(self, inputs):
        t0 = time.process_time()
        a = self.ref.step(inputs)
        t1 = time.process_time()
        self.fast.step(inputs)
        self.spent[0] += t1 - t0
        self.spent[1] += time.process_time() - t1
        self.spent[2] += 1
        return a


def per_step(scenario: str, seconds: float) -> tuple[float, float, int]:
    """(reference, compiled) CPU seconds per robot frame, and the frames."""
    from coordination.sim.controller import TeamDecoder
    from coordination.sim.fast.brains import FastBrainController
    from coordination.sim.match import Match, team_brain_config
    from coordination.sim.reference import reference_path
    from coordination.sim.scenario import load

    sc = load(scenario).with_minutes(seconds / 60.0)
    spent = [0.0, 0.0, 0]
    with reference_path():
        match = Match(sc)
        match.reset()
        decoders = [TeamDecoder(0), TeamDecoder(1)]
        for i, s in enumerate(match.robots):
            team = sc.teams[s.team]
            if team.policy == "playbook":
                fast = FastBrainController(s.team, s.number, team.playbook,
                                           team_brain_config(team), decoders[s.team])  # fmt: skip
                match.controllers[i] = _Timed(match.controllers[i], fast, spent)
        while not match.step():
            pass
    n = int(spent[2])
    return spent[0] / n, spent[1] / n, n


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(FIVE))
    p.add_argument("--seconds", type=float, default=120.0)
    args = p.parse_args(argv)
    print(
        f"cold compile (fresh process, empty numba cache): {cold_compile(args.scenario):.1f} s CPU"
    )
    ref, fast, n = per_step(args.scenario, args.seconds)
    print(f"one robot's frame over {n} frames: reference {ref * 1e6:.1f} us, "
          f"compiled {fast * 1e6:.1f} us ({ref / fast:.1f}x)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
