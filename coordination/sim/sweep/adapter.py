"""The one call from the sweep into the simulator: play one point, return its row.

``compute`` is what every backend ships to its workers, so it must be importable by name and
free of any state of the process that submitted it. It reads the scenario file itself (once
per worker process), applies the point's parameters to the home team (the team under test)
with ``dataclasses.replace`` on the scenario's frozen objects, plays the match and flattens
the report into the fixed metric columns of ``store``.

A test hook lives here too: with ``PLAYBOOK_SWEEP_CRASH_DIR`` set, a file named after a point
id holding a number N makes the next N runs of that point kill their process (``os._exit``),
as a segfaulting or OOM-killed worker would. It costs one environment lookup per point.
"""

from __future__ import annotations

import functools
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from coordination.params import BY_NAME, SECTIONS
from coordination.sim.sweep.points import Point
from coordination.sim.sweep.spec import PARAMETERS, Value

CRASH_DIR_ENV = "PLAYBOOK_SWEEP_CRASH_DIR"
CRASH_EXIT_CODE = 70
# In the crash folder: while this file holds 0, a worker waits before its next point until the
# file is removed; a positive count lets that many more points through first.
HOLD_FILE = "_hold_after"

# The report's measures as flat columns: how to read each from the report (home team).
METRICS: dict[str, tuple[str, ...]] = {
    "sim_seconds": ("sim_seconds",),
    "playing_seconds": ("playing_seconds",),
    "one_chaser": ("chasers", "home", "1"),
    "no_chaser": ("chasers", "home", "0"),
    "multi_chaser": ("chasers", "home", "2+"),
    "ball_unknown": ("chasers", "home", "ball_unknown"),
    "one_chaser_ball_known": ("one_chaser_ball_known", "home"),
    "role_switches_per_minute": ("role_switches_per_minute", "home"),
    "formation_role_switches_per_minute": ("formation_role_switches_per_minute", "home"),
    "goals_for": ("goals", "home"),
    "goals_against": ("goals", "away"),
    "illegal_defender_seconds": ("illegal_defender_seconds", "home"),
    "messages_sent": ("messages", "home", "sent"),
    "messages_delivered": ("messages", "home", "delivered"),
    "messages_dropped": ("messages", "home", "dropped"),
    "messages_refused": ("messages", "home", "refused"),
    "backup_position_seconds": ("backup_position_seconds", "home"),
    "penalties": ("penalties",),
    "falls": ("falls",),
    "kicks": ("kicks",),
}


class InvalidPoint(ValueError):
    """The point's parameters do not make a valid configuration for its scenario (e.g. it
    sets epsilon above the scenario's delta). Not retried: it is recorded as skipped."""


@dataclass(frozen=True)
class Outcome:
    """What one run of a point gives: the effective parameter values (the scenario's where
    the point sets none), the flat metrics, and the wall time of the match (the one number
    that differs between runs)."""

    point_id: str
    effective: tuple[tuple[str, Value], ...]
    metrics: tuple[tuple[str, float | int], ...]
    wall_seconds: float


@functools.lru_cache(maxsize=32)
def _scenario(path: str):
    # Workers play many points of few scenarios: parse each file (and its playbook) once.
    from coordination.sim.scenario import load

    return load(Path(path))


def configure(point: Point):
    """The point's scenario with its parameters applied (raises InvalidPoint)."""
    scenario = _scenario(point.scenario_path)
    if point.minutes is not None:
        scenario = scenario.with_minutes(point.minutes)
    p = dict(point.params)
    home = scenario.home
    brain, net = home.brain, home.network
    by = {sec: {k: v for k, v in p.items() if BY_NAME[k].section == sec} for sec in SECTIONS}
    try:
        chaser = brain.chaser_thresholds
        if by["chaser"]:
            c = {"epsilon": chaser.epsilon, "delta": chaser.delta, "lambda": chaser.lambda_}
            c.update(by["chaser"])
            chaser = type(chaser)(epsilon=c["epsilon"], delta=c["delta"], lambda_=c["lambda"])
        brain = replace(brain, chaser_thresholds=chaser, **by["brain"])
        if "budget" in by["network"]:  # per 10-minute game: the match gets its share
            by["network"]["budget"] = _budget_for(by["network"]["budget"], scenario.match.minutes)
        net = replace(net, **by["network"])
    except ValueError as exc:  # the frozen configs check themselves
        raise InvalidPoint(str(exc)) from None
    if home.policy != "playbook" and p:
        raise InvalidPoint("the home team plays no playbook, so it has no parameters to set")
    return replace(scenario, home=replace(home, brain=brain, network=net))


# A sweep's budget is per SPL game of this many minutes; shorter matches get their share.
GAME_MINUTES = 10.0


def _budget_for(budget, minutes: float):
    """A per-game budget (None: no limit) scaled to a match of ``minutes``."""
    return None if budget is None else round(budget * minutes / GAME_MINUTES)


def _per_game(budget, minutes: float):
    """The match's budget as the per-game budget it was scaled from (``_budget_for``)."""
    return None if budget is None else round(budget * GAME_MINUTES / minutes)


def effective(scenario) -> tuple[tuple[str, Value], ...]:
    """Every sweep parameter as the home team of ``scenario`` plays it (the budget per
    10-minute game, the send policy as resolved)."""
    b, n = scenario.home.brain, scenario.home.network
    where = {"brain": b, "chaser": b.chaser_thresholds, "network": n}
    played = {"budget": _per_game(n.budget, scenario.match.minutes), "pacing": n.policy}
    return tuple(
        (name, played[name] if name in played else
         getattr(where[BY_NAME[name].section], "lambda_" if name == "lambda" else name))
        for name in PARAMETERS
    )  # fmt: skip


def flatten(report: dict) -> tuple[tuple[str, float | int], ...]:
    out = []
    for column, keys in METRICS.items():
        value = report
        for k in keys:
            value = value[k]
        out.append((column, value))
    return tuple(out)


def _maybe_hold(gate: Path) -> None:
    """The test hook that lets a test interrupt a sweep at a known place instead of racing
    it: see ``HOLD_FILE``."""
    try:
        left = int(gate.read_text())
    except (OSError, ValueError):
        return
    if left > 0:
        gate.write_text(str(left - 1))
        return
    while gate.exists():
        time.sleep(0.05)


def _maybe_crash(point_id: str) -> None:
    folder = os.environ.get(CRASH_DIR_ENV)
    if not folder:
        return
    _maybe_hold(Path(folder) / HOLD_FILE)
    marker = Path(folder) / point_id
    try:
        left = int(marker.read_text() or "0")
    except (OSError, ValueError):
        return
    if left > 0:
        marker.write_text(str(left - 1))
        os._exit(CRASH_EXIT_CODE)


def simulate(scenario, seed: int) -> dict:
    """Play one match of ``scenario`` with ``seed``; the simulate command's report."""
    from coordination.sim.match import Match

    with Match(scenario) as match:
        match.reset(seed)
        return match.run()


# Frames a worker plays of each scenario to warm up: past the first send slots (frame 30 at
# 30 Hz), so that the kernels every frame uses are loaded from numba's cache.
WARM_FRAMES = 40


def warm(scenario_paths: Sequence[str]) -> None:
    """Make this process ready to play points of these scenarios: the simulator imported,
    each scenario read (kept, as ``compute`` reads it) and its compiled kernels loaded from
    the disk cache by playing its first frames. A worker runs it as it starts, while the
    parent is still expanding the sweep. Best effort: a scenario that cannot be read or
    played is left for its points to report."""
    from coordination.sim.match import Match

    for path in scenario_paths:
        try:
            match = Match(_scenario(path))
            match.reset()
            for _ in range(WARM_FRAMES):
                if match.step():
                    break
        except Exception:  # noqa: BLE001 - reported by the points themselves, located
            continue


def compute(point: Point) -> Outcome:
    """Play ``point``; what every backend runs on its workers."""
    _maybe_crash(point.point_id)
    scenario = configure(point)
    t0 = time.perf_counter()
    report = simulate(scenario, point.seed)
    wall = time.perf_counter() - t0
    return Outcome(point.point_id, effective(scenario), flatten(report), wall)
