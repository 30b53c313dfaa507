"""The localization trial behind ``benchmarks/localization.py``: a robot walks a seeded route in
the simulator's world (pymunk, the simulator's walk limits) among walking opponents and a
rolling ball; at the halfway mark it is carried to a random spot. The same percepts each frame
feed two world models, one on the particle filter and one on the EKF, so the two are compared
on identical input.

Where the percepts come from is named by ``observations``: "model" is the seeded noise and miss
model of ``agent.world.synthetic``; "rendered" renders the camera image of the scene (the 2008
field colours: blue and yellow goals, orange ball, red and blue robot markings) with
``agent.vision.render`` and runs vision's whole pipeline (``agent.vision.process``) on it, at
``vision_hz`` (the filters predict with odometry in the frames between).

Seeds: one ``numpy.random.SeedSequence`` from the seed, spawned into the world, the route, the
odometry noise, the percepts and the particle filter, so a seed fixes every figure but the
timings.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from agent.localization.ekf import ExtendedKalmanLocalizer
from agent.localization.mcl import MCLConfig, MonteCarloLocalizer
from agent.localization.models import wrap
from agent.localization.observations import LandmarkFrame, Odometry, Pose, PoseEstimate
from agent.world.model import WorldBelief, WorldModel
from agent.world.percepts import Percepts
from agent.world.synthetic import SyntheticVision
from coordination.sim.walk import walk_command
from coordination.sim.world import RobotSpec, World
from playbook.field import NAO2008, FieldGeometry

OBSERVATION_SOURCES = ("model", "rendered")


@dataclass(frozen=True)
class TrialConfig:
    """seconds: route length; fps: camera frames per second; kidnap_at_s: when the robot is
    carried away; opponents: how many walk about; kick_every_s: how often the ball is sent
    rolling; head_period_s / head_yaw_rad: the head's scan; odometry_*: the walk odometry's
    error (a per-run scale bias and per-frame noise); vision_hz, resolution, camera_pitch_rad:
    the rendered camera's."""

    seconds: float = 120.0
    fps: float = 30.0
    kidnap_at_s: float = 60.0
    opponents: int = 3
    particles: int = 200
    head_period_s: float = 4.0
    head_yaw_rad: float = 1.2
    odometry_bias_sigma: float = 0.05
    odometry_noise: float = 0.05
    recovery_xy_m: float = 0.3
    recovery_rad: float = 0.3
    recovery_hold_s: float = 2.0
    kick_every_s: float = 15.0
    vision_hz: float = 10.0
    resolution: tuple[int, int] = (320, 240)
    camera_pitch_rad: float = 0.25


class _Timed:
    """A localizer wrapper that adds up the wall time of its predict, update and estimate."""

    def __init__(self, inner: MonteCarloLocalizer | ExtendedKalmanLocalizer) -> None:
        self.inner = inner
        self.seconds: list[float] = []  # CPU time per frame
        self.wall: list[float] = []
        self._t = self._w = 0.0

    def reset(self, pose: Pose | None = None) -> None:
        self.inner.reset(pose)

    def predict(self, odometry: Odometry) -> None:
        t0, w0 = time.process_time(), time.perf_counter()
        self.inner.predict(odometry)
        self._t, self._w = time.process_time() - t0, time.perf_counter() - w0

    def update(self, frame: LandmarkFrame) -> None:
        t0, w0 = time.process_time(), time.perf_counter()
        self.inner.update(frame)
        self._t += time.process_time() - t0
        self._w += time.perf_counter() - w0

    def estimate(self) -> PoseEstimate:
        t0, w0 = time.process_time(), time.perf_counter()
        e = self.inner.estimate()
        self.seconds.append(self._t + time.process_time() - t0)
        self.wall.append(self._w + time.perf_counter() - w0)
        return e


def _waypoint(field: FieldGeometry, rng: np.random.Generator, margin: float = 0.3) -> Pose:
    b = field.bounds
    return (
        float(rng.uniform(b.x_min + margin, b.x_max - margin)),
        float(rng.uniform(b.y_min + margin, b.y_max - margin)),
        float(rng.uniform(-math.pi, math.pi)),
    )


class _Route:
    """Every robot walks to seeded waypoints one after another, with the simulator's walk."""

    def __init__(self, world: World, rng: np.random.Generator) -> None:
        self.world, self.rng = world, rng
        self.targets = [_waypoint(world.field, rng) for _ in range(world.n)]

    def commands(self, poses: np.ndarray) -> list[tuple[float, float, float]]:
        out = []
        for i in range(self.world.n):
            pose = (float(poses[i, 0]), float(poses[i, 1]), float(poses[i, 2]))
            t = self.targets[i]
            if math.hypot(t[0] - pose[0], t[1] - pose[1]) < 0.15:
                self.targets[i] = t = _waypoint(self.world.field, self.rng)
            out.append(walk_command(pose, t, self.world.limits))
        return out


def _odometry(
    command: tuple[float, float, float], dt: float, scale: np.ndarray, rng: np.random.Generator,
    noise: float,
) -> Odometry:  # fmt: skip
    """What the walk reports for one frame of an applied command: biased and noisy."""
    e = rng.standard_normal(3) * noise
    return Odometry(
        command[0] * dt * scale[0] * (1.0 + e[0]),
        command[1] * dt * scale[0] * (1.0 + e[1]),
        command[2] * dt * scale[1] * (1.0 + e[2]),
    )


@dataclass
class _Log:
    t: list[float]
    xy: list[float]
    rad: list[float]
    lost: list[bool]


def _new_log() -> _Log:
    return _Log([], [], [], [])


def _record(log: _Log, t: float, truth: Pose, est: PoseEstimate) -> None:
    log.t.append(t)
    log.xy.append(math.hypot(est.pose[0] - truth[0], est.pose[1] - truth[1]))
    log.rad.append(abs(float(wrap(est.pose[2] - truth[2]))))
    log.lost.append(est.lost)


def run_trial(
    seed: int,
    config: TrialConfig = TrialConfig(),
    field: FieldGeometry = NAO2008,
    observations: str = "model",
) -> dict:
    """Walk the route and return the report (see ``benchmarks/localization.py``)."""
    if observations not in OBSERVATION_SOURCES:
        raise ValueError(f"observations must be one of {OBSERVATION_SOURCES}, got {observations!r}")
    streams = np.random.SeedSequence(seed).spawn(5)
    rng_world, rng_route, rng_odo, rng_vision, rng_mcl = (np.random.default_rng(s) for s in streams)
    specs = [RobotSpec(0, 2)] + [RobotSpec(1, k + 1) for k in range(config.opponents)]
    world = World(field, specs, rng_world)
    route = _Route(world, rng_route)
    for i in range(world.n):
        world.place_robot(i, *_waypoint(field, rng_route))
    world.place_ball(0.0, 0.0)
    start = tuple(float(v) for v in world.state().poses[0])
    mcl = _Timed(MonteCarloLocalizer(field, rng_mcl, MCLConfig(particles=config.particles), start))
    ekf = _Timed(ExtendedKalmanLocalizer(field, start=start))
    timers = {"mcl": mcl, "ekf": ekf}
    models = {name: WorldModel(t) for name, t in timers.items()}
    vision = _source(observations, field, rng_vision, config)
    scale = 1.0 + config.odometry_bias_sigma * rng_odo.standard_normal(2)
    logs = {name: _new_log() for name in models}
    track_err: list[float] = []
    covered: list[bool] = []
    ball_err: list[float] = []
    dt = 1.0 / config.fps
    frames = int(round(config.seconds * config.fps))
    kidnap_frame = int(round(config.kidnap_at_s * config.fps))
    kick_every = int(round(config.kick_every_s * config.fps))
    for k in range(frames):
        if k == kidnap_frame:
            world.place_robot(0, *_kidnap_spot(field, world.state().poses[0], rng_route))
        if k and k % kick_every == 0:
            _kick_ball(world, rng_route)
        poses = world.state().poses
        world.drive(route.commands(poses), dt, [float(h) for h in poses[:, 2]])
        world.step(dt)
        state = world.state()
        truth = tuple(float(v) for v in state.poses[0])
        odo = _odometry(world.command[0], dt, scale, rng_odo, config.odometry_noise)
        if k == kidnap_frame:
            odo = Odometry()  # carried: the walk reports nothing
        percepts = vision(k, k * dt, truth, state, dt, odo)
        for name, model in models.items():
            belief = model.step(percepts)
            _record(logs[name], (k + 1) * dt, truth, belief.pose)
            if name == "mcl":
                track_err.extend(_track_errors(belief, state.poses[1:]))
                covered.extend(_covered(belief, state.poses[1:]))
                ball_err.extend(_ball_error(belief, state.ball))
    report = {name: _summary(logs[name], timers[name], config) for name in models}
    report["opponents"] = {
        "mean_error_m": _mean(track_err),
        "confirmed_tracks_per_frame": len(track_err) / frames,
        "coverage": float(np.mean(covered)) if covered else 0.0,
    }
    report["ball"] = {"mean_error_m": _mean(ball_err)}
    report["run"] = {
        "seed": seed,
        "observations": observations,
        "field": field.name,
        "seconds": config.seconds,
        "fps": config.fps,
        "particles": config.particles,
        "kidnap_at_s": config.kidnap_at_s,
    }
    return report


def _kick_ball(world: World, rng: np.random.Generator) -> None:
    """Somebody kicked it: the ball rolls off at 0.5 to 1.5 m/s in a random direction."""
    speed, direction = rng.uniform(0.5, 1.5), rng.uniform(-math.pi, math.pi)
    world.ball_body.velocity = (speed * math.cos(direction), speed * math.sin(direction))


def _kidnap_spot(field: FieldGeometry, now: np.ndarray, rng: np.random.Generator) -> Pose:
    """A random pose at least 2 m from where the robot stands."""
    while True:
        p = _waypoint(field, rng)
        if math.hypot(p[0] - now[0], p[1] - now[1]) >= 2.0:
            return p


def _head_yaw(t: float, config: TrialConfig) -> float:
    return config.head_yaw_rad * math.sin(2.0 * math.pi * t / config.head_period_s)


def _source(name: str, field: FieldGeometry, rng: np.random.Generator, config: TrialConfig):
    """A callable (frame index, t, truth, world state, dt, odometry) -> Percepts."""
    if name == "rendered":
        return _RenderedVision(field, rng, config)
    vision = SyntheticVision(field, rng)

    def model(k: int, t: float, truth: Pose, state, dt: float, odo: Odometry) -> Percepts:
        yaw = _head_yaw(t, config)
        others = [(float(p[0]), float(p[1]), True) for p in state.poses[1:]]
        return Percepts(
            dt=dt,
            odometry=odo,
            landmarks=vision.landmarks(truth, yaw),
            ball=vision.ball(truth, yaw, (float(state.ball[0]), float(state.ball[1]))),
            robots=vision.robots(truth, yaw, others),
        )

    return model


class _RenderedVision:
    """Camera images of the true scene through vision's pipeline, every few frames."""

    OWN, OPPONENT = "blue", "red"

    def __init__(self, field: FieldGeometry, rng: np.random.Generator, config: TrialConfig):
        from agent.vision.camera import Intrinsics
        from agent.vision.objects import goal_colours

        self.field, self.rng, self.config = field, rng, config
        self.intrinsics = Intrinsics(*config.resolution)
        self.goals = goal_colours()
        self.stride = max(1, int(round(config.fps / config.vision_hz)))

    def __call__(self, k: int, t: float, truth: Pose, state, dt: float, odo: Odometry):
        from agent.motion.cameras import camera_pose_ground
        from agent.vision.process import process
        from agent.vision.render import Scene, SceneRobot, render
        from agent.world.vision_adapter import percepts_from_vision

        if k % self.stride:
            return Percepts(dt, odo, LandmarkFrame())
        # The top camera, placed by the head kinematics for these head angles.
        cam = camera_pose_ground("top", _head_yaw(t, self.config), self.config.camera_pitch_rad)
        robots = tuple(SceneRobot(float(p[0]), float(p[1]), self.OPPONENT) for p in state.poses[1:])
        scene = Scene(self.field, (float(state.ball[0]), float(state.ball[1])), robots, self.goals)
        shot = render(scene, truth, cam, self.intrinsics, rng=self.rng)
        result = process(shot.frame, shot.camera)
        return percepts_from_vision(
            result, shot.camera, dt=dt, odometry=odo, field=self.field, goals=self.goals,
            own_colour=self.OWN,
        )  # fmt: skip


def _track_errors(belief: WorldBelief, opponents: np.ndarray) -> list[float]:
    """For each confirmed track, the distance to the nearest true opponent."""
    return [
        float(np.min(np.hypot(opponents[:, 0] - t.position[0], opponents[:, 1] - t.position[1])))
        for t in belief.opponents
    ]


def _covered(belief: WorldBelief, opponents: np.ndarray, within: float = 0.5) -> list[bool]:
    """For each true opponent, whether a confirmed track lies within ``within`` of it."""
    if not belief.opponents:
        return [False] * len(opponents)
    tracks = np.array([t.position for t in belief.opponents])
    d = np.hypot(
        opponents[:, None, 0] - tracks[None, :, 0], opponents[:, None, 1] - tracks[None, :, 1]
    )
    return [bool(v) for v in d.min(axis=1) < within]


def _ball_error(belief: WorldBelief, ball: np.ndarray) -> list[float]:
    """The ball estimate's error while the ball was seen within the last second."""
    b = belief.ball
    if b is None or b.age > 1.0:
        return []
    return [math.hypot(b.position[0] - ball[0], b.position[1] - ball[1])]


def _mean(values: list[float]) -> float | None:
    return float(np.mean(values)) if values else None


def recovery_time(log_t: list[float], xy: list[float], rad: list[float], since: float,
                  config: TrialConfig) -> float | None:  # fmt: skip
    """Seconds from ``since`` until the error stays under both thresholds for the hold time,
    None if it never does (or the run ends before the hold is complete)."""
    t = np.asarray(log_t)
    good = (np.asarray(xy) < config.recovery_xy_m) & (np.asarray(rad) < config.recovery_rad)
    start = None
    for k in np.flatnonzero(t > since):
        if not good[k]:
            start = None
            continue
        if start is None:
            start = t[k]
        if t[k] - start >= config.recovery_hold_s:
            return float(start - since)
    return None


def _summary(log: _Log, timer: _Timed, config: TrialConfig) -> dict:
    """Error figures over every frame but those between the kidnapping and the recovery (all
    frames after it when the filter never recovers); mean_error_all_m counts every frame."""
    recovery = recovery_time(log.t, log.xy, log.rad, config.kidnap_at_s, config)
    if recovery is not None:
        recovery = round(recovery, 3)  # whole frames: 1 / fps
    t = np.asarray(log.t)
    end = config.kidnap_at_s + (recovery if recovery is not None else math.inf)
    keep = (t <= config.kidnap_at_s) | (t > end)
    xy, rad = np.asarray(log.xy), np.asarray(log.rad)
    ms, wall = np.asarray(timer.seconds) * 1000.0, np.asarray(timer.wall) * 1000.0
    return {
        "mean_error_m": float(xy[keep].mean()),
        "p95_error_m": float(np.percentile(xy[keep], 95)),
        "heading_error_mean_rad": float(rad[keep].mean()),
        "kidnap_recovery_s": recovery,
        "update_ms": float(ms.mean()),
        "update_ms_p95": float(np.percentile(ms, 95)),
        "update_wall_ms": float(wall.mean()),
        "mean_error_all_m": float(xy.mean()),
        "lost_fraction": float(np.mean(log.lost)),
    }
