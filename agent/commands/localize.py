"""``playbook localize``: the particle filter against the seed's EKF on one seeded route.

    playbook localize --seed S [--json OUT] [--observations model|rendered]
                      [--seconds T] [--particles N] [--vision-hz H]

(``benchmarks/localization.py`` runs the same.)

A robot walks a seeded 2-minute route on the 2008 field (6 x 4 m) in the simulator's world
among three walking opponents; halfway (60 s) it is carried to a random spot. Both filters get the
same odometry (biased, noisy) and the same percepts every frame (30 Hz). Printed, and written
to OUT as ``{"mcl": {...}, "ekf": {...}, "opponents": {...}, "ball": {...}, "run": {...}}``:

- ``mean_error_m``, ``p95_error_m``, ``heading_error_mean_rad``: over every frame but those
  between the kidnapping and the recovery (``mean_error_all_m`` counts those too);
- ``kidnap_recovery_s``: until the error stays under 0.3 m and 0.3 rad for 2 s (null: never);
- ``update_ms``: CPU milliseconds per frame of predict + update + estimate (``update_wall_ms``
  beside it; on a shared machine CPU time is the steadier figure);
- ``opponents.mean_error_m``: each confirmed track's distance to the nearest true opponent;
  ``opponents.coverage``: the share of (frame, opponent) pairs with a confirmed track within
  0.5 m (the robot looks where its head scans, so most opponents are out of sight at a time).

``--observations rendered``: the camera image of the true scene is rendered (320 x 240, the
2008 colours) and vision's pipeline reads it, ``--vision-hz`` times a second (default 10;
rendering costs about 70 ms a frame, so a 2-minute route takes a few minutes).
``--observations model`` (the default, fast): percepts come from the ground truth through the
seeded noise and miss model of ``agent.world.synthetic``.
"""

from __future__ import annotations

import argparse
import json
import sys

from playbook.argtypes import real, whole

SUMMARY = "localization measured: MCL against the seed's EKF on a seeded route with a kidnapping"


def main(argv: list[str] | None = None) -> int:
    from agent.localization.evaluation import OBSERVATION_SOURCES, TrialConfig, run_trial
    from coordination.commands.simulate import MAX_SEED, writable, write_report

    p = argparse.ArgumentParser(prog="playbook localize", description=SUMMARY)
    p.add_argument("--seed", type=whole(0, MAX_SEED, what="seed"), default=1)
    p.add_argument("--json", metavar="OUT", help="write the report as JSON to OUT")
    p.add_argument("--observations", choices=OBSERVATION_SOURCES, default="model")
    p.add_argument("--seconds", type=real(10.0, 3600.0, what="seconds"), default=120.0)
    p.add_argument("--particles", type=whole(10, 100_000, what="particles"), default=200)
    p.add_argument("--vision-hz", type=real(0.5, 30.0, what="vision rate"), default=10.0)
    args = p.parse_args(argv)
    if args.json and (why := writable(args.json)):
        print(f"{args.json}: cannot write: {why}", file=sys.stderr)
        return 1
    config = TrialConfig(
        seconds=args.seconds,
        kidnap_at_s=args.seconds / 2.0,
        particles=args.particles,
        vision_hz=args.vision_hz,
    )
    report = run_trial(args.seed, config, observations=args.observations)
    print(_table(report))
    if args.json:
        write_report(args.json, json.dumps(report, indent=2) + "\n")
    return 0


def _table(report: dict) -> str:
    keys = (
        "mean_error_m", "p95_error_m", "heading_error_mean_rad", "kidnap_recovery_s",
        "update_ms", "update_wall_ms", "mean_error_all_m", "lost_fraction",
    )  # fmt: skip
    run = report["run"]
    lines = [
        f"seed {run['seed']}, observations {run['observations']}, field {run['field']}, "
        f"{run['seconds']:g} s at {run['fps']:g} Hz, {run['particles']} particles",
        f"{'':24}{'mcl':>10}{'ekf':>10}",
    ]
    for k in keys:
        cells = [report[f].get(k) for f in ("mcl", "ekf")]
        text = ["never" if v is None else f"{v:.3f}" for v in cells]
        lines.append(f"{k:24}{text[0]:>10}{text[1]:>10}")
    opp, ball = report["opponents"]["mean_error_m"], report["ball"]["mean_error_m"]
    lines.append(f"opponents mean_error_m  {'-' if opp is None else f'{opp:.3f}'}")
    lines.append(f"opponents coverage      {report['opponents']['coverage']:.3f}")
    lines.append(f"ball mean_error_m       {'-' if ball is None else f'{ball:.3f}'}")
    return "\n".join(lines)
