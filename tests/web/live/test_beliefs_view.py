"""Each agent's belief on the live field: the geometry (the covariance ellipse by hand, one
heading tick per particle, team colours) and the live view drawing it, toggled off and on."""

import math
from dataclasses import replace

import numpy as np
import pytest

from coordination.sim.beliefs import RobotBelief
from web.live.beliefs import BELIEF_COLOURS, ELLIPSE_POINTS, belief_segments, ellipse


def _belief(x, y, n=3):
    particles = np.array([[x + 0.1 * k, y, k * math.pi / 2] for k in range(n)])
    return RobotBelief((x, y, 0.0), ((0.09, 0.0), (0.0, 0.01)), particles, False)


def test_ellipse_axes_are_two_sigmas_along_the_covariances_eigenvectors():
    # cov of x and y 0.03, variances 0.05: eigenvalues 0.08 along (1, 1), 0.02 along (1, -1).
    pts = ellipse((1.0, -1.0), ((0.05, 0.03), (0.03, 0.05)), 2.0, 8)
    d = pts - (1.0, -1.0)
    r = np.hypot(d[:, 0], d[:, 1])
    assert r.max() == pytest.approx(2.0 * math.sqrt(0.08))
    assert r.min() == pytest.approx(2.0 * math.sqrt(0.02))
    major = d[np.argmax(r)]
    assert abs(major[0]) == pytest.approx(abs(major[1]))  # on the diagonal


def test_segments_hold_each_robots_ellipse_and_particle_ticks_in_its_team_colour():
    segs, cols, pts, pcols = belief_segments({0: _belief(-1.0, 0.0), 5: _belief(2.0, 1.0, 2)},
                                             {0: 0, 5: 1})  # fmt: skip
    assert segs.shape == (2 * ELLIPSE_POINTS + 3 + 2, 2, 3)
    assert len(pts) == 5 and tuple(pcols[0]) == BELIEF_COLOURS[0]
    assert tuple(pcols[-1]) == BELIEF_COLOURS[1]
    assert tuple(cols[-1, 0]) == BELIEF_COLOURS[1]
    # The ellipse of robot 0 closes: each segment ends where the next begins.
    ring = segs[:ELLIPSE_POINTS]
    assert np.allclose(ring[:-1, 1], ring[1:, 0]) and np.allclose(ring[-1, 1], ring[0, 0])
    # The second particle of robot 0 faces +y: its tick points up the field's y.
    tick = segs[ELLIPSE_POINTS + 1]
    assert tick[1, 0] - tick[0, 0] == pytest.approx(0.0, abs=1e-6) and tick[1, 1] > tick[0, 1]


def test_the_live_view_draws_the_beliefs_and_hides_them_on_the_toggle(live_app):
    live = live_app.live
    live.show()
    frame = replace(live.runner.frame(), beliefs={0: _belief(-1.0, 0.0), 1: _belief(1.0, 1.0)})
    live._on_frame(frame)
    assert live.beliefs.drawn == 2
    assert live.beliefs._lines.visible and len(live.beliefs._points.points) == 6
    live.show_beliefs.value = False
    live._toggle_beliefs()
    live._on_frame(frame)
    assert live.beliefs.drawn == 0 and not live.beliefs._lines.visible
    live.show_beliefs.value = True
    live._toggle_beliefs()
    live._on_frame(frame)
    assert live.beliefs.drawn == 2
    live._on_frame(replace(frame, beliefs={}))  # a match without beliefs draws none
    assert live.beliefs.drawn == 0 and not live.beliefs._points.visible


SHORT = """\
format: 1
name: vision-live
seed: 2
match: {minutes: 0.2, initial_seconds: 1.0}
teams:
  home: {playbook: nbites2008, players: [1, 2]}
  away: {policy: simple, players: 2}
"""


def test_the_live_runner_hands_the_agents_beliefs_to_the_view():
    from coordination.sim import scenario as scenarios
    from web.live.runner import LiveRunner

    frames = []
    runner = LiveRunner(scenarios.loads(SHORT, "<vision-live>"), frames.append, threaded=False)
    try:
        runner.agents = True
        runner.set_perception("vision")
        for _ in range(6):
            runner.step()
        beliefs = frames[-1].beliefs
        assert sorted(beliefs) == [0, 1]  # both home agents, by robot index
        assert all(b.particles.shape == (50, 3) for b in beliefs.values())
    finally:
        runner.stop()
