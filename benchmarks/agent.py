"""The agent's speed: its frame time without vision (the Brain's ten steps on simulated
percepts, team packets and GameController packets), and the real-time factor of a match of
agent processes against the same match in process, with their one-chaser fractions.

    python benchmarks/agent.py [--frames N] [--scenario FILE] [--minutes M] [--seeds 1,2]

Prints microseconds per frame (median and 95th percentile), then per seed: the wall time
and real-time factor of the agent-process match (process start-up included), of the same
agents hosted in process (``agent.sim_host``) and of the in-process match, and the
one-chaser fractions of each: the home team's difference split into what the processes
change (agent processes against the same agents in process: zero when the comm path is
transparent) and what the agent's behaviour changes (its FSAs and ball skills against the
simulator's brain); the away team, in process in all three, shows how much a different
course of the match alone moves the figure.
"""

from __future__ import annotations

import argparse
import math
import os
import random
import statistics
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Run as a script, this file's folder comes first on the path, and this file is "agent":
# drop the folder so that ``import agent`` finds the package.
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != os.path.dirname(__file__)]


def frame_time(frames: int) -> tuple[float, float]:
    from agent.brain import Brain, FrameInput
    from agent.comm.gamecontroller import encode
    from agent.gamecontroller.core import GameControllerCore, GCConfig
    from agent.playbook_module import ExportedPlaybook, load_module
    from coordination.messages import TeamMessage
    from coordination.messages import encode as encode_msg
    from playbook.export import export_source
    from playbook.io import load

    path = os.path.join(REPO, "strategies", "nbites2008.yaml")
    with tempfile.TemporaryDirectory() as d:
        module = os.path.join(d, "pb.py")
        with open(module, "w", encoding="utf-8") as fh:
            fh.write(export_source(load(path), path))
        brain = Brain(17, 2, ExportedPlaybook(load_module(module)))
    gc = GameControllerCore(GCConfig(teams=(17, 4), players_per_team=4))
    for c in ("ready", "set", "play"):
        gc.command(c)
    rng = random.Random(1)
    times = []
    for k in range(frames):
        t = 0.1 * k
        mates = [encode_msg(TeamMessage(n, 17, (rng.uniform(-3, 3), rng.uniform(-2, 2), 0.0),
                                        (0.5, 0.1), 0.1, True, rng.uniform(0, 6), 2.0,
                                        "DEFENDER", False, False, k % 65536))
                 for n in (1, 3, 4) if rng.random() < 0.6]  # fmt: skip
        ball = (rng.uniform(-3, 3), rng.uniform(-2, 2))
        inp = FrameInput(t, ((rng.uniform(-3, 3), rng.uniform(-2, 2), rng.uniform(-3, 3)), ball,
                             0.0 if rng.random() < 0.8 else math.inf, 5, False),
                         tuple(mates), (encode(gc.data()),) if k % 5 == 0 else ())  # fmt: skip
        t0 = time.perf_counter()
        brain.step(inp)
        times.append(time.perf_counter() - t0)
    times.sort()
    return statistics.median(times) * 1e6, times[int(0.95 * len(times))] * 1e6


def matches(scenario: str, minutes: float, seeds: list[int]) -> None:
    from agent.sim_host import AgentsInProcess
    from coordination.sim import scenario as scenarios
    from coordination.sim.match import Match
    from coordination.sim.process_match import ProcessMatch

    gaps = []
    for seed in seeds:
        sc = scenarios.load(scenario).with_minutes(minutes).with_seed(seed)
        t0 = time.perf_counter()
        procs = ProcessMatch(sc).run()
        wall_p = time.perf_counter() - t0
        t0 = time.perf_counter()
        hosted = AgentsInProcess(sc).run()
        wall_h = time.perf_counter() - t0
        m = Match(sc)
        m.reset()
        t0 = time.perf_counter()
        inproc = m.run()
        wall_i = time.perf_counter() - t0
        sim = procs["sim_seconds"]
        one = [r["chasers"]["home"]["1"] for r in (procs, hosted, inproc)]
        away = [r["chasers"]["away"]["1"] for r in (procs, hosted, inproc)]
        gaps.append((one[0] - one[2], one[0] - one[1], one[1] - one[2], away[0] - away[2]))
        print(f"seed {seed}: agent processes {wall_p:6.2f} s wall, {sim / wall_p:5.1f} x real "
              f"time (stepping alone {procs['realtime_factor']:.1f} x); agents in process "
              f"{wall_h:5.2f} s, {sim / wall_h:5.1f} x; in process {wall_i:5.2f} s, "
              f"{sim / wall_i:5.1f} x")  # fmt: skip
        print(f"  one chaser, home: processes {one[0]:.3f}, agents in process {one[1]:.3f}, "
              f"in process {one[2]:.3f} (difference {one[0] - one[2]:+.3f}: processes "
              f"{one[0] - one[1]:+.3f}, agent behaviour {one[1] - one[2]:+.3f}); away (in "
              f"process in all three): {away[0]:.3f} / {away[1]:.3f} / {away[2]:.3f}")  # fmt: skip
    mean = [statistics.fmean(g[k] for g in gaps) for k in range(4)]
    print(f"mean over {len(seeds)} seeds: home {mean[0]:+.3f} (processes {mean[1]:+.3f}, agent "
          f"behaviour {mean[2]:+.3f}); away {mean[3]:+.3f}")  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--frames", type=int, default=2000)
    p.add_argument("--scenario", default=os.path.join(REPO, "scenarios", "loss-30.yaml"))
    p.add_argument("--minutes", type=float, default=1.0)
    p.add_argument("--seeds", default="1,2")
    args = p.parse_args(argv)
    median, p95 = frame_time(args.frames)
    print(f"agent frame (no vision): median {median:.0f} us, 95th percentile {p95:.0f} us "
          f"over {args.frames} frames")  # fmt: skip
    matches(args.scenario, args.minutes, [int(s) for s in args.seeds.split(",")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
