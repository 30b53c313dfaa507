"""The network model's exact behaviour: its limits and messages, the send schedule, the
budget's pacing, and the draw order that makes a run repeatable, each worked out from the
model's documented rules (coordination/sim/network.py) rather than read off a run."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coordination.sim.network import GilbertElliott, Network, NetworkConfig, RobotWindow, Window


def net(config=None, players=(1, 2), seed=0, game_seconds=600.0) -> Network:
    return Network(config or NetworkConfig(), np.random.default_rng(seed), players, game_seconds)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: NetworkConfig(loss=1.5), r"loss must be a probability in \[0, 1\], got 1.5"),
        (lambda: GilbertElliott(p_good_to_bad=-0.125, p_bad_to_good=0.5),
         r"p_good_to_bad must be a probability in \[0, 1\], got -0.125"),
        (lambda: net().set_loss(2.0), r"loss must be a probability in \[0, 1\], got 2.0"),
        (lambda: NetworkConfig(latency_s=math.inf), "latency and jitter must be >= 0: inf, 0.0"),
        (lambda: NetworkConfig(jitter_s=math.inf), "latency and jitter must be >= 0: 0.0, inf"),
        (lambda: NetworkConfig(budget=-1), "budget must be >= 0 or None, got -1"),
        (lambda: NetworkConfig(pacing="lazy"),
         r"unknown pacing 'lazy'; known: \('even', 'greedy', 'event', 'urgent'\)"),
        (lambda: NetworkConfig(send_rate_hz=math.inf), "send_rate_hz must be positive, got inf"),
        (lambda: Window(2.0, 1.0),
         r"window must not end before it starts: Window\(start_s=2.0, end_s=1.0\)"),
        (lambda: net(players=(1, 2, 1)), r"player numbers must be unique, got \[1, 2, 1\]"),
        (lambda: net(game_seconds=0.0), "game_seconds must be positive, got 0.0"),
        (lambda: net(game_seconds=math.inf), "game_seconds must be positive, got inf"),
        (lambda: net().should_send(9, 0.0), r"unknown player 9; known: \(1, 2\)"),
        (lambda: net().set_deaf(9, True), r"unknown player 9; known: \(1, 2\)"),
    ],
)  # fmt: skip
def test_limits_say_what_is_wrong(make, message):
    with pytest.raises(ValueError, match=f"^{message}$"):
        make()


def test_the_generator_must_be_numpys():
    with pytest.raises(TypeError, match=r"^rng must be a numpy\.random\.Generator$"):
        Network(NetworkConfig(), np.random.RandomState(0), (1, 2))  # type: ignore[arg-type]


def test_edges_of_the_limits_are_allowed():
    assert net(NetworkConfig(budget=0)).budget_remaining == 0
    assert not net(NetworkConfig(budget=0)).send(1, 1.0, b"m")  # a zero budget sends nothing
    net(game_seconds=0.5)
    empty = Window(1.0, 1.0)  # an empty window is allowed and contains nothing
    assert not empty.contains(1.0)


def test_refusals_are_counted():
    network = net()
    assert network.send(1, 1.0, b"a")
    assert not network.send(1, 1.0, b"b")
    assert not network.send(1, 1.0, b"c")
    assert network.stats.refused == 2


def test_a_deaf_robot_does_not_hold_up_the_others_packets():
    # robot 1 sends to 2 (deaf) and 3 in the same step: 3 hears it in that same step
    network = net(players=(1, 2, 3))
    network.set_deaf(2, True)
    assert network.send(1, 1.0, b"m")
    assert [d.receiver for d in network.deliver(1.0)] == [3]
    network.set_deaf(2, False)  # and deafness can be switched off again
    assert network.send(1, 2.0, b"n")
    assert sorted(d.receiver for d in network.deliver(2.0)) == [2, 3]


def test_a_robot_exactly_one_interval_late_starts_its_schedule_again():
    # 4 Hz: interval 0.25 s. The first send at 1.0 is at least 0.75 s after the first due time,
    # so the schedule restarts there: next due 1.25. Sending at 1.5 is exactly one interval
    # late, which counts as falling a whole interval behind: the schedule restarts at 1.5, so
    # the next send is due at 1.75, not at once.
    network = net(NetworkConfig(send_rate_hz=4.0))
    assert network.send(1, 1.0, b"a")
    assert not network.should_send(1, 1.125)
    assert network.send(1, 1.5, b"b")
    assert not network.should_send(1, 1.625)
    assert network.should_send(1, 1.75)


def test_frame_quantised_time_still_averages_the_set_rate():
    # 6 Hz asked at 100 Hz steps: each send is due 1/6 s after the last one's due time, not
    # after the frame it went in, so 120 s give 720 sends per robot (to within the first one).
    network = net(NetworkConfig(send_rate_hz=6.0))
    sends = 0
    for k in range(12_000):
        if network.send(1, k * 0.01, b"m"):
            sends += 1
    assert 719 <= sends <= 721


def test_the_network_enforces_the_rate_and_the_budget_not_the_pacing():
    # Pacing is the robots' send policy now (coordination.send_policy, tested there): the
    # network only lets a robot send at its rate and stops the team at the budget. Budget 3,
    # two robots at 6 Hz, a 1 s game: each sends at its anchor in [0, 1/6) and again 1/6 s
    # later, so the three messages have all gone by 1/3 s and nothing goes after.
    network = net(NetworkConfig(budget=3, pacing="even"), game_seconds=1.0)
    sent = []
    for k in range(101):
        now = k * 0.01
        for p in (1, 2):
            if network.send(p, now, b"m"):
                sent.append(now)
    assert len(sent) == 3
    assert max(sent) < 2.0 / 6.0 + 0.01
    assert network.budget_remaining == 0


def test_a_mute_robot_leaves_the_budget_to_the_others():
    # Robot 2 is mute all game: robot 1 alone spends all 11 messages, one every 1/6 s.
    cfg = NetworkConfig(budget=11, pacing="even", mute=(RobotWindow(2, Window(0.0)),))
    network = net(cfg, game_seconds=10.0)
    sent = [k * 0.01 for k in range(1000) if network.send(1, k * 0.01, b"m")]
    assert network.stats.sent == len(sent) == 11
    # The k-th message goes at the first 0.01 s tick at or after anchor + k/6.
    assert sent[0] < 1.0 / 6.0 + 0.01
    for k, at in enumerate(sent):
        assert abs(at - sent[0] - k / 6.0) < 0.01 + 1e-9


def test_arrival_is_latency_plus_the_fourth_draw_of_the_link():
    # The documented draw order: one uniform first-send time per robot (in player order) at
    # construction, then four numbers per link event (state, burst, loss, jitter). A twin
    # generator gives the jitter draw, so the arrival time follows from the rule
    # latency + jitter * (2 u - 1).
    latency, jitter = 0.25, 0.125
    network = net(NetworkConfig(send_rate_hz=1.0, latency_s=latency, jitter_s=jitter), seed=21)
    twin = np.random.default_rng(21)
    twin.uniform(0.0, 1.0)
    twin.uniform(0.0, 1.0)
    u = twin.random((1, 4))[0][3]
    arrival = 2.0 + latency + jitter * (2.0 * u - 1.0)
    assert network.send(1, 2.0, b"m")
    assert network.deliver(arrival - 1e-9) == []
    assert [d.sender for d in network.deliver(arrival + 1e-9)] == [1]


def test_the_default_game_is_one_ten_minute_half():
    # SPL rules: a half lasts 10 minutes; budget time counts to its end and never below zero.
    default = Network(NetworkConfig(), np.random.default_rng(0), (1, 2))
    assert default.seconds_left(0.0) == 600.0
    assert default.seconds_left(599.5) == 0.5
    assert default.seconds_left(650.0) == 0.0
    assert net(game_seconds=90.0).seconds_left(30.0) == 60.0
