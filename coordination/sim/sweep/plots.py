"""The sweep's figures, as PNG files (matplotlib with the Agg backend: no display needed).

- ``heatmap-one_chaser.png`` and ``heatmap-role_switches.png``: the metric over (epsilon,
  delta), one panel per loss level (one colour scale for all), each cell annotated with its
  value, for the points whose decider reads the thresholds.
  Other parameters are pooled: a cell is the mean of every match with that epsilon, delta and
  loss. Cells the sweep has no point for (epsilon >= delta) stay blank. Thresholds drawn at
  random rather than on a grid are drawn as coloured dots instead.
- ``headline.png``: the fraction of playing time with exactly one chaser against packet loss,
  one curve per decider, with one standard error bars.
- ``budget.png`` (issue #10): against the team's message budget per 10-minute game (no
  budget drawn as "unlimited" at the right), the fraction of the playing time in which the
  team knows where the ball is with exactly one chaser, and the decision-caused role switches
  per minute; one curve per decider and send policy.

matplotlib is imported when a figure is drawn, never with this module.
"""

from __future__ import annotations

import contextlib
import math
import os
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

from coordination.sim.sweep.recommend import stat
from coordination.sim.sweep.spec import Value

Row = Mapping[str, Value]
HEATMAPS = (
    ("one_chaser", "heatmap-one_chaser.png", "fraction of playing time with exactly one chaser"),
    ("role_switches_per_minute", "heatmap-role_switches.png", "role switches per minute"),
)
# Beyond this many distinct values per axis the thresholds were drawn, not gridded.
_MAX_GRID = 24
DECIDER_LABELS = {
    "seed": "seed rule (epsilon / delta / lambda)",
    "nearest": "nearest chases",
    "stay_bonus": "time to reach ball + 1 s stay bonus",
    "forecast": "forecast (seed thresholds on predicted chase times)",
    "keeper": "keeper (the claim kept; handover by a wide margin)",
}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: Path, dpi: int) -> None:
    """``fig`` as a PNG at ``path``, atomically: a temporary file in the same folder, synced,
    then renamed over the old figure, so a crash never leaves half a PNG."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fig.savefig(fh, format="png", dpi=dpi)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _cells(rows: Sequence[Row], metric: str) -> dict[tuple[float, float, float], list[float]]:
    cells: dict[tuple[float, float, float], list[float]] = {}
    for r in rows:
        if r.get(metric) is None:
            continue
        k = (float(r["loss"]), float(r["epsilon"]), float(r["delta"]))  # type: ignore[arg-type]
        cells.setdefault(k, []).append(float(r[metric]))  # type: ignore[arg-type]
    return cells


def threshold_rows(rows: Sequence[Row]) -> list[Row]:
    """The rows a heat map can show: deciders that read the thresholds (the seed's)."""
    return [r for r in rows if r.get("decider") == "seed" and r.get("epsilon") is not None]


def heatmaps(rows: Sequence[Row], out: Path, title: str = "") -> list[Path]:
    """Both heat maps, when the rows vary epsilon and delta; the files written."""
    rows = threshold_rows(rows)
    if len({r["epsilon"] for r in rows}) < 2 and len({r["delta"] for r in rows}) < 2:
        return []
    plt = _pyplot()
    written = []
    for metric, name, label in HEATMAPS:
        cells = _cells(rows, metric)
        losses = sorted({k[0] for k in cells})
        eps = sorted({k[1] for k in cells})
        dels = sorted({k[2] for k in cells})
        means = {k: stat(v).mean for k, v in cells.items()}
        # One colour scale for all panels, spanning the data: the interesting differences in
        # the one-chaser fraction lie within a few percent of 1.
        lo, hi = min(means.values()), max(means.values())
        if hi - lo < 1e-9:
            lo, hi = lo - 0.5e-2, hi + 0.5e-2
        cols = min(len(losses), 4)
        nrows = math.ceil(len(losses) / cols)
        fig, axes = plt.subplots(nrows, cols, figsize=(3.6 * cols + 1.2, 3.3 * nrows + 0.6),
                                 squeeze=False, constrained_layout=True)  # fmt: skip
        gridded = len(eps) <= _MAX_GRID and len(dels) <= _MAX_GRID
        image = None
        for ax, loss in zip(axes.flat, losses, strict=False):
            if gridded:
                grid = [[means.get((loss, e, d), math.nan) for e in eps] for d in dels]
                image = ax.imshow(grid, origin="lower", cmap="viridis", vmin=lo, vmax=hi,
                                  aspect="auto")  # fmt: skip
                ax.set_xticks(range(len(eps)), [f"{e:g}" for e in eps])
                ax.set_yticks(range(len(dels)), [f"{d:g}" for d in dels])
                for yi, d in enumerate(dels):
                    for xi, e in enumerate(eps):
                        v = means.get((loss, e, d))
                        if v is not None:
                            dark = (v - lo) / (hi - lo) < 0.6  # viridis is dark at the low end
                            ax.text(xi, yi, f"{v:.3f}" if abs(v) < 10 else f"{v:.1f}",
                                    ha="center", va="center", fontsize=7,
                                    color="white" if dark else "black")  # fmt: skip
            else:
                pts = [(k[1], k[2], v) for k, v in means.items() if k[0] == loss]
                image = ax.scatter([p[0] for p in pts], [p[1] for p in pts],
                                   c=[p[2] for p in pts], cmap="viridis", vmin=lo, vmax=hi, s=18)  # fmt: skip
            ax.set_title(f"loss {loss:.0%}")
            ax.set_xlabel("epsilon (s)")
            ax.set_ylabel("delta (s)")
        for ax in list(axes.flat)[len(losses) :]:
            ax.set_visible(False)
        if image is not None:
            fig.colorbar(image, ax=axes, shrink=0.85, label=label)
        n = sum(len(v) for v in cells.values())
        fig.suptitle(f"{title + ': ' if title else ''}{label}\n(decider 'seed', {n} matches, "
                     "other parameters pooled)", fontsize=10)  # fmt: skip
        path = out / name
        try:
            save(fig, path, dpi=110)
        finally:
            plt.close(fig)
        written.append(path)
    return written


def headline(rows: Sequence[Row], out: Path, title: str = "") -> Path | None:
    """One-chaser fraction against packet loss, one curve per decider; None when the rows
    have a single loss level."""
    by: dict[str, dict[float, list[float]]] = {}
    for r in rows:
        if r.get("one_chaser") is None or r.get("loss") is None:
            continue
        curve = by.setdefault(str(r["decider"]), {})
        curve.setdefault(float(r["loss"]), []).append(float(r["one_chaser"]))  # type: ignore[arg-type]
    if len({x for c in by.values() for x in c}) < 2:
        return None
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 4.4), constrained_layout=True)
    order = [d for d in DECIDER_LABELS if d in by] + sorted(set(by) - set(DECIDER_LABELS))
    n = 0
    for decider in order:
        curve = by[decider]
        xs = sorted(curve)
        stats = [stat(curve[x]) for x in xs]
        n += sum(len(v) for v in curve.values())
        ax.errorbar([100 * x for x in xs], [s.mean for s in stats], yerr=[s.se for s in stats],
                    marker="o", capsize=3, label=DECIDER_LABELS.get(decider, decider))  # fmt: skip
    ax.set_xlabel("packet loss (%)")
    ax.set_ylabel("fraction of playing time with exactly one chaser")
    ax.set_ylim(0.0, 1.0)
    ax.set_xlim(-3, 100 * max(x for c in by.values() for x in c) + 3)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left")
    ax.set_title(f"{title + ': ' if title else ''}one chaser vs packet loss ({n} matches; "
                 "bars: one standard error)", fontsize=10)  # fmt: skip
    path = out / "headline.png"
    try:
        save(fig, path, dpi=120)
    finally:
        plt.close(fig)
    return path


def _budget_curves(rows: Sequence[Row], metric: str) -> dict[str, dict[float, list[float]]]:
    """metric by budget (``math.inf`` for none), per "decider / policy" label."""
    by: dict[str, dict[float, list[float]]] = {}
    for r in rows:
        if r.get(metric) is None or "budget" not in r:
            continue
        budget = math.inf if r["budget"] is None else float(r["budget"])  # type: ignore[arg-type]
        label = f"{DECIDER_LABELS.get(str(r['decider']), r['decider'])}, {r.get('pacing', '')}"
        by.setdefault(label, {}).setdefault(budget, []).append(float(r[metric]))  # type: ignore[arg-type]
    return by


def budget(rows: Sequence[Row], out: Path, title: str = "") -> Path | None:
    """One-chaser fraction (ball known) and role switches per minute against the message
    budget, one curve per decider and send policy; None with fewer than two budgets."""
    panels = (
        ("one_chaser_ball_known", "exactly one chaser\n(fraction of time the ball is known)"),
        ("role_switches_per_minute", "role switches per minute\n(decision-caused)"),
    )
    curves = [_budget_curves(rows, metric) for metric, _ in panels]
    budgets = sorted({b for c in curves[0].values() for b in c})
    if len(budgets) < 2:
        return None
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.4), constrained_layout=True)
    xs = {b: i for i, b in enumerate(budgets)}
    n = sum(len(v) for c in curves[0].values() for v in c.values())
    for ax, (metric, label), by in zip(axes, panels, curves, strict=True):
        for name in sorted(by):
            curve = by[name]
            keys = sorted(curve)
            stats = [stat(curve[b]) for b in keys]
            ax.errorbar([xs[b] for b in keys], [s.mean for s in stats],
                        yerr=[s.se for s in stats], marker="o", capsize=3, label=name)  # fmt: skip
        ax.set_xticks(range(len(budgets)),
                      ["unlimited" if b == math.inf else f"{b:g}" for b in budgets])  # fmt: skip
        ax.set_xlabel("team message budget per 10-minute game")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        if metric == "one_chaser_ball_known":
            ax.set_ylim(min(0.5, ax.get_ylim()[0]), 1.0)
        else:
            ax.set_ylim(bottom=0.0)
    axes[0].legend(loc="lower right", fontsize=7)
    fig.suptitle(f"{title + ': ' if title else ''}team play against the message budget "
                 f"({n} matches; bars: one standard error)", fontsize=10)  # fmt: skip
    path = out / "budget.png"
    try:
        save(fig, path, dpi=120)
    finally:
        plt.close(fig)
    return path
