"""How fast the simulator runs: a 10-minute, 5-vs-5 match in fast (headless) mode on one
core, reported as wall seconds and real-time factor (simulated seconds per wall second).

    python benchmarks/sim_realtime.py [--scenario PATH] [--minutes M] [--seed S] [--repeat R]
                                      [--profile N] [--phases] [--reference-phases]
                                      [--no-reference] [--no-cold]

The match is ``scenarios/five-a-side.yaml`` (SPL field, the spl7 playbook on both sides, five
robots each, 6 messages a second per robot with 10 % loss, decisions at 30 Hz, physics at
60 Hz). CPU seconds (``time.process_time``) are printed beside wall seconds: on a shared,
busy machine they are the steadier figure. ``--repeat R`` plays the match R times (afresh each
time, same seed) and reports the fastest. ``--profile N`` runs it under cProfile and prints the
N most expensive functions. ``--phases`` plays it once more with a CPU timer around each phase
of a frame (referee, perception, network, each robot's controller and within it the brain's
decision and send policy, walk, physics, metrics) and prints each phase's share; the timers
add their own cost, spread over the phases.

``--constant-controllers`` plays the same match once more (fastest of ``--repeat``) with every
robot's controller answering a fixed output (``_Constant``: a fixed walk target, a fixed packet
whenever its network may send, a fixed decision), and prints the CPU per frame, the part of
it spent in the fast frame's controller loop (``FastFrame._each``: the robots' inputs, the
controllers and acting on their outputs), the rest (the simulator's own share of a frame) and
that match's phases.

The same match is then played once more on the reference path
(``coordination.sim.reference.reference_path``: every speed-up off, e.g. every teammate
predicted whole by ``coordination.teammates.predict`` every frame), in the same process, and
the ratio of the CPU times printed (``--no-reference`` skips it). The fast path compiles its
kernels with numba (``coordination.fast.jit``, cached on disk): the figures above are warm,
and the cold cost is measured beside them by playing a 20 s match in a fresh process with an
empty numba cache (``NUMBA_CACHE_DIR`` a new directory), then again with that cache, once
with every kernel and once with the simulator's alone (the compiled brain off; ``--no-cold``
skips both). ``--reference-phases`` times the phases on the reference path too.
Last, the peak resident memory of the process.
"""

from __future__ import annotations

import argparse
import collections
import cProfile
import pstats
import resource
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
    p.add_argument("--phases", action="store_true", help="time each phase of a frame")
    p.add_argument(
        "--reference-phases", action="store_true", help="time each phase on the reference path too"
    )
    p.add_argument("--no-reference", action="store_true", help="skip the reference run")
    p.add_argument("--no-cold", action="store_true", help="skip the cold-compile measurement")
    p.add_argument(
        "--constant-controllers", action="store_true",
        help="time the simulator's own share of a frame, every controller answering a constant",
    )  # fmt: skip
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
    if args.phases:
        _phases(sc)
    if args.reference_phases:
        from coordination.sim.reference import reference_path

        with reference_path():
            _phases(sc, REFERENCE_PHASES)
    if args.constant_controllers:
        _constant(sc, args.repeat)
    if not args.no_cold:
        for what, label in (("all", "every kernel"), ("simulator", "the simulator's alone")):
            cold, cached = _cold(args.scenario, what)
            print(f"first run in a fresh process ({COLD_SECONDS:g} s match, CPU, {label}): "
                  f"{cold:.2f} s with an empty numba cache, {cached:.2f} s with the cache on "
                  f"disk; cold compile cost {cold - cached:.2f} s")  # fmt: skip
    if not args.no_reference:
        from coordination.sim.reference import reference_path

        with reference_path():
            (_, ref_cpu), ref_report = _play(sc, 1, 0)
        same = "same report" if _comparable(ref_report) == _comparable(report) else "REPORTS DIFFER"
        print(f"reference path: {ref_cpu:.2f} s CPU, real-time factor {sim / ref_cpu:.1f} (CPU); "
              f"fast/reference speed-up {ref_cpu / cpu:.2f}x, {same}")  # fmt: skip
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux
    print(f"peak memory (resident) {peak:.0f} MB")
    return 0


COLD_SECONDS = 20.0  # INITIAL, READY, SET and some PLAYING: every kernel is called
_COLD = """
import sys, time
if sys.argv[3] == "simulator":  # the compiled brain off: the simulator's own kernels only
    try:
        import coordination.sim.fast.brains as brains
        brains.ENABLED = False
    except ImportError:
        pass
from coordination.sim import scenario
from coordination.sim.match import Match
sc = scenario.load(sys.argv[1]).with_minutes(float(sys.argv[2]) / 60.0)
t0 = time.process_time()
match = Match(sc)
match.reset()
match.run()
print(time.process_time() - t0)
"""


def _cold(path: str, what: str = "all") -> tuple[float, float]:
    """CPU seconds of a short match in a fresh process, first with an empty numba cache
    (every kernel compiled), then with the cache that run left on disk. ``what``: "all", or
    "simulator" for the simulator's kernels alone (the compiled brain off)."""
    import os
    import subprocess
    import tempfile

    out = []
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for _ in range(2):
            done = subprocess.run(
                [sys.executable, "-c", _COLD, path, str(COLD_SECONDS), what], env=env,
                cwd=REPO, check=True, capture_output=True, text=True,
            )  # fmt: skip
            out.append(float(done.stdout.split()[-1]))
    return out[0], out[1]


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


# (label, module, class, method): the phases of a frame, outermost first. A phase's time
# includes the phases it calls (the brain's decision is inside the robot's controller).
_ROBOTS = (
    ("  controller (decode, brain, encode)", "coordination.sim.controller", "BrainController",
     "step"),
    ("  controller (compiled brain)", "coordination.sim.fast.brains", "FastBrainController",
     "step"),
    ("  team of compiled brains, one call", "coordination.sim.fast.brains", "TeamBank",
     "decide"),
    ("    brain: decide", "coordination.brain.playbook_brain", "PlaybookBrain", "decide"),
    ("    brain: send policy", "coordination.brain.playbook_brain", "PlaybookBrain",
     "should_send"),
)  # fmt: skip
REFERENCE_PHASES = (
    ("referee, ball placements", "coordination.sim.match", "Match", "_judge"),
    ("perception, ball filters", "coordination.sim.match", "Match", "_perceive"),
    ("network delivery", "coordination.sim.match", "Match", "_deliver"),
    ("robots (controllers, walk, sending)", "coordination.sim.match", "Match", "_decide"),
    *_ROBOTS,
    ("world: drive", "coordination.sim.world", "World", "drive"),
    ("world: physics", "coordination.sim.world", "World", "step"),
    ("world: read state", "coordination.sim.world", "World", "state"),
    ("metrics", "coordination.sim.metrics", "Metrics", "frame"),
)  # fmt: skip
# The fast path's frame (coordination.sim.fast.frame.FastFrame): the walk is part of drive.
FAST = "coordination.sim.fast.frame"
PHASES = (
    ("world read, referee check, perception", FAST, "FastFrame", "_judge"),
    ("  referee (acting frames)", "coordination.sim.match", "Match", "_judge"),
    ("network delivery", FAST, "FastFrame", "_deliver"),
    ("robots (controllers, sending)", FAST, "FastFrame", "_decide"),
    *_ROBOTS,
    ("walk and drive", FAST, "FastFrame", "_drive"),
    ("world: physics", "coordination.sim.world", "World", "step"),
    ("metrics", "coordination.sim.metrics", "Metrics", "frame"),
)  # fmt: skip


def _phases(sc, phases=PHASES, controllers=None) -> None:
    """Play the match once with a CPU timer around every phase; print their shares."""
    import importlib

    from coordination.sim.match import Match

    spent: collections.Counter[str] = collections.Counter()
    calls: collections.Counter[str] = collections.Counter()
    clock = time.process_time
    saved = []
    for label, module, cls_name, name in phases:
        cls = getattr(importlib.import_module(module), cls_name)
        fn = cls.__dict__[name]
        saved.append((cls, name, fn))

        def timed(*a, _fn=fn, _label=label, **k):
            t0 = clock()
            try:
                return _fn(*a, **k)
            finally:
                spent[_label] += clock() - t0
                calls[_label] += 1

        setattr(cls, name, timed)
    try:
        match = Match(sc, controllers=controllers)
        match.reset()
        t0 = clock()
        match.run()
        total = clock() - t0
    finally:
        for cls, name, fn in saved:
            setattr(cls, name, fn)
    print(f"phases (timed run: {total:.2f} s CPU, {match.frame} frames):")
    for label, *_ in phases:
        each = 1e6 * spent[label] / max(1, calls[label])
        print(f"  {label:38s} {spent[label]:7.2f} s {100 * spent[label] / total:5.1f} %  "
              f"{calls[label]:8d} calls, {each:6.1f} us each")  # fmt: skip


class _Constant:
    """A controller answering the same every frame: walk to a spot of its own (team frame),
    a fixed packet whenever its network may send, a fixed decision (so the metrics count)."""

    def __init__(self, team: int, number: int) -> None:
        from coordination.brain import Decision
        from coordination.sim.controller import Output

        target = (-3.0 + 0.8 * number, 1.5 * (number % 3 - 1), 0.0)
        d = Decision(target, "Defender", "Left", "Kickoff", False, False, False, (0.0, 0.0), 0.0)
        packet = bytes([team, number]) * 20
        self._quiet = Output(target=target, decision=d)
        self._sending = Output(target=target, message=packet, decision=d)

    def step(self, inputs):  # type: ignore[no-untyped-def]
        return self._sending if inputs.may_send else self._quiet


CONSTANT_PHASES = tuple(p for p in PHASES if p[1] != "coordination.sim.fast.brains") + (
    ("  controllers' loop, acting", FAST, "FastFrame", "_each"),
)


def _cpu_timed(fn, spent: list):  # type: ignore[no-untyped-def]
    """``fn`` with a CPU timer: ``spent[0]`` sums its seconds, ``spent[1]`` counts calls."""
    clock = time.process_time

    def timed(*a):  # type: ignore[no-untyped-def]
        t0 = clock()
        fn(*a)
        spent[0] += clock() - t0
        spent[1] += 1

    return timed


def _constant(sc, repeat: int) -> None:
    """The match with every controller a ``_Constant``: CPU per frame, the controllers' loop
    within it (a CPU timer around ``FastFrame._each``; the timer's own cost, measured around
    a no-op as many times, taken out of both figures), the simulator's share (the rest),
    then the phases."""
    from coordination.sim.fast.frame import FastFrame
    from coordination.sim.match import Match

    controllers = {(t, n): _Constant for t, team in enumerate(sc.teams) for n in team.players}
    each = FastFrame.__dict__["_each"]
    clock = time.process_time
    best = None
    for _ in range(max(1, repeat)):
        spent = [0.0, 0]
        FastFrame._each = _cpu_timed(each, spent)
        try:
            match = Match(sc, controllers=controllers)
            match.reset()
            cpu0 = clock()
            match.run()
            cpu = clock() - cpu0
        finally:
            FastFrame._each = each
        idle = [0.0, 0]
        noop = _cpu_timed(lambda *a: None, idle)
        t0 = clock()
        for _ in range(spent[1]):
            noop(None, None, None, None, None)
        timers = clock() - t0  # what the timers added to the match
        cpu, loop = cpu - timers, spent[0] - idle[0]
        if best is None or cpu < best[0]:
            best = (cpu, loop, match.frame)
    cpu, loop, frames = best
    per, in_loop = 1e6 * cpu / frames, 1e6 * loop / frames
    print(f"constant controllers: {cpu:.2f} s CPU (timer cost taken out), {frames} frames, "
          f"{per:.1f} us a frame; the controllers' loop {in_loop:.1f} us, the simulator's "
          f"share {per - in_loop:.1f} us a frame ({(cpu - loop):.2f} s a match)")  # fmt: skip
    _phases(sc, CONSTANT_PHASES, controllers)


if __name__ == "__main__":
    sys.exit(main())
