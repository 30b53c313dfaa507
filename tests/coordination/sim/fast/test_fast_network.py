"""The compiled network (``coordination.sim.fast.network.FastNetwork``) against the reference
``Network``, call for call: two networks from the same seed, the same traffic (robots asking
and sending at random, also when refused), the same knobs turned mid-run; at every step the
same answers to ``should_send``, the same deliveries in the same order, the same counters."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coordination.sim.fast.network import FastNetwork
from coordination.sim.network import GilbertElliott, Network, NetworkConfig, RobotWindow, Window

CONFIGS = {
    "plain": NetworkConfig(),
    "loss, latency, jitter": NetworkConfig(loss=0.3, latency_s=0.05, jitter_s=0.04),
    "burst": NetworkConfig(burst=GilbertElliott(0.15, 0.1, 0.05, 0.9), jitter_s=0.02),
    "breakdown": NetworkConfig(loss=0.1, breakdowns=(Window(1.0, 2.5), Window(4.0))),
    "deaf and mute": NetworkConfig(
        latency_s=0.1, jitter_s=0.1,
        deaf=(RobotWindow(3, Window(0.5, 2.0)), RobotWindow(9, Window(0.0))),
        mute=(RobotWindow(2, Window(1.0, 3.0)), RobotWindow(5, Window(2.0))),
    ),
    "budget": NetworkConfig(budget=40, send_rate_hz=10.0, latency_s=0.02),
    "zero jitter ties": NetworkConfig(send_rate_hz=30.0, latency_s=1.0 / 30.0),
}  # fmt: skip
PLAYERS = (1, 2, 3, 5, 7)


def _knobs(step, ref, fast):
    """The live view's knobs, turned the same way on both at a few steps."""
    for net in (ref, fast):
        if step == 40:
            net.set_loss(0.5)
        elif step == 60:
            net.set_deaf(5, True)
            net.set_mute(7, True)
        elif step == 90:
            net.set_breakdown(True)
        elif step == 110:
            net.set_breakdown(False)
            net.set_deaf(5, False)
            net.set_mute(7, False)
            net.set_loss(0.0)


@pytest.mark.parametrize("name", list(CONFIGS))
def test_the_fast_network_is_the_reference_call_for_call(name):
    config = CONFIGS[name]
    for seed in range(4):
        ref = Network(config, np.random.default_rng(seed), PLAYERS, 6.0)
        fast = FastNetwork.of(Network(config, np.random.default_rng(seed), PLAYERS, 6.0))
        traffic = np.random.default_rng(100 + seed)
        delivered = 0
        for step in range(180):
            now = step / 30.0
            _knobs(step, ref, fast)
            for p in PLAYERS:
                asked = ref.should_send(p, now)
                assert fast.should_send(p, now) == asked, (step, p)
                if traffic.random() < (0.8 if asked else 0.1):
                    payload = bytes([p, step % 256])
                    assert fast.send(p, now, payload) == ref.send(p, now, payload)
            got = fast.deliver(now)
            assert got == ref.deliver(now), step
            delivered += len(got)
            assert fast.stats == ref.stats
            assert fast.budget_remaining == ref.budget_remaining
        assert delivered > 0 or name == "breakdown"
        assert len(fast._payloads) <= fast.stats.in_flight  # payloads kept only in flight


@pytest.mark.parametrize("name", list(CONFIGS))
def test_delivery_into_the_inbox_is_the_reference_delivery(name):
    """``deliver_into`` (the fast frame's delivery) hands every robot row what the reference
    ``deliver`` delivers, in its order, and lists (team, sender, receiver) alike."""
    config = CONFIGS[name]
    rows = {p: 10 + k for k, p in enumerate(PLAYERS)}  # robot indices by player
    for seed in range(3):
        ref = Network(config, np.random.default_rng(seed), PLAYERS, 6.0)
        fast = FastNetwork.of(Network(config, np.random.default_rng(seed), PLAYERS, 6.0))
        by_slot = {fast.slot[p]: r for p, r in rows.items()}
        traffic = np.random.default_rng(200 + seed)
        for step in range(180):
            now = step / 30.0
            _knobs(step, ref, fast)
            for p in PLAYERS:
                if traffic.random() < 0.6:
                    payload = bytes([p, step % 256])
                    assert fast.send(p, now, payload) == ref.send(p, now, payload)
            want: dict[int, list[bytes]] = {}
            want_delivered = []
            for d in ref.deliver(now):
                want.setdefault(rows[d.receiver], []).append(d.payload)
                want_delivered.append((1, d.sender, d.receiver))
            inbox: dict[int, list[bytes]] = {}
            delivered: list = []
            fast.deliver_into(now, 1, by_slot, inbox, delivered)
            assert inbox == want and delivered == want_delivered, step
            assert fast.stats == ref.stats
        assert len(fast._payloads) <= fast.stats.in_flight


def test_transmit_is_send_after_the_check_and_counts_the_budget():
    config = NetworkConfig(budget=3, send_rate_hz=30.0)
    fast = FastNetwork.of(Network(config, np.random.default_rng(1), (1, 2), 60.0))
    assert fast.budget_left == 3
    now = 1.0
    due = fast.due_now(now).tolist()
    assert due == [True, True]  # both first sends are due within the first period
    fast.transmit(1, now, b"x")
    assert fast.budget_left == 2 and fast.stats.sent == 1
    assert fast.due_now(now).tolist() == [False, True]  # robot 1 waits for its interval
    assert FastNetwork.of(Network(NetworkConfig(), np.random.default_rng(1), (1,))).budget_left == (
        math.inf)  # fmt: skip
