"""The network model: rate, budget, loss, bursts, latency, breakdowns, deaf and mute robots."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coordination.sim.network import (
    GilbertElliott,
    Network,
    NetworkConfig,
    RobotWindow,
    Window,
)

DT = 0.01  # a 100 Hz simulation step


def net(config=None, players=(1, 2, 3, 4), seed=0, game_seconds=600.0) -> Network:
    return Network(config or NetworkConfig(), np.random.default_rng(seed), players, game_seconds)


def run(network: Network, seconds: float, start: float = 0.0):
    """Every robot sends whenever allowed; returns all deliveries with their step time."""
    out = []
    steps = round(seconds / DT)
    for k in range(steps + 1):
        now = start + k * DT
        for p in network.player_numbers:
            if network.should_send(p, now):
                network.send(p, now, bytes([p]) + k.to_bytes(4, "little"))
        out.extend((now, d) for d in network.deliver(now))
    return out


def test_default_rate_is_about_six_hertz():
    network = net(players=(1, 2))
    run(network, 10.0)
    assert 59 <= network.stats.sent / 2 <= 61


def test_perfect_network_delivers_everything_at_once():
    network = net()
    got = run(network, 2.0)
    stats = network.stats
    assert stats.delivered == 3 * stats.sent and stats.dropped == 0
    assert all(d.sent_time == now for now, d in got)
    assert all(d.receiver != d.sender for _, d in got)


def test_should_send_is_a_pure_query():
    network = net()
    assert network.should_send(1, 1.0) == network.should_send(1, 1.0)
    assert network.stats.sent == 0


def test_send_outside_the_rate_is_refused():
    network = net(players=(1, 2))
    assert network.send(1, 1.0, b"a")
    assert not network.send(1, 1.0 + DT, b"b")
    assert network.stats.refused == 1 and network.stats.sent == 1


def test_bernoulli_loss_rate():
    network = net(NetworkConfig(loss=0.3), seed=1)
    run(network, 30.0)
    stats = network.stats
    assert stats.lost / (stats.lost + stats.delivered) == pytest.approx(0.3, abs=0.03)


def test_total_loss():
    network = net(NetworkConfig(loss=1.0))
    assert run(network, 1.0) == []
    assert network.stats.lost == 3 * network.stats.sent


def loss_runs(config: NetworkConfig, seconds: float, seed: int) -> tuple[float, float]:
    """Loss rate and mean length of loss bursts on the link 1 -> 2."""
    network = net(config, players=(1, 2), seed=seed)
    got = {d.payload for _, d in run(network, seconds) if d.sender == 1}
    # What robot 1 sent, in order: the same seed draws the same send schedule, so a loss-free
    # twin delivers exactly those payloads.
    twin = net(NetworkConfig(), players=(1, 2), seed=seed)
    sent = [d.payload for _, d in run(twin, seconds) if d.sender == 1]
    lost = [p not in got for p in sent]
    runs, length = [], 0
    for is_lost in lost:
        if is_lost:
            length += 1
        elif length:
            runs.append(length)
            length = 0
    return sum(lost) / len(lost), sum(runs) / len(runs)


def test_gilbert_elliott_bursts():
    # GOOD -> BAD 0.1, BAD -> GOOD 0.5, lose everything in BAD: stationary loss 0.1 / 0.6, mean
    # burst 1 / 0.5 = 2 packets. Bernoulli loss at the same rate has bursts of 1 / (1 - p) = 1.2.
    burst = GilbertElliott(p_good_to_bad=0.1, p_bad_to_good=0.5, loss_in_good=0.0, loss_in_bad=1.0)
    rate, mean_burst = loss_runs(NetworkConfig(burst=burst), 300.0, seed=3)
    assert rate == pytest.approx(1 / 6, abs=0.03)
    assert mean_burst == pytest.approx(2.0, abs=0.3)
    rate_b, mean_b = loss_runs(NetworkConfig(loss=1 / 6), 300.0, seed=3)
    assert rate_b == pytest.approx(1 / 6, abs=0.03)
    assert mean_b == pytest.approx(1.2, abs=0.15)


def test_latency_and_jitter_bounds():
    network = net(NetworkConfig(latency_s=0.05, jitter_s=0.02), players=(1, 2), seed=4)
    got = run(network, 5.0)
    delays = [now - d.sent_time for now, d in got]
    assert delays and min(delays) >= 0.03 - 1e-9 and max(delays) <= 0.07 + DT + 1e-9
    assert len({round(x, 2) for x in delays}) > 1  # jitter varies


def test_latency_is_never_negative():
    network = net(NetworkConfig(latency_s=0.0, jitter_s=0.1), players=(1, 2), seed=5)
    network.send(1, 1.0, b"x")
    assert network.deliver(0.999) == []
    assert len(network.deliver(1.0) + network.deliver(1.2)) == 1


def test_delivery_order_is_arrival_then_send_order():
    network = net(players=(1, 2, 3))
    network.send(1, 0.5, b"first")
    network.send(2, 0.5, b"second")
    got = network.deliver(0.5)
    assert [(d.sender, d.receiver) for d in got] == [(1, 2), (1, 3), (2, 1), (2, 3)]


def test_greedy_budget_stops_sending():
    network = net(NetworkConfig(budget=50, pacing="greedy"))
    run(network, 10.0)
    assert network.stats.sent == 50 and network.budget_remaining == 0
    assert not any(network.should_send(p, 11.0) for p in network.player_numbers)


def test_the_network_enforces_the_budget_and_leaves_pacing_to_the_robots():
    # Robots asking at every frame get the full rate until the budget is spent: spreading it
    # over the game is the robots' send policy (coordination.send_policy), as on the field.
    network = net(
        NetworkConfig(budget=120, pacing="even"), players=(1, 2, 3, 4, 5), game_seconds=60
    )
    run(network, 10.0)
    assert network.stats.sent == 120 and network.budget_remaining == 0
    assert network.seconds_left(20.0) == 40.0 and network.seconds_left(90.0) == 0.0


@pytest.mark.parametrize(
    ("budget", "pacing", "policy"),
    [
        (None, None, "even"),
        (1200, None, "urgent"),
        (1200, "even", "even"),
        (None, "greedy", "greedy"),
    ],
)
def test_the_config_names_the_send_policy(budget, pacing, policy):
    assert NetworkConfig(budget=budget, pacing=pacing).policy == policy


def test_breakdown_window():
    config = NetworkConfig(breakdowns=(Window(1.0, 2.0),))
    network = net(config)
    got = run(network, 3.0)
    sent_times = [d.sent_time for _, d in got]
    assert not any(1.0 <= t < 2.0 for t in sent_times)
    assert any(t < 1.0 for t in sent_times) and any(t >= 2.0 for t in sent_times)
    assert network.stats.broken_down > 0


def test_deaf_robot_hears_nothing_but_is_heard():
    network = net(NetworkConfig(deaf=(RobotWindow(2, Window(0.0, 5.0)),)))
    got = run(network, 2.0)
    assert not any(d.receiver == 2 for _, d in got)
    assert any(d.sender == 2 for _, d in got)


def test_mute_robot_sends_nothing_but_hears():
    network = net(NetworkConfig(mute=(RobotWindow(3),)))
    got = run(network, 2.0)
    assert not any(d.sender == 3 for _, d in got)
    assert any(d.receiver == 3 for _, d in got)
    assert not network.should_send(3, 0.5)


def test_runtime_switches():
    network = net(players=(1, 2))
    network.set_mute(1, True)
    assert not network.should_send(1, 5.0)
    network.set_mute(1, False)
    network.set_breakdown(True)
    assert network.send(1, 5.0, b"x") and network.deliver(6.0) == []
    network.set_breakdown(False)
    network.set_deaf(2, True)
    network.send(1, 7.0, b"y")
    assert network.deliver(8.0) == []
    network.set_deaf(2, False)
    network.set_loss(1.0)
    network.send(1, 9.0, b"z")
    assert network.deliver(10.0) == []
    stats = network.stats
    assert (stats.broken_down, stats.deaf, stats.lost) == (1, 1, 1)
    with pytest.raises(ValueError):
        network.set_loss(1.5)
    with pytest.raises(ValueError):
        network.set_deaf(9, True)


FAULTY = NetworkConfig(
    loss=0.2,
    burst=GilbertElliott(0.05, 0.3, 0.01, 0.8),
    latency_s=0.03,
    jitter_s=0.02,
    budget=200,
    breakdowns=(Window(2.0, 2.5),),
)


def test_same_seed_same_deliveries():
    a = run(net(FAULTY, seed=42), 8.0)
    b = run(net(FAULTY, seed=42), 8.0)
    assert a == b and len(a) > 0


def test_different_seed_different_deliveries():
    assert run(net(FAULTY, seed=1), 8.0) != run(net(FAULTY, seed=2), 8.0)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"send_rate_hz": 0.0},
        {"loss": 1.5},
        {"latency_s": -0.1},
        {"jitter_s": math.nan},
        {"budget": -1},
        {"pacing": "lazy"},
    ],
)
def test_bad_config_raises(kwargs):
    with pytest.raises(ValueError):
        NetworkConfig(**kwargs)


def test_bad_construction():
    with pytest.raises(ValueError):
        GilbertElliott(1.2, 0.5)
    with pytest.raises(ValueError):
        Window(2.0, 1.0)
    with pytest.raises(TypeError):
        Network(NetworkConfig(), np.random.RandomState(0), (1, 2))  # never legacy global-style
    with pytest.raises(ValueError):
        Network(NetworkConfig(), np.random.default_rng(0), (1, 1))
