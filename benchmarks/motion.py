"""What the motion code costs: leg and arm IK solves per second, the walk generator's and the
whole engine's cost per 12 ms LoLA cycle, and the late cycles of a real-time motion loop
against the LoLA emulator (in its own process, as LoLA is on a Nao).

    python benchmarks/motion.py [--seconds 10] [--ik N] [--cycles N]

Cycle costs are printed as median, 99th percentile and worst, on one core; the aim for the
walk generator is under 2 ms.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def _ik_rate(chain: str, n: int, position_only: bool = False) -> float:
    from agent.motion import nao
    from agent.motion.kinematics import forward, inverse

    rng = np.random.default_rng(1)
    lims = np.array(nao.chain_limits(chain))
    targets = []
    for _ in range(n):
        q = rng.uniform(lims[:, 0], lims[:, 1])
        if chain.endswith("_leg"):
            q[3] = rng.uniform(0.0, lims[3, 1])
        targets.append(forward(chain, q))
    start = time.perf_counter()
    for t in targets:
        inverse(chain, t, position_only=position_only)
    return n / (time.perf_counter() - start)


def _cycle_costs(step, cycles: int) -> list[tuple[float, float]]:
    """(CPU time of this thread, wall time) of each call: the CPU figure is the cost on one
    core, the wall figure adds whatever else the machine was running."""
    costs = []
    for _ in range(cycles):
        c, t = time.thread_time(), time.perf_counter()
        step()
        costs.append((time.thread_time() - c, time.perf_counter() - t))
    return costs


def _describe(costs: list[tuple[float, float]]) -> str:
    parts = []
    for name, ms in (("CPU", [c * 1000 for c, _ in costs]), ("wall", [w * 1000 for _, w in costs])):
        ms.sort()
        p99 = ms[min(len(ms) - 1, int(0.99 * len(ms)))]
        parts.append(f"{name} median {statistics.median(ms):.3f} ms, p99 {p99:.3f} ms, "
                     f"worst {ms[-1]:.3f} ms")  # fmt: skip
    return "; ".join(parts)


def _walk_costs(cycles: int) -> list[tuple[float, float]]:
    from agent.motion.walk import WalkGenerator

    walk = WalkGenerator()
    commands = [(0.3, 0.0, 0.0), (0.1, 0.15, 0.0), (0.2, 0.0, 1.0), (-0.1, -0.1, -0.5)]
    costs: list[tuple[float, float]] = []
    per = cycles // len(commands)
    for command in commands:
        walk.set_velocity(command)
        costs += _cycle_costs(lambda: walk.sample(0.012), per)
    return costs


def _engine_costs(cycles: int) -> list[tuple[float, float]]:
    from agent.motion.engine import MotionEngine
    from agent.platform.base import HeadRequest, MotionKind, MotionRequest, SensorFrame

    engine = MotionEngine()
    frame = SensorFrame(time_s=0.0)
    walk = MotionRequest(MotionKind.WALK, velocity=(0.25, 0.05, 0.4))
    head = HeadRequest(0.5, 0.1)
    for _ in range(300):  # stand up out of the boot posture first
        engine.step(frame, walk, head)
    return _cycle_costs(lambda: engine.step(frame, walk, head), cycles)


def _emulator_late(seconds: float) -> str:
    from agent.motion.loop import constant, run_motion_loop
    from agent.platform.base import MotionKind, MotionRequest
    from agent.platform.lola import LolaPlatform

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "robocup")
        code = "from playbook.cli import run; run()"
        server = subprocess.Popen(
            [sys.executable, "-c", code, "lola-emulator", "--socket", path, "--once"],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
        )  # fmt: skip
        try:
            body = LolaPlatform(path, connect_timeout_s=20.0)
            walk = MotionRequest(MotionKind.WALK, velocity=(0.25, 0.0, 0.3))
            with body:
                run_motion_loop(body, constant(walk), seconds=2.0)  # stand up, start walking
                before = body.stats.late, body.stats.skipped, body.stats.cycles
                report = run_motion_loop(body, constant(walk), seconds=seconds)
            out, _ = server.communicate(timeout=30)
        finally:
            server.kill()
    late = report.late - before[0]
    skipped = report.skipped - before[1]
    cycles = body.stats.cycles - before[2]
    return (
        f"{cycles} cycles in {report.seconds:.1f} s: {late} late answers, {skipped} stale "
        f"sensor maps skipped, slowest answer {report.max_answer_ms:.2f} ms"
        f" (emulator: {out.strip()})"
    )


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=10.0, help="emulator run (default 10 s)")
    p.add_argument("--ik", type=int, default=2000, help="leg IK solves to time")
    p.add_argument("--cycles", type=int, default=4000, help="walk cycles to time")
    args = p.parse_args(argv)
    for chain in ("left_leg", "right_leg"):
        print(f"IK {chain} (closed form): {_ik_rate(chain, args.ik):,.0f} solves/s")
    n = max(20, args.ik // 50)
    print(f"IK left_arm (damped least squares, pose): {_ik_rate('left_arm', n):,.0f} solves/s")
    rate = _ik_rate("left_arm", n, position_only=True)
    print(f"IK left_arm (damped least squares, position): {rate:,.0f} solves/s")
    print(f"walk generator per 12 ms cycle: {_describe(_walk_costs(args.cycles))}")
    print(f"motion engine per 12 ms cycle (walk, head): {_describe(_engine_costs(args.cycles))}")
    print(f"motion loop against the LoLA emulator: {_emulator_late(args.seconds)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
