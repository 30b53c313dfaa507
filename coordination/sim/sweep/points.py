"""A sweep file expanded into points: one match each, named by a stable id.

Everything here is a pure function of the sweep file, never of the order points run in, so
every backend computes the same rows:

- the grid is the product of its axes, in the fixed order of ``spec.PARAMETERS``;
- random draws come from one generator seeded by the sweep seed, drawn before anything else,
  parameter by parameter in ``PARAMETERS`` order (never the file's key order), and rounded to 6 significant digits, so a value reads back from the CSV exactly;
- the match seed of a point depends on the sweep seed, the scenario and the replicate only:
  every parameter setting plays the same matches of randomness (common random numbers), so
  differences between settings are not drowned in seed noise;
- the point id hashes the canonical text of everything that makes the point (scenario,
  parameters, replicate, minutes, match seed).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from coordination.sim.sweep.spec import (
    PARAMETERS,
    THRESHOLD_NAMES,
    Choice,
    RandomSpec,
    SweepSpec,
    Uniform,
    Value,
)

Params = tuple[tuple[str, Value], ...]


@dataclass(frozen=True)
class Point:
    """One match of a sweep. ``params`` are the parameters this point sets, in
    ``PARAMETERS`` order; ``minutes`` None keeps the scenario's match length."""

    point_id: str
    scenario: str
    scenario_path: str
    params: Params
    replicate: int
    seed: int
    minutes: float | None

    def param(self, name: str, default: Value = None) -> Value:
        return dict(self.params).get(name, default)


@dataclass(frozen=True)
class Skipped:
    """A combination left out, and why (e.g. epsilon >= delta)."""

    scenario: str
    params: Params
    reason: str


def _digest(text: str) -> bytes:
    return hashlib.sha256(text.encode("utf-8")).digest()


def match_seed(sweep_seed: int, scenario: str, replicate: int) -> int:
    """The match seed of one replicate of one scenario, in [0, 2**63)."""
    text = json.dumps(["match-seed", sweep_seed, scenario, replicate])
    return int.from_bytes(_digest(text)[:8], "big") >> 1


def point_id(
    scenario: str, params: Params, replicate: int, minutes: float | None, seed: int
) -> str:
    """16 hex digits naming a point; the same inputs give the same id on every machine.
    ``repr`` of a float is exact and the same everywhere, so the text is canonical."""
    text = json.dumps(
        [scenario, [[k, repr(v)] for k, v in params], replicate, repr(minutes), seed],
        separators=(",", ":"),
    )
    return _digest(text).hex()[:16]


def _round(x: float) -> float:
    return float(f"{x:.6g}")


def draw(random: RandomSpec, sweep_seed: int) -> list[Params]:
    """The random samples, each one value per drawn parameter. The parameters are drawn in
    ``PARAMETERS`` order, whatever order the sweep file (or ``random.draws``) names them in,
    so reordering the keys under ``random:`` changes no value."""
    rng = np.random.default_rng([sweep_seed, 0x5EED])
    order = list(PARAMETERS)
    draws = sorted(random.draws, key=lambda nd: order.index(nd[0]))
    out: list[Params] = []
    for _ in range(random.samples):
        sample: list[tuple[str, Value]] = []
        for name, dist in draws:
            if isinstance(dist, Choice):
                sample.append((name, dist.options[int(rng.integers(len(dist.options)))]))
            elif isinstance(dist, Uniform) and dist.log:
                u = rng.uniform(math.log(dist.low), math.log(dist.high))
                sample.append((name, _round(min(max(math.exp(u), dist.low), dist.high))))
            else:
                sample.append((name, _round(rng.uniform(dist.low, dist.high))))
        out.append(tuple(sample))
    return out


def _combinations(spec: SweepSpec, samples: list[Params]) -> Iterator[Params]:
    """Grid axes crossed with the random samples (either may be absent), one at a time: the
    product is never built (the sweep's size was checked, not its memory)."""
    axes = [[(name, v) for v in values] for name, values in spec.grid]
    order = list(PARAMETERS)
    for g in itertools.product(*axes):
        for s in samples:
            yield tuple(sorted(g + s, key=lambda kv: order.index(kv[0])))


def _resolve(params: Params) -> Params:
    """Replaces a threshold that names another ('lambda: delta') by that one's value."""
    values = dict(params)
    out = []
    for k, v in params:
        if isinstance(v, str) and k in THRESHOLD_NAMES:
            target = values.get(v)
            if not isinstance(target, float):
                raise ValueError(f"{k} = {v} needs {v} set to a number in the same point")
            v = target
        out.append((k, v))
    return tuple(out)


def walk(spec: SweepSpec) -> Iterator[Point | Skipped]:
    """Every point of the sweep, in a fixed order (scenario, combination, replicate), and
    each combination skipped as invalid, as they come. Duplicate combinations (a random draw
    equal to another) collapse into one point."""
    seen: set[str] = set()
    samples = draw(spec.random, spec.seed) if spec.random is not None else [()]
    for ref in spec.scenarios:
        for raw in _combinations(spec, samples):
            try:
                params = _resolve(raw)
            except ValueError as exc:
                yield Skipped(ref.name, raw, str(exc))
                continue
            values = dict(params)
            eps, delta = values.get("epsilon"), values.get("delta")
            if isinstance(eps, float) and isinstance(delta, float) and not eps < delta:
                yield Skipped(ref.name, params, f"epsilon={eps} >= delta={delta}: "
                              "the seed needs epsilon < delta")  # fmt: skip
                continue
            for r in range(spec.seeds):
                seed = match_seed(spec.seed, ref.name, r)
                pid = point_id(ref.name, params, r, spec.minutes, seed)
                if pid in seen:
                    continue
                seen.add(pid)
                yield Point(pid, ref.name, ref.path, params, r, seed, spec.minutes)


def points_of(items: Iterator[Point | Skipped], skipped: list[Skipped]) -> Iterator[Point]:
    """The points of ``items`` one at a time; the skipped combinations go to ``skipped``."""
    for item in items:
        if isinstance(item, Point):
            yield item
        else:
            skipped.append(item)


def expand(spec: SweepSpec) -> tuple[list[Point], list[Skipped]]:
    """``walk`` sorted into the points and the skipped combinations."""
    skipped: list[Skipped] = []
    return list(points_of(walk(spec), skipped)), skipped


def describe(params: Params) -> str:
    """``epsilon=0.5 delta=1.0``, for tables and notes."""
    return " ".join(f"{k}={'none' if v is None else v}" for k, v in params) or "(scenario values)"
