"""A team network (``coordination.sim.network.Network``) with its state in arrays and its
per-packet work compiled: who may send now (rate, mute windows), what a broadcast does on
every link (Bernoulli and burst loss, latency and jitter), and what arrives at ``now`` (in
arrival order, ties in send order; deaf receivers' packets dropped). The generator calls are
the reference's own, made in Python in its order; the kernels get the drawn numbers.

Players are slots 0..k-1 in the order of ``Network.player_numbers`` (sorted); the queue of
packets in flight is a set of parallel arrays (not a heap: a frame delivers everything due,
sorted, so the order is the heap's), payloads kept in Python by id."""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.fast.mathops import pymax
from coordination.sim.network import _TIME_SLACK_S, Delivery, Network, NetworkStats

# Queue columns (float64): arrival, order, receiver slot, sender slot, payload id, sent time.
Q_ARRIVAL, Q_ORDER, Q_RECEIVER, Q_SENDER, Q_PAYLOAD, Q_SENT = range(6)


@jit
def in_window(slot, t, slots, starts, ends):
    """Whether robot ``slot`` has a window [start, end) holding ``t`` (``is_mute``,
    ``is_deaf`` without the forced sets)."""
    for w in range(slots.size):
        if slots[w] == slot and starts[w] <= t < ends[w]:
            return True
    return False


@jit
def may_send(now, first_due, anchor, has_sent, interval, forced_mute, mute_slots, mute_starts,
             mute_ends, out):  # fmt: skip
    """``Network.should_send`` for every player but the budget (the caller's running count):
    not mute and its send interval has passed, into ``out``."""
    for p in range(first_due.size):
        mute = forced_mute[p] or in_window(p, now, mute_slots, mute_starts, mute_ends)
        due = first_due[p] if not has_sent[p] else anchor[p] + interval
        out[p] = not mute and now + _TIME_SLACK_S >= due


@jit
def send(s, now, interval, first_due, anchor, has_sent, broken, draws, loss, burst, link_bad,
         latency, jitter, queue, size, order, payload):  # fmt: skip
    """``Network.send`` after its ``should_send`` check, from sender slot ``s``: the schedule,
    then (unless ``broken``: a breakdown) every other player's link by its row of ``draws``,
    the packets that survive appended to ``queue`` from row ``size``. ``burst``: (on,
    p_good_to_bad, p_bad_to_good, loss_in_good, loss_in_bad). Returns (new size, next order,
    packets lost)."""
    due = first_due[s] if not has_sent[s] else anchor[s] + interval
    anchor[s] = due if now - due < interval else now
    has_sent[s] = True
    if broken:
        return size, order, 0
    lost_n = 0
    j = 0
    for r in range(first_due.size):
        if r == s:
            continue
        u_state, u_burst, u_loss, u_jitter = draws[j, 0], draws[j, 1], draws[j, 2], draws[j, 3]
        j += 1
        lost = u_loss < loss
        if burst[0] != 0.0:
            bad = link_bad[s, r]
            bad = u_state >= burst[2] if bad else u_state < burst[1]
            link_bad[s, r] = bad
            lost = lost or u_burst < (burst[4] if bad else burst[3])
        if lost:
            lost_n += 1
            continue
        jit_s = jitter * (2.0 * u_jitter - 1.0)
        q = queue[size]
        q[Q_ARRIVAL] = now + pymax(0.0, latency + jit_s)
        q[Q_ORDER] = order
        q[Q_RECEIVER] = r
        q[Q_SENDER] = s
        q[Q_PAYLOAD] = payload
        q[Q_SENT] = now
        size += 1
        order += 1
    return size, order, lost_n


@jit
def _later(queue, i, j):
    """Packet ``i`` leaves after packet ``j``: later arrival, or the same and sent later."""
    if queue[i, Q_ARRIVAL] != queue[j, Q_ARRIVAL]:
        return queue[i, Q_ARRIVAL] > queue[j, Q_ARRIVAL]
    return queue[i, Q_ORDER] > queue[j, Q_ORDER]


@jit
def deliver(now, queue, size, forced_deaf, deaf_slots, deaf_starts, deaf_ends, out):
    """``Network.deliver``: the packets due by ``now`` leave the queue in (arrival, order)
    order; those for a receiver deaf at their arrival are dropped. Writes the delivered rows
    into ``out``; returns (new size, delivered, dropped as deaf, smallest payload id still
    queued or -1)."""
    due = np.empty(size, dtype=np.int64)
    k = 0
    for i in range(size):
        if queue[i, Q_ARRIVAL] <= now:
            due[k] = i
            k += 1
    for a in range(1, k):  # insertion sort by (arrival, order): a handful of packets
        x = due[a]
        b = a - 1
        while b >= 0 and _later(queue, due[b], x):
            due[b + 1] = due[b]
            b -= 1
        due[b + 1] = x
    got = 0
    deaf_n = 0
    for a in range(k):
        i = due[a]
        r = int(queue[i, Q_RECEIVER])
        if forced_deaf[r] or in_window(r, queue[i, Q_ARRIVAL], deaf_slots, deaf_starts,
                                       deaf_ends):  # fmt: skip
            deaf_n += 1
            continue
        for c in range(6):
            out[got, c] = queue[i, c]
        got += 1
    kept = 0
    oldest = -1.0
    for i in range(size):
        if queue[i, Q_ARRIVAL] > now:
            for c in range(6):
                queue[kept, c] = queue[i, c]
            if oldest < 0.0 or queue[kept, Q_PAYLOAD] < oldest:
                oldest = queue[kept, Q_PAYLOAD]
            kept += 1
    return kept, got, deaf_n, oldest


class FastNetwork(Network):
    """``Network`` on the kernels above; made from a network just constructed (``of``), so
    the generator has drawn what the reference's constructor draws. Every query and knob of
    ``Network`` works; ``due_now`` and ``arrivals`` are the fast frame's batched forms of
    ``should_send`` and ``deliver``."""

    @classmethod
    def of(cls, net: Network) -> FastNetwork:
        fast = cls.__new__(cls)
        fast.__dict__.update(net.__dict__)
        fast._arrays()
        return fast

    def _arrays(self) -> None:
        players = self._players
        slot = {p: i for i, p in enumerate(players)}
        self.slot = slot
        c = self._config
        self._first = np.array([self._first_due[p] for p in players], dtype=np.float64)
        self._anchors = np.array([self._anchor[p] for p in players], dtype=np.float64)
        self._sent_yet = np.array([self._has_sent[p] for p in players], dtype=np.bool_)
        k = len(players)
        self._bad = np.zeros((k, k), dtype=np.bool_)
        self._period = 1.0 / c.send_rate_hz  # Network._interval
        b = c.burst
        self._burst = np.array(
            [0.0, 0.0, 0.0, 0.0, 0.0] if b is None
            else [1.0, b.p_good_to_bad, b.p_bad_to_good, b.loss_in_good, b.loss_in_bad]
        )  # fmt: skip
        self._mute_w = _windows(c.mute, slot)
        self._deaf_w = _windows(c.deaf, slot)
        self._muted = np.zeros(k, dtype=np.bool_)
        self._deafened = np.zeros(k, dtype=np.bool_)
        self._q = np.zeros((64, 6))
        self._q_size = 0
        self._arrived = np.zeros((64, 6))
        self._payloads: dict[int, bytes] = {}
        self._next_payload = 0
        self._oldest_payload = 0
        self._due = np.zeros(k, dtype=np.bool_)
        self._oldest_queued = -1.0
        self._draws = np.zeros((k - 1, 4))
        self._no_draws = np.zeros((0, 4))
        self._numbers = dict(enumerate(players))  # by slot
        # may_send's arguments after ``now`` (arrays changed in place only, never replaced)
        self._due_args = (self._first, self._anchors, self._sent_yet, self._period, self._muted,
                          *self._mute_w, self._due)  # fmt: skip

    def set_deaf(self, player: int, deaf: bool) -> None:
        super().set_deaf(player, deaf)
        self._deafened[self.slot[player]] = deaf

    def set_mute(self, player: int, mute: bool) -> None:
        super().set_mute(player, mute)
        self._muted[self.slot[player]] = mute

    @property
    def stats(self) -> NetworkStats:
        return NetworkStats(
            sent=self._sent, refused=self._refused, delivered=self._delivered, lost=self._lost,
            broken_down=self._broken_down, deaf=self._deaf, in_flight=self._q_size,
        )  # fmt: skip

    def due_now(self, now: float) -> np.ndarray:
        """By slot: may send at ``now`` as far as mute and rate go (``should_send`` without
        the budget, which the caller checks against ``budget_left``)."""
        may_send(now, *self._due_args)
        return self._due

    @property
    def budget_left(self) -> float:
        """Messages left before ``should_send`` refuses for the budget (inf: no budget)."""
        budget = self._config.budget
        return math.inf if budget is None else budget - self._sent

    def should_send(self, player: int, now: float) -> bool:
        if player not in self.slot:
            self._check_player(player)
        return bool(self.due_now(now)[self.slot[player]]) and self.budget_left > 0

    def send(self, sender: int, now: float, payload: bytes) -> bool:
        if not self.should_send(sender, now):
            self._refused += 1
            return False
        self.transmit(sender, now, payload)
        return True

    def transmit(self, sender: int, now: float, payload: bytes) -> None:
        """``send`` once ``should_send`` said yes (the fast frame has asked already)."""
        self._sent += 1
        k = len(self._players)
        broken = self._forced_breakdown or (bool(self._config.breakdowns)
                                            and self.in_breakdown(now))  # fmt: skip
        if broken:
            self._broken_down += k - 1
            draws = self._no_draws
        else:
            draws = self._draws
            self._rng.random(out=draws)  # random((k - 1, 4)), into the kept array
        if self._q_size + k > len(self._q):
            self._q = np.concatenate([self._q, np.zeros_like(self._q)])
            self._arrived = np.zeros_like(self._q)
        pid = self._next_payload
        self._next_payload += 1
        size = self._q_size
        self._q_size, self._order, lost = send(
            self.slot[sender], now, self._period, self._first, self._anchors, self._sent_yet,
            broken, draws, self._loss, self._burst, self._bad, self._config.latency_s,
            self._config.jitter_s, self._q, size, self._order, float(pid),
        )  # fmt: skip
        self._lost += lost
        if self._q_size > size:  # kept while a packet of it is in flight
            self._payloads[pid] = payload

    def arrivals(self, now: float) -> list[tuple[int, int, bytes, float]]:
        """``deliver`` as (receiver, sender, payload, sent time) tuples."""
        got = self._deliver_now(now)
        if got <= 0:
            if got == 0:
                self._forget_payloads()
            return []
        players, payloads = self._players, self._payloads
        out = [
            (players[int(r)], players[int(s)], payloads[int(p)], t)
            for r, s, p, t in self._arrived[:got, Q_RECEIVER : Q_SENT + 1].tolist()
        ]
        self._forget_payloads()
        return out

    def deliver_into(self, now: float, team: int, rows: dict[int, int], inbox: dict,
                     delivered: list) -> None:  # fmt: skip
        """``deliver`` for the fast frame: each payload appended to ``inbox[rows[slot]]``
        (``rows``: the robots' indices by receiver slot), (``team``, sender, receiver) to
        ``delivered``, in delivery order. (The slots and payload ids come out of the queue
        as floats; a dict finds an integer key by the equal float.)"""
        got = self._deliver_now(now)
        if got <= 0:
            if got == 0:
                self._forget_payloads()
            return
        numbers, payloads = self._numbers, self._payloads
        for r, s, p in self._arrived[:got, Q_RECEIVER : Q_PAYLOAD + 1].tolist():
            row = rows[r]
            box = inbox.get(row)
            if box is None:
                inbox[row] = [payloads[p]]
            else:
                box.append(payloads[p])
            delivered.append((team, numbers[s], numbers[r]))
        self._forget_payloads()

    def _deliver_now(self, now: float) -> int:
        """The ``deliver`` kernel: how many packets ``_arrived`` holds now (-1: the queue
        was empty, the kernel not called)."""
        if not self._q_size:
            return -1
        self._q_size, got, deaf, oldest = deliver(now, self._q, self._q_size, self._deafened,
                                                  *self._deaf_w, self._arrived)  # fmt: skip
        self._deaf += deaf
        self._delivered += got
        self._oldest_queued = oldest
        return got

    def _forget_payloads(self) -> None:
        """Drop the payloads no queued packet refers to any more."""
        oldest, payloads = self._oldest_queued, self._payloads
        stop = self._next_payload if oldest < 0.0 else int(oldest)
        for pid in range(self._oldest_payload, stop):
            payloads.pop(pid, None)
        self._oldest_payload = stop

    def deliver(self, now: float) -> list[Delivery]:
        return [Delivery(*a) for a in self.arrivals(now)]


def _windows(windows, slot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """RobotWindows as (slot or -1, start, end) arrays."""
    return (
        np.array([slot.get(w.player, -1) for w in windows], dtype=np.int64),
        np.array([w.window.start_s for w in windows], dtype=np.float64),
        np.array([w.window.end_s for w in windows], dtype=np.float64),
    )
