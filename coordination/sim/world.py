"""The physical world, top-down, in pymunk: the carpet with its boundary, two goals with
posts and nets, a ball with rolling friction, and robots driven by omnidirectional walk
commands that fall over when they run into each other hard.

Coordinates are the world frame: the field frame of the home team (+x toward the away goal).
Robots are rows 0..n-1 of every array. Positions and velocities are read and written for all
bodies at once through ``pymunk.batch``: per-body attribute access costs microseconds, and a
match does it hundreds of thousands of times.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pymunk
import pymunk.batch as batch

from coordination.sim.walk import NAO_WALK, Command, WalkLimits, limit_command
from playbook.field import FieldGeometry

_ROBOT, _BALL, _STATIC = 1, 2, 3
_BALL_CATEGORY = 0b01
_ROBOT_CATEGORY = 0b10
_STATE_FIELDS = (
    batch.BodyFields.BODY_ID
    | batch.BodyFields.POSITION
    | batch.BodyFields.ANGLE
    | (batch.BodyFields.VELOCITY)
)
_DRIVE_FIELDS = batch.BodyFields.VELOCITY | batch.BodyFields.ANGULAR_VELOCITY
_STILL = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class WorldConfig:
    """Physical constants. Masses in kg, lengths in m, speeds in m/s, times in s.

    ball_decel_mps2: rolling friction as a constant deceleration (carpet).
    fall_closing_speed_mps: robots meeting faster than this (along the contact normal) may
        fall; fall_probability: the chance each of them does.
    kick_reach_m: how far in front of the robot's edge the ball may be for a kick;
        kick_half_angle_rad: how far off the robot's nose.
    kick_seconds: the robot stands still this long while kicking.
    """

    robot_radius_m: float = 0.15
    robot_mass_kg: float = 5.0
    ball_mass_kg: float = 0.045
    ball_decel_mps2: float = 0.5
    ball_elasticity: float = 0.8
    post_elasticity: float = 0.8
    wall_elasticity: float = 0.5
    robot_elasticity: float = 0.4
    fall_closing_speed_mps: float = 0.45
    fall_probability: float = 0.5
    get_up_seconds: float = 3.0
    kick_speed_mps: float = 2.5
    kick_reach_m: float = 0.10
    kick_half_angle_rad: float = 0.5
    kick_seconds: float = 0.5
    kick_direction_noise_rad: float = 0.08
    solver_iterations: int = 6


@dataclass(frozen=True)
class RobotSpec:
    """One robot: team 0 (home, attacking +x) or 1 (away), and its player number."""

    team: int
    number: int


@dataclass(frozen=True)
class WorldState:
    """All bodies at one instant, world frame. poses (n, 3): x, y, heading; velocities (n, 2);
    ball (2,) and ball_velocity (2,)."""

    poses: np.ndarray
    velocities: np.ndarray
    ball: np.ndarray
    ball_velocity: np.ndarray


class World:
    """The pymunk space and the robots' bodily state (fallen, kicking, off the field)."""

    def __init__(
        self,
        field: FieldGeometry,
        robots: Sequence[RobotSpec],
        rng: np.random.Generator,
        config: WorldConfig = WorldConfig(),
        limits: WalkLimits = NAO_WALK,
    ) -> None:
        self.field = field
        self.robots = tuple(robots)
        self.config = config
        self.limits = limits
        self._rng = rng
        n = len(self.robots)
        self.n = n
        self.time = 0.0
        self.fallen_until = [-math.inf] * n
        self.busy_until = [-math.inf] * n  # kicking
        self.on_field = [False] * n  # robots enter with ``place_robot``
        self.command: list[Command] = [(0.0, 0.0, 0.0)] * n  # as applied, robot frame
        self.last_touch: int | None = None  # robot index that touched the ball last
        self.falls = 0
        self._pending_falls: list[int] = []

        space = pymunk.Space()
        space.iterations = config.solver_iterations
        self.space = space
        self.step_space = space.step  # the fast frame puts the same step without set-up here
        self._add_statics()
        self.ball_body = self._add_ball()
        self.robot_bodies: list[pymunk.Body] = []
        self._robot_shapes: list[pymunk.Circle] = []
        self._index_of_body: dict[int, int] = {}
        for i in range(n):
            body = pymunk.Body(config.robot_mass_kg, math.inf)
            body.position = self.parking_spot(i)
            shape = pymunk.Circle(body, config.robot_radius_m)
            shape.elasticity = config.robot_elasticity
            shape.friction = 0.0
            shape.collision_type = _ROBOT
            shape.filter = pymunk.ShapeFilter(categories=0, mask=0)
            space.add(body, shape)
            self.robot_bodies.append(body)
            self._robot_shapes.append(shape)
            self._index_of_body[id(body)] = i
        space.on_collision(_ROBOT, _ROBOT, begin=self._robots_meet)
        space.on_collision(_ROBOT, _BALL, begin=self._robot_touches_ball)
        self._map_batch_rows()

    # -- construction -----------------------------------------------------------------------

    def _add_statics(self) -> None:
        f, c = self.field, self.config
        static = self.space.static_body
        shapes: list[pymunk.Shape] = []
        carpet = f.carpet
        corners = [
            (carpet.x_min, carpet.y_min), (carpet.x_max, carpet.y_min),
            (carpet.x_max, carpet.y_max), (carpet.x_min, carpet.y_max),
        ]  # fmt: skip
        for a, b in zip(corners, corners[1:] + corners[:1], strict=True):
            wall = pymunk.Segment(static, a, b, 0.02)
            wall.elasticity = c.wall_elasticity
            shapes.append(wall)
        post_r = f.goal_post_diameter / 2.0
        for side in (-1, 1):
            x_line = side * f.half_length
            x_back = side * (f.half_length + f.goal_depth)
            for px, py in f.goal_post_centres(side):
                post = pymunk.Circle(static, post_r, (px, py))
                post.elasticity = c.post_elasticity
                shapes.append(post)
                # The side of the net, from behind the post to the back of the goal.
                side_net = pymunk.Segment(static, (x_line + side * post_r, py), (x_back, py), 0.01)
                side_net.elasticity = 0.2
                shapes.append(side_net)
            y_post = f.goal_width / 2.0 + post_r
            back = pymunk.Segment(static, (x_back, -y_post), (x_back, y_post), 0.01)
            back.elasticity = 0.2
            shapes.append(back)
        for s in shapes:
            s.friction = 0.0
            s.collision_type = _STATIC
        self.space.add(*shapes)

    def _add_ball(self) -> pymunk.Body:
        c = self.config
        body = pymunk.Body(c.ball_mass_kg, math.inf)  # spin plays no part top-down
        shape = pymunk.Circle(body, self.field.ball_diameter / 2.0)
        shape.elasticity = c.ball_elasticity
        shape.friction = 0.0
        shape.collision_type = _BALL
        shape.filter = pymunk.ShapeFilter(categories=_BALL_CATEGORY)
        # Rolling friction: a pivot to the static body that may not correct position errors
        # (max_bias 0) and may push back with at most m * a: a constant deceleration that stops
        # the ball dead once it is slow enough.
        friction = pymunk.PivotJoint(self.space.static_body, body, (0.0, 0.0), (0.0, 0.0))
        friction.max_bias = 0.0
        friction.max_force = c.ball_mass_kg * c.ball_decel_mps2
        self.space.add(body, shape, friction)
        return body

    def _map_batch_rows(self) -> None:
        """Which batch record belongs to which body. The batch also lists the static body
        (its records are skipped on reading and written as zero); the space never gains or
        loses bodies after construction, so the order found here holds for the whole match."""
        buf = batch.Buffer()
        batch.get_space_bodies(self.space, batch.BodyFields.BODY_ID, buf)
        ids = list(memoryview(buf.int_buf()).cast("P"))
        by_id = {b.id: k for k, b in enumerate([*self.robot_bodies, self.ball_body])}
        records = [k for k, i in enumerate(ids) if i in by_id]
        bodies = [by_id[ids[k]] for k in records]
        if sorted(bodies) != list(range(self.n + 1)):
            raise RuntimeError("pymunk batch records do not match the world's bodies")
        self._records = np.array(records)  # record _records[j] is body _bodies[j]
        self._bodies = np.array(bodies)
        # For each record, its row in drive()'s [ball, robot 0, robot 1, ...], or -1 (static).
        row_of = {k: (0 if b == self.n else b + 1) for k, b in zip(records, bodies, strict=True)}
        self._drive_rows = [row_of.get(k, -1) for k in range(len(ids))]
        self._n_records = len(ids)
        self._read_buf = batch.Buffer()
        self._drive = np.zeros((len(ids), 3))
        self._drive_buf = batch.Buffer()
        self._drive_buf.set_float_buf(self._drive)

    def parking_spot(self, i: int) -> tuple[float, float]:
        """Where a robot off the field waits: beyond the carpet, out of everything's way."""
        return (-self.field.half_length + 0.5 * i, self.field.carpet.y_max + 2.0)

    # -- collisions -------------------------------------------------------------------------

    def _robots_meet(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        a, b = arbiter.bodies
        n = arbiter.normal
        closing = (a.velocity - b.velocity).dot(n)
        if abs(closing) > self.config.fall_closing_speed_mps:
            # Decided after the step: the callback runs inside the solver.
            self._pending_falls.append(self._index_of_body[id(a)])
            self._pending_falls.append(self._index_of_body[id(b)])

    def _robot_touches_ball(
        self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object
    ) -> None:
        self.last_touch = self._index_of_body[id(arbiter.bodies[0])]

    # -- reading ----------------------------------------------------------------------------

    def state(self) -> WorldState:
        buf = self._read_buf
        buf.clear()
        batch.get_space_bodies(self.space, _STATE_FIELDS, buf)
        rec = np.frombuffer(buf.float_buf(), dtype=np.float64).reshape(-1, 5)
        rows = np.empty((self.n + 1, 5))
        rows[self._bodies] = rec[self._records]  # robots 0..n-1, then the ball
        poses = np.empty((self.n, 3))
        poses[:, 0:2] = rows[: self.n, 1:3]
        poses[:, 2] = (rows[: self.n, 0] + math.pi) % (2.0 * math.pi) - math.pi
        return WorldState(
            poses=poses,
            velocities=rows[: self.n, 3:5].copy(),
            ball=rows[self.n, 1:3].copy(),
            ball_velocity=rows[self.n, 3:5].copy(),
        )

    def fallen(self) -> list[bool]:
        t = self.time
        return [u > t for u in self.fallen_until]

    def kicking(self) -> list[bool]:
        t = self.time
        return [u > t for u in self.busy_until]

    # -- acting -----------------------------------------------------------------------------

    def drive(self, wanted: Sequence[Command], dt: float, headings: Sequence[float]) -> None:
        """Apply wanted omni commands, robot frame, for the next ``dt`` seconds. The body
        enforces the walk's limits whatever is asked; fallen, kicking and parked robots stand
        still (and start again from rest). ``headings`` are the robots' current headings."""
        t = self.time
        limits = self.limits
        bv = self.ball_body.velocity
        values = [(bv.x, bv.y, 0.0)]  # the ball's record first, robots after
        for i in range(self.n):
            if self.fallen_until[i] > t or self.busy_until[i] > t or not self.on_field[i]:
                cmd = (0.0, 0.0, 0.0)
            else:
                cmd = limit_command(self.command[i], wanted[i], limits, dt)
            self.command[i] = cmd
            c, s = math.cos(headings[i]), math.sin(headings[i])
            values.append((c * cmd[0] - s * cmd[1], s * cmd[0] + c * cmd[1], cmd[2]))
        self._drive[:] = [values[k] if k >= 0 else _STILL for k in self._drive_rows]
        batch.set_space_bodies(self.space, _DRIVE_FIELDS, self._drive_buf)

    def step(self, dt: float) -> None:
        self.step_space(dt)
        self.time += dt
        if self._pending_falls:
            for i in dict.fromkeys(self._pending_falls):  # once each, in order
                if self.fallen_until[i] <= self.time and self.on_field[i]:
                    if self._rng.random() < self.config.fall_probability:
                        self.fall(i)
            self._pending_falls.clear()

    def fall(self, i: int) -> None:
        self.fallen_until[i] = self.time + self.config.get_up_seconds
        self.busy_until[i] = -math.inf
        self.command[i] = (0.0, 0.0, 0.0)
        self.robot_bodies[i].velocity = (0.0, 0.0)
        self.robot_bodies[i].angular_velocity = 0.0
        self.falls += 1

    def can_kick(self, i: int) -> bool:
        """The ball is within reach in front of robot ``i``, which is up and not kicking."""
        if (
            not self.on_field[i]
            or self.fallen_until[i] > self.time
            or self.busy_until[i] > self.time
        ):
            return False
        body = self.robot_bodies[i]
        rx, ry = body.position
        bx, by = self.ball_body.position
        dx, dy = bx - rx, by - ry
        c, s = math.cos(body.angle), math.sin(body.angle)
        fx, fy = c * dx + s * dy, -s * dx + c * dy
        edge = self.config.robot_radius_m + self.field.ball_diameter / 2.0
        return (
            edge - 0.02 <= math.hypot(fx, fy) <= edge + self.config.kick_reach_m
            and abs(math.atan2(fy, fx)) <= self.config.kick_half_angle_rad
        )

    def kick(self, i: int) -> bool:
        """Kick along robot ``i``'s heading if it can; True when the ball was kicked."""
        if not self.can_kick(i):
            return False
        body = self.robot_bodies[i]
        direction = body.angle + self._rng.normal(0.0, self.config.kick_direction_noise_rad)
        v = self.config.kick_speed_mps
        self.ball_body.velocity = (v * math.cos(direction), v * math.sin(direction))
        self.busy_until[i] = self.time + self.config.kick_seconds
        self.command[i] = (0.0, 0.0, 0.0)
        self.last_touch = i
        return True

    def place_ball(self, x: float, y: float) -> None:
        self.ball_body.position = (x, y)
        self.ball_body.velocity = (0.0, 0.0)
        self.space.reindex_shapes_for_body(self.ball_body)

    def place_robot(self, i: int, x: float, y: float, heading: float) -> None:
        """Put robot ``i`` on the field at a pose, standing and at rest."""
        body = self.robot_bodies[i]
        body.position = (x, y)
        body.angle = heading
        body.velocity = (0.0, 0.0)
        body.angular_velocity = 0.0
        self.command[i] = (0.0, 0.0, 0.0)
        if not self.on_field[i]:
            self._robot_shapes[i].filter = pymunk.ShapeFilter(categories=_ROBOT_CATEGORY)
            self.on_field[i] = True
        self.space.reindex_shapes_for_body(body)

    def remove_robot(self, i: int) -> None:
        """Take robot ``i`` off the field (a penalty): parked, colliding with nothing."""
        body = self.robot_bodies[i]
        self._robot_shapes[i].filter = pymunk.ShapeFilter(categories=0, mask=0)
        body.position = self.parking_spot(i)
        body.velocity = (0.0, 0.0)
        body.angular_velocity = 0.0
        self.command[i] = (0.0, 0.0, 0.0)
        self.fallen_until[i] = -math.inf
        self.busy_until[i] = -math.inf
        self.on_field[i] = False
        if self.last_touch == i:
            self.last_touch = None
        self.space.reindex_shapes_for_body(body)
