"""Draw docs/figures/keeper-takeover.png: when the 'keeper' decider lets a robot that does
not chase take a called ball over, against the caller's predicted chase time, for claims
heard at three ages (the uncertainty of the prediction grows with the age), beside the
seed's rule 3 for the same robot.

    .venv/bin/python scripts/keeper_figure.py [-o OUT.png]

Every point of the figure is an answer of the decider itself (``coordination.deciders``),
asked on a grid: nothing is simulated. The line for an age is the largest chase time with
which the robot still takes the ball over.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def takeover_line(decide, caller_times, sigma: float, me_number: int = 2) -> list[float]:
    """Per caller time, the largest own chase time (s, on a 0.01 s grid) with which
    ``decide`` claims a ball called by a robot 3 with that time and ``sigma``."""
    from coordination.roles import Candidate

    out = []
    for t in caller_times:
        caller = Candidate(3, t, True, chase_sigma=sigma, claim_age=60.0)
        best = float("nan")
        for k in range(0, int(t * 100) + 1):
            mine = k / 100.0
            if decide(Candidate(me_number, mine, False), [caller], was_chasing=False):
                best = mine
        out.append(best)
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("-o", "--out", default=str(REPO / "docs" / "figures" / "keeper-takeover.png"))
    args = p.parse_args(argv)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from coordination.deciders import get_decider
    from coordination.teammates import PredictionParams, chase_sigma

    keeper, seed = get_decider("keeper"), get_decider("seed")
    times = [0.5 * i for i in range(1, 61)]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    ax.plot(times, times, color="0.7", lw=1, ls=":", label="equal chase times")
    ax.plot(times, takeover_line(seed, times, 0.0), color="black", lw=1.5,
            label="seed rule 3 (beat a higher caller by lambda = 1 s)")  # fmt: skip
    params = PredictionParams()
    for age, color in ((0.0, "tab:blue"), (2.5, "tab:orange"), (5.0, "tab:red")):
        sigma = chase_sigma(params, age)
        ax.plot(times, takeover_line(keeper, times, sigma), color=color, lw=2,
                label=f"keeper, claim heard {age:g} s ago (sigma {sigma:.2f} s)")  # fmt: skip
    ax.set_xlabel("caller's predicted chase time (s)")
    ax.set_ylabel("largest own chase time that takes over (s)")
    ax.set_title("When a robot not chasing takes a called ball over")
    ax.set_xlim(0, 30)
    ax.set_ylim(0, 30)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
