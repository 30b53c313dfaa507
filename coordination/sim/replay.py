"""What a decision frame looks like from outside (``Snapshot``), for drawing and for the
replay log: true poses, the ball, every robot's decided role and target, the messages sent
and delivered in that frame.

The replay log is JSON Lines: a header line (``{"replay": 1, ...}``) naming the scenario, the
seed and the robots, then one line per decision frame with numbers rounded to the millimetre
and milliradian, which is all a drawing needs and keeps a 10-minute match to some megabytes.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import IO

REPLAY_FORMAT = 1


@dataclass(frozen=True)
class RobotView:
    """One robot, world frame (the home team's field frame). ``target`` is where it walks
    (None while off the field); ``ball_estimate`` its own ball (None if never seen)."""

    team: int
    number: int
    pose: tuple[float, float, float]
    pose_estimate: tuple[float, float, float]
    ball_estimate: tuple[float, float] | None
    role: str
    sub_role: str
    formation: str
    chasing: bool
    backup: bool
    fallen: bool
    penalized: bool
    target: tuple[float, float, float] | None
    chase_time: float = math.inf
    fsa_state: str = ""  # an agent process's FSA states (player / tracking / navigator)


@dataclass(frozen=True)
class Snapshot:
    """One decision frame. sent: (team, player) of each message sent this frame; delivered:
    (team, sender, receiver) of each message delivered this frame."""

    frame: int
    time: float
    state: str
    score: tuple[int, int]
    ball: tuple[float, float]
    robots: tuple[RobotView, ...]
    sent: tuple[tuple[int, int], ...]
    delivered: tuple[tuple[int, int, int], ...]

    def as_dict(self) -> dict:
        """Compact, JSON-ready: numbers rounded for drawing."""
        return {
            "f": self.frame,
            "t": round(self.time, 4),
            "state": self.state,
            "score": list(self.score),
            "ball": _r(self.ball),
            "robots": [
                {
                    "team": r.team,
                    "n": r.number,
                    "pose": _r(r.pose),
                    "est": _r(r.pose_estimate),
                    "ball": _r(r.ball_estimate) if r.ball_estimate is not None else None,
                    "role": r.role,
                    "sub": r.sub_role,
                    "form": r.formation,
                    "chase": r.chasing,
                    "backup": r.backup,
                    "fallen": r.fallen,
                    "pen": r.penalized,
                    "target": _r(r.target) if r.target is not None else None,
                    "ct": round(r.chase_time, 3) if math.isfinite(r.chase_time) else None,
                }
                for r in self.robots
            ],
            "sent": [list(s) for s in self.sent],
            "delivered": [list(d) for d in self.delivered],
        }


def _r(values) -> list[float]:
    return [round(float(v), 3) for v in values]


class ReplayLog:
    """The replay log. With ``out`` (a text stream) every frame is written as it comes, so a
    long match costs no memory; without, frames are kept in ``frames`` and written by
    ``write`` / ``dump``."""

    def __init__(self, header: dict, out: IO[str] | None = None) -> None:
        self.header = {"replay": REPLAY_FORMAT, **header}
        self.frames: list[dict] = []
        self._out = out
        if out is not None:
            out.write(json.dumps(self.header, sort_keys=True) + "\n")

    def add(self, snap: Snapshot) -> None:
        if self._out is not None:
            self._out.write(json.dumps(snap.as_dict(), separators=(",", ":")) + "\n")
        else:
            self.frames.append(snap.as_dict())

    def dump(self, out: IO[str]) -> None:
        out.write(json.dumps(self.header, sort_keys=True) + "\n")
        for f in self.frames:
            out.write(json.dumps(f, separators=(",", ":")) + "\n")

    def write(self, path: str | Path) -> None:
        with open(path, "w", encoding="utf-8") as out:
            self.dump(out)


def read_replay(path: str | Path) -> tuple[dict, list[dict]]:
    """(header, frames) of a replay file."""
    with open(path, encoding="utf-8") as f:
        lines = [json.loads(line) for line in f if line.strip()]
    if not lines or lines[0].get("replay") != REPLAY_FORMAT:
        raise ValueError(f"{path}: not a replay file of format {REPLAY_FORMAT}")
    return lines[0], lines[1:]
