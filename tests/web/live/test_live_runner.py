"""The live runner without a browser: pacing, stepping, knobs, and what it hands the view."""

import math
import threading

import pytest

from coordination.sim.scenario import loads
from web.live.runner import Frame, LiveRunner, blend
from web.live.view import BUILTIN_5V5, CHASER_RING, message_segments, robot_looks
from web.markers import OPPONENTS, TEAM


@pytest.fixture(scope="module")
def scenario():
    return loads(BUILTIN_5V5, "<5v5>")


@pytest.fixture
def runner(scenario):
    frames: list[Frame] = []
    lock = threading.Lock()

    def on_frame(f: Frame) -> None:
        with lock:
            frames.append(f)

    r = LiveRunner(scenario, on_frame)
    r.frames = frames  # type: ignore[attr-defined]
    yield r
    r.stop()


def test_step_advances_one_decision_frame(runner):
    start = runner.frame().snapshot.frame
    runner.step()
    runner.step()
    assert runner.frame().snapshot.frame == start + 2
    assert not runner.playing


class FakeClock:
    """Seconds that pass only when the test says so."""

    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_play_keeps_clock_pace_and_draws_every_tick(scenario):
    clock = FakeClock()
    drawn: list[Frame] = []
    r = LiveRunner(scenario, drawn.append, clock=clock, threaded=False)
    hz = scenario.match.decision_hz
    r.set_speed(2.0)
    r.play()
    start = r.frame().snapshot.frame
    before = len(drawn)
    for _ in range(40):  # one second of clock in 40 display ticks
        clock.now += 1.0 / 40.0
        r.tick()
    r.pause()
    # two seconds of match in one second of clock at 2x: 2 * hz decision frames, give or take
    # the one whose time has not quite come through float rounding
    assert 2 * hz - 1 <= r.frame().snapshot.frame - start <= 2 * hz
    # every tick drew one frame, and pausing drew one more
    assert len(drawn) - before == 41


def test_a_slow_tick_is_capped(scenario):
    # a 10 s stall of the clock does not make the runner step 10 s of match at once
    from web.live.runner import MAX_STEPS_PER_TICK

    clock = FakeClock()
    r = LiveRunner(scenario, lambda f: None, clock=clock, threaded=False)
    r.play()
    clock.now += 10.0
    r.tick()
    assert r.frame().snapshot.frame == MAX_STEPS_PER_TICK


def test_knobs_reach_the_network(runner):
    runner.set_loss(0.5)
    runner.set_breakdown(True)
    runner.set_deaf(3, True)
    runner.set_mute(2, True)
    assert runner.loss == 0.5 and runner.breakdown and runner.deaf == {3} and runner.mute == {2}
    for _ in range(400):  # past READY and SET (the network counts only then)
        runner.step()
    assert runner.report()["messages"]["home"]["delivered"] == 0  # breakdown: nothing arrives
    runner.set_breakdown(False)
    runner.reset()
    assert runner.deaf == set() and runner.frame().snapshot.frame == 0


def test_blend_goes_part_way_and_the_short_way_round(runner):
    runner.step()
    a = runner.frame().snapshot
    runner.step()
    b = runner.frame().snapshot
    poses, ball = blend(a, b, 0.5)
    for p, ra, rb in zip(poses, a.robots, b.robots, strict=True):
        assert p[0] == pytest.approx((ra.pose[0] + rb.pose[0]) / 2)
    assert blend(a, b, 1.0)[0] == tuple(r.pose for r in b.robots)
    # Across the +-pi seam the blend stays near pi instead of swinging through 0.
    from web.live.runner import _lerp_angle

    assert abs(abs(_lerp_angle(3.1, -3.1, 0.5)) - math.pi) < 0.05


def test_looks_colour_teams_plainly_and_ring_the_chaser(runner):
    for _ in range(420):
        runner.step()
    f = runner.frame()
    looks = robot_looks(f.snapshot, f.poses)
    for look, r in zip(looks, f.snapshot.robots, strict=True):
        assert look.colour == (TEAM if r.team == 0 else OPPONENTS)
        assert r.role in look.caption
        assert (look.ring == CHASER_RING) == r.chasing
    pts, cols = message_segments(f.snapshot, f.poses, [(0, 2, 3)])
    assert pts.shape == (1, 2, 3) and cols.shape == (1, 2, 3)
