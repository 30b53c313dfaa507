"""The particle filter: the ambiguous post, negative information, the kidnapped robot."""

import math

import numpy as np
import pytest

from agent.localization.mcl import MCLConfig, MonteCarloLocalizer
from agent.localization.models import wrap
from agent.localization.observations import LandmarkFrame, LandmarkObservation, Odometry, View
from agent.world.synthetic import SyntheticVision
from playbook.field import NAO2008

# The opponent goal's posts are at (3, +-0.75).
PLUS, MINUS = (3.0, 0.75), (3.0, -0.75)


def two_clusters(seed=0, n=200):
    """Half the particles near (1, 0.75, 0), half near the mirror (1, -0.75, 0): from either
    pose a post is seen 2 m dead ahead."""
    f = MonteCarloLocalizer(NAO2008, np.random.default_rng(seed), MCLConfig(particles=n))
    rng = np.random.default_rng(seed + 1)
    f.particles = np.zeros((n, 3))
    f.particles[:, 0] = 1.0 + 0.02 * rng.standard_normal(n)
    f.particles[:, 1] = np.where(np.arange(n) < n // 2, 0.75, -0.75) + 0.02 * rng.standard_normal(n)
    f.particles[:, 2] = 0.01 * rng.standard_normal(n)
    f.weights = np.full(n, 1.0 / n)
    return f


def share_plus(f):
    return float(f.weights[f.particles[:, 1] > 0].sum())


def post(candidates):
    return LandmarkObservation("post", 2.0, 0.0, tuple(candidates), 0.1, 0.03, goal=1)


def test_an_unidentified_post_keeps_both_hypotheses():
    f = two_clusters()
    for _ in range(10):
        f.predict(Odometry())
        f.update(LandmarkFrame((post([PLUS, MINUS]),)))
    # Both clusters explain the sighting: both survive, each with a fair share.
    assert 0.25 < share_plus(f) < 0.75
    assert f.estimate().lost  # two modes: the heaviest cluster holds about half the weight


def test_an_identified_post_picks_one():
    # The mirror cluster sees (3, 0.75) 2.5 m away at 0.64 rad: nothing left but the floor,
    # 0.02 against about 1.
    f = two_clusters()
    f.update(LandmarkFrame((post([PLUS]),)))
    assert share_plus(f) == pytest.approx(1.0 / 1.02, abs=0.01)
    f.update(LandmarkFrame((post([PLUS]),)))
    assert share_plus(f) > 0.99


def test_negative_information_weighs_down_who_should_have_seen_a_post():
    # Same two clusters, but the camera looks to the right (-y) by 0.35 rad, with the view's
    # half angle 0.3: from (1, -0.75) the post (3, -0.75) is at 0 - 0.35 ... in view; from
    # (1, 0.75) the post (3, -0.75) is at -0.64 rad, 0.29 off centre, outside 0.9 * 0.3, and
    # (3, 0.75) is 0.35 off centre: also out. No post is reported.
    f = two_clusters()
    f.config = MCLConfig(negative_miss=0.3)
    view = View(yaw=0.0, half_fov=0.3, max_range=4.0)
    f.update(LandmarkFrame((), (), view))
    # Facing +x from either cluster a post stands dead ahead 2 m away: both lose equally.
    assert share_plus(f) == pytest.approx(0.5, abs=0.05)
    f = two_clusters()
    view = View(yaw=-0.5, half_fov=0.3, max_range=4.0)
    # Looking 0.5 rad right: from (1, 0.75) the post (3, -0.75) is at atan2(-1.5, 2) = -0.64,
    # 0.14 off centre: in view. From (1, -0.75) both posts are 0.5 and 1.14 off: out of view.
    f.update(LandmarkFrame((), (), view))
    assert share_plus(f) == pytest.approx(0.3 / 1.3, abs=0.03)


def run_still(f, vision, truth, frames, t0=0):
    """The robot stands at ``truth`` and scans with its head; errors per frame."""
    errors = []
    for k in range(t0, t0 + frames):
        yaw = 1.2 * math.sin(2.0 * math.pi * k / 120.0)
        f.predict(Odometry())
        f.update(vision.landmarks(truth, yaw))
        e = f.estimate()
        errors.append(
            (
                math.hypot(e.pose[0] - truth[0], e.pose[1] - truth[1]),
                abs(wrap(e.pose[2] - truth[2])),
                e.lost,
            )
        )
    return errors


@pytest.mark.parametrize("seed", [7, 8, 9])
def test_the_kidnapped_robot_recovers_within_ten_seconds(seed):
    here, there = (-1.5, 1.0, 0.3), (1.5, -1.0, 2.5)
    f = MonteCarloLocalizer(NAO2008, np.random.default_rng(seed), start=here)
    vision = SyntheticVision(NAO2008, np.random.default_rng(seed + 50))
    before = run_still(f, vision, here, 90)
    assert max(xy for xy, _, _ in before[-30:]) < 0.3
    after = run_still(f, vision, there, 300, t0=90)  # carried away; 10 s at 30 Hz
    assert after[0][0] > 3.0
    assert any(lost for _, _, lost in after[:60])  # it notices within 2 s
    tail = after[-60:]
    assert max(xy for xy, _, _ in tail) < 0.3 and max(r for _, r, _ in tail) < 0.3
    assert not tail[-1][2]


def test_a_filter_started_at_the_wrong_pose_finds_itself():
    truth = (-1.5, 1.0, 0.3)
    f = MonteCarloLocalizer(NAO2008, np.random.default_rng(3), start=(1.5, -1.0, 2.5))
    vision = SyntheticVision(NAO2008, np.random.default_rng(4))
    errors = run_still(f, vision, truth, 300)
    assert any(lost for _, _, lost in errors[:60])
    assert max(xy for xy, _, _ in errors[-60:]) < 0.3


def test_a_seed_fixes_the_particles():
    def run(seed):
        f = MonteCarloLocalizer(NAO2008, np.random.default_rng(seed), start=(0.0, 0.0, 0.0))
        vision = SyntheticVision(NAO2008, np.random.default_rng(seed + 100))
        run_still(f, vision, (0.5, 0.5, 0.0), 30)
        return f.particles.copy()

    assert np.array_equal(run(4), run(4))
    assert not np.array_equal(run(4), run(5))


def test_the_estimate_is_the_heaviest_clusters_mean_and_covariance():
    f = MonteCarloLocalizer(NAO2008, np.random.default_rng(0), MCLConfig(particles=5))
    # Four particles around the origin and one far away, all of equal weight.
    f.particles = np.array(
        [[0.1, 0.0, 0.0], [-0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, -0.1, 0.0], [2.5, 1.5, 3.0]]
    )
    f.weights = np.full(5, 0.2)
    e = f._make_estimate()
    assert e.pose == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)
    # Each axis: two of four particles 0.1 off: variance 0.005.
    assert np.array(e.covariance) == pytest.approx(np.diag([0.005, 0.005, 0.0]), abs=1e-12)
    assert not e.lost  # the cluster holds 0.8 of the weight


def test_sensor_reset_proposals_explain_the_sighting():
    f = MonteCarloLocalizer(NAO2008, np.random.default_rng(1), start=(0.0, 0.0, 0.0))
    obs = LandmarkObservation("post", 2.0, 0.3, (PLUS,), 1e-9, 1e-9, goal=1)
    p = f._proposals(LandmarkFrame((obs,)), 50)
    dx, dy = PLUS[0] - p[:, 0], PLUS[1] - p[:, 1]
    assert np.hypot(dx, dy) == pytest.approx(np.full(50, 2.0))
    assert wrap(np.arctan2(dy, dx) - p[:, 2]) == pytest.approx(np.full(50, 0.3))
