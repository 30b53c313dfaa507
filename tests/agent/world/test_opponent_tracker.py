import math

from agent.localization.observations import PoseEstimate, View
from agent.world.opponents import OpponentTracker
from agent.world.percepts import RobotObservation

POSE = PoseEstimate((0.0, 0.0, 0.0))
VIEW = View(yaw=0.0, half_fov=0.6, max_range=4.0)


def robot_at(x, y):
    return RobotObservation(math.hypot(x, y), math.atan2(y, x), 0.05, 0.02)


def test_two_opponents_become_two_confirmed_tracks():
    t = OpponentTracker()
    for _ in range(5):
        t.predict(0.033)
        t.update(POSE, (robot_at(2.0, 0.5), robot_at(2.0, -0.5)), VIEW)
    tracks = sorted(t.tracks(), key=lambda k: k.position[1])
    assert len(tracks) == 2
    assert abs(tracks[0].position[1] + 0.5) < 0.05 and abs(tracks[1].position[1] - 0.5) < 0.05


def test_an_opponent_in_view_but_not_seen_is_dropped_and_one_out_of_view_kept():
    t = OpponentTracker()
    for _ in range(5):
        t.predict(0.033)
        t.update(POSE, (robot_at(2.0, 0.0), robot_at(0.0, 2.0)), View(0.8, 1.2, 4.0))
    assert len(t.tracks()) == 2
    # Now looking straight ahead (half angle 0.6): (2, 0) is in view and missing, (0, 2) is
    # out of view. A few misses drop the first; the second waits.
    for _ in range(8):
        t.predict(0.033)
        t.update(POSE, (), VIEW)
    left = t.tracks(confirmed_only=False)
    assert len(left) == 1 and abs(left[0].position[1] - 2.0) < 0.1


def test_teammates_are_not_opponents():
    t = OpponentTracker()
    mate = RobotObservation(2.0, 0.0, 0.05, 0.02, opponent=False)
    for _ in range(5):
        t.update(POSE, (mate,), VIEW)
    assert t.tracks(confirmed_only=False) == ()
