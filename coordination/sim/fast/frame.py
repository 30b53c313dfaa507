"""``Match.step`` restructured for speed: one decision frame with every body read once into
arrays, one compiled call per phase (referee checks, perception and ball filters, walk and
drive) and the velocities written back in one batch, the same pymunk calls in the same order
as the reference, and the random numbers drawn by the reference's generator calls in its
order. What stays Python: the controllers (a robot's brain is whatever the match hosts), the
network's queue of packets (bytes), the referee on the frames where it acts, the metrics'
role and formation names, and pymunk itself.

A match made while ``coordination.sim.fast.ENABLED`` holds (the default) plays on this path;
the reference path (``coordination.sim.reference.reference_path``) plays ``Match``'s own
methods. tests/coordination/sim/test_reference_equality.py holds the two to the same frames.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pymunk.batch as batch

from coordination.brain import Perceived
from coordination.sim.controller import Inputs
from coordination.sim.fast.perception import FastBallTracker, pack_perception, perceive
from coordination.sim.fast.referee import pack_referee, quiet, quiet_inputs
from coordination.sim.fast.walk import pack_walk
from coordination.sim.fast.world import STILL, TARGET, VELOCITY, drive, state
from coordination.sim.referee import PLAYING
from coordination.sim.world import _DRIVE_FIELDS, _STATE_FIELDS, WorldState

_TALKING_STATES = frozenset(("READY", "SET", "PLAYING"))  # as Match's


class FastFrame:
    """Plays ``match``'s frames. Made at the end of ``Match.reset`` (before the referee's
    first actions): it turns the world's per-robot lists into arrays (the world's own methods
    write them the same way) and gives the match a ``FastBallTracker``."""

    def __init__(self, match) -> None:  # type: ignore[no-untyped-def]
        self.m = match
        w, n = match.world, match.n
        w.command = np.zeros((n, 3))
        w.fallen_until = np.full(n, -math.inf)
        w.busy_until = np.full(n, -math.inf)
        old = match.tracker
        match.tracker = FastBallTracker(n, old._bounds, old.config)
        self.teams = np.array([s.team for s in match.robots], dtype=np.int64)
        self.numbers = [s.number for s in match.robots]
        self.walk = pack_walk(w.limits)
        self.perception = pack_perception(match.perception.config)
        self.referee = pack_referee(match.referee)
        self.records = np.asarray(w._records, dtype=np.int64)
        self.bodies = np.asarray(w._bodies, dtype=np.int64)
        self.drive_rows = np.asarray(w._drive_rows, dtype=np.int64)
        self.mode = np.zeros(n, dtype=np.int64)
        self.asked = np.zeros((n, 3))
        self._on_key: tuple[bool, ...] | None = None
        self.on = np.zeros(n, dtype=np.bool_)

    def step(self) -> bool:
        """``Match.step`` after its checks."""
        m = self.m
        t0 = time.perf_counter()
        now = m.frame * m.decision_dt
        m.time = now
        ws, unexpected = self._judge(now)
        if ws is None:
            m._state = self._read()
            m.done = True
            m._wall += time.perf_counter() - t0
            return True
        state_now = m.referee.state
        dt = m.decision_dt
        views, ages, fallen = self._perceive(now, ws)
        inbox = m._deliver(now)
        self._decide(now, state_now, unexpected, inbox, views, ages, fallen)
        self._drive(ws)
        world = m.world
        for _ in range(m.physics_substeps):
            world.step(m.physics_dt)
        if state_now == PLAYING:
            m.metrics.frame(dt, m.decisions, ages, ws.poses, m._backup_xy)
        else:
            m.metrics.not_playing()
        m._state = ws
        if m.replay is not None:
            m.replay.add(m.snapshot())
        m.frame += 1
        m._wall += time.perf_counter() - t0
        return False

    def _read(self) -> WorldState:
        """``World.state``, through ``coordination.sim.fast.world.state``."""
        w = self.m.world
        buf = w._read_buf
        buf.clear()
        batch.get_space_bodies(w.space, _STATE_FIELDS, buf)
        rec = np.frombuffer(buf.float_buf(), dtype=np.float64)
        return WorldState(*state(rec, self.records, self.bodies, self.m.n))

    def _sync_on(self) -> None:
        key = tuple(self.m.world.on_field)
        if key != self._on_key:  # who is on the field changes only now and then
            self._on_key = key
            self.on = np.array(key, dtype=np.bool_)

    def _judge(self, now: float):
        """``Match._judge``: the compiled check first; on a frame where the referee or a ball
        placement acts, the reference's own ``_judge``."""
        m = self.m
        ws = self._read()
        self._sync_on()
        placing = m._placements and m._placements[0].at_s <= now
        code, since, pending, ill0, ill1 = quiet_inputs(m.referee)
        if not placing and quiet(now, code, since, pending, ill0, ill1, self.referee,
                                 ws.ball[0], ws.ball[1], ws.poses, self.on,
                                 m.referee.penalized_until, self.teams):  # fmt: skip
            return ws, False
        out = m._judge(now)
        self._sync_on()
        return out

    def _perceive(self, now: float, ws: WorldState):
        """``Match._perceive``, the robots' team-frame views and who has fallen, in one
        call; the draws are ``Perception.observe``'s."""
        m = self.m
        pr, tr, w = m.perception, m.tracker, m.world
        n = m.n
        normal = pr._rng.normal(0.0, 1.0, (n, 3))
        uniform = pr._rng.random((n, 3))
        est, views, ages, fallen = perceive(
            now, m.decision_dt, w.time, ws.poses, w.fallen_until, self.on, ws.ball[0],
            ws.ball[1], pr.pose_error, normal, uniform, self.perception, tr.ball_xy,
            tr.velocity_xy, tr.seen_at, tr.frames, tr.packed, self.teams,
        )  # fmt: skip
        m._estimate = est
        return views.tolist(), ages.tolist(), fallen.tolist()

    def _decide(self, now, state_now, unexpected, inbox, views, ages, fallen) -> None:
        """``Match._decide`` up to the walk: every robot's controller in turn, the sends in
        the same order; the walk targets go to ``self.asked``, the kicks after the loop (in
        robot order: nothing in the loop reads what a kick changes)."""
        m = self.m
        games = m._games(now, state_now, unexpected)
        talking = state_now in _TALKING_STATES
        world = m.world
        on_field = world.on_field
        frames_seen = m.tracker.frames.tolist()
        decisions, networks, sent = m.decisions, m.networks, m._sent
        teams, numbers = m.robots, self.numbers
        mode, asked = self.mode, self.asked
        kicks = []
        for i, controller in enumerate(m.controllers):
            if not on_field[i]:
                decisions[i] = None
                mode[i] = STILL
                continue
            team, number = teams[i].team, numbers[i]
            x, y, h, bx, by = views[i]
            p = Perceived((x, y, h), (bx, by), ages[i], frames_seen[i], fallen[i])
            net = networks[team]
            may_send = talking and net is not None and net.should_send(number, now)
            out = controller.step(Inputs(p, tuple(inbox.get(i, ())), games[team], may_send))
            decisions[i] = out.decision
            if out.velocity is not None:
                mode[i] = VELOCITY
                asked[i] = out.velocity
            elif out.target is None:
                mode[i] = STILL
            else:
                mode[i] = TARGET
                asked[i] = out.target
            if out.kick:
                kicks.append(i)
            if may_send and out.message is not None:
                net.send(number, now, out.message)
                sent.append((team, number))
        for i in kicks:
            if world.kick(i):
                m.kicks += 1

    def _drive(self, ws: WorldState) -> None:
        """``Match._walk`` and ``World.drive`` for every robot in one call."""
        m = self.m
        w = m.world
        bv = w.ball_body.velocity
        drive(self.mode, self.asked, m._estimate, self.teams, w.command, w.fallen_until,
              w.busy_until, self.on, w.time, self.walk, m.decision_dt, ws.poses, bv.x, bv.y,
              self.drive_rows, w._drive)  # fmt: skip
        batch.set_space_bodies(w.space, _DRIVE_FIELDS, w._drive_buf)
