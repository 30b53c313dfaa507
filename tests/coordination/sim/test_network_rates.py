"""The network model's loss statistics against the closed-form rates of its loss models, over
long seeded runs, and the exact ends of its time windows.

Bernoulli loss p loses a fraction p of the link events. A Gilbert-Elliott link that moves
GOOD -> BAD with probability g and BAD -> GOOD with probability b per packet spends
pi_B = g / (g + b) of the packets in BAD, so it loses (1 - pi_B) l_G + pi_B l_B of them; after a
packet sent in BAD the next is lost with probability (1 - b) l_B + b l_G, after one in GOOD with
g l_B + (1 - g) l_G. The rates are chosen asymmetric (g != b, l_G != l_B) so a model that swaps
the two directions, or the two states, gives a different number. Tolerances are four to five
standard deviations of the estimate; the runs are seeded, so each result is fixed.
"""

from __future__ import annotations

import numpy as np
import pytest

from coordination.sim.network import GilbertElliott, Network, NetworkConfig, RobotWindow, Window

SENDS = 4_000  # per robot, so 2 x SENDS link events on two robots


def outcomes(config: NetworkConfig, seed: int, sends: int = SENDS, players=(1, 2)):
    """Per directed link, whether each packet arrived (True) or was lost (False). One send per
    robot per second at 1 Hz, no latency, so each packet is delivered in its own step."""
    network = Network(config, np.random.default_rng(seed), players, game_seconds=1e9)
    links: dict[tuple[int, int], list[bool]] = {
        (s, r): [] for s in players for r in players if s != r
    }
    for k in range(1, sends + 1):
        now = float(k)
        for p in players:
            assert network.send(p, now, b"x")
            heard = {d.receiver for d in network.deliver(now)}
            for r in players:
                if r != p:
                    links[(p, r)].append(r in heard)
    return links


def loss_rate(links) -> float:
    events = [ok for seq in links.values() for ok in seq]
    return 1.0 - sum(events) / len(events)


def conditional_loss(links) -> tuple[float, float]:
    """P(lost | previous packet on the link lost), P(lost | previous delivered)."""
    after_lost = after_ok = lost_after_lost = lost_after_ok = 0
    for seq in links.values():
        for prev, cur in zip(seq, seq[1:], strict=False):
            if prev:
                after_ok += 1
                lost_after_ok += not cur
            else:
                after_lost += 1
                lost_after_lost += not cur
    return lost_after_lost / after_lost, lost_after_ok / after_ok


def one_link(rate_hz=1.0, **kw) -> NetworkConfig:
    return NetworkConfig(send_rate_hz=rate_hz, **kw)


@pytest.mark.slow
@pytest.mark.parametrize("p", [0.05, 0.3, 0.9])
def test_bernoulli_loss_matches_p(p):
    links = outcomes(one_link(loss=p), seed=11)
    assert loss_rate(links) == pytest.approx(p, abs=4 * (p * (1 - p) / (2 * SENDS)) ** 0.5)
    # memoryless: the loss after a loss is as likely as after a delivery
    after_lost, after_ok = conditional_loss(links)
    assert after_lost == pytest.approx(p, abs=0.05)
    assert after_ok == pytest.approx(p, abs=0.05)


@pytest.mark.slow
def test_gilbert_elliott_stationary_rate_and_transitions():
    # g = 0.1, b = 0.4, lose all in BAD, none in GOOD: pi_B = 0.1 / 0.5 = 0.2; after a loss the
    # link was BAD, so the next is lost with 1 - b = 0.6; after a delivery (GOOD) with g = 0.1.
    burst = GilbertElliott(p_good_to_bad=0.1, p_bad_to_good=0.4, loss_in_good=0.0, loss_in_bad=1.0)
    links = outcomes(one_link(burst=burst), seed=12)
    assert loss_rate(links) == pytest.approx(0.2, abs=0.03)
    after_lost, after_ok = conditional_loss(links)
    assert after_lost == pytest.approx(0.6, abs=0.05)
    assert after_ok == pytest.approx(0.1, abs=0.015)


@pytest.mark.slow
def test_gilbert_elliott_with_loss_in_both_states():
    # g = 0.2, b = 0.3: pi_B = 0.4; loss 0.1 in GOOD, 0.7 in BAD:
    # 0.6 * 0.1 + 0.4 * 0.7 = 0.34 (swapping the states' losses would give 0.46).
    burst = GilbertElliott(p_good_to_bad=0.2, p_bad_to_good=0.3, loss_in_good=0.1, loss_in_bad=0.7)
    assert loss_rate(outcomes(one_link(burst=burst), seed=13)) == pytest.approx(0.34, abs=0.04)


@pytest.mark.slow
def test_bernoulli_and_burst_loss_combine_independently():
    # a packet survives both: 1 - (1 - 0.25) (1 - 0.2) = 0.4
    burst = GilbertElliott(p_good_to_bad=0.1, p_bad_to_good=0.4)
    assert loss_rate(outcomes(one_link(loss=0.25, burst=burst), seed=14)) == pytest.approx(
        0.4, abs=0.035
    )


@pytest.mark.slow
def test_every_link_starts_good_and_moves_before_it_loses():
    # The first packet on a link that starts GOOD and first moves, then loses: lost with
    # g l_B + (1 - g) l_G = 0.3 (starting BAD would give 1 - b = 0.8; losing before moving,
    # l_G = 0). 12 robots have 132 links; 20 seeds give 2640 first packets.
    burst = GilbertElliott(p_good_to_bad=0.3, p_bad_to_good=0.2)
    players = tuple(range(1, 13))
    firsts = []
    for seed in range(20):
        links = outcomes(one_link(burst=burst), seed=seed, sends=1, players=players)
        firsts += [seq[0] for seq in links.values()]
    assert 1.0 - sum(firsts) / len(firsts) == pytest.approx(0.3, abs=0.03)


def deliveries(network: Network, times, players=(1, 2)):
    out = []
    for now in times:
        for p in players:
            if network.should_send(p, now):
                network.send(p, now, bytes([p]))
        out += [(now, d.receiver, d.sender, d.sent_time) for d in network.deliver(now)]
    return out


STEPS = [k * 0.05 for k in range(1, 400)]


def test_the_loss_slider_does_not_reshuffle_later_draws():
    # Each link event draws four numbers whatever the loss is, so two runs that differ only in
    # the loss before t = 10 s deliver the same packets after it.
    a = Network(NetworkConfig(jitter_s=0.02, latency_s=0.05), np.random.default_rng(5), (1, 2, 3))
    b = Network(
        NetworkConfig(jitter_s=0.02, latency_s=0.05, loss=0.5), np.random.default_rng(5), (1, 2, 3)
    )
    before = [t for t in STEPS if t < 10.0]
    after = [t for t in STEPS if t >= 10.0]
    deliveries(a, before, (1, 2, 3))
    deliveries(b, before, (1, 2, 3))
    b.set_loss(0.0)
    later_a = [x for x in deliveries(a, after, (1, 2, 3)) if x[3] >= 10.0]
    later_b = [x for x in deliveries(b, after, (1, 2, 3)) if x[3] >= 10.0]
    assert later_a and later_a == later_b


def test_a_link_that_never_turns_bad_draws_like_no_burst_model():
    base = NetworkConfig(loss=0.2, jitter_s=0.03, latency_s=0.05)
    never_bad = GilbertElliott(p_good_to_bad=0.0, p_bad_to_good=1.0)
    a = Network(base, np.random.default_rng(9), (1, 2, 3))
    b = Network(
        NetworkConfig(loss=0.2, jitter_s=0.03, latency_s=0.05, burst=never_bad),
        np.random.default_rng(9),
        (1, 2, 3),
    )
    assert deliveries(a, STEPS, (1, 2, 3)) == deliveries(b, STEPS, (1, 2, 3))


def sends_at(config: NetworkConfig, times, players=(1, 2)):
    """(time, sender, receiver) of every packet heard, sending from robot 1 at each time."""
    network = Network(config, np.random.default_rng(0), players, game_seconds=1e9)
    heard = []
    for now in times:
        assert network.send(1, now, b"m") or config.mute
        heard += [(now, d.sender, d.receiver) for d in network.deliver(now)]
    return network, heard


def test_breakdown_window_is_closed_at_its_start_and_open_at_its_end():
    # [2, 3): the packets sent at 2.0 and 2.5 are lost, the one at 3.0 gets through
    cfg = NetworkConfig(send_rate_hz=2.0, breakdowns=(Window(2.0, 3.0),))
    network, heard = sends_at(cfg, [1.0, 1.5, 2.0, 2.5, 3.0, 3.5])
    assert [t for t, _, _ in heard] == [1.0, 1.5, 3.0, 3.5]
    assert network.stats.broken_down == 2


def test_a_packet_sent_before_a_breakdown_still_arrives():
    # latency 1 s: sent at 1.5, arrives at 2.5 inside the breakdown [2, 3): breakdowns are
    # judged when a packet is sent
    cfg = NetworkConfig(send_rate_hz=2.0, latency_s=1.0, breakdowns=(Window(2.0, 3.0),))
    network = Network(cfg, np.random.default_rng(0), (1, 2), game_seconds=1e9)
    assert network.send(1, 1.5, b"m")
    assert [d.sent_time for d in network.deliver(2.5)] == [1.5]


def test_deaf_window_is_judged_at_arrival():
    # robot 2 deaf in [2, 3); latency 0.5 s. Sent at 1.5 -> arrives 2.0: dropped. Sent at 2.5
    # -> arrives 3.0: the window has ended, heard.
    cfg = NetworkConfig(send_rate_hz=2.0, latency_s=0.5, deaf=(RobotWindow(2, Window(2.0, 3.0)),))
    network = Network(cfg, np.random.default_rng(0), (1, 2), game_seconds=1e9)
    heard = []
    for now in [1.0, 1.5, 2.0, 2.5]:
        assert network.send(1, now, b"m")
        heard += [d.sent_time for d in network.deliver(now + 0.5)]
    assert heard == [1.0, 2.5]
    assert network.stats.deaf == 2


def test_mute_window_ends_exactly():
    # robot 1 mute in [2, 3): it may send at 1.5 and again at 3.0, not at 2.0 or 2.5
    cfg = NetworkConfig(send_rate_hz=2.0, mute=(RobotWindow(1, Window(2.0, 3.0)),))
    network = Network(cfg, np.random.default_rng(0), (1, 2), game_seconds=1e9)
    sent = [now for now in [1.0, 1.5, 2.0, 2.5, 3.0] if network.send(1, now, b"m")]
    assert sent == [1.0, 1.5, 3.0]
    assert Window(2.0, 3.0).contains(2.0) and not Window(2.0, 3.0).contains(3.0)
