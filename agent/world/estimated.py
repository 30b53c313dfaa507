"""The agent's perception on its own camera: each frame the camera's image (when it took one)
goes through vision (``agent.vision.Vision``), its posts, corners, lines, ball and robots
through the adapters into the world model (Monte Carlo localization fed by the walk's
odometry, the ball's Kalman filter, the opponent tracker); the belief becomes the percept the
Brain decides from (pose, ball, ball age, consecutive sightings, fallen; team frame). The team
ball fuses the ball estimate from there, as it does any robot's own ball.

``wire()`` is what the robot tells the world of its belief each frame (the world knows the
truth and measures the error): the pose estimate, its covariance, a subsample of the particles
and whether this frame's image showed the ball."""

from __future__ import annotations

import math

import numpy as np

from agent.localization.mcl import MCLConfig, MonteCarloLocalizer
from agent.localization.observations import Odometry
from agent.platform.base import SensorFrame
from agent.platform.sim_camera import SimCamera
from agent.vision.params import VisionParams
from agent.vision.process import Vision
from agent.world.model import WorldBelief, WorldModel
from agent.world.vision_adapter import percepts_from_vision

#: Particles sent to the world each frame for the live view (a subsample of the set).
WIRE_PARTICLES = 50
#: Spread of the start prior about the sideline (m) and about facing straight in (rad).
SIDELINE_SIGMA_M, SIDELINE_SIGMA_RAD = 0.15, 0.2


def sideline_prior(field, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` poses where a robot waits before the game (the SPL's rule: on a sideline of its
    own half, facing into the field), both sidelines alike: (x, y, heading) rows."""
    side = np.where(rng.uniform(size=n) < 0.5, -1.0, 1.0)
    out = np.empty((n, 3))
    out[:, 0] = rng.uniform(-field.half_length, 0.0, n)
    out[:, 1] = side * field.half_width + rng.normal(0.0, SIDELINE_SIGMA_M, n)
    out[:, 2] = -side * math.pi / 2 + rng.normal(0.0, SIDELINE_SIGMA_RAD, n)
    return out


class EstimatedPerception:
    """Vision and the world model between the camera and the Brain."""

    def __init__(self, camera: SimCamera, rng: np.random.Generator, *, goalie: bool = False,
                 particles: int = 200) -> None:  # fmt: skip
        self.camera = camera
        field = camera.field
        self.vision = Vision(params=VisionParams(field=field, goals=camera.goals, goalie=goalie))
        self.mcl = MonteCarloLocalizer(field, rng, MCLConfig(particles=particles))
        self.mcl.particles = sideline_prior(field, particles, rng)
        self.model = WorldModel(self.mcl)
        self.belief: WorldBelief | None = None
        self.ball_seen: bool | None = None  # this frame's image showed it (None: no image)
        self.ball_visible: bool | None = None
        self._last_t: float | None = None
        self._percept = None
        self._cycle_s = 1.0 / 30.0

    def perceive(self, sensors: SensorFrame):
        """This frame's percept (``agent.brain.Percept``) from the image and the odometry;
        asked again for the same moment (the body looked ahead of the frame), the same."""
        t = sensors.time_s
        if self._percept is not None and self._last_t == t:
            return self._percept
        dt = self._cycle_s if self._last_t is None else max(t - self._last_t, 0.0)
        if self._last_t is not None and dt > 0.0:
            self._cycle_s = dt
        self._last_t = t
        odometry = Odometry(*sensors.odometry)
        shot = self.camera.capture()
        self.ball_seen = self.ball_visible = None
        if shot is None or sensors.fallen:  # a robot on the ground sees nothing useful
            self.belief = self.model.coast(dt, odometry)
        else:
            result = self.vision.process(shot.image, shot.camera)
            self.ball_seen = result.ball is not None
            self.ball_visible = shot.ball_visible
            c = self.camera
            percepts = percepts_from_vision(
                result, shot.camera, dt=dt, odometry=odometry, field=c.field, goals=c.goals,
                own_colour=c.own_colour,
            )  # fmt: skip
            self.belief = self.model.step(percepts)
        p = self.belief.perceived(sensors.fallen)
        self._percept = (p.pose, p.ball, p.ball_age, p.ball_frames, p.fallen)
        return self._percept

    def wire(self) -> dict:
        """The belief as the world hears it (team frame): pose, covariance (3x3 row-major),
        lost, ``WIRE_PARTICLES`` particles as float32 (x, y, heading) bytes, and this frame's
        ball sighting and visibility (None without an image)."""
        if self.belief is None:
            return {}
        est = self.belief.pose
        parts = self.mcl.particles
        step = max(1, len(parts) // WIRE_PARTICLES)
        sample = np.ascontiguousarray(parts[::step][:WIRE_PARTICLES], dtype=np.float32)
        return {
            "pose": [float(v) for v in est.pose],
            "cov": [float(v) for row in est.covariance for v in row],
            "lost": bool(est.lost),
            "particles": sample.tobytes(),
            "ball_seen": self.ball_seen,
            "ball_visible": self.ball_visible,
        }
