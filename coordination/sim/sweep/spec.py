"""Sweep files: which parameters to vary, over which scenarios and how many seeds, validated
with located errors like playbooks and scenarios.

```yaml
format: 1
name: thresholds-small          # names the output folder; default: the file's stem
seed: 2008                      # the sweep seed: every match seed derives from it
seeds: 2                        # matches per point (replicates)
minutes: 0.3                    # simulated minutes per match; default: the scenario's
scenarios: [perfect-comm]       # shipped scenario names, or paths relative to this file
grid:                           # every combination of these values
  decider: [seed]
  epsilon: [0.25, 0.5]
  delta: [0.5, 1.0]
  lambda: [delta]               # 'delta' (or 'epsilon'): the same value as this point's delta
  loss: [0.0, 0.3]
random:                         # optional: draws crossed with the grid
  samples: 8
  send_rate_hz: {uniform: [2, 8]}
  budget: {choice: [600, 1200, null]}
plots: [heatmaps, headline]
recommend: {target_loss: 0.3, decider: seed}
```

The parameters (``PARAMETERS``) override the home team of every scenario: the team under test.
A parameter a point does not set keeps the scenario's value.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from coordination.params import RETIRED, Param, sweepable
from playbook.io.checker import Checker, describe
from playbook.io.errors import PlaybookError, Problem
from playbook.io.named import parse_named
from playbook.io.yamlsafe import Map, Node, Scalar, parse
from playbook.shipped import file_or_shipped, shipped_file

SWEEP_FORMAT = 1
PLOTS = ("heatmaps", "headline", "budget")
# One value of a parameter: a decider name, a number, or None (no message budget).
Value = str | float | int | None
# Thresholds that another threshold may name as its value ("lambda: [delta]").
THRESHOLD_NAMES = ("epsilon", "delta", "lambda")
# Points a sweep may have unless the caller (``playbook sweep --max-points``) allows more:
# the grid is a product, and a few lines of YAML can name more matches than any cluster plays.
DEFAULT_MAX_POINTS = 100_000


@dataclass(frozen=True)
class Parameter:
    """One sweepable parameter: what it means and how a value is checked. ``check`` returns
    the canonical value (floats as float, so 1 and 1.0 name the same point) or raises
    ValueError saying what was expected."""

    name: str
    meaning: str
    check: Callable[[object], Value]


def _threshold(p: Param) -> Callable[[object], Value]:
    # A threshold may instead name another one, resolved per point when the grid is expanded.
    def check(v: object) -> Value:
        if isinstance(v, str):
            if v not in THRESHOLD_NAMES:
                raise ValueError(
                    f"expected a number ({p.unit}) or one of {', '.join(THRESHOLD_NAMES)}, "
                    f"got {v!r}"
                )
            return v
        return p.check(v)

    return check


def _meaning(p: Param) -> str:
    return f"{p.meaning}{', ' + p.unit if p.unit else ''}"


# The sweepable rows of the parameter table, in table order (the CSV's column order).
PARAMETERS: dict[str, Parameter] = {
    p.name: Parameter(p.name, _meaning(p), _threshold(p) if p.section == "chaser" else p.check)
    for p in sweepable()
}


@dataclass(frozen=True)
class ScenarioRef:
    """A scenario as the sweep names it (``name`` keys the points) and the file it is."""

    name: str
    path: str


@dataclass(frozen=True)
class Uniform:
    """Draw a float uniformly from [low, high] (``log``: uniformly in log space)."""

    low: float
    high: float
    log: bool = False


@dataclass(frozen=True)
class Choice:
    """Draw one of ``options`` with equal chance."""

    options: tuple[Value, ...]


Distribution = Uniform | Choice


@dataclass(frozen=True)
class RandomSpec:
    samples: int
    draws: tuple[tuple[str, Distribution], ...]


@dataclass(frozen=True)
class RecommendSpec:
    """For which loss rate to recommend thresholds, among the points of which decider."""

    target_loss: float | None = None
    decider: str = "seed"


@dataclass(frozen=True)
class SweepSpec:
    name: str
    file: str
    scenarios: tuple[ScenarioRef, ...]
    grid: tuple[tuple[str, tuple[Value, ...]], ...] = ()
    random: RandomSpec | None = None
    seed: int = 0
    seeds: int = 1
    minutes: float | None = None
    plots: tuple[str, ...] = PLOTS
    recommend: RecommendSpec = RecommendSpec()
    description: str = ""

    @property
    def size(self) -> int:
        """Points before invalid combinations are left out: grid axes x random samples x
        seeds x scenarios, counted without building any of them."""
        return (
            math.prod(len(v) for _, v in self.grid)
            * _size_of_random(self.random)
            * (self.seeds * len(self.scenarios))
        )


def _size_of_random(random: RandomSpec | None) -> int:
    return random.samples if random is not None else 1


# -- loading -------------------------------------------------------------------------------------


def load(path: str | Path, *, max_points: int | None = DEFAULT_MAX_POINTS) -> SweepSpec:
    """Read and check a sweep file; PlaybookError lists every problem, located. A sweep of
    more than ``max_points`` points (None: no limit) is refused."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise PlaybookError(
            [Problem(str(path), 1, 1, "", f"cannot read: {exc.strerror}")]
        ) from None
    return loads(data, str(path), base=path.parent, default_name=path.stem, max_points=max_points)


def loads(
    data: bytes | str,
    file: str = "<sweep>",
    *,
    base: Path | None = None,
    default_name: str = "sweep",
    max_points: int | None = DEFAULT_MAX_POINTS,
) -> SweepSpec:
    """Check sweep text. Scenario paths are relative to ``base`` (default: the current
    directory)."""
    parsed = parse(data, file)
    checker = _Checker(file, base or Path("."))
    checker.problems.extend(parsed.problems)
    spec = checker.sweep(parsed.tree, default_name)
    if spec is not None and max_points is not None:
        checker.size(parsed.tree, spec, max_points)
    if checker.problems or spec is None:
        raise PlaybookError(checker.problems or [Problem(file, 1, 1, "", "not a sweep file")])
    return spec


def shipped_scenario(name: str) -> Path | None:
    """The shipped scenario ``scenarios/NAME.yaml``, if there is one."""
    return shipped_file("scenarios", name)


class _Checker(Checker):
    """Walks the located tree, collecting every problem; each method returns the value or
    None after recording why."""

    MISSING_KEY = "missing required key {!r}"
    EMPTY_LIST = "expected at least one value"

    def __init__(self, file: str, base: Path) -> None:
        super().__init__(file)
        self.base = base

    def value(self, name: str, node: Node, path: str) -> tuple[bool, Value]:
        """(ok, canonical value) of one parameter value."""
        if not isinstance(node, Scalar):
            self.bad(node, path, f"expected a single value, got {describe(node)}")
            return False, None
        try:
            return True, PARAMETERS[name].check(node.value)
        except ValueError as exc:
            self.bad(node, path, str(exc))
            return False, None

    # - the document -

    def sweep(self, tree: Node | None, default_name: str) -> SweepSpec | None:
        top = self.mapping(
            tree, "",
            {"format": True, "name": False, "description": False, "seed": False, "seeds": False,
             "minutes": False, "scenarios": True, "grid": False, "random": False, "plots": False,
             "recommend": False},
        )  # fmt: skip
        if top is None:
            return None
        if "format" in top:
            n = self.integer(top["format"], "format", 0, 10**6)
            if n is not None and n != SWEEP_FORMAT:
                self.bad(
                    top["format"],
                    "format",
                    f"unsupported sweep format {n}; this version reads {SWEEP_FORMAT}",
                )
        name = self.name(top["name"]) if "name" in top else default_name
        description = ""
        if "description" in top:
            description = self.text(top["description"], "description") or ""
        seed = self.integer(top["seed"], "seed", 0, 2**63 - 1) if "seed" in top else 0
        seeds = self.integer(top["seeds"], "seeds", 1, 10_000) if "seeds" in top else 1
        minutes = self.minutes(top["minutes"]) if "minutes" in top else None
        scenarios = self.scenarios(top["scenarios"]) if "scenarios" in top else None
        grid = self.grid(top["grid"]) if "grid" in top else ()
        in_grid = {n for n, _ in grid or ()}
        random = self.random(top["random"], in_grid) if "random" in top else None
        plots = self.plots(top["plots"]) if "plots" in top else PLOTS
        recommend = self.recommend(top["recommend"]) if "recommend" in top else RecommendSpec()
        if None in (name, seed, seeds, scenarios, grid, plots, recommend):
            return None
        if "minutes" in top and minutes is None:
            return None
        if "random" in top and random is None:
            return None
        assert name is not None and scenarios is not None and grid is not None
        assert (
            seed is not None and seeds is not None and plots is not None and recommend is not None
        )
        return SweepSpec(
            name=name, file=self.file, scenarios=scenarios, grid=grid, random=random, seed=seed,
            seeds=seeds, minutes=minutes, plots=plots, recommend=recommend, description=description,
        )  # fmt: skip

    def size(self, tree: Node | None, spec: SweepSpec, limit: int) -> None:
        """Refuses a sweep of more than ``limit`` points, located at the key that multiplies
        it most (the grid, the random samples, the seeds or the scenarios)."""
        total = spec.size
        if total <= limit:
            return
        factors = {
            "grid": math.prod(len(v) for _, v in spec.grid),
            "random": _size_of_random(spec.random),
            "seeds": spec.seeds,
            "scenarios": len(spec.scenarios),
        }
        where = max(factors, key=lambda k: factors[k])
        keys = {k.value: k for k, _ in tree.entries} if isinstance(tree, Map) else {}
        node = keys.get(where)
        shown = " x ".join(f"{factors[k]:,} {k}" for k in factors)
        self.bad(node if node is not None else tree, where,
                 f"the sweep has {total:,} points ({shown}), more than the limit of {limit:,}; "
                 "shrink it or raise the limit (playbook sweep --max-points N)")  # fmt: skip

    def name(self, node: Node) -> str | None:
        text = self.text(node, "name", non_empty=True)
        # The name becomes a folder: keep it to one plain path component.
        if text is not None and (text in (".", "..") or any(c in text for c in "/\\\0")):
            self.bad(node, "name", f"a sweep name must not contain path separators, got {text!r}")
            return None
        return text

    def minutes(self, node: Node) -> float | None:
        v = node.value if isinstance(node, Scalar) else None
        if isinstance(v, bool) or not isinstance(v, int | float) or not 0 < v <= 120:
            self.bad(
                node, "minutes", f"expected simulated minutes > 0 and <= 120, got {describe(node)}"
            )
            return None
        return float(v)

    def scenarios(self, node: Node) -> tuple[ScenarioRef, ...] | None:
        items = self.seq(node, "scenarios")
        if items is None:
            return None
        out: list[ScenarioRef] = []
        for i, item in enumerate(items):
            where = f"scenarios[{i}]"
            ref = self.text(item, where, non_empty=True)
            if ref is None:
                continue
            if ref in (s.name for s in out):
                self.bad(item, where, f"scenario {ref!r} is listed twice")
                continue
            candidate = file_or_shipped(ref, self.base, "scenarios")
            if candidate is None:
                self.bad(item, where, f"no scenario {ref!r}: neither a shipped scenario name "
                         f"nor a file relative to {self.base}")  # fmt: skip
                continue
            try:
                parse_named(candidate, "scenario")
            except PlaybookError as exc:
                self.bad(item, where, f"scenario {ref!r} is not a scenario file")
                self.problems.extend(exc.problems)
                continue
            except OSError as exc:
                self.bad(item, where, f"cannot read scenario {ref!r}: {exc.strerror or exc}")
                continue
            out.append(ScenarioRef(ref, str(candidate.resolve())))
        return tuple(out) if len(out) == len(items) else None

    def grid(self, node: Node) -> tuple[tuple[str, tuple[Value, ...]], ...] | None:
        m = self.mapping(node, "grid", dict.fromkeys(PARAMETERS, False), RETIRED)
        if m is None:
            return None
        ok = True
        axes: list[tuple[str, tuple[Value, ...]]] = []
        for pname in PARAMETERS:  # a fixed axis order, whatever order the file uses
            if pname not in m:
                continue
            items = self.seq(m[pname], f"grid.{pname}")
            if items is None:
                ok = False
                continue
            values: list[Value] = []
            for i, item in enumerate(items):
                good, v = self.value(pname, item, f"grid.{pname}[{i}]")
                ok &= good
                if good and v == pname:
                    self.bad(item, f"grid.{pname}[{i}]", f"{pname} cannot be set to itself")
                    ok = False
                elif good and v in values:
                    self.bad(item, f"grid.{pname}[{i}]", f"value {v!r} is listed twice")
                    ok = False
                elif good:
                    values.append(v)
            axes.append((pname, tuple(values)))
        return tuple(axes) if ok else None

    def random(self, node: Node, in_grid: set[str]) -> RandomSpec | None:
        keys = {"samples": True, **dict.fromkeys(PARAMETERS, False)}
        m = self.entries(node, "random", keys, RETIRED)
        if m is None:
            return None
        for pname in in_grid & m.keys():
            self.bad(m[pname][0], f"random.{pname}", f"{pname} is already a grid axis; vary it "
                     "in one place only")  # fmt: skip
            return None
        samples = (
            self.integer(m["samples"][1], "random.samples", 1, 1_000_000)
            if "samples" in m
            else None
        )
        draws: list[tuple[str, Distribution]] = []
        ok = samples is not None
        for pname in PARAMETERS:
            if pname in m:
                d = self.distribution(pname, m[pname][1], f"random.{pname}")
                ok &= d is not None
                if d is not None:
                    draws.append((pname, d))
        if ok and not draws:
            self.bad(node, "random", "name at least one parameter to draw")
            return None
        return RandomSpec(int(samples), tuple(draws)) if ok and samples is not None else None

    def distribution(self, pname: str, node: Node, path: str) -> Distribution | None:
        m = self.mapping(node, path, {"uniform": False, "log_uniform": False, "choice": False})
        if m is None:
            return None
        if len(m) != 1:
            if m or not (isinstance(node, Map) and node.entries):  # unknown keys said enough
                self.bad(node, path, "give exactly one of uniform, log_uniform, choice")
            return None
        ((kind, v),) = m.items()
        where = f"{path}.{kind}"
        items = self.seq(v, where)
        if items is None:
            return None
        if kind == "choice":
            values = [self.value(pname, item, f"{where}[{i}]") for i, item in enumerate(items)]
            if not all(ok for ok, _ in values):
                return None
            if any(isinstance(x, str) and x in THRESHOLD_NAMES for _, x in values):
                self.bad(v, where, "a drawn threshold cannot name another threshold")
                return None
            return Choice(tuple(x for _, x in values))
        if len(items) != 2:
            self.bad(v, where, "expected [low, high]")
            return None
        lo_ok, lo = self.value(pname, items[0], f"{where}[0]")
        hi_ok, hi = self.value(pname, items[1], f"{where}[1]")
        if not (lo_ok and hi_ok):
            return None
        if not (isinstance(lo, float) and isinstance(hi, float)):
            self.bad(v, where, f"{pname} takes no continuous range; use choice")
            return None
        if not lo < hi:
            self.bad(v, where, f"low must be below high, got [{lo}, {hi}]")
            return None
        if kind == "log_uniform" and lo <= 0.0:
            self.bad(items[0], f"{where}[0]", f"log_uniform needs low > 0, got {lo}")
            return None
        return Uniform(lo, hi, log=kind == "log_uniform")

    def plots(self, node: Node) -> tuple[str, ...] | None:
        items = self.seq(node, "plots", non_empty=False)
        if items is None:
            return None
        out: list[str] = []
        for i, item in enumerate(items):
            v = self.choice(item, f"plots[{i}]", PLOTS, "plot")
            if v is not None:
                out.append(v)
        return tuple(out) if len(out) == len(items) else None

    def recommend(self, node: Node) -> RecommendSpec | None:
        m = self.mapping(node, "recommend", {"target_loss": False, "decider": False})
        if m is None:
            return None
        spec = RecommendSpec()
        if "target_loss" in m:
            ok, v = self.value("loss", m["target_loss"], "recommend.target_loss")
            if not ok:
                return None
            spec = RecommendSpec(float(v), spec.decider)  # type: ignore[arg-type]
        if "decider" in m:
            ok, d = self.value("decider", m["decider"], "recommend.decider")
            if not ok:
                return None
            spec = RecommendSpec(spec.target_loss, str(d))
        return spec
