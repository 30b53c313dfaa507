"""The measures every scenario reports, counted the same way every time.

Counted per team, per decision frame, during PLAYING only, from the roles the robots decided
themselves (never from what the simulator knows):

- chasers: the fraction of playing time with 0, 1 and 2+ robots of the team chasing (a robot
  chases when it plays the ball: the CHASER slot, the goalie clearing, a fail-safe robot
  clearing its back third). "0" counts only frames where the ball is known, i.e. some robot of
  the team on the field has its own sighting younger than ``ball_known_s`` (2 s); frames with
  no chaser and the ball unknown go to "ball_unknown" instead. The four fractions sum to 1.
- one_chaser_ball_known: the fraction of the playing time in which the team knows where the
  ball is that has exactly one chaser ("1" / (1 - "ball_unknown")).
- role_switches_per_minute: role changes between consecutive playing frames of each robot
  that its own decision caused (its formation stayed the same), summed over the team, per
  minute of playing time; formation_role_switches_per_minute: those that came with a change
  of the formation the robot plays (the playbook's answer to the situation, not a decision
  between teammates); role_switch_pairs: per team, how many switches went between each pair
  of roles (both kinds), as "A<->B" with the names sorted.
- backup_position_seconds: robot-seconds spent in the communication fail-safe.
- backup_reached: the player numbers that, while in the fail-safe, stood within
  ``backup_reach_m`` of their backup position (true position).
- formation_seconds: robot-seconds per formation the robots chose.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from coordination.brain import Decision

TEAM_NAMES = ("home", "away")


@dataclass(frozen=True)
class MetricsConfig:
    ball_known_s: float = 2.0
    backup_reach_m: float = 0.3


class Metrics:
    def __init__(
        self, teams: Sequence[int], numbers: Sequence[int], config: MetricsConfig = MetricsConfig()
    ) -> None:
        self.config = config
        self._teams = list(teams)
        self._numbers = list(numbers)
        self.playing_seconds = 0.0
        self._buckets = [dict.fromkeys(("0", "1", "2+", "ball_unknown"), 0.0) for _ in (0, 1)]
        self._switches = [0, 0]
        self._formation_switches = [0, 0]
        self._pairs: list[dict[str, int]] = [{}, {}]
        self._last_formation: list[str | None] = [None] * len(self._numbers)
        self._backup_seconds = [0.0, 0.0]
        self._reached: list[set[int]] = [set(), set()]
        self._formations: list[dict[str, float]] = [{}, {}]
        self._last_role: list[str | None] = [None] * len(self._numbers)

    def frame(
        self,
        dt: float,
        decisions: Sequence[Decision | None],
        ball_age: Sequence[float],
        true_xy: Sequence[Sequence[float]],
        backup_xy: Sequence[tuple[float, float] | None],
    ) -> None:
        """Count one playing frame. ``decisions[i]`` is None for a robot off the field;
        ``backup_xy[i]`` is robot i's backup position in the world frame (None: none)."""
        self.playing_seconds += dt
        chasers = [0, 0]
        known = [False, False]
        known_s = self.config.ball_known_s
        for i, d in enumerate(decisions):
            if d is None:
                self._last_role[i] = None
                continue
            team = self._teams[i]
            chasers[team] += d.chasing
            known[team] = known[team] or ball_age[i] < known_s
            last = self._last_role[i]
            if last is not None and last != d.role:
                if d.formation != self._last_formation[i]:
                    self._formation_switches[team] += 1
                else:
                    self._switches[team] += 1
                pair = "<->".join(sorted((last, d.role)))
                self._pairs[team][pair] = self._pairs[team].get(pair, 0) + 1
            self._last_role[i] = d.role
            self._last_formation[i] = d.formation
            forms = self._formations[team]
            forms[d.formation] = forms.get(d.formation, 0.0) + dt
            if d.backup:
                self._backup_seconds[team] += dt
                spot = backup_xy[i]
                if (
                    spot is not None
                    and math.dist(true_xy[i][:2], spot) <= self.config.backup_reach_m
                ):
                    self._reached[team].add(self._numbers[i])
        for team in (0, 1):
            if team not in self._teams:
                continue
            n = chasers[team]
            key = "2+" if n >= 2 else "1" if n == 1 else ("0" if known[team] else "ball_unknown")
            self._buckets[team][key] += dt

    def not_playing(self) -> None:
        """A frame outside PLAYING: role changes across it are not switches in play."""
        self._last_role = [None] * len(self._numbers)

    def summary(self) -> dict:
        minutes = self.playing_seconds / 60.0
        out: dict = {"chasers": {}, "one_chaser_ball_known": {}, "role_switches_per_minute": {},
                     "formation_role_switches_per_minute": {}, "role_switch_pairs": {},
                     "backup_position_seconds": {}, "backup_reached": {},
                     "formation_seconds": {}}  # fmt: skip
        for team, name in enumerate(TEAM_NAMES):
            b = self._buckets[team]
            total = self.playing_seconds
            out["chasers"][name] = {k: (v / total if total > 0 else 0.0) for k, v in b.items()}
            known = total - b["ball_unknown"]
            out["one_chaser_ball_known"][name] = b["1"] / known if known > 0 else 0.0
            out["role_switches_per_minute"][name] = (
                self._switches[team] / minutes if minutes > 0 else 0.0
            )
            out["formation_role_switches_per_minute"][name] = (
                self._formation_switches[team] / minutes if minutes > 0 else 0.0
            )
            out["role_switch_pairs"][name] = dict(sorted(self._pairs[team].items()))
            out["backup_position_seconds"][name] = self._backup_seconds[team]
            out["backup_reached"][name] = sorted(self._reached[team])
            out["formation_seconds"][name] = dict(sorted(self._formations[team].items()))
        return out
