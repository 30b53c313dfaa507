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

The counting is one compiled function (``_count``, the same source uncompiled without the JIT)
over the decisions as name codes (``coordination.sim.fast.brains.Decisions``; a list of
``Decision`` is turned into one), so that the fast path counts without making a ``Decision``;
names are looked up in ``NAMES`` for the summary only.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from coordination.brain import Decision
from coordination.fast import jit
from coordination.fast.mathops import dist2
from coordination.sim.fast.brains import (
    D_BACKUP,
    D_CHASING,
    D_FORM,
    D_ROLE,
    K_NONE,
    NAMES,
    Decisions,
)

TEAM_NAMES = ("home", "away")
BUCKETS = ("0", "1", "2+", "ball_unknown")
# The counters of a team (``Metrics._ints``, ``Metrics._floats``; per team, per name code).
I_SWITCHES, I_FORMATION_SWITCHES = 0, 1
F_BACKUP_SECONDS = len(BUCKETS)  # after the buckets' seconds
_NUMBERS = 256  # player numbers on the wire: 1..255


@dataclass(frozen=True)
class MetricsConfig:
    ball_known_s: float = 2.0
    backup_reach_m: float = 0.3


@jit
def _count(dt: float, kinds: np.ndarray, codes: np.ndarray, ball_age: np.ndarray,
           true_xy: np.ndarray, known_s: float, reach: float, backup_xy: np.ndarray,
           teams: np.ndarray, numbers: np.ndarray, present: np.ndarray, last: np.ndarray,
           ints: np.ndarray, floats: np.ndarray, pairs: np.ndarray, forms: np.ndarray,
           formed: np.ndarray, reached: np.ndarray) -> None:  # fmt: skip
    """``Metrics.frame`` on the robots' decisions as codes (``kinds``, ``codes``: as
    ``coordination.sim.fast.brains.Decisions`` keeps them); ``last[i]``: robot i's role and
    formation of its last playing frame (-1: none), ``backup_xy`` NaN where there is none."""
    chasers = np.zeros(2, dtype=np.int64)
    known = np.zeros(2, dtype=np.bool_)
    for i in range(kinds.size):
        if kinds[i] == K_NONE:
            last[i, 0] = -1
            continue
        team = teams[i]
        role, form = int(codes[i, D_ROLE]), int(codes[i, D_FORM])
        if codes[i, D_CHASING] != 0.0:
            chasers[team] += 1
        known[team] = known[team] or ball_age[i] < known_s
        was = last[i, 0]
        if was >= 0 and was != role:
            if form != last[i, 1]:
                ints[team, I_FORMATION_SWITCHES] += 1
            else:
                ints[team, I_SWITCHES] += 1
            pairs[team, was, role] += 1
        last[i, 0], last[i, 1] = role, form
        forms[team, form] += dt
        formed[team, form] = True
        if codes[i, D_BACKUP] != 0.0:
            floats[team, F_BACKUP_SECONDS] += dt
            bx, by = backup_xy[i, 0], backup_xy[i, 1]
            if not math.isnan(bx) and dist2(true_xy[i, 0], true_xy[i, 1], bx, by) <= reach:
                reached[team, numbers[i]] = True
    for team in range(2):
        if not present[team]:
            continue
        n = chasers[team]
        key = 2 if n >= 2 else 1 if n == 1 else (0 if known[team] else 3)
        floats[team, key] += dt


class Metrics:
    def __init__(
        self, teams: Sequence[int], numbers: Sequence[int], config: MetricsConfig = MetricsConfig()
    ) -> None:
        self.config = config
        self._teams = np.array(teams, dtype=np.int64)
        self._numbers = np.array(numbers, dtype=np.int64)
        self._present = np.array([t in self._teams for t in (0, 1)], dtype=np.bool_)
        self.playing_seconds = 0.0
        n = len(self._numbers)
        self._last = np.full((n, 2), -1, dtype=np.int64)
        self._ints = np.zeros((2, 2), dtype=np.int64)
        self._floats = np.zeros((2, F_BACKUP_SECONDS + 1))
        self._reached = np.zeros((2, _NUMBERS), dtype=np.bool_)
        self._grow(64)
        self._backup_of: Sequence | None = None
        self._backup_xy = np.full((n, 2), math.nan)
        self._list = Decisions(n)  # a plain list of decisions is counted through one

    def _grow(self, size: int) -> None:
        """Room for ``size`` name codes (``NAMES`` grows as playbooks bring names)."""
        pairs = np.zeros((2, size, size), dtype=np.int64)
        forms = np.zeros((2, size))
        formed = np.zeros((2, size), dtype=np.bool_)
        if hasattr(self, "_pairs"):
            k = self._pairs.shape[1]
            pairs[:, :k, :k], forms[:, :k], formed[:, :k] = self._pairs, self._forms, self._formed
        self._pairs, self._forms, self._formed = pairs, forms, formed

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
        if type(decisions) is not Decisions:
            listed = self._list
            for i, d in enumerate(decisions):
                listed[i] = d
            decisions = listed
        if backup_xy is not self._backup_of or len(NAMES.names) > self._pairs.shape[1]:
            self._refresh(backup_xy)
        kinds, codes = decisions.counted()
        _count(dt, kinds, codes, np.asarray(ball_age, dtype=np.float64),
               np.asarray(true_xy, dtype=np.float64), *self._state)  # fmt: skip

    def _refresh(self, backup_xy: Sequence[tuple[float, float] | None]) -> None:
        """The backup positions as an array (NaN: none), room for every name code, and
        ``_count``'s arguments from them."""
        if len(NAMES.names) > self._pairs.shape[1]:
            self._grow(2 * len(NAMES.names))
        self._backup_of = backup_xy
        for i, spot in enumerate(backup_xy):
            self._backup_xy[i] = (math.nan, math.nan) if spot is None else spot
        c = self.config
        self._state = (c.ball_known_s, c.backup_reach_m, self._backup_xy, self._teams,
                       self._numbers, self._present, self._last, self._ints, self._floats,
                       self._pairs, self._forms, self._formed, self._reached)  # fmt: skip

    def not_playing(self) -> None:
        """A frame outside PLAYING: role changes across it are not switches in play."""
        self._last[:, 0] = -1

    def summary(self) -> dict:
        minutes = self.playing_seconds / 60.0
        out: dict = {"chasers": {}, "one_chaser_ball_known": {}, "role_switches_per_minute": {},
                     "formation_role_switches_per_minute": {}, "role_switch_pairs": {},
                     "backup_position_seconds": {}, "backup_reached": {},
                     "formation_seconds": {}}  # fmt: skip
        names = NAMES.names
        for team, name in enumerate(TEAM_NAMES):
            floats, ints = self._floats[team].tolist(), self._ints[team].tolist()
            b = dict(zip(BUCKETS, floats, strict=False))
            total = self.playing_seconds
            out["chasers"][name] = {k: (v / total if total > 0 else 0.0) for k, v in b.items()}
            known = total - b["ball_unknown"]
            out["one_chaser_ball_known"][name] = b["1"] / known if known > 0 else 0.0
            out["role_switches_per_minute"][name] = (
                ints[I_SWITCHES] / minutes if minutes > 0 else 0.0
            )
            out["formation_role_switches_per_minute"][name] = (
                ints[I_FORMATION_SWITCHES] / minutes if minutes > 0 else 0.0
            )
            pairs: dict[str, int] = {}
            for a, z in zip(*np.nonzero(self._pairs[team]), strict=True):
                key = "<->".join(sorted((names[a], names[z])))
                pairs[key] = pairs.get(key, 0) + int(self._pairs[team, a, z])
            out["role_switch_pairs"][name] = dict(sorted(pairs.items()))
            out["backup_position_seconds"][name] = floats[F_BACKUP_SECONDS]
            out["backup_reached"][name] = np.nonzero(self._reached[team])[0].tolist()
            seconds = self._forms[team].tolist()
            forms = {names[f]: seconds[f] for f in np.nonzero(self._formed[team])[0].tolist()}
            out["formation_seconds"][name] = dict(sorted(forms.items()))
        return out
