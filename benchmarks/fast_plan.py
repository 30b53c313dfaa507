"""What the playbook's whole answer to one situation costs (the formation, every field slot's
target and the goalie's): the library's ``LazyPlan``, the compiled plan called from Python
(``coordination.fast.plan.CompiledPlaybook``), and its kernels called from compiled code (as
the compiled brain calls them); and the cold compile of ``coordination.fast.plan``.

    python benchmarks/fast_plan.py [PLAYBOOK.yaml] [-n SITUATIONS] [--repeat R] [--no-cold]

CPU microseconds per situation, best of R runs. The cold compile runs in a child process
with an empty numba cache directory.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COLD = """
import time
t0 = time.process_time()
from playbook import io
from playbook.situation import Situation
from coordination.fast.plan import CompiledPlaybook
source = CompiledPlaybook(io.load({path!r}))
plan = source.plan(Situation(0.5, 0.5, "PLAYING"))
plan.chosen, plan.target(0), plan.goalie_target()
print(time.process_time() - t0)
"""


def _situations(pb, n, seed):
    import numpy as np

    from playbook.situation import GAME_STATES, Situation

    rng = np.random.default_rng(seed)
    hl, hw = pb.field.half_length, pb.field.half_width
    out = []
    for k in range(n):
        bx, by = (float(v) for v in rng.uniform(-1.1, 1.1, 2) * (hl, hw))
        state = GAME_STATES[3] if k % 4 else GAME_STATES[k % 5]
        lost = float(rng.choice([0.0, 0.0, rng.uniform(0.0, 8.0)]))
        kick = float(rng.choice([float("inf"), rng.uniform(0.0, 20.0)]))
        out.append(Situation(bx, by, state, 0, True, kick, lost, float(rng.uniform(0, 600))))
    return out


def _python_cost(source, situations) -> float:
    t0 = time.process_time()
    for s in situations:
        plan = source.plan(s)
        _ = plan.chosen
        for i in range(len(plan.roles)):
            plan.target(i)
        plan.goalie_target()
    return (time.process_time() - t0) / len(situations) * 1e6


def _compiled_loop():
    import numpy as np

    from coordination.fast import jit
    from coordination.fast.plan import goalie_target, plan_formation, slot_count, slot_target

    @jit
    def whole_answers(ti, tf, si, sf):
        acc = 0.0
        for k in range(si.shape[0]):
            bx, by, kick, lost, gt = sf[k, 0], sf[k, 1], sf[k, 2], sf[k, 3], sf[k, 4]
            state, fp, goalie = si[k, 0], si[k, 1], si[k, 2] == 1
            f = plan_formation(ti, tf, bx, by, state, fp, goalie, kick, lost, gt, -1)
            for i in range(slot_count(ti, tf, f, fp)):
                acc += slot_target(ti, tf, f, i, bx, by, state, fp, goalie, kick, lost, gt)[2]
            acc += goalie_target(ti, tf, f, bx, by, state, fp, goalie, kick, lost, gt)[2]
        return acc

    return whole_answers, np


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="time LazyPlan vs the compiled plan")
    p.add_argument("file", nargs="?", default=os.path.join(REPO, "strategies", "spl7.yaml"))
    p.add_argument("-n", "--situations", type=int, default=5000)
    p.add_argument("--repeat", type=int, default=5, help="runs; the best is reported")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--no-cold", action="store_true", help="skip the cold compile")
    args = p.parse_args(argv)

    from coordination.brain.plan import LibraryPlaybook
    from coordination.fast.plan import CompiledPlaybook, situation_numbers
    from playbook import io

    pb = io.load(args.file)
    situations = _situations(pb, args.situations, args.seed)
    library, compiled = LibraryPlaybook(pb), CompiledPlaybook(pb)
    whole_answers, np = _compiled_loop()
    nums = [situation_numbers(s) for s in situations]
    si = np.array([(n[2], n[3], int(n[4])) for n in nums], dtype=np.int64)
    sf = np.array([(n[0], n[1], n[5], n[6], n[7]) for n in nums], dtype=np.float64)
    ti, tf = compiled.tables.ints, compiled.tables.floats
    whole_answers(ti, tf, si[:1], sf[:1])
    _python_cost(compiled, situations[:10])

    def inside() -> float:
        t0 = time.process_time()
        whole_answers(ti, tf, si, sf)
        return (time.process_time() - t0) / len(situations) * 1e6

    lazy = min(_python_cost(library, situations) for _ in range(args.repeat))
    from_python = min(_python_cost(compiled, situations) for _ in range(args.repeat))
    from_numba = min(inside() for _ in range(args.repeat))
    print(f"{os.path.relpath(args.file, REPO)}: {len(situations)} situations, the whole answer")
    print(f"  LazyPlan (library)            {lazy:8.2f} us CPU")
    print(f"  CompiledPlaybook, from Python {from_python:8.2f} us CPU ({lazy / from_python:.1f}x)")
    print(f"  kernels, from compiled code   {from_numba:8.2f} us CPU ({lazy / from_numba:.1f}x)")
    if not args.no_cold:
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache)
            out = subprocess.run(
                [sys.executable, "-c", COLD.format(path=args.file)],
                env=env, cwd=REPO, capture_output=True, text=True, check=True,
            )  # fmt: skip
        print(f"  cold compile and first answer {float(out.stdout):8.2f} s CPU (import included)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
