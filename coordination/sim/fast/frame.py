"""``Match.step`` restructured for speed: one decision frame with every body read once into
arrays, two compiled calls (``coordination.sim.fast.arrays.start``: world read, referee's
quiet check, perception, ball filters and the robots' views; ``finish``: walk and drive)
around the robots' controllers, the velocities written back in one batch, the same pymunk
calls in the same order as the reference, and the random numbers drawn by the reference's
generator calls in its order. A team of compiled brains (``coordination.sim.fast.brains``)
decides in one call that also decodes its packets, encodes what it sends and writes its walk
targets and decisions into arrays (``Match.decisions`` is a ``Decisions`` over them). What
stays Python: any other controller (a robot's brain is whatever the match hosts), the
packets' bytes on the network, the referee on the frames where it acts, and pymunk itself.

A match reset while ``coordination.sim.fast.ENABLED`` holds (the default) plays on this
path; the reference path (``coordination.sim.reference.reference_path``) plays ``Match``'s
own methods. tests/coordination/sim/test_reference_equality.py holds the two to the same
frames.
"""

from __future__ import annotations

import time

import numpy as np

from coordination.brain import GameInfo, Perceived
from coordination.sim.controller import Inputs
from coordination.sim.fast import arrays as fa
from coordination.sim.fast.brains import Decisions
from coordination.sim.fast.network import FastNetwork
from coordination.sim.fast.perception import FastBallTracker, pack_perception, pack_tracker
from coordination.sim.fast.referee import pack_referee, quiet_inputs
from coordination.sim.fast.walk import pack_walk
from coordination.sim.fast.world import STILL, TARGET, VELOCITY, Bodies
from coordination.sim.world import WorldState

_TALKING_STATES = frozenset(("READY", "SET", "PLAYING"))  # as Match's


class _Frame:
    """What one frame's robots share while they decide."""

    def __init__(self, now: float, talking: bool, frames: list, fallen: list, inbox: dict,
                 kicks: list[int]) -> None:  # fmt: skip
        self.now, self.talking, self.frames, self.fallen, self.inbox = (
            now, talking, frames, fallen, inbox)  # fmt: skip
        self.due: list[list[bool] | None] = [None, None]
        self.left = [0.0, 0.0]
        self.kicks = kicks


class FastFrame:
    """Plays ``match``'s frames. Made in ``Match.reset`` before the referee's first actions:
    it moves the per-robot state of the world (commands, fallen and busy clocks), the
    perception (pose errors), the referee (penalty clocks) and a ``FastBallTracker`` into
    the blocks of ``coordination.sim.fast.arrays.Blocks``; their own methods keep writing
    them there. ``Match._state`` and ``Match._estimate`` are views of the blocks: the next
    frame overwrites them (a ``Snapshot`` copies what it shows)."""

    def __init__(self, match) -> None:  # type: ignore[no-untyped-def]
        self.m = match
        w, n = match.world, match.n
        b = self.b = fa.Blocks(n)
        self.P, self.F, self.I = b.P, b.F, b.I
        self.fallen = np.zeros(n, dtype=np.bool_)
        self.s = b["scalars"]
        b["referee"][:] = pack_referee(match.referee)
        b["perception"][:] = pack_perception(match.perception.config)
        old = match.tracker
        b["tracker"][:] = pack_tracker(old.config, old._bounds)
        b["walk"][:] = pack_walk(w.limits)
        for name in ("command", "fallen_until", "busy_until"):
            b[name][:] = getattr(w, name)
            setattr(w, name, b[name])
        b["pose_error"][:] = match.perception.pose_error
        match.perception.pose_error = b["pose_error"]
        b["penalized"][:] = match.referee.penalized_until
        match.referee.penalized_until = b["penalized"]
        match.tracker = FastBallTracker(n, old._bounds, old.config)
        match.tracker.use(b["ball_xy"], b["velocity_xy"], b["seen_at"], b["frames"])
        self.drive_rows = np.asarray(w._drive_rows, dtype=np.int64)
        self.bodies = Bodies(w)
        w.step_space = self.bodies.step
        self._normal, self._uniform = np.zeros((n, 3)), np.zeros((n, 3))  # drawn into
        self.s[fa.S_DT] = match.decision_dt
        self._quiet: tuple | None = None
        self._views = b["views"]
        self._listed: list[list[float]] | None = None
        # Per team network: the robots' indices by receiver slot (for delivery).
        self._receivers = [
            None if net is None else {k: match._index[(t, p)] for k, p in enumerate(net._players)}
            for t, net in enumerate(match.networks)
        ]
        b["records"][:] = w._records
        b["bodies"][:] = w._bodies
        b["teams"][:] = [s.team for s in match.robots]
        self.numbers = [s.number for s in match.robots]
        match.networks = [None if net is None else FastNetwork.of(net) for net in match.networks]
        self.timelines = [bool(t.loss_changes) for t in match.scenario.teams]
        self.team_rows = [[i for i, s in enumerate(match.robots) if s.team == t] for t in (0, 1)]
        self.banks = [self._bank_of(rows) for rows in self.team_rows]
        self.slots = [
            None if net is None else net.slot[s.number]
            for s, net in ((s, match.networks[s.team]) for s in match.robots)
        ]
        self._attach()
        self.ws = WorldState(b["poses"], b["velocities"], b["ball"], b["ball_velocity"])
        self._on_key: tuple[bool, ...] | None = None

    def _bank_of(self, rows: list[int]):  # type: ignore[no-untyped-def]
        """The one bank every controller of ``rows`` belongs to (a ``TeamBank`` of compiled
        brains, a ``coordination.sim.fast.opponents.SimpleBank`` of simple opponents), or
        None."""
        banks = {id(b): b for b in (getattr(self.m.controllers[i], "bank", None) for i in rows)}
        if len(banks) != 1:
            return None
        (bank,) = banks.values()
        return bank

    def step(self) -> bool:
        """``Match.step`` after its checks."""
        m = self.m
        t0 = time.perf_counter()
        now = m.frame * m.decision_dt
        m.time = now
        unexpected = self._judge(now)
        if unexpected is None:
            m._state = self._read()
            m.done = True
            m._wall += time.perf_counter() - t0
            return True
        state_now = m.referee.state
        m._estimate = self.b["estimate"]
        inbox = self._deliver(now)
        kicked = self._decide(now, state_now, unexpected, inbox)
        self._drive(kicked)
        world = m.world
        for _ in range(m.physics_substeps):
            world.step(m.physics_dt)
        return m._end_frame(state_now, self.ages, self.ws.poses, self.ws, t0)

    def _records(self) -> np.ndarray:
        return self.bodies.read()

    def _read(self) -> WorldState:
        """``World.state``, into the blocks."""
        fa.read(self.P, self.F, self.I, self._records())
        return self.ws

    def _sync_on(self) -> None:
        key = tuple(self.m.world.on_field)
        if key != self._on_key:  # who is on the field changes only now and then
            self._on_key = key
            self.b["on"][:] = key

    def _judge(self, now: float) -> bool | None:
        """``Match._judge`` and ``Match._perceive``: the compiled frame start; on a frame
        where the referee or a ball placement acts, the reference's own ``_judge`` between
        the world read and perception. Returns whether the ball went out or a robot was
        penalised (None once FINISHED)."""
        m = self.m
        if now >= m.referee.match_seconds:  # the final whistle: no frame is played
            m._judge(now)
            return None
        s = self.s
        s[fa.S_NOW] = now
        s[fa.S_WORLD_TIME] = m.world.time
        if self._quiet is None:  # the referee's state changes only in its update
            self._quiet = quiet_inputs(m.referee)
            s[fa.S_CODE : fa.S_ILL1 + 1] = self._quiet
        if self._on_key is None:  # who is on the field changes only when the referee acts
            self._sync_on()
        # The reference's normal(0, 1, (n, 3)) then random((n, 3)), drawn into arrays kept
        # for it (``observe`` reads standard normals as normal(0, 1) to the bit).
        rng = m.perception._rng
        normal, uniform = self._normal, self._uniform
        rng.standard_normal(out=normal)
        rng.random(out=uniform)
        placing = m._placements and m._placements[0].at_s <= now
        rec = self._records()
        unexpected = False
        if placing or not fa.start(self.P, self.F, self.I, self.fallen, rec, normal, uniform, True):
            ws, unexpected = m._judge(now)
            self._quiet = None  # the referee has looked (and may have changed its state)
            if ws is None:
                return None
            self._sync_on()
            b = self.b
            b["poses"][:] = ws.poses
            b["velocities"][:] = ws.velocities
            b["ball"][:] = ws.ball
            b["ball_velocity"][:] = ws.ball_velocity
            fa.start(self.P, self.F, self.I, self.fallen, rec, normal, uniform, False)
        self._listed = None
        self.ages = self._views[:, 5].tolist()
        return unexpected

    @property
    def views(self) -> list[list[float]]:
        """This frame's views (``b["views"]``: x, y, heading, ball x, ball y in each robot's
        team frame, then the ball's age) as lists, made when first asked (a team of
        compiled brains reads the block itself)."""
        listed = self._listed
        if listed is None:
            listed = self._listed = self._views.tolist()
        return listed

    def _deliver(self, now: float) -> dict[int, list[bytes]]:
        """``Match._deliver`` on ``FastNetwork.deliver_into`` (a team without scheduled loss
        changes has no timeline to look at)."""
        m = self.m
        inbox: dict[int, list[bytes]] = {}
        m._delivered = delivered = []
        m._sent = []
        for t, net in enumerate(m.networks):
            if net is None:
                continue
            if self.timelines[t]:
                m._timeline(t, net, now)
            net.deliver_into(now, t, self._receivers[t], inbox, delivered)
        return inbox

    def _decide(self, now, state_now, unexpected, inbox) -> bool:
        """``Match._decide`` up to the walk: every robot's controller in robot order, the
        sends in the same order; the walk targets go to the blocks, the kicks after the loop
        (in robot order: nothing in the loop reads what a kick changes). A team whose robots
        are all compiled brains of one bank (``coordination.sim.fast.brains.TeamBank``) or
        all compiled simple opponents (``coordination.sim.fast.opponents.SimpleBank``)
        decides in one call. Returns whether a kick happened."""
        m = self.m
        games = m._game_fields(now, state_now, unexpected)
        talking = state_now in _TALKING_STATES
        on_field = m.world.on_field
        kicks: list[int] = []
        frame = None
        for team, rows in enumerate(self.team_rows):
            bank, net = self.banks[team], m.networks[team]
            if bank is not None:
                kicks += self._bank(team, bank, net, games[team], inbox, on_field, now, talking)
                continue
            on = []
            for i in rows:
                if on_field[i]:
                    on.append(i)
                else:
                    m.decisions[i] = None
                    self.b["mode"][i] = STILL
            if not on:
                continue
            if frame is None:
                frame = _Frame(now, talking, self.b["frames"].tolist(), self.fallen.tolist(),
                               inbox, kicks)  # fmt: skip
            frame.due[team] = None if net is None or not talking else net.due_now(now).tolist()
            frame.left[team] = 0.0 if net is None else net.budget_left
            self._each(team, on, GameInfo(*games[team]), frame)
        kicked = False
        for i in kicks:
            if m.world.kick(i):
                m.kicks += 1
                kicked = True
        return kicked

    def _each(self, team: int, on: list[int], game, frame: _Frame) -> None:
        """The robots ``on`` of ``team``, one controller step each."""
        m = self.m
        controllers, views, slots, due = m.controllers, self.views, self.slots, frame.due[team]
        net = m.networks[team]
        for i in on:
            x, y, h, bx, by, age = views[i]
            p = Perceived((x, y, h), (bx, by), age, frame.frames[i], frame.fallen[i])
            may_send = frame.talking and net is not None and due[slots[i]] and frame.left[team] > 0
            out = controllers[i].step(Inputs(p, tuple(frame.inbox.get(i, ())), game, may_send))
            self._act(i, team, out, may_send, frame)

    def _bank(self, team: int, bank, net, game, inbox, on_field, now, talking) -> list[int]:
        """The robots of ``team`` on the field, all compiled brains of ``bank``, in one call
        that also does what ``_act`` does but the sending (it answers what each controller's
        ``step`` would, in robot order); ``game``: the team's ``GameInfo`` fields. Returns
        the robots that kick."""
        due = net.due_now(now) if talking and net is not None else None
        left = 0.0 if net is None else net.budget_left
        _, sent, kicks = bank.decide(game, inbox, on_field, due, left, talking)
        if sent:
            m, numbers = self.m, self.numbers
            for i, payload in sent:
                number = numbers[i]
                net.transmit(number, now, payload)
                m._sent.append((team, number))
        return kicks

    def _attach(self) -> None:
        """``Match.decisions`` made only when read for banked robots, and each bank bound
        to the blocks it reads and writes."""
        m, b = self.m, self.b
        m.decisions = self.decisions = Decisions(m.n)
        for bank, rows in zip(self.banks, self.team_rows, strict=True):
            if bank is not None:
                members = [(i, m.controllers[i].slot, self.slots[i] or 0) for i in rows]
                bank.attach(members, b["views"], b["frames"], self.fallen, b["on"], b["mode"],
                            b["asked"], self.decisions)  # fmt: skip

    def _act(self, i: int, team: int, out, may_send: bool, frame: _Frame) -> None:
        """Robot ``i``'s output: its decision, its walk target, its kick, its packet."""
        m = self.m
        m.decisions[i] = out.decision
        mode = self.b["mode"]
        if out.velocity is not None:
            mode[i] = VELOCITY
            self.b["asked"][i] = out.velocity
        elif out.target is None:
            mode[i] = STILL
        else:
            mode[i] = TARGET
            self.b["asked"][i] = out.target
        if out.kick:
            frame.kicks.append(i)
        if may_send and out.message is not None:
            number = self.numbers[i]
            m.networks[team].transmit(number, frame.now, out.message)
            frame.left[team] -= 1
            m._sent.append((team, number))

    def _drive(self, kicked: bool) -> None:
        """``Match._walk`` and ``World.drive`` for every robot in one call."""
        w = self.m.world
        if kicked:
            bv = w.ball_body.velocity
            self.s[fa.S_BVX], self.s[fa.S_BVY] = bv.x, bv.y
        fa.finish(self.P, self.F, self.I, self.drive_rows, w._drive, kicked)
        self.bodies.write()
