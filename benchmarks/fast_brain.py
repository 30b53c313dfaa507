"""What the compiled team brain costs: its cold compile, and one robot's frame
(``FastBrainController.step`` against ``BrainController`` over ``PlaybookBrain``).

    python benchmarks/fast_brain.py [--scenario PATH] [--seconds S] [--kernels]

The cold compile is measured in a fresh process with an empty numba cache (``NUMBA_CACHE_DIR``
a new temporary directory): the CPU seconds of the first frame of a match minus those of the
second. The per-frame cost: a match played on the reference path with every playbook robot's
controller shadowed by a compiled brain stepped on the same inputs; each side's CPU time over
all its steps, per step (the compiled side is warm: its code came from the cache).

``--kernels`` instead plays the match on the fast path, each team's frame made as its
compiled parts called from Python (``TeamBank.split``, so that ``step_team`` is called from
Python, one call per team and frame): three times timing each ``step_team`` call from Python
(CPU time, so with numba's dispatch of its arguments; the fastest match counts), and once with
``step_team`` replaced by a copy of it that reads the CPU's cycle counter between the parts
of each robot's ``step`` (hearing, deciding up to the playbook's question, the playbook's
answer, the rest of the decision, the ball skills and the end of it, the send policy, the
message), and prints each part's share per call. Both copies do the same work, so the two
matches are the same match. The cycle counter runs on while the process waits for a core:
on a busy machine the first figure (CPU time) is the one to trust, and the parts' shares.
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


def _cycle_counter():  # type: ignore[no-untyped-def]
    """The CPU's cycle counter in compiled code (LLVM's readcyclecounter)."""
    from llvmlite import ir
    from numba import types
    from numba.extending import intrinsic

    @intrinsic
    def cycles(typingctx):  # type: ignore[no-untyped-def]
        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            fnty = ir.FunctionType(ir.IntType(64), [])
            fn = builder.module.declare_intrinsic("llvm.readcyclecounter", [], fnty)
            return builder.call(fn, [])

        return types.int64(), codegen

    return cycles


def _cycle_kernels():  # type: ignore[no-untyped-def]
    """The instrumented ``step_team`` (compiled here, not in ``coordination``: it measures)."""
    from coordination.fast import borrowed, jit
    from coordination.fast import brain as fb
    from coordination.sim.fast import brains

    cycles = _cycle_counter()

    @jit
    def now_cycles():  # type: ignore[no-untyped-def]
        return cycles()

    @jit  # brains.step's body, its parts timed (brains.step is inlined into step_team)
    def step(cfg, sf, si, hf, hi, pm, mates, inp, active, rows, n_rows, ti, tf, codes, plan_i,
             plan_f, roles, targets, gt, skill, ws, out, may_send, said, acc):  # fmt: skip
        c0 = cycles()
        if n_rows:
            fb.hear(cfg, sf, si, hf, hi, rows, n_rows, inp[fb.X_NOW])
        c1 = cycles()
        fb.decide_pre(cfg, sf, si, hf, hi, pm, mates, inp, active, ws)
        c2 = cycles()
        brains._plan(cfg, sf, si, inp, ti, tf, codes, plan_i, plan_f, roles, targets, gt)
        c3 = cycles()
        fb.decide_post(cfg, sf, si, hf, hi, pm, mates, inp, active, ti, tf, codes, plan_i,
                       plan_f, roles, targets, gt, ws, out)  # fmt: skip
        c4 = cycles()
        if fb.chases(inp, out):
            brains._skills(cfg, sf, inp, skill)
        fb.decide_end(cfg, sf, si, inp, skill, out)
        c5 = cycles()
        talk = may_send and fb.should_send(cfg, sf, si, hf, hi, inp, active, mates)
        c6 = cycles()
        if talk:
            fb.message(cfg, sf, si, inp, said)
            fb.sent(cfg, sf, si, said, inp[fb.X_NOW])
        c7 = cycles()
        acc[0] += c1 - c0
        acc[1] += c2 - c1
        acc[2] += c3 - c2
        acc[3] += c4 - c3
        acc[4] += c5 - c4
        acc[5] += c6 - c5
        acc[6] += c7 - c6
        return talk

    @jit
    def step_team(cfg, sf, si, hf, hi, pm, mates, inp, active, rows, row_at, order, ti, tf,
                  codes, plan_i, plan_f, roles, targets, gt, skill, ws, out, due, left,
                  talking, said, sends, acc):  # fmt: skip
        c0 = cycles()
        for j in range(order.size):
            r = order[j]
            a, b = row_at[j], row_at[j + 1]
            may = talking and due[r] and left > 0
            c1 = cycles()
            # Every array borrowed, as brains.step borrows them.
            sent = step(
                borrowed(cfg)[r], borrowed(sf)[r], borrowed(si)[r], borrowed(hf)[r],
                borrowed(hi)[r], borrowed(pm)[r], borrowed(mates)[r], borrowed(inp)[r],
                borrowed(active), borrowed(rows)[a:b], b - a, borrowed(ti), borrowed(tf),
                borrowed(codes), borrowed(plan_i), borrowed(plan_f), borrowed(roles),
                borrowed(targets), borrowed(gt), borrowed(skill), borrowed(ws), borrowed(out)[r],
                may, borrowed(said)[r], acc,
            )  # fmt: skip
            took = cycles() - c1
            acc[8] += took
            acc[10 + min(j, 7)] += took
            sends[r] = sent
            if sent:
                left -= 1
        acc[7] += cycles() - c0
        acc[9] += order.size
        return left

    return now_cycles, step_team


KERNEL_PARTS = ("hear", "decide_pre", "_plan", "decide_post", "skills+end", "should_send",
                "message+sent")  # fmt: skip


def _fast_match(scenario: str, seconds: float) -> None:
    from coordination.sim.match import Match
    from coordination.sim.scenario import load

    match = Match(load(scenario).with_minutes(seconds / 60.0))
    match.reset()
    while not match.step():
        pass


def kernels(scenario: str, seconds: float) -> None:
    """Print where a ``step_team`` call's time goes (see the module docstring)."""
    import numpy as np

    from coordination.sim.fast import brains

    now_cycles, timed = _cycle_kernels()
    original = brains.step_team
    spent = [0.0, 0]

    def wall(*args):  # type: ignore[no-untyped-def]
        t = time.process_time()
        got = original(*args)
        spent[0] += time.process_time() - t
        spent[1] += 1
        return got

    acc = np.zeros(18, dtype=np.int64)

    def counted(*args):  # type: ignore[no-untyped-def]
        return timed(*args, acc)

    split = brains.TeamBank.split
    try:
        brains.TeamBank.split = True  # step_team called from Python, where it is replaced
        brains.step_team = counted
        _fast_match(scenario, 1.0)  # warm both copies
        acc[:] = 0
        _fast_match(scenario, seconds)
        brains.step_team = wall
        best = float("inf")
        for _ in range(3):  # the fastest of three (a busy machine slows some)
            spent[:] = [0.0, 0]
            _fast_match(scenario, seconds)
            best = min(best, spent[0] / spent[1])
    finally:
        brains.step_team = original
        brains.TeamBank.split = split
    t0, c0 = time.perf_counter(), now_cycles()
    while time.perf_counter() - t0 < 0.2:
        pass
    per_us = (now_cycles() - c0) / ((time.perf_counter() - t0) * 1e6)
    calls, robots = spent[1], int(acc[9])
    print(f"step_team over {calls} calls ({robots / calls:.2f} robots a call), "
          f"cycle counter {per_us:.0f} per us")  # fmt: skip
    print(f"  per call, from Python (CPU time):     {best * 1e6:7.2f} us (fastest of 3 matches)")
    print(f"  per call, inside the kernel:          {acc[7] / calls / per_us:7.2f} us")
    print(f"  per robot, its step (with the call):  {acc[8] / robots / per_us:7.2f} us")
    print("  per robot by its place in the call:  "
          + ", ".join(f"{acc[10 + j] / calls / per_us:.2f}" for j in range(round(robots / calls)))
          + " us")  # fmt: skip
    for k, name in enumerate(KERNEL_PARTS):
        print(f"    {name:<14} {acc[k] / robots / per_us:7.2f} us a robot "
              f"({100 * acc[k] / acc[7]:4.1f} % of the kernel)")  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(FIVE))
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--kernels", action="store_true", help="where a step_team call's time goes")
    args = p.parse_args(argv)
    if args.kernels:
        kernels(args.scenario, args.seconds)
        return 0
    print(
        f"cold compile (fresh process, empty numba cache): {cold_compile(args.scenario):.1f} s CPU"
    )
    ref, fast, n = per_step(args.scenario, args.seconds)
    print(f"one robot's frame over {n} frames: reference {ref * 1e6:.1f} us, "
          f"compiled {fast * 1e6:.1f} us ({ref / fast:.1f}x)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
