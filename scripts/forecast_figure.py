"""Draw docs/figures/forecast-prediction.png: what one robot knows of a teammate's chase time
under the SPL message budget, as the message said it (a step every few seconds) and as the
teammate model predicts it (``coordination.teammates``), against the teammate's own chase
time, frame by frame.

    .venv/bin/python scripts/forecast_figure.py [--scenario PATH] [--seconds S] [--seed N]
                                               [--observer K] [--mate M] [-o OUT.png]

The match is played headless; the figure reads the observer's brain (its teammate model) and
the teammate's own decision, which only the simulator can see side by side.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def trace(scenario: Path, seconds: float, seed: int, observer: int, mate: int):
    """(times, reported, predicted, own) chase times in s, ``math.nan`` where unknown."""
    from coordination.sim.match import Match
    from coordination.sim.scenario import load

    sc = load(scenario).with_minutes(seconds / 60.0).with_seed(seed)
    match = Match(sc)
    match.reset()
    index = {(r.team, r.number): i for i, r in enumerate(match.robots)}
    watcher = match.controllers[index[(0, observer)]].brain
    cfg = watcher.config
    times, reported, predicted, own = [], [], [], []
    while not match.step():
        if match.referee.state != "PLAYING":
            continue
        d_mate = match.decisions[index[(0, mate)]]
        d_obs = match.decisions[index[(0, observer)]]
        heard = watcher.mates.heard.get(mate)
        if heard is None or d_mate is None or d_obs is None:
            continue
        ball = d_obs.ball if math.isfinite(d_obs.ball_lost_for) else None
        p = heard.predicted(
            match.time, ball, opponent_goal=(watcher.field.half_length, 0.0),
            own_goal=(-watcher.field.half_length, 0.0), robot=cfg.robot,
            params=cfg.prediction, lined_up_bonus_s=cfg.chase.lined_up_bonus_s,
        )  # fmt: skip
        times.append(match.time)
        reported.append(heard.msg.chase_time_s)
        predicted.append(p.chaser.chase_time)
        own.append(d_mate.chase_time)
    return times, reported, predicted, own


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(REPO / "scenarios" / "spl-message-budget.yaml"))
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--seed", type=int, default=8)
    ap.add_argument("--observer", type=int, default=2)
    ap.add_argument("--mate", type=int, default=4)
    ap.add_argument(
        "-o", "--out", default=str(REPO / "docs" / "figures" / "forecast-prediction.png")
    )
    args = ap.parse_args(argv)

    times, reported, predicted, own = trace(
        Path(args.scenario), args.seconds, args.seed, args.observer, args.mate
    )
    if not times:
        print("no playing frame with the teammate heard", file=sys.stderr)
        return 1

    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    from coordination.sim.sweep.plots import save

    def err(xs):
        pairs = [(a, b) for a, b in zip(xs, own, strict=True) if math.isfinite(a + b)]
        return sum(abs(a - b) for a, b in pairs) / max(1, len(pairs))

    fig, ax = plt.subplots(figsize=(9.0, 3.8), constrained_layout=True)
    ax.plot(times, own, color="black", lw=1.0, label=f"robot {args.mate}'s own chase time")
    ax.step(times, reported, where="post", color="tab:orange", lw=1.2,
            label=f"as its last message said (mean error {err(reported):.2f} s)")  # fmt: skip
    ax.plot(times, predicted, color="tab:blue", lw=1.2,
            label=f"as robot {args.observer} predicts it (mean error {err(predicted):.2f} s)")  # fmt: skip
    ax.set_xlabel("match time (s)")
    ax.set_ylabel("chase time (s)")
    ax.set_ylim(0, min(20.0, max(v for v in own if math.isfinite(v)) + 2))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{Path(args.scenario).stem}: a teammate between messages (seed {args.seed})",
                 fontsize=10)  # fmt: skip
    out = Path(args.out)
    save(fig, out, dpi=120)
    plt.close(fig)
    print(
        f"wrote {out}: mean error reported {err(reported):.2f} s, predicted {err(predicted):.2f} s"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
