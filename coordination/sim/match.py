"""A simulated match: two teams of robots, each deciding from its own world model and the
messages the team network delivered to it, in a pymunk world judged by a referee.

The contract is Gymnasium's, without actions (the robots act for themselves):

    match = Match(scenario)
    snap = match.reset(seed)      # one numpy Generator from which every random thing flows
    while not match.step():       # one decision frame; True once the match is FINISHED
        draw(match.snapshot())
    report = match.report()

``run()`` does the loop as fast as it can (headless); a live view calls ``step()`` at its own
pace, reads ``snapshot()`` and may turn the network knobs (``set_loss``, ``set_breakdown``,
``set_deaf``, ``set_mute``) in between.

One frame: the referee looks and acts; every robot perceives (its own noisy sighting and pose
estimate); the networks deliver what has arrived; every robot on the field decides and, when
its network allows, sends its report; the walk turns targets into commands; physics runs a
fixed number of steps. Same scenario, same seed: the same match, frame for frame.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import replace
from typing import IO

import numpy as np

import coordination.sim.fast as sim_fast
import coordination.sim.fast.frame as fast_frame
from coordination.brain import Decision, GameInfo, Perceived, PlaybookBrain
from coordination.sim.controller import (
    BrainController,
    Controller,
    Controllers,
    Inputs,
    TeamDecoder,
)
from coordination.sim.fast.brains import fast_brain
from coordination.sim.fast.opponents import fast_simple
from coordination.sim.metrics import TEAM_NAMES, Metrics
from coordination.sim.network import Network
from coordination.sim.opponents import SimpleBrain
from coordination.sim.perception import BallTracker, Perception, PerceptionConfig
from coordination.sim.referee import (
    FINISHED,
    PLAYING,
    PlaceBall,
    PlaceRobot,
    Referee,
    RefereeConfig,
    RemoveRobot,
    ScheduledPenalty,
)
from coordination.sim.replay import ReplayLog, RobotView, Snapshot
from coordination.sim.scenario import Scenario, TeamSpec
from coordination.sim.skills import SIM_SKILLS
from coordination.sim.walk import NAO_WALK, walk_command
from coordination.sim.world import RobotSpec, World, WorldConfig
from coordination.situational import backup_position
from playbook.runtime import wrap_angle

_TALKING_STATES = frozenset(("READY", "SET", "PLAYING"))  # SPL counts messages only then
_STILL = (0.0, 0.0, 0.0)


def team_brain_config(team: TeamSpec):
    """The team's brain settings with the send policy and rate its network config names: what
    every robot of the team decides by, in process or as an agent process."""
    net = team.network
    return replace(team.brain, send_policy=net.policy, send_rate_hz=net.send_rate_hz)


class Match:
    """One match of a scenario. ``record``: keep a replay log of every decision frame, in
    memory (``replay.frames``), or streamed to ``replay_to`` (a text stream) when given."""

    def __init__(
        self,
        scenario: Scenario,
        *,
        record: bool = False,
        replay_to: IO[str] | None = None,
        world_config: WorldConfig | None = None,
        controllers: Controllers | None = None,
    ) -> None:
        """``controllers``: who decides for which robot, ``(team, number) -> factory``, made
        afresh at every reset; a robot not named gets its team's default (the playbook brain,
        or the opponent its scenario names)."""
        self.scenario = scenario
        self._factories = dict(controllers or {})
        self.record = record or replay_to is not None
        self._replay_to = replay_to
        self.world_config = world_config or WorldConfig()
        m = scenario.match
        self.decision_dt = 1.0 / m.decision_hz
        self.physics_substeps = m.physics_hz // m.decision_hz
        self.physics_dt = 1.0 / m.physics_hz
        self.replay: ReplayLog | None = None
        self._reset_done = False

    # -- set-up -----------------------------------------------------------------------------

    def reset(self, seed: int | None = None) -> Snapshot:
        """Start the match afresh; ``seed`` defaults to the scenario's."""
        sc = self.scenario
        self.seed = sc.seed if seed is None else int(seed)
        children = np.random.SeedSequence(self.seed).spawn(5)
        rngs = [np.random.default_rng(c) for c in children]
        field = sc.field
        specs = [RobotSpec(t, n) for t, team in enumerate(sc.teams) for n in team.players]
        self.robots = tuple(specs)
        n = len(specs)
        self.n = n
        self._index = {(s.team, s.number): i for i, s in enumerate(specs)}
        self.world = World(field, specs, rngs[0], self.world_config, NAO_WALK)
        pconf = replace(PerceptionConfig(), **dict(sc.perception))
        self.perception = Perception(n, pconf, rngs[1])
        self.tracker = BallTracker(n, (field.carpet.x_max, field.carpet.y_max))
        self.referee = self._referee(rngs[2])
        self.networks: list[Network | None] = []
        for t, team in enumerate(sc.teams):
            if team.policy == "playbook":
                self.networks.append(
                    Network(team.network, rngs[3 + t], team.players, sc.match.seconds)
                )
            else:
                self.networks.append(None)
        self._base_loss = [t.network.loss for t in sc.teams]
        self._loss_now = list(self._base_loss)
        self.controllers: list[Controller] = self._controllers()
        self._backup_xy = [self._backup_spot(s) for s in specs]
        self.metrics = Metrics([s.team for s in specs], [s.number for s in specs])
        self._placements = sorted(sc.ball_placements, key=lambda b: b.at_s)
        self.frame = 0
        self.time = 0.0
        self.done = False
        self.decisions: list[Decision | None] = [None] * n
        self._sent: list[tuple[int, int]] = []
        self._delivered: list[tuple[int, int, int]] = []
        self._events_seen = 0
        self._active_numbers: list[tuple[int, ...] | None] = [None, None]
        self._active_sets: list[frozenset[int]] = [frozenset(), frozenset()]
        self._on_key: tuple[bool, ...] | None = None
        self._active_pair: tuple[frozenset[int], frozenset[int]] = (frozenset(), frozenset())
        self.kicks = 0
        self._fast = fast_frame.FastFrame(self) if sim_fast.ENABLED else None  # fast frames
        self._apply(self.referee.start())
        self._state = self.world.state()
        self._estimate = [tuple(p) for p in self._state.poses.tolist()]
        self.replay = None
        if self.record:
            self.replay = ReplayLog(out=self._replay_to, header={
                "scenario": sc.name, "seed": self.seed, "field": field.name,
                "decision_hz": sc.match.decision_hz,
                "robots": [[s.team, s.number] for s in specs],
            })  # fmt: skip
        self._wall = 0.0
        self._reset_done = True
        return self.snapshot()

    def _referee(self, rng: np.random.Generator) -> Referee:
        sc, m = self.scenario, self.scenario.match
        goalies = tuple(
            (t.playbook.goalie_number if t.playbook is not None and t.playbook.goalie else 1)
            for t in sc.teams
        )
        return Referee(
            sc.field, list(self.robots), goalies, rng, m.seconds,
            RefereeConfig(
                initial_seconds=m.initial_seconds, ready_seconds=m.ready_seconds,
                set_seconds=m.set_seconds, penalty_seconds=m.penalty_seconds,
                goal_box_limit=m.goal_box_limit,
                penalize_illegal_defender=m.penalize_illegal_defender,
            ),
            penalties=[
                ScheduledPenalty(self._index[(p.team, p.player)], p.at_s, p.seconds)
                for p in sc.penalties
            ],
            robot_radius_m=self.world_config.robot_radius_m,
        )  # fmt: skip

    def _controllers(self) -> list[Controller]:
        """Every robot's controller: the caller's where it named one, else the team's own
        (the playbook brain, with one packet decoder per team, or the scenario's opponent)."""
        sc = self.scenario
        decoders = [TeamDecoder(0), TeamDecoder(1)]
        out: list[Controller] = []
        for s in self.robots:
            factory = self._factories.get((s.team, s.number))
            team = sc.teams[s.team]
            if factory is not None:
                out.append(factory(s.team, s.number))
            elif team.policy == "playbook":
                assert team.playbook is not None
                config = team_brain_config(team)
                numbers = [r.number for r in self.robots if r.team == s.team]
                fast = fast_brain(s.team, s.number, team.playbook, config, decoders[s.team],
                                  numbers)  # fmt: skip
                brain = None if fast is not None else PlaybookBrain(
                    s.team, s.number, team.playbook, config, skills=SIM_SKILLS
                )  # fmt: skip
                out.append(fast if brain is None else BrainController(brain, decoders[s.team]))
            else:
                simple = SimpleBrain(s.team, s.number, sc.field, len(team.players))
                fast_opp = fast_simple(simple, decoders[s.team])  # None off the fast path
                out.append(fast_opp or BrainController(simple, decoders[s.team]))
        return out

    def _backup_spot(self, s: RobotSpec) -> tuple[float, float] | None:
        """Where a field player of a playbook team goes in the fail-safe, world frame (None
        for the goalie and for a team without a playbook)."""
        pb = self.scenario.teams[s.team].playbook
        if pb is None or self.scenario.teams[s.team].policy != "playbook":
            return None
        if pb.goalie is not None and s.number == pb.goalie_number:
            return None
        bx, by = backup_position(s.number, self.scenario.field)
        return (bx * self._sign_of(s.team), by * self._sign_of(s.team))

    @staticmethod
    def _sign_of(team: int) -> float:
        return 1.0 if team == 0 else -1.0

    def close(self) -> None:
        """Nothing to release; here for the Gymnasium shape (and ``with``)."""

    def __enter__(self) -> Match:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- knobs for a live view ----------------------------------------------------------------

    def _net(self, team: int) -> Network:
        net = self.networks[team]
        if net is None:
            raise ValueError(f"the {TEAM_NAMES[team]} team plays without a network")
        return net

    def set_loss(self, p: float, team: int = 0) -> None:
        self._net(team).set_loss(p)
        self._base_loss[team] = self._loss_now[team] = p

    def set_breakdown(self, on: bool, team: int = 0) -> None:
        self._net(team).set_breakdown(on)

    def set_deaf(self, player: int, on: bool, team: int = 0) -> None:
        self._net(team).set_deaf(player, on)

    def set_mute(self, player: int, on: bool, team: int = 0) -> None:
        self._net(team).set_mute(player, on)

    # -- one decision frame -------------------------------------------------------------------

    def step(self) -> bool:
        """Advance one decision frame; True when the match is over."""
        if not self._reset_done:
            raise RuntimeError("call reset() before step()")
        if self.done:
            return True
        if self._fast is not None:
            return self._fast.step()
        t0 = time.perf_counter()
        now = self.frame * self.decision_dt
        self.time = now
        ws, unexpected = self._judge(now)
        if ws is None:
            # The final whistle ends the match at this instant: no frame is played.
            self._state = self.world.state()
            self.done = True
            self._wall += time.perf_counter() - t0
            return True
        state = self.referee.state
        dt = self.decision_dt
        poses = [tuple(p) for p in ws.poses.tolist()]
        fallen = self.world.fallen()
        ages = self._perceive(now, poses, fallen, (float(ws.ball[0]), float(ws.ball[1])))
        inbox = self._deliver(now)
        commands = self._decide(now, state, unexpected, inbox, fallen, ages)
        self.world.drive(commands, dt, [p[2] for p in poses])
        for _ in range(self.physics_substeps):
            self.world.step(self.physics_dt)
        return self._end_frame(state, ages, poses, ws, t0)

    def _end_frame(self, state: str, ages, poses, ws, t0: float) -> bool:
        """A played frame's metrics, replay record and clocks (the fast frame ends here
        too); returns False (the match goes on)."""
        if state == PLAYING:
            self.metrics.frame(self.decision_dt, self.decisions, ages, poses, self._backup_xy)
        else:
            self.metrics.not_playing()
        self._state = ws
        if self.replay is not None:
            self.replay.add(self.snapshot())
        self.frame += 1
        self._wall += time.perf_counter() - t0
        return False

    def _judge(self, now: float):
        """The referee looks and acts, and the scenario's ball placements fall due. Returns
        the world state to play this frame from (None once FINISHED) and whether the ball went
        out or a robot was penalised this frame."""
        world, ref = self.world, self.referee
        ws = world.state()
        last = world.last_touch
        acts = ref.update(now, self.decision_dt, ws, world.on_field,
                          None if last is None else self.robots[last].team)  # fmt: skip
        while self._placements and self._placements[0].at_s <= now:
            b = self._placements.pop(0)
            acts.append(PlaceBall(b.x, b.y))
        if acts:
            self._apply(acts)
            ws = world.state()
        if ref.state == FINISHED:
            return None, False
        unexpected = False
        for e in ref.events[self._events_seen :]:
            unexpected |= e.kind in ("ball_out", "penalty")
        self._events_seen = len(ref.events)
        return ws, unexpected

    def _perceive(self, now: float, poses: list, fallen: list, ball: tuple[float, float]):
        """Every robot's own sighting and pose estimate; returns the ball estimates' ages."""
        on_field = self.world.on_field
        can_see = [o and not f for o, f in zip(on_field, fallen, strict=True)]
        obs = self.perception.observe(poses, can_see, on_field, ball, self.decision_dt)
        self.tracker.update(now, self.decision_dt, obs)
        self._estimate = obs.pose_estimate
        return self.tracker.age(now)

    def _deliver(self, now: float) -> dict[int, list[bytes]]:
        """What the networks deliver at ``now``, by receiving robot's index."""
        inbox: dict[int, list[bytes]] = {}
        self._delivered = []
        self._sent = []
        for t, net in enumerate(self.networks):
            if net is None:
                continue
            self._timeline(t, net, now)
            for d in net.deliver(now):
                inbox.setdefault(self._index[(t, d.receiver)], []).append(d.payload)
                self._delivered.append((t, d.sender, d.receiver))
        return inbox

    def _games(self, now: float, state: str, unexpected: bool) -> list[GameInfo]:
        return [GameInfo(*g) for g in self._game_fields(now, state, unexpected)]

    def _game_fields(self, now: float, state: str, unexpected: bool) -> list[tuple]:
        """Each team's ``GameInfo`` as the tuple of its fields (a team of compiled brains
        reads them so, without a ``GameInfo`` made)."""
        on_field = self.world.on_field
        on_key = tuple(on_field)
        if on_key != self._on_key:  # who is on the field changes only now and then
            self._on_key = on_key
            self._active_pair = (self._active_now(0, on_field), self._active_now(1, on_field))
        active = self._active_pair
        since = self.referee.since_kickoff(now)
        kickoff = self.referee.kickoff_team
        return [
            (now, state, since, kickoff == t, active[t], unexpected, *self._budget_info(t, now))
            for t in (0, 1)
        ]

    def _budget_info(self, team: int, now: float) -> tuple[float, float]:
        """(messages the team may still send, game seconds left): what the game controller
        tells the robots."""
        net = self.networks[team]
        if net is None:
            return math.inf, math.inf
        return net.budget_remaining, net.seconds_left(now)

    def _decide(self, now, state, unexpected, inbox, fallen, ages) -> list:
        """Every robot on the field decides through its controller and, when its network
        allows, sends; returns the walk commands."""
        games = self._games(now, state, unexpected)
        talking = state in _TALKING_STATES
        on_field = self.world.on_field
        est, balls = self._estimate, self.tracker.ball
        frames_seen = self.tracker.frames_seen
        decisions, networks, robots, sent = self.decisions, self.networks, self.robots, self._sent
        commands = []
        for i, controller in enumerate(self.controllers):
            if not on_field[i]:
                decisions[i] = None
                commands.append(_STILL)
                continue
            # The away team sees the field turned round: its own frame is the world's rotated
            # by half a turn.
            team, number = robots[i].team, robots[i].number
            pose_est = est[i]
            x, y, h = pose_est
            bx, by = balls[i]
            if team == 1:
                x, y, h, bx, by = -x, -y, wrap_angle(h + math.pi), -bx, -by
            p = Perceived((x, y, h), (bx, by), ages[i], frames_seen[i], fallen[i])
            net = networks[team]
            may_send = talking and net is not None and net.should_send(number, now)
            out = controller.step(Inputs(p, tuple(inbox.get(i, ())), games[team], may_send))
            decisions[i] = out.decision
            commands.append(self._walk(team, pose_est, out))
            if out.kick and self.world.kick(i):
                self.kicks += 1
            if may_send and out.message is not None:
                net.send(number, now, out.message)
                sent.append((team, number))
        return commands

    @staticmethod
    def _walk(team: int, pose_est, out):
        """The walk command for a controller's output; the robot walks by where it believes
        it is."""
        if out.velocity is not None:
            return out.velocity
        if out.target is None:
            return _STILL
        target = out.target
        if team == 1:
            tx, ty, th = target
            target = (-tx, -ty, th + math.pi)
        return walk_command(pose_est, target, NAO_WALK)

    def _active_now(self, team: int, on_field: list[bool]) -> frozenset[int]:
        """The player numbers of ``team`` on the field; the same object while that holds, so
        that a brain can tell at a glance that nothing changed."""
        numbers = tuple(
            s.number for s, on in zip(self.robots, on_field, strict=True) if on and s.team == team
        )
        if numbers != self._active_numbers[team]:
            self._active_numbers[team] = numbers
            self._active_sets[team] = frozenset(numbers)
        return self._active_sets[team]

    def _timeline(self, team: int, net: Network, now: float) -> None:
        """Loss changes the scenario schedules for this team."""
        loss = self._base_loss[team]
        for c in self.scenario.teams[team].loss_changes:
            if c.start_s <= now < c.end_s:
                loss = c.loss
        if loss != self._loss_now[team]:
            net.set_loss(loss)
            self._loss_now[team] = loss

    def _apply(self, acts) -> None:
        world = self.world
        for a in acts:
            if isinstance(a, PlaceBall):
                world.place_ball(a.x, a.y)
                world.last_touch = None
            elif isinstance(a, PlaceRobot):
                world.place_robot(a.robot, a.x, a.y, a.heading)
            elif isinstance(a, RemoveRobot):
                world.remove_robot(a.robot)
                self.tracker.forget(a.robot)

    # -- running and reporting -------------------------------------------------------------------

    def run(self, progress: Callable[[float, float], None] | None = None) -> dict:
        """Play the whole match headless (reset first if needed); ``progress(done_s,
        total_s)`` is called about once per simulated second. Returns the report."""
        if not self._reset_done:
            self.reset()
        total = self.scenario.match.seconds
        every = max(1, int(round(1.0 / self.decision_dt)))
        while not self.step():
            if progress is not None and self.frame % every == 0:
                progress(self.time, total)
        if progress is not None:
            progress(total, total)
        return self.report()

    def play(
        self,
        on_frame: Callable[[Snapshot], None],
        *,
        speed: float = 1.0,
        should_stop: Callable[[], bool] | None = None,
        clock: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> dict:
        """Real-time mode: step at ``speed`` times real time (reset first if needed), handing
        every frame's snapshot to ``on_frame``; stops at the end of the match or when
        ``should_stop()`` says so. A frame that takes too long is not made up for: the match
        falls behind rather than skipping frames. Returns the report so far."""
        if not speed > 0:
            raise ValueError(f"speed must be positive, got {speed}")
        if not self._reset_done:
            self.reset()
        start, first = clock(), self.frame
        while not (should_stop is not None and should_stop()):
            if self.step():
                break
            on_frame(self.snapshot())
            due = start + (self.frame - first) * self.decision_dt / speed
            wait = due - clock()
            if wait > 0:
                sleep(wait)
            elif wait < -0.5:
                start, first = clock(), self.frame  # fell behind: carry on from here
        return self.report()

    def snapshot(self) -> Snapshot:
        ws = self._state
        ref = self.referee
        penalized = ref.penalized(self.time)
        fallen = self.world.fallen()
        seen = [math.isfinite(t) for t in self.tracker.last_seen]
        robots = []
        for i, s in enumerate(self.robots):
            d = self.decisions[i]
            target = None
            if d is not None:
                x, y, h = d.target
                if s.team == 1:
                    x, y, h = -x, -y, h + math.pi
                target = (x, y, wrap_angle(h + math.pi))
            robots.append(RobotView(
                team=s.team, number=s.number,
                pose=tuple(float(v) for v in ws.poses[i]),
                pose_estimate=tuple(float(v) for v in self._estimate[i]),
                ball_estimate=tuple(float(v) for v in self.tracker.ball[i]) if seen[i] else None,
                role=d.role if d else "", sub_role=d.sub_role if d else "",
                formation=d.formation if d else "", chasing=bool(d and d.chasing),
                backup=bool(d and d.backup), fallen=bool(fallen[i]),
                penalized=bool(penalized[i]), target=target,
                chase_time=d.chase_time if d else math.inf,
                fsa_state=getattr(self.controllers[i], "fsa_state", ""),
            ))  # fmt: skip
        return Snapshot(
            frame=self.frame, time=self.time, state=ref.state,
            score=(ref.score[0], ref.score[1]),
            ball=(float(ws.ball[0]), float(ws.ball[1])),
            robots=tuple(robots), sent=tuple(self._sent), delivered=tuple(self._delivered),
        )  # fmt: skip

    def report(self) -> dict:
        """The scenario's measures (see ``coordination.sim.metrics``), JSON-ready. Every value
        but ``wall_seconds`` and ``realtime_factor`` depends only on scenario and seed."""
        ref = self.referee
        sim_seconds = self.frame * self.decision_dt
        wall = self._wall
        messages: dict = {"sent": 0, "delivered": 0, "dropped": 0}
        for t, net in enumerate(self.networks):
            st = net.stats if net is not None else None
            row = {
                "sent": st.sent if st else 0,
                "delivered": st.delivered if st else 0,
                "dropped": st.dropped if st else 0,
                "refused": st.refused if st else 0,
                "in_flight": st.in_flight if st else 0,
            }
            messages[TEAM_NAMES[t]] = row
            for k in ("sent", "delivered", "dropped"):
                messages[k] += row[k]
        summary = self.metrics.summary()
        events = ref.events
        report = {
            "scenario": self.scenario.name,
            "seed": self.seed,
            "sim_seconds": sim_seconds,
            "playing_seconds": self.metrics.playing_seconds,
            "wall_seconds": wall,
            "realtime_factor": sim_seconds / wall if wall > 0 else math.inf,
            "goals": {TEAM_NAMES[t]: ref.score[t] for t in (0, 1)},
            "chasers": summary["chasers"],
            "one_chaser_ball_known": summary["one_chaser_ball_known"],
            "role_switches_per_minute": summary["role_switches_per_minute"],
            "formation_role_switches_per_minute": summary["formation_role_switches_per_minute"],
            "role_switch_pairs": summary["role_switch_pairs"],
            "illegal_defender_seconds": {
                TEAM_NAMES[t]: ref.illegal_defender_seconds[t] for t in (0, 1)
            },
            "messages": messages,
            "backup_position_seconds": summary["backup_position_seconds"],
            "backup_reached": summary["backup_reached"],
            "formation_seconds": summary["formation_seconds"],
            "penalties": sum(1 for e in events if e.kind == "penalty"),
            "ball_out": sum(1 for e in events if e.kind == "ball_out"),
            "falls": self.world.falls,
            "kicks": self.kicks,
        }
        return _rounded(report)


def _rounded(value):
    """Floats to 6 decimals, so that reports compare as text."""
    if isinstance(value, float):
        return round(value, 6) if math.isfinite(value) else value
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_rounded(v) for v in value]
    return value


def report_json(report: dict) -> str:
    """The report as the text ``playbook simulate --json`` writes."""
    return json.dumps(report, indent=2, sort_keys=False) + "\n"
