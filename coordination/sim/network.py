"""A model of one team's wireless network, for communication-breakdown experiments.

Every fault the seed's robots met, and today's SPL rules add, can be switched on: a send rate
per robot (the seed's robots reported about 6 times a second), a team message budget (SPL:
1200 per game) that the network enforces as the GameController counts it, while the robots'
send policy (``pacing``, a name in ``coordination.send_policy``) decides when each robot
spends it, Bernoulli loss per link, burst loss per link
(Gilbert-Elliott), latency with jitter, windows of total breakdown, deaf robots (hear nothing)
and mute robots (send nothing).

All randomness comes from the one ``numpy.random.Generator`` handed in, and every link event
draws the same four numbers whatever the settings, so the same seed and the same calls give the
same deliveries, and moving the loss slider in a live view does not reshuffle later draws.

When each fault applies: mute, budget and breakdown are judged when a packet is sent (a packet
sent before a breakdown starts still arrives); deafness is judged when it arrives. One
``Network`` carries one team, so its budget is the team's budget; the caller only calls it in
the game states where messages count (Ready, Set and Playing).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from coordination.params import section
from coordination.send_policy import SEND_POLICIES, default_policy

PACING_POLICIES = tuple(SEND_POLICIES)
# Float time steps (0.01 s frames) must not miss a send that is due to the microsecond.
_TIME_SLACK_S = 1e-9


def _probability(name: str, p: float) -> None:
    if not 0.0 <= p <= 1.0:
        raise ValueError(f"{name} must be a probability in [0, 1], got {p}")


@dataclass(frozen=True)
class GilbertElliott:
    """Two-state burst loss on one directed link. Per packet the link first moves between
    GOOD and BAD with the given probabilities, then loses the packet with the loss probability
    of its state. Every link starts GOOD."""

    p_good_to_bad: float
    p_bad_to_good: float
    loss_in_good: float = 0.0
    loss_in_bad: float = 1.0

    def __post_init__(self) -> None:
        for name in ("p_good_to_bad", "p_bad_to_good", "loss_in_good", "loss_in_bad"):
            _probability(name, getattr(self, name))


@dataclass(frozen=True)
class Window:
    """The time interval [start_s, end_s), s of game time."""

    start_s: float
    end_s: float = math.inf

    def __post_init__(self) -> None:
        if not self.start_s <= self.end_s:
            raise ValueError(f"window must not end before it starts: {self}")

    def contains(self, t: float) -> bool:
        return self.start_s <= t < self.end_s


@dataclass(frozen=True)
class RobotWindow:
    """One robot is deaf (or mute) during [start_s, end_s)."""

    player: int
    window: Window = Window(0.0)


_DEFAULT = {p.name: p.default for p in section("network")}


@dataclass(frozen=True)
class NetworkConfig:
    """Everything about the network that does not change during a run.

    send_rate_hz: how often each robot may send, Hz. loss: Bernoulli loss per packet and link.
    burst: burst loss per link, or None for none. latency_s / jitter_s: each packet arrives
    latency_s plus a uniform draw in [-jitter_s, +jitter_s] after it was sent, never before.
    budget: messages the team may send in the game, or None for no limit. pacing: the robots'
    send policy by name (``coordination.send_policy``: "even" spreads what is left of the
    budget over what is left of the game, B-Human style; "greedy" sends at the full rate
    until the budget runs out; "event" sends on news, paced by the budget); None: the default
    for the budget (``policy``). breakdowns: windows in which nothing gets through.
    deaf / mute: robots that hear / send nothing for a while.
    """

    # The defaults of the parameter table's network rows (coordination.params).
    send_rate_hz: float = _DEFAULT["send_rate_hz"]  # type: ignore[assignment]
    loss: float = _DEFAULT["loss"]  # type: ignore[assignment]
    burst: GilbertElliott | None = None
    latency_s: float = _DEFAULT["latency_s"]  # type: ignore[assignment]
    jitter_s: float = _DEFAULT["jitter_s"]  # type: ignore[assignment]
    budget: int | None = _DEFAULT["budget"]  # type: ignore[assignment]
    pacing: str | None = _DEFAULT["pacing"]  # type: ignore[assignment]
    breakdowns: tuple[Window, ...] = ()
    deaf: tuple[RobotWindow, ...] = ()
    mute: tuple[RobotWindow, ...] = ()

    def __post_init__(self) -> None:
        if not 0.0 < self.send_rate_hz < math.inf:
            raise ValueError(f"send_rate_hz must be positive, got {self.send_rate_hz}")
        _probability("loss", self.loss)
        if not (0.0 <= self.latency_s < math.inf and 0.0 <= self.jitter_s < math.inf):
            raise ValueError(f"latency and jitter must be >= 0: {self.latency_s}, {self.jitter_s}")
        if self.budget is not None and self.budget < 0:
            raise ValueError(f"budget must be >= 0 or None, got {self.budget}")
        if self.pacing is not None and self.pacing not in PACING_POLICIES:
            raise ValueError(f"unknown pacing {self.pacing!r}; known: {PACING_POLICIES}")

    @property
    def policy(self) -> str:
        """The send policy the robots use: the one named, else the default for the budget."""
        return self.pacing if self.pacing is not None else default_policy(self.budget)


class Delivery(NamedTuple):
    """A packet arriving: who hears it, who sent it, what, and when it was sent (s)."""

    receiver: int
    sender: int
    payload: bytes
    sent_time: float


@dataclass(frozen=True)
class NetworkStats:
    """Counters since the network was made. ``sent`` counts packets that left a robot (each
    spends one budget message); the other counts are per receiving link."""

    sent: int
    refused: int  # send() calls the rate, budget or mute gate turned away
    delivered: int
    lost: int  # Bernoulli or burst loss
    broken_down: int  # sent during a breakdown
    deaf: int  # arrived at a deaf robot
    in_flight: int

    @property
    def dropped(self) -> int:
        return self.lost + self.broken_down + self.deaf


class Network:
    """One team's network. Call ``send`` when a robot wants to talk and ``deliver`` once per
    simulation step; times are seconds of game time and should not run backwards."""

    def __init__(
        self,
        config: NetworkConfig,
        rng: np.random.Generator,
        player_numbers: Iterable[int],
        game_seconds: float = 600.0,
    ) -> None:
        if not isinstance(rng, np.random.Generator):
            raise TypeError("rng must be a numpy.random.Generator")
        players = list(player_numbers)
        if len(set(players)) != len(players):
            raise ValueError(f"player numbers must be unique, got {players}")
        if not 0.0 < game_seconds < math.inf:
            raise ValueError(f"game_seconds must be positive, got {game_seconds}")
        self._config = config
        self._rng = rng
        self._players = tuple(sorted(players))
        self._game_seconds = game_seconds
        self._loss = config.loss
        self._forced_breakdown = False
        self._forced_deaf: set[int] = set()
        self._forced_mute: set[int] = set()
        period = 1.0 / config.send_rate_hz
        # Robots boot at different moments: a random first send within one period keeps them
        # from all sending in the same frame. Afterwards a robot's next send is due one
        # interval after its anchor, its last scheduled send.
        self._first_due = {p: float(rng.uniform(0.0, period)) for p in self._players}
        self._anchor = dict(self._first_due)
        self._has_sent = dict.fromkeys(self._players, False)
        self._link_bad = {(s, r): False for s in self._players for r in self._players if s != r}
        self._queue: list[tuple[float, int, int, int, bytes, float]] = []
        self._order = 0
        self._sent = self._refused = self._delivered = 0
        self._lost = self._broken_down = self._deaf = 0

    # ---- runtime switches (a live view may slide these) -------------------------------------

    def set_loss(self, p: float) -> None:
        """Replace the Bernoulli loss probability from now on."""
        _probability("loss", p)
        self._loss = p

    def set_breakdown(self, active: bool) -> None:
        """Force a total breakdown on or off; the configured windows still apply as well."""
        self._forced_breakdown = active

    def set_deaf(self, player: int, deaf: bool) -> None:
        """Make ``player`` deaf or not, on top of the configured deaf windows."""
        self._check_player(player)
        (self._forced_deaf.add if deaf else self._forced_deaf.discard)(player)

    def set_mute(self, player: int, mute: bool) -> None:
        """Make ``player`` mute or not, on top of the configured mute windows."""
        self._check_player(player)
        (self._forced_mute.add if mute else self._forced_mute.discard)(player)

    # ---- queries ----------------------------------------------------------------------------

    @property
    def player_numbers(self) -> tuple[int, ...]:
        return self._players

    @property
    def stats(self) -> NetworkStats:
        return NetworkStats(
            sent=self._sent,
            refused=self._refused,
            delivered=self._delivered,
            lost=self._lost,
            broken_down=self._broken_down,
            deaf=self._deaf,
            in_flight=len(self._queue),
        )

    def seconds_left(self, now: float) -> float:
        """Game time left at ``now`` in which messages count, s."""
        return max(0.0, self._game_seconds - now)

    @property
    def budget_remaining(self) -> float:
        """Messages the team may still send (``math.inf`` without a budget)."""
        if self._config.budget is None:
            return math.inf
        return max(0, self._config.budget - self._sent)

    # The three below run for every packet and every send; plain loops over what is usually
    # an empty tuple cost far less than a generator each time.
    def is_mute(self, player: int, now: float) -> bool:
        if player in self._forced_mute:
            return True
        for w in self._config.mute:
            if w.player == player and w.window.start_s <= now < w.window.end_s:
                return True
        return False

    def is_deaf(self, player: int, now: float) -> bool:
        if player in self._forced_deaf:
            return True
        for w in self._config.deaf:
            if w.player == player and w.window.start_s <= now < w.window.end_s:
                return True
        return False

    def in_breakdown(self, now: float) -> bool:
        if self._forced_breakdown:
            return True
        for w in self._config.breakdowns:
            if w.start_s <= now < w.end_s:
                return True
        return False

    def should_send(self, player: int, now: float) -> bool:
        """Whether ``player`` may send at ``now``: not mute, budget left, and its send interval
        (the rate) has passed. Asking changes nothing. When to spend the budget within that
        is the robot's send policy's business."""
        if player not in self._anchor:
            self._check_player(player)
        if self.is_mute(player, now):
            return False
        budget = self._config.budget
        if budget is not None and budget - self._sent <= 0:  # no budget remaining
            return False
        return now + _TIME_SLACK_S >= self._due(player, now)

    # ---- traffic ----------------------------------------------------------------------------

    def send(self, sender: int, now: float, payload: bytes) -> bool:
        """Broadcast ``payload`` from ``sender`` to every teammate if ``should_send`` allows;
        returns whether it left the robot."""
        if not self.should_send(sender, now):
            self._refused += 1
            return False
        interval = self._interval(now)
        due = self._due(sender, now)
        # Keep to the schedule so frame-quantised time still averages the set rate, unless the
        # robot fell a whole interval behind (it was mute, or not asked).
        self._anchor[sender] = due if now - due < interval else now
        self._has_sent[sender] = True
        self._sent += 1
        receivers = [r for r in self._players if r != sender]
        if self.in_breakdown(now):
            self._broken_down += len(receivers)
            return True
        # As Python floats: the same values, without numpy scalars in the loop below.
        draws = self._rng.random((len(receivers), 4)).tolist()
        burst = self._config.burst
        for receiver, (u_state, u_burst, u_loss, u_jitter) in zip(receivers, draws, strict=True):
            link = (sender, receiver)
            lost = u_loss < self._loss
            if burst is not None:
                bad = self._link_bad[link]
                bad = u_state >= burst.p_bad_to_good if bad else u_state < burst.p_good_to_bad
                self._link_bad[link] = bad
                lost = lost or u_burst < (burst.loss_in_bad if bad else burst.loss_in_good)
            if lost:
                self._lost += 1
                continue
            jitter = self._config.jitter_s * (2.0 * u_jitter - 1.0)
            arrival = now + max(0.0, self._config.latency_s + jitter)
            heapq.heappush(self._queue, (arrival, self._order, receiver, sender, payload, now))
            self._order += 1
        return True

    def deliver(self, now: float) -> list[Delivery]:
        """Packets arriving by ``now``, in arrival order, ties in the order they were sent.
        Packets for a robot deaf at their arrival time are dropped."""
        out: list[Delivery] = []
        while self._queue and self._queue[0][0] <= now:
            arrival, _, receiver, sender, payload, sent_time = heapq.heappop(self._queue)
            if self.is_deaf(receiver, arrival):
                self._deaf += 1
                continue
            self._delivered += 1
            out.append(Delivery(receiver, sender, payload, sent_time))
        return out

    # ---- internals --------------------------------------------------------------------------

    def _check_player(self, player: int) -> None:
        if player not in self._anchor:
            raise ValueError(f"unknown player {player}; known: {self._players}")

    def _due(self, player: int, now: float) -> float:
        """When ``player`` may send next. The first message goes at the set rate even under
        pacing, so that teammates hear everyone early in the game."""
        if not self._has_sent[player]:
            return self._first_due[player]
        return self._anchor[player] + self._interval(now)

    def _interval(self, now: float) -> float:
        """Seconds between two sends of one robot: the send rate's period."""
        del now
        return 1.0 / self._config.send_rate_hz
