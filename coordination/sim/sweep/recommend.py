"""From rows to answers: settings averaged over their matches, ranked, and the thresholds to
use at a given loss rate.

A setting is a scenario with every parameter value as played (the scenario's where the point
set none); its matches are the replicates. Ranking puts the largest fraction of playing time
with exactly one chaser first (the seed's aim: "one, and only one, robot chase the ball"),
then the fewest role switches.

The recommendation follows the one-standard-error rule: among the settings at the measured
loss level nearest the target, take those whose one-chaser fraction is within one standard
error of the best, and of those the one that switches roles least. Differences smaller than
the seed noise then do not decide, and the calmer team wins.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from coordination.sim.sweep.points import describe
from coordination.sim.sweep.spec import PARAMETERS, Value

PRIMARY = "one_chaser"
SECONDARY = "role_switches_per_minute"
SUMMARISED = (
    "one_chaser", "no_chaser", "multi_chaser", "ball_unknown", "role_switches_per_minute",
    "goals_for", "goals_against", "illegal_defender_seconds", "messages_sent",
    "messages_dropped", "backup_position_seconds",
)  # fmt: skip


@dataclass(frozen=True)
class Stat:
    mean: float
    se: float  # standard error of the mean; 0 with one match

    def __str__(self) -> str:
        return f"{self.mean:.3f} ± {self.se:.3f}"


def stat(values: Sequence[float]) -> Stat:
    n = len(values)
    if n == 0:
        return Stat(math.nan, math.nan)
    mean = math.fsum(values) / n
    if n == 1:
        return Stat(mean, 0.0)
    var = math.fsum((v - mean) ** 2 for v in values) / (n - 1)
    return Stat(mean, math.sqrt(var / n))


@dataclass(frozen=True)
class Setting:
    """One scenario and parameter setting, summarised over its ``n`` matches."""

    scenario: str
    params: tuple[tuple[str, Value], ...]
    n: int
    stats: tuple[tuple[str, Stat], ...]

    def param(self, name: str) -> Value:
        return dict(self.params)[name]

    def get(self, metric: str) -> Stat:
        return dict(self.stats)[metric]


def settings(rows: Iterable[Mapping[str, Value]], *, pool_scenarios: bool = False) -> list[Setting]:
    """Rows grouped by scenario and parameters (``pool_scenarios``: by parameters only), in
    the order each setting first appears."""
    groups: dict[tuple, list[Mapping[str, Value]]] = {}
    for r in rows:
        params = tuple((k, r.get(k)) for k in PARAMETERS)
        scenario = "*" if pool_scenarios else str(r["scenario"])
        groups.setdefault((scenario, params), []).append(r)
    out = []
    for (scenario, params), members in groups.items():
        stats = tuple(
            (m, stat([float(x[m]) for x in members if x.get(m) is not None])) for m in SUMMARISED
        )
        out.append(Setting(scenario, params, len(members), stats))
    return out


def rank(items: Iterable[Setting]) -> list[Setting]:
    """Most one-chaser time first, then fewest role switches."""
    return sorted(items, key=lambda s: (-s.get(PRIMARY).mean, s.get(SECONDARY).mean))


def varying(items: Sequence[Setting]) -> list[str]:
    """The parameters that take more than one value among ``items``: the ones a table shows."""
    return [k for k in PARAMETERS if len({s.param(k) for s in items}) > 1]


@dataclass(frozen=True)
class Recommendation:
    target_loss: float
    measured_loss: float  # the loss level the recommendation was measured at
    setting: Setting
    best: Setting  # the top one-chaser fraction (may be the same)
    candidates: int  # settings within one standard error of the best
    considered: int

    def thresholds(self) -> dict[str, Value]:
        return {k: self.setting.param(k) for k in ("epsilon", "delta", "lambda")}

    def text(self) -> str:
        t = self.thresholds()
        s = self.setting
        others = describe(tuple(kv for kv in s.params if kv[0] not in (*t, "loss", "decider")))
        lines = [
            f"For {self.target_loss:.0%} packet loss (measured at {self.measured_loss:.0%}), "
            f"decider {s.param('decider')}: epsilon={t['epsilon']} s, delta={t['delta']} s, "
            f"lambda={t['lambda']} s.",
            f"  one chaser {s.get(PRIMARY)} of playing time, "
            f"{s.get(SECONDARY).mean:.1f} role switches per minute, {s.n} matches.",
        ]
        if self.best is not s:
            lines.append(
                f"  The top one-chaser setting ({self._brief(self.best)}: {self.best.get(PRIMARY)}) "
                f"is within one standard error; this one switches roles less "
                f"({self.best.get(SECONDARY).mean:.1f} per minute there)."
            )
        lines.append(f"  {self.candidates} of {self.considered} settings were within one "
                     "standard error of the best.")  # fmt: skip
        lines.append(f"  Measured with {others}.")
        return "\n".join(lines)

    @staticmethod
    def _brief(s: Setting) -> str:
        return " ".join(f"{k}={s.param(k)}" for k in ("epsilon", "delta", "lambda"))


def recommend(
    rows: Iterable[Mapping[str, Value]], target_loss: float, decider: str = "seed"
) -> Recommendation | None:
    """Thresholds for ``decider`` at the loss level nearest ``target_loss`` (None when the
    rows have no point of that decider)."""
    mine = [r for r in rows if r.get("decider") == decider and r.get("loss") is not None]
    if not mine:
        return None
    levels = sorted({float(r["loss"]) for r in mine})  # type: ignore[arg-type]
    level = min(levels, key=lambda x: (abs(x - target_loss), x))
    pool = settings([r for r in mine if r["loss"] == level], pool_scenarios=True)
    best = max(pool, key=lambda s: (s.get(PRIMARY).mean, -s.get(SECONDARY).mean))
    floor = best.get(PRIMARY).mean - best.get(PRIMARY).se
    near = [s for s in pool if s.get(PRIMARY).mean >= floor]
    pick = min(near, key=lambda s: (s.get(SECONDARY).mean, -s.get(PRIMARY).mean))
    return Recommendation(target_loss, level, pick, best, len(near), len(pool))
