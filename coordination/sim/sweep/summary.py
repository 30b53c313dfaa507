"""The ranked table, the failures and the recommendation, as text: one table model drawn
twice, as Markdown for summary.md and as a rich table for the terminal."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from coordination.sim.sweep.points import describe
from coordination.sim.sweep.recommend import Recommendation, Setting, rank, settings, varying
from coordination.sim.sweep.runner import SweepRun

SUMMARY = "summary.md"


def ranked_table(run: SweepRun, top: int) -> tuple[list[str], list[list[str]]]:
    """Headers and rows of the ranked settings (at most ``top``), then one row per point
    given up, so that a failure is never missing from the table."""
    ranked = rank(settings(run.rows))
    shown: Sequence[Setting] = ranked[:top]
    params = varying(ranked) or ["decider"]
    multi = len({s.scenario for s in ranked}) > 1 or bool(run.failures)
    headers = ["#", *(["scenario"] if multi else []), *params, "n", "1 chaser", "0", "2+",
               "sw/min", "goals"]  # fmt: skip
    body = []
    for i, s in enumerate(shown, 1):
        g_for, g_against = s.get("goals_for").mean, s.get("goals_against").mean
        body.append([
            str(i), *([s.scenario] if multi else []),
            *("none" if s.param(p) is None else f"{s.param(p):g}" if isinstance(s.param(p), float)
              else str(s.param(p)) for p in params),
            str(s.n), f"{s.get('one_chaser').mean:.3f}±{s.get('one_chaser').se:.3f}", f"{s.get('no_chaser').mean:.3f}",
            f"{s.get('multi_chaser').mean:.3f}", f"{s.get('role_switches_per_minute').mean:.1f}",
            f"{g_for:.1f}/{g_against:.1f}",
        ])  # fmt: skip
    for f in run.failures:
        p = f.point
        body.append(["FAILED", *([p.scenario] if multi else []),
                     *(str(p.param(k, "-")) for k in params), "0",
                     f"failed ({f.attempts} tries)", "", "", "", ""])  # fmt: skip
    return headers, body


def markdown(run: SweepRun, rec: Recommendation | None, figures: Sequence[Path], top: int) -> str:
    spec = run.spec
    failed = len(run.failures)
    lines = [
        f"# Sweep {spec.name}",
        "",
        f"Sweep file `{spec.file}`; {len(run.points)} points ({run.computed} computed in this "
        f"run, {run.reused} read back from results.csv), {failed} failed, "
        f"{len(run.skipped)} combinations skipped; backend: {run.backend}.",
        "",
        f"## Ranked settings (top {min(top, len(settings(run.rows)))})",
        "",
        "Mean over the matches of each setting (n), ± one standard error. '1 chaser', '0' and "
        "'2+': fractions of playing time with exactly one, no (ball known) and two or more "
        "robots of the home team chasing; sw/min: role switches per minute; goals: for/against.",
        "",
    ]
    headers, body = ranked_table(run, top)
    lines.append("| " + " | ".join(headers) + " |")
    lines.append("|" + "---|" * len(headers))
    lines += ["| " + " | ".join(c.replace("|", "/") for c in row) + " |" for row in body]
    lines += ["", "## Recommendation", ""]
    lines.append(rec.text() if rec is not None else "No recommendation: set recommend.target_loss "
                 "in the sweep file (or pass --target-loss) and include the decider's points.")  # fmt: skip
    if run.failures:
        lines += ["", "## Failures", "", "| point | scenario | parameters | attempts | error |",
                  "|---|---|---|---|---|"]  # fmt: skip
        for f in run.failures:
            p = f.point
            lines.append(f"| {p.point_id} | {p.scenario} | {describe(p.params)} "
                         f"(replicate {p.replicate}) | {f.attempts} | {f.error.replace('|', '/')} |")  # fmt: skip
    if run.skipped:
        lines += ["", "## Skipped combinations", ""]
        lines += [f"- {s.scenario}: {describe(s.params)}: {s.reason}" for s in run.skipped]
    if figures:
        lines += ["", "## Figures", ""]
        lines += [f"![{p.stem}]({p.name})" for p in figures]
    return "\n".join(lines) + "\n"


def print_console(run: SweepRun, rec: Recommendation | None, top: int, console) -> None:
    """The ranked table, failures and recommendation on a rich console."""
    from rich.table import Table

    headers, body = ranked_table(run, top)
    table = Table(title=f"sweep {run.spec.name}: ranked by one-chaser time", title_justify="left")
    for h in headers:
        table.add_column(h, justify="left" if h in ("scenario", "decider") else "right")
    for row in body:
        table.add_row(*row, style="red" if row[0] == "FAILED" else None)
    console.print(table)
    for s in run.skipped[:5]:
        console.print(f"skipped {s.scenario}: {describe(s.params)}: {s.reason}", style="yellow")
    if len(run.skipped) > 5:
        console.print(
            f"... and {len(run.skipped) - 5} more skipped (listed in {SUMMARY})", style="yellow"
        )
    if rec is not None:
        console.print(rec.text())
