"""The simulated body's camera: each frame the world tells the body where things truly are
(its ``truth``: the robot's pose, the ball, the other robots, team frame); the camera renders
what the top camera sees from there (``agent.vision.render`` through ``SyntheticCamera``),
with the camera pose from the head kinematics for the head's current joint angles.

The head is the body's: it follows the agent's head requests at their speed, as the motion
engine moves it on a Nao (``agent.motion.engine.head_toward``). The truth is only ever used
to paint the picture; what the agent knows comes out of vision.

Colours are the 2008 field's: the home team's own goal (x < 0 in its frame, the world's) is
blue, the other yellow; the home robots wear blue markings, the away team red.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from agent.motion.cameras import camera_pose_ground
from agent.motion.engine import head_toward
from agent.platform.base import HeadRequest
from agent.platform.camera_synthetic import SyntheticCamera
from agent.vision.camera import Camera, Intrinsics
from agent.vision.objects import goal_colours
from agent.vision.render import ID_BALL, Effects, Scene, SceneRobot
from playbook.field import FieldGeometry

#: Marking colour of each team (index 0 home, 1 away).
TEAM_MARKINGS = ("blue", "red")
#: Goal colours of the world's x < 0 and x > 0 goals.
WORLD_GOALS = ("blue", "yellow")
#: Ball pixels a frame must show for the ball to count as visible (vision's benchmark's 20).
VISIBLE_BALL_PIXELS = 20
CAMERA = "top"


def goals_for(side: int) -> dict[int, str]:
    """Goal colour by side in the team frame of team ``side`` (0 home, 1 away): the away
    team's own goal is the world's x > 0 one."""
    own, other = WORLD_GOALS if side == 0 else WORLD_GOALS[::-1]
    return goal_colours(own, other)


@dataclass(frozen=True)
class Truth:
    """What the world says of this moment, team frame (metres, radians): the robot's pose,
    the ball, and each other robot on the field with whether it is a teammate."""

    pose: tuple[float, float, float]
    ball: tuple[float, float]
    robots: tuple[tuple[float, float, bool], ...]

    @staticmethod
    def from_wire(d: dict) -> Truth:
        return Truth(
            tuple(float(v) for v in d["pose"]),
            tuple(float(v) for v in d["ball"]),
            tuple((float(x), float(y), bool(mate)) for x, y, mate in d["robots"]),
        )  # fmt: skip


@dataclass(frozen=True, eq=False)
class Shot:
    """One camera frame: the YUYV image, the camera as the robot knows it (its pose in the
    ground frame), and how many pixels show the ball (ground truth, for the report)."""

    image: np.ndarray
    camera: Camera
    ball_pixels: int

    @property
    def ball_visible(self) -> bool:
        return self.ball_pixels >= VISIBLE_BALL_PIXELS


class SimCamera:
    """The top camera of a simulated robot, taking a frame every ``stride`` body frames."""

    def __init__(self, field: FieldGeometry, side: int, *, width: int = 320, height: int = 240,
                 stride: int = 1, rng: np.random.Generator | None = None,
                 effects: Effects | None = None) -> None:  # fmt: skip
        self.field = field
        self.side = side
        self.goals = goals_for(side)
        self.own_colour = TEAM_MARKINGS[side]
        self.other_colour = TEAM_MARKINGS[1 - side]
        self.intrinsics = Intrinsics(width, height)
        self.stride = max(1, int(stride))
        self.head = (0.0, 0.0)  # HeadYaw, HeadPitch (rad)
        self.truth: Truth | None = None
        self._frames = 0
        self._camera = SyntheticCamera(self._view, CAMERA, width, height, effects, rng)

    def see_world(self, truth: dict | None) -> None:
        """This frame's truth from the world (None: the world sent none)."""
        self.truth = Truth.from_wire(truth) if truth is not None else None

    def move_head(self, request: HeadRequest | None, dt: float) -> None:
        self.head = head_toward(*self.head, request, dt)

    def pose(self) -> np.ndarray:
        """The camera -> robot ground frame pose for the head's angles now (4x4)."""
        return camera_pose_ground(CAMERA, *self.head)

    def _view(self):
        t = self.truth
        assert t is not None
        robots = tuple(
            SceneRobot(x, y, self.own_colour if mate else self.other_colour)
            for x, y, mate in t.robots
        )
        return Scene(self.field, t.ball, robots, self.goals), t.pose, self.pose(), 0.0

    def capture(self) -> Shot | None:
        """This body frame's camera frame, or None when the camera takes none now (between
        frames at its rate, or no truth to paint from)."""
        k, self._frames = self._frames, self._frames + 1
        truth, self.truth = self.truth, None  # one picture per truth the world sent
        if truth is None or k % self.stride:
            return None
        self.truth = truth
        frame = self._camera.capture()
        self.truth = None
        shot = self._camera.last
        assert shot is not None
        return Shot(frame.image, shot.camera, int(np.count_nonzero(shot.ids == ID_BALL)))
