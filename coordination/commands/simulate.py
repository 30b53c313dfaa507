"""``playbook simulate SCENARIO [--minutes M] [--seed S] [--json OUT] [--replay OUT]``: play
a scenario's match headless, with a progress bar, and print a summary table.

Exit status: 0 when the match was played, 1 when the scenario (or a playbook it names) is
not valid or cannot be read or an output file cannot be written (checked before the match
where possible), 2 for a usage error. With ``--json -`` the report alone goes to stdout and
the progress bar and table go to stderr.
"""

from __future__ import annotations

import argparse
import os
import stat
import sys
from contextlib import ExitStack
from pathlib import Path

from playbook.argtypes import real, whole
from playbook.commands import parse_or_exit_code

MAX_SEED = 2**63 - 1
SUMMARY = "play a scenario's simulated match and report its team-play measures"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook simulate", description=SUMMARY)
    p.add_argument("scenario", metavar="SCENARIO", help="scenario YAML file (see scenarios/)")
    p.add_argument(
        "--minutes",
        type=real(0.0, 120.0, what="minutes", lo_open=True),
        help="match length, overriding the scenario's",
    )
    p.add_argument(
        "--seed",
        type=whole(0, MAX_SEED, what="seed"),
        help="random seed, overriding the scenario's",
    )
    p.add_argument("--json", metavar="OUT", help="write the report as JSON to OUT ('-': stdout)")
    p.add_argument("--replay", metavar="OUT", help="write a replay log (JSON Lines) to OUT")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no table")
    p.add_argument(
        "--agents",
        choices=("none", "processes"),
        default="none",
        help="'processes': the home team's robots run as 'playbook agent' processes "
        "(team packets over loopback UDP through the scenario's network model)",
    )
    p.add_argument(
        "--agents-team",
        choices=("home", "both"),
        default="home",
        help="with --agents processes: whose robots are processes",
    )
    p.add_argument(
        "--agent-wait",
        type=real(0.0, 3600.0, what="seconds", lo_open=True),
        default=10.0,
        help="how long a frame waits for a slow agent before it counts as late",
    )
    p.add_argument("--agent-walk", choices=("model", "zmp"), default="model",
                   help="with --agents processes: 'zmp' moves each agent's robot by the "
                   "agent's own ZMP walk (its odometry plus the scenario's noise)")  # fmt: skip
    p.add_argument("--perception", choices=("model", "vision"), default="model",
                   help="with --agents processes: 'vision' makes each agent render its own "
                   "camera (320x240) and play on its vision and Monte Carlo localization; the "
                   "report adds each robot's localization error and how often it saw the ball")  # fmt: skip
    p.add_argument("--camera-hz", type=real(0.0, 1000.0, what="Hz", lo_open=True), default=10.0,
                   help="with --perception vision: camera frames per second")  # fmt: skip
    p.add_argument("--agent-logs", metavar="DIR", help="with --agents processes: each agent "
                   "writes its per-frame log into DIR (see 'playbook replay')")  # fmt: skip
    return p


def writable(path: str) -> str | None:
    """Why ``path`` cannot be written as an output file, or None when it looks writable:
    checked before the match, so a typo does not cost a whole match."""
    target = Path(path)
    if target.is_dir():
        return "is a directory"
    parent = target.parent
    if not parent.exists():
        return f"no such directory: {parent}"
    if not parent.is_dir():
        return f"not a directory: {parent}"
    if target.exists():
        if not os.access(target, os.W_OK):
            return "permission denied"
    elif not os.access(parent, os.W_OK | os.X_OK):
        return f"permission denied in {parent}"
    return None


def write_report(path: str, text: str) -> None:
    """The report into ``path``: atomically for a regular file (or a new one); written in
    place for a device or pipe (/dev/stdout, say), which a rename would replace."""
    try:
        regular = stat.S_ISREG(os.stat(path).st_mode)
    except FileNotFoundError:
        regular = True
    if regular:
        from playbook.io import write_atomic

        write_atomic(path, text, backup=False)
    else:
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    if args.perception != "model" and args.agents != "processes":
        print("playbook simulate: --perception vision needs --agents processes (the agents "
              "see with their own cameras)", file=sys.stderr)  # fmt: skip
        return 2
    from coordination.sim import scenario as scenarios
    from coordination.sim.match import Match, report_json
    from playbook.io import PlaybookError

    try:
        sc = scenarios.load(args.scenario)
    except PlaybookError as exc:
        for problem in exc.problems:
            print(problem, file=sys.stderr)
        return 1
    if args.minutes is not None:
        sc = sc.with_minutes(args.minutes)
    if args.seed is not None:
        sc = sc.with_seed(args.seed)
    for out in (args.json, args.replay):
        if out and out != "-" and (why := writable(out)) is not None:
            print(f"{out}: cannot write: {why}", file=sys.stderr)
            return 1
    # With the report on stdout, everything else goes to stderr: stdout stays valid JSON.
    to_stderr = args.json == "-"
    try:
        with ExitStack() as stack:
            replay = None
            if args.replay:
                replay = stack.enter_context(open(args.replay, "w", encoding="utf-8"))
            if args.agents == "processes":
                return _with_agents(sc, args, to_stderr)
            match = Match(sc, replay_to=replay)
            match.reset()
            if args.quiet:
                report = match.run()
            else:
                report = _run_with_progress(match, sc.name, to_stderr)
    except OSError as exc:  # the replay log is the one file written during the match
        if not args.replay:
            raise
        print(f"{args.replay}: cannot write: {exc.strerror or exc}", file=sys.stderr)
        return 1
    if args.json == "-":
        sys.stdout.write(report_json(report))
        sys.stdout.flush()
    elif args.json:
        try:
            write_report(args.json, report_json(report))
        except OSError as exc:
            print(f"{args.json}: cannot write: {exc.strerror or exc}", file=sys.stderr)
            return 1
    if not args.quiet:
        print_summary(report, to_stderr)
    return 0


def _with_agents(sc, args, to_stderr: bool) -> int:
    """The match with agent processes; crashed and late agents reported on stderr."""
    from coordination.sim.match import report_json
    from coordination.sim.process_match import ProcessMatch, ProcessMatchConfig

    if args.replay:
        print("--replay: not available with --agents processes (each agent can --log)",
              file=sys.stderr)  # fmt: skip
        return 2
    teams = (0, 1) if args.agents_team == "both" else (0,)
    try:
        if args.agent_logs is not None and not Path(args.agent_logs).is_dir():
            raise ValueError(f"--agent-logs: not a directory: {args.agent_logs}")
        pm = ProcessMatch(sc, ProcessMatchConfig(
            teams=teams, agent_wait_s=args.agent_wait, log_dir=args.agent_logs,
            agent_args=("--walk", args.agent_walk), perception=args.perception,
            camera_hz=args.camera_hz,
        ))  # fmt: skip
    except ValueError as exc:
        print(f"{args.scenario}: {exc}", file=sys.stderr)
        return 1
    try:
        report = pm.run() if args.quiet else _run_with_progress(pm, sc.name, to_stderr)
    except (RuntimeError, OSError) as exc:  # the GameController or a socket failed
        print(f"{args.scenario}: the match of agent processes stopped: {exc}", file=sys.stderr)
        return 1
    for team, number, why in pm.crashed:
        print(f"agent of {('home', 'away')[team]} player {number} crashed: {why}",
              file=sys.stderr)  # fmt: skip
    for (team, number), frames in pm.late.items():
        print(f"agent of {('home', 'away')[team]} player {number}: late in {frames} frames",
              file=sys.stderr)  # fmt: skip
    if args.json == "-":
        sys.stdout.write(report_json(report))
    elif args.json:
        write_report(args.json, report_json(report))
    if not args.quiet:
        print_summary(report, to_stderr)
        if "localization" in report:
            print_perception(report, to_stderr)
    return 0


def _run_with_progress(match, name: str, to_stderr: bool = False) -> dict:
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    columns = (
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.completed:.0f}/{task.total:.0f} s"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, transient=True, console=Console(stderr=to_stderr)) as progress:
        task = progress.add_task(name, total=match.scenario.match.seconds)
        return match.run(lambda done, total: progress.update(task, completed=done))


def print_summary(report: dict, to_stderr: bool = False) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{report['scenario']} (seed {report['seed']})")
    table.add_column("measure")
    table.add_column("home", justify="right")
    table.add_column("away", justify="right")
    ch = report["chasers"]

    def pct(team: str, key: str) -> str:
        return f"{100 * ch[team][key]:.2f} %"

    rows = [
        ("goals", *(str(report["goals"][t]) for t in ("home", "away"))),
        ("time with 0 chasers (ball known)", pct("home", "0"), pct("away", "0")),
        ("time with 1 chaser", pct("home", "1"), pct("away", "1")),
        ("time with 2+ chasers", pct("home", "2+"), pct("away", "2+")),
        ("time with the ball unknown", pct("home", "ball_unknown"), pct("away", "ball_unknown")),
        ("1 chaser while the ball is known",
         *(f"{100 * report['one_chaser_ball_known'][t]:.2f} %" for t in ("home", "away"))),
        ("role switches per minute (decisions)",
         *(f"{report['role_switches_per_minute'][t]:.1f}" for t in ("home", "away"))),
        ("role switches per minute (formations)",
         *(f"{report['formation_role_switches_per_minute'][t]:.1f}" for t in ("home", "away"))),
        ("illegal defender (s)",
         *(f"{report['illegal_defender_seconds'][t]:.1f}" for t in ("home", "away"))),
        ("messages sent / delivered / dropped",
         *(f"{report['messages'][t]['sent']} / {report['messages'][t]['delivered']} / "
           f"{report['messages'][t]['dropped']}" for t in ("home", "away"))),
        ("in the fail-safe (robot-s)",
         *(f"{report['backup_position_seconds'][t]:.1f}" for t in ("home", "away"))),
        ("reached their backup position",
         *(", ".join(map(str, report["backup_reached"][t])) or "-" for t in ("home", "away"))),
    ]  # fmt: skip
    for row in rows:
        table.add_row(*row)
    console = Console(stderr=to_stderr)
    console.print(table)
    console.print(
        f"{report['sim_seconds']:.0f} s simulated ({report['playing_seconds']:.0f} s of play) in "
        f"{report['wall_seconds']:.2f} s: {report['realtime_factor']:.1f} x real time"
    )


def print_perception(report: dict, to_stderr: bool = False) -> None:
    """Each agent's localization error and ball sightings (``--perception vision``)."""
    from rich.console import Console
    from rich.table import Table

    table = Table(title="agents on their own vision and localization")
    for col in ("robot", "mean error (m)", "p95 (m)", "heading (rad)", "lost", "ball seen",
                "recall"):  # fmt: skip
        table.add_column(col, justify="left" if col == "robot" else "right")

    def num(v, fmt: str) -> str:
        return "-" if v is None else format(v, fmt)

    for name, loc in report["localization"].items():
        ball = report["ball_seen"].get(name, {})
        table.add_row(
            name, num(loc["mean_error_m"], ".3f"), num(loc["p95_error_m"], ".3f"),
            num(loc["heading_error_mean_rad"], ".3f"), num(loc["lost_fraction"], ".2f"),
            num(ball.get("seen_fraction"), ".2f"), num(ball.get("recall"), ".2f"),
        )  # fmt: skip
    Console(stderr=to_stderr).print(table)
