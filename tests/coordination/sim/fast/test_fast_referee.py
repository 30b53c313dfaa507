"""The compiled referee check (``coordination.sim.fast.referee.quiet``) against the
reference: on every recorded ``Referee.update`` of shipped matches (kick-offs, goals, balls
out, penalties, illegal defenders), a frame it calls quiet is one where the reference
referee acted not at all and changed nothing; and it calls most frames quiet."""

from __future__ import annotations

import numpy as np

from coordination.sim.fast.referee import STATE_CODES, pack_referee, quiet


def test_a_quiet_frame_is_one_where_the_reference_referee_does_nothing(recorded):
    calls = recorded["referee"]
    assert len(calls) > 1000
    quiet_frames = acting = 0
    kinds = set()
    for now, ws, on_field, ref, inputs, penalized, before, acts, after in calls:
        teams = np.array([r.team for r in ref.robots], dtype=np.int64)
        q = quiet(now, *inputs, pack_referee(ref), ws.ball[0], ws.ball[1], ws.poses,
                  np.array(on_field, dtype=np.bool_), penalized, teams)  # fmt: skip
        changed = bool(acts) or before != after
        if q:
            assert not changed, (now, acts)
            quiet_frames += 1
        acting += changed
        kinds.add(before[0])
    assert quiet_frames > 0.9 * len(calls)
    assert acting > 10  # the recorded matches have frames where the referee acts
    assert kinds >= set(STATE_CODES) - {"FINISHED"}


def test_every_state_code_names_a_referee_state():
    from coordination.sim import referee

    assert STATE_CODES == {referee.INITIAL: 0, referee.READY: 1, referee.SET: 2,
                           referee.PLAYING: 3, referee.FINISHED: 4}  # fmt: skip
