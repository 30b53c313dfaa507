"""`playbook sweep SWEEP.yaml`: run a parameter sweep of simulated matches, rank the settings,
draw the figures and recommend thresholds.

Exit status: 0 when every point has a result, 1 for a bad sweep file or output folder,
3 when some points failed after their retries (they are listed, never dropped), 130 when
interrupted (run the same command again to resume).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from playbook.argtypes import real, whole

SUMMARY = "run a parameter sweep of simulated matches; rank, plot and recommend thresholds"
EXIT_FAILED_POINTS = 3


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook sweep", description=SUMMARY)
    p.add_argument("file", help="sweep YAML file (examples in sweeps/)")
    p.add_argument("--out", type=Path, metavar="DIR",
                   help="output folder (default: sweep-results/NAME/); a run there resumes")  # fmt: skip
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=whole(1), metavar="N",
                       help="local process pool size (default: all cores)")  # fmt: skip
    where.add_argument("--scheduler", metavar="tls://HOST:PORT",
                       help="run on the Dask cluster of this scheduler (tcp:// only on a "
                       "trusted network: Dask unpickles what it is sent)")  # fmt: skip
    where.add_argument("--local-cluster", type=whole(1), metavar="N",
                       help="start a Dask cluster of N local workers for this sweep")  # fmt: skip
    p.add_argument("--tls-ca-file", metavar="PEM",
                   help="for a tls:// scheduler: the CA that signed the cluster's certificates")  # fmt: skip
    p.add_argument(
        "--tls-cert", metavar="PEM", help="for a tls:// scheduler: this client's certificate"
    )
    p.add_argument("--tls-key", metavar="PEM", help="for a tls:// scheduler: this client's key")
    p.add_argument("--retries", type=whole(0), default=None, metavar="N",
                   help="runs again of a point whose worker raised or died (default: 2)")  # fmt: skip
    p.add_argument("--fresh", action="store_true", help="discard earlier results in --out")
    p.add_argument("--top", type=whole(1), default=15, metavar="N", help="rows of the ranked table")
    p.add_argument("--target-loss", type=real(0.0, 1.0, what="a loss rate"), metavar="P",
                   help="recommend thresholds for this loss rate (default: the sweep file's)")  # fmt: skip
    p.add_argument("--no-plots", action="store_true", help="write no figures")
    p.add_argument(
        "--dry-run", action="store_true", help="check the file, count the points, run nothing"
    )
    p.add_argument("--max-points", type=whole(1), default=None, metavar="N",
                   help="refuse a sweep of more points than this (default: 100000)")  # fmt: skip
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    return p


def _backend(args: argparse.Namespace, retries: int):
    from coordination.sim.sweep.backends import DaskBackend, LocalPool, TlsFiles

    tls = TlsFiles(args.tls_ca_file, args.tls_cert, args.tls_key)
    if tls.given and not args.scheduler:
        raise ValueError("--tls-ca-file, --tls-cert and --tls-key are for --scheduler tls://...")
    if args.scheduler:
        if not args.scheduler.startswith("tls://"):
            print(f"playbook sweep: warning: {args.scheduler} is not encrypted or authenticated; "
                  "anyone who can reach it can run code in this process (use tls://, or a "
                  "trusted network only)", file=sys.stderr)  # fmt: skip
        return DaskBackend(args.scheduler, retries=retries, tls=tls)
    if args.local_cluster:
        return DaskBackend(local_workers=args.local_cluster, retries=retries)
    return LocalPool(args.workers)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from rich.console import Console

    from coordination.sim.sweep.backends import DEFAULT_RETRIES
    from coordination.sim.sweep.points import points_of, walk
    from coordination.sim.sweep.runner import check_points, run_sweep
    from coordination.sim.sweep.spec import DEFAULT_MAX_POINTS, load
    from coordination.sim.sweep.store import StoreError
    from playbook.io.errors import PlaybookError

    err = Console(stderr=True, highlight=False)
    out_console = Console(highlight=False)
    if not out_console.is_terminal:  # a log file: do not squeeze the table into 80 columns
        out_console = Console(highlight=False, width=160)
    try:
        spec = load(args.file, max_points=args.max_points or DEFAULT_MAX_POINTS)
        if args.dry_run:
            skipped: list = []
            # One point at a time: only the valid ones are kept, to be counted.
            good, invalid = check_points(points_of(walk(spec), skipped))
    except PlaybookError as exc:
        for problem in exc.problems:
            print(problem, file=sys.stderr)
        return 1
    out = args.out or Path("sweep-results") / spec.name
    if args.dry_run:
        print(f"{args.file}: {len(good)} points ({len(spec.scenarios)} scenarios x "
              f"{spec.seeds} seeds), {len(skipped) + len(invalid)} combinations skipped; "
              f"results would go to {out}/")  # fmt: skip
        return 0
    try:  # before a backend is started: a cluster takes a while to come up
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        print(f"{out}: cannot use as output folder: {exc.strerror or exc}", file=sys.stderr)
        return 1
    retries = DEFAULT_RETRIES if args.retries is None else args.retries
    started = time.perf_counter()
    try:
        backend = _backend(args, retries)
    except (OSError, TimeoutError, ValueError) as exc:
        print(f"playbook sweep: cannot start the backend: {exc}", file=sys.stderr)
        return 1
    try:
        with _Progress(err, args.quiet) as bar:
            run = run_sweep(spec, backend, out, retries=retries, fresh=args.fresh, progress=bar)
    except StoreError as exc:
        print(f"playbook sweep: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"playbook sweep: interrupted; finished points are in {out}/results.csv, "
              "run the same command again to resume", file=sys.stderr)  # fmt: skip
        return 130
    finally:
        backend.close()
    return _report(args, spec, run, out, time.perf_counter() - started, out_console)


def _report(args, spec, run, out: Path, wall: float, out_console) -> int:
    """After the run: the figures, the summary file, the console table and the failures."""
    from coordination.sim.sweep import plots
    from coordination.sim.sweep.recommend import recommend
    from coordination.sim.sweep.summary import SUMMARY as SUMMARY_FILE
    from coordination.sim.sweep.summary import markdown, print_console
    from playbook.io import write_atomic

    figures: list[Path] = []
    title = spec.name
    target = args.target_loss if args.target_loss is not None else spec.recommend.target_loss
    rec = recommend(run.rows, target, spec.recommend.decider) if target is not None else None
    try:
        if not args.no_plots and run.rows:
            if "heatmaps" in spec.plots:
                figures += plots.heatmaps(run.rows, out, title)
            if "headline" in spec.plots:
                h = plots.headline(run.rows, out, title)
                figures += [h] if h is not None else []
            if "budget" in spec.plots:
                b = plots.budget(run.rows, out, title)
                figures += [b] if b is not None else []
        summary = out / SUMMARY_FILE
        write_atomic(summary, markdown(run, rec, figures, args.top), backup=False)
    except OSError as exc:
        print(f"playbook sweep: cannot write into {out}/: {exc.strerror or exc} (the results "
              f"are in {out}/results.csv)", file=sys.stderr)  # fmt: skip
        return 1
    print_console(run, rec, args.top, out_console)
    rate = run.match_minutes / wall if wall > 0 else 0.0
    out_console.print(
        f"{_n(run.computed, 'point')} computed, {run.reused} reused, {len(run.failures)} failed, "
        f"in {wall:.1f} s on {run.backend} ({rate:.2f} match-minutes per second); "
        f"results in {out}/ ({', '.join(p.name for p in figures) or 'no figures'})"
    )
    if run.failures:
        for f in run.failures:
            print(f"playbook sweep: point {f.point.point_id} ({f.point.scenario}) failed after "
                  f"{f.attempts} attempts: {f.error}", file=sys.stderr)  # fmt: skip
        return EXIT_FAILED_POINTS
    return 0


def _n(count: int, noun: str) -> str:
    return f"{count} {noun}{'s' * (count != 1)}"


class _Progress:
    """A rich progress bar fed by the runner's (finished, total) callback; silent when
    ``quiet`` or when there is nothing to run."""

    def __init__(self, console, quiet: bool) -> None:
        self._console = console
        self._quiet = quiet
        self._bar = None
        self._task = None

    def __enter__(self) -> _Progress:
        if not self._quiet:
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self._bar = Progress(
                TextColumn("sweep"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                TextColumn("eta"), TimeRemainingColumn(), console=self._console, transient=False,
            )  # fmt: skip
            self._bar.start()
        return self

    def __call__(self, finished: int, total: int) -> None:
        if self._bar is None:
            return
        if self._task is None:
            self._task = self._bar.add_task("points", total=total)
        self._bar.update(self._task, completed=finished, total=total)

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.stop()
