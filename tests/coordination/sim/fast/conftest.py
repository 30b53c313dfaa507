"""Recorded inputs for the phase tests: shipped scenarios played on the reference path with
every reference phase's inputs and outputs written down as it runs, so that each compiled
phase can be held to the very calls it replaces (and a mismatch is found in its phase)."""

from __future__ import annotations

import copy
from collections import defaultdict
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[4]
SCENARIOS = ("five-a-side", "goal-box-defence", "kickoff-play")
SECONDS = 40.0


def _record(monkeypatch, log):
    from coordination.sim.match import Match
    from coordination.sim.perception import BallTracker, Perception
    from coordination.sim.referee import Referee
    from coordination.sim.world import World

    observe, update, drive, walk, judge = (
        Perception.observe, BallTracker.update, World.drive, Match._walk, Referee.update
    )  # fmt: skip

    def rec_observe(self, poses, can_see, on_field, ball, dt):
        before = (self.pose_error.copy(), copy.deepcopy(self._rng.bit_generator.state))
        obs = observe(self, poses, can_see, on_field, ball, dt)
        log["observe"].append((list(poses), list(can_see), list(on_field), ball, dt, *before,
                               obs, self.pose_error.copy()))  # fmt: skip
        return obs

    def rec_update(self, now, dt, obs):
        state = (list(self.ball), list(self.velocity), list(self.last_seen),
                 list(self.frames_seen))  # fmt: skip
        update(self, now, dt, obs)
        after = (list(self.ball), list(self.velocity), list(self.last_seen),
                 list(self.frames_seen))  # fmt: skip
        log["update"].append((now, dt, obs, self.config, self._bounds, state, after))

    def rec_drive(self, wanted, dt, headings):
        bv = self.ball_body.velocity
        before = (list(self.command), list(wanted), dt, list(headings), list(self.fallen_until),
                  list(self.busy_until), list(self.on_field), self.time, (bv.x, bv.y),
                  list(self._drive_rows))  # fmt: skip
        drive(self, wanted, dt, headings)
        log["drive"].append((*before, list(self.command), self._drive.copy()))

    def rec_walk(team, pose_est, out):
        cmd = walk(team, pose_est, out)
        log["walk"].append((team, pose_est, out, cmd))
        return cmd

    def rec_judge(self, now, dt, world, on_field, last_touch_team):
        from coordination.sim.fast.referee import quiet_inputs

        before = (quiet_inputs(self), self.penalized_until.copy(), _fingerprint(self))
        acts = judge(self, now, dt, world, on_field, last_touch_team)
        log["referee"].append((now, world, list(on_field), self, *before, list(acts),
                               _fingerprint(self)))  # fmt: skip
        return acts

    monkeypatch.setattr(Perception, "observe", rec_observe)
    monkeypatch.setattr(BallTracker, "update", rec_update)
    monkeypatch.setattr(World, "drive", rec_drive)
    monkeypatch.setattr(Match, "_walk", staticmethod(rec_walk))
    monkeypatch.setattr(Referee, "update", rec_judge)


def _fingerprint(ref):
    """Everything ``Referee.update`` may change."""
    return (ref.state, ref.state_since, tuple(ref.score), ref.penalized_until.tolist(),
            tuple(ref.illegal_defender_seconds), tuple(ref._illegal_for), len(ref.events),
            len(ref._pending), ref.kickoff_team, ref.kickoff_time,
            str(ref._rng.bit_generator.state))  # fmt: skip


@pytest.fixture(scope="module")
def recorded():
    """{phase: [(inputs..., outputs...), ...]} over the recorded scenarios."""
    from coordination.sim.match import Match
    from coordination.sim.reference import reference_path
    from coordination.sim.scenario import load

    log: dict[str, list] = defaultdict(list)
    with pytest.MonkeyPatch.context() as mp, reference_path():
        _record(mp, log)
        for name in SCENARIOS:
            sc = load(ROOT / "scenarios" / f"{name}.yaml").with_minutes(SECONDS / 60.0)
            match = Match(sc)
            match.reset()
            match.run()
    return log
