"""The synthetic camera: the simulated world as a Nao camera sees it, one YUYV frame.

Vectorised ray casting in numpy: a ray per pixel (or per pixel of an object's screen box) is
met with the ground plane (carpet, white lines from ``FieldGeometry.concrete_lines`` and the
centre circle), the ball's sphere, the goal posts' and robots' upright cylinders and the crossbars'
boxes; the nearest hit paints the pixel with a little shading. Then, optionally, uneven light,
blur, sensor noise, 4:2:2 chroma subsampling and the camera faults of the seed's section 2.7.2
(U and V swapped; a black frame).

The scene is plain data (``Scene``): the simulator hands over where things are, the renderer
never asks it anything. Every random number comes from the generator passed in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from dataclasses import field as dc_field

import numpy as np

from agent.vision.camera import Camera, Intrinsics, planar_pose
from agent.vision.objects import (
    GOAL_HEIGHT,
    ROBOT_BAND,
    ROBOT_HEIGHT,
    ROBOT_RADIUS,
    goal_colours,
)
from agent.vision.palette import GOAL_MATERIAL, MATERIALS, TEAM_MATERIAL
from agent.vision.yuv import pack_yuyv, rgb_to_yuv, swap_uv
from playbook.field import NAO2008, FieldGeometry

MATERIAL_NAMES = tuple(MATERIALS)
_RGB = np.array([MATERIALS[m][0] for m in MATERIAL_NAMES], dtype=np.float32)
_M = {name: i for i, name in enumerate(MATERIAL_NAMES)}
_LIGHT = np.array([0.4, 0.3, 0.87]) / np.linalg.norm([0.4, 0.3, 0.87])

# Object ids in the id image: what each pixel shows (for ground truth).
ID_NONE, ID_CARPET, ID_LINE, ID_BALL = 0, 1, 2, 3
ID_POST0 = 10  # + 2 * (side == +1) + index of the post in goal_post_centres
ID_CROSSBAR0 = 20  # + (side == +1)
ID_ROBOT0 = 30  # + index in Scene.robots


@dataclass(frozen=True)
class SceneRobot:
    x: float
    y: float
    team: str = "red"  # "red" or "blue" marking


@dataclass(frozen=True)
class Scene:
    """What is on the field (field frame, metres). ``goals``: colour by side (-1 own goal at
    x < 0, +1 the other); "white" for today's white goals."""

    field: FieldGeometry = NAO2008
    ball: tuple[float, float] | None = (0.0, 0.0)
    robots: tuple[SceneRobot, ...] = ()
    goals: dict[int, str] = dc_field(default_factory=goal_colours)


@dataclass(frozen=True)
class Effects:
    """Realism and faults. ``noise``: sensor noise sigma in YUV units; ``light``: amplitude of
    the uneven illumination (0 = even); ``blur``: a 3x3 blur; ``fault``: None, "uv_swap" or
    "black"."""

    noise: float = 3.0
    light: float = 0.15
    blur: bool = True
    fault: str | None = None

    def __post_init__(self) -> None:
        if self.fault not in (None, "uv_swap", "black"):
            raise ValueError(f"unknown camera fault {self.fault!r}")


@dataclass(frozen=True, eq=False)
class Rendered:
    frame: np.ndarray  # YUYV (H, W, 2) uint8
    ids: np.ndarray  # (H, W) int16 object id of each pixel
    camera: Camera  # the camera as the robot knows it (pose in its ground frame)
    camera_field: np.ndarray  # 4x4 camera -> field


class _Hits:
    """Nearest hit so far per ray: distance, material, shade and object id."""

    def __init__(self, n: int):
        self.t = np.full(n, np.inf)
        self.mat = np.full(n, _M["sky"], dtype=np.int16)
        self.shade = np.ones(n, dtype=np.float32)
        self.ids = np.zeros(n, dtype=np.int16)

    def take(self, sel, t, mat, shade, obj) -> None:
        """Keep hits ``t`` of rays ``sel`` (indices) that are nearer than what they have."""
        closer = t < self.t[sel]
        idx = sel[closer]
        self.t[idx] = t[closer]
        self.mat[idx] = mat[closer] if isinstance(mat, np.ndarray) else mat
        self.shade[idx] = shade[closer] if isinstance(shade, np.ndarray) else shade
        self.ids[idx] = obj


def _shade(normal: np.ndarray) -> np.ndarray:
    return (0.72 + 0.28 * np.clip(normal @ _LIGHT, -1, 1)).astype(np.float32)


def _ground(h: _Hits, o, d, scene: Scene) -> None:
    down = np.flatnonzero(d[:, 2] < -1e-9)
    t = -o[2] / d[down, 2]
    gx = o[0] + t * d[down, 0]
    gy = o[1] + t * d[down, 1]
    f = scene.field
    carpet = f.carpet
    on_carpet = (np.abs(gx) <= carpet.x_max) & (np.abs(gy) <= carpet.y_max)
    half = f.line_width / 2.0
    on_line = np.zeros(len(down), dtype=bool)
    for line in f.concrete_lines:
        ax, ay, bx, by = line.x1, line.y1, line.x2, line.y2
        # Only points in the line's box widened by half its width can be on it: the exact
        # test runs on those alone (a frame sees each line in a few of its pixels).
        near = np.flatnonzero(
            (gx >= min(ax, bx) - half) & (gx <= max(ax, bx) + half)
            & (gy >= min(ay, by) - half) & (gy <= max(ay, by) + half)
        )  # fmt: skip
        px, py = gx[near], gy[near]
        ex, ey = bx - ax, by - ay
        s = np.clip(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0)
        on_line[near] |= np.hypot(px - ax - s * ex, py - ay - s * ey) <= half
    on_line |= np.abs(np.hypot(gx, gy) - f.centre_circle_diameter / 2.0) <= half
    mat = np.where(on_carpet, np.where(on_line, _M["line"], _M["carpet"]), _M["wall"])
    ids = np.where(on_carpet, np.where(on_line, ID_LINE, ID_CARPET), ID_NONE)
    h.t[down] = t
    h.mat[down] = mat
    h.shade[down] = 1.0
    h.ids[down] = ids


def _sphere(h: _Hits, sel, o, d, centre, radius, mat, obj) -> None:
    oc = o - centre
    dd = d[sel]
    a = np.einsum("ij,ij->i", dd, dd)
    b = dd @ oc
    c = oc @ oc - radius * radius
    disc = b * b - a * c
    ok = disc >= 0
    t = (-b[ok] - np.sqrt(disc[ok])) / a[ok]
    front = t > 0
    sel = sel[ok][front]
    t = t[front]
    n = (o + t[:, None] * d[sel] - centre) / radius
    h.take(sel, t, mat, _shade(n), obj)


def _cylinder(h: _Hits, sel, o, d, cx, cy, radius, z0, z1, mat_of_z, obj) -> None:
    dd = d[sel]
    ox, oy = o[0] - cx, o[1] - cy
    a = dd[:, 0] ** 2 + dd[:, 1] ** 2
    b = 2.0 * (ox * dd[:, 0] + oy * dd[:, 1])
    c = ox * ox + oy * oy - radius * radius
    disc = b * b - 4 * a * c
    ok = (disc >= 0) & (a > 1e-12)
    t = (-b[ok] - np.sqrt(disc[ok])) / (2 * a[ok])
    sel = sel[ok]
    z = o[2] + t * dd[ok][:, 2]
    keep = (t > 0) & (z >= z0) & (z <= z1)
    sel, t, z = sel[keep], t[keep], z[keep]
    p = o + t[:, None] * d[sel]
    n = np.stack([(p[:, 0] - cx) / radius, (p[:, 1] - cy) / radius, np.zeros_like(t)], axis=1)
    h.take(sel, t, mat_of_z(z), _shade(n), obj)


def _box(h: _Hits, sel, o, d, lo, hi, mat, obj) -> None:
    dd = d[sel]
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo - o) / dd
        t2 = (hi - o) / dd
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    ok = (tmax >= tmin) & (tmin > 0)
    h.take(sel[ok], tmin[ok], mat, 0.9, obj)


def _screen_box(cam: Camera, corners: np.ndarray, w: int, h: int):
    """Pixel box (u0, u1, v0, v1) holding the projection of a convex body's bounding corners,
    or None when it is all behind the camera or off the image."""
    u, v, front = cam.project(corners)
    if not front.any():
        return None
    if not front.all():
        return 0, w, 0, h  # straddles the camera plane: take the whole frame
    u0, u1 = int(max(0, math.floor(u.min()) - 1)), int(min(w, math.ceil(u.max()) + 2))
    v0, v1 = int(max(0, math.floor(v.min()) - 1)), int(min(h, math.ceil(v.max()) + 2))
    if u0 >= u1 or v0 >= v1:
        return None
    return u0, u1, v0, v1


def _box_corners(x0, x1, y0, y1, z0, z1) -> np.ndarray:
    return np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)], dtype=float)


def _rays_in(cam_field: Camera, box, w: int) -> np.ndarray:
    u0, u1, v0, v1 = box
    cols = np.arange(u0, u1)
    rows = np.arange(v0, v1)
    return (rows[:, None] * w + cols[None, :]).ravel()


def _objects(h: _Hits, cam_f: Camera, o, d, scene: Scene, w: int, hgt: int) -> None:
    f = scene.field
    if scene.ball is not None:
        r = f.ball_diameter / 2.0
        centre = np.array([scene.ball[0], scene.ball[1], r])
        box = _screen_box(cam_f, _box_corners(*(centre[0] - r, centre[0] + r),
                                              *(centre[1] - r, centre[1] + r), 0, 2 * r), w, hgt)  # fmt: skip
        if box:
            _sphere(h, _rays_in(cam_f, box, w), o, d, centre, r, _M["ball"], ID_BALL)
    pr = f.goal_post_diameter / 2.0
    for side in (-1, 1):
        mat = _M[GOAL_MATERIAL[scene.goals[side]]]
        for k, (px, py) in enumerate(f.goal_post_centres(side)):
            box = _screen_box(
                cam_f, _box_corners(px - pr, px + pr, py - pr, py + pr, 0, GOAL_HEIGHT), w, hgt
            )
            if box:
                _cylinder(h, _rays_in(cam_f, box, w), o, d, px, py, pr, 0.0, GOAL_HEIGHT,
                          lambda z, m=mat: m, ID_POST0 + 2 * (side > 0) + k)  # fmt: skip
        x = side * f.half_length
        yw = f.goal_width / 2.0 + f.goal_post_diameter
        lo = np.array([x - pr, -yw, GOAL_HEIGHT - 2 * pr])
        hi = np.array([x + pr, yw, GOAL_HEIGHT])
        box = _screen_box(cam_f, _box_corners(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]), w, hgt)
        if box:
            _box(h, _rays_in(cam_f, box, w), o, d, lo, hi, mat, ID_CROSSBAR0 + (side > 0))
    for i, robot in enumerate(scene.robots):
        team = _M[TEAM_MATERIAL[robot.team]]
        rr = ROBOT_RADIUS
        box = _screen_box(
            cam_f,
            _box_corners(robot.x - rr, robot.x + rr, robot.y - rr, robot.y + rr, 0, ROBOT_HEIGHT),
            w,
            hgt,
        )
        if box:

            def mat_of_z(z, team=team):
                m = np.full(z.shape, _M["robot"], dtype=np.int16)
                m[z < 0.06] = _M["robot_dark"]
                m[(z >= ROBOT_BAND[0]) & (z <= ROBOT_BAND[1])] = team
                return m

            _cylinder(h, _rays_in(cam_f, box, w), o, d, robot.x, robot.y, rr, 0.0, ROBOT_HEIGHT,
                      mat_of_z, ID_ROBOT0 + i)  # fmt: skip


def _effects(rgb: np.ndarray, fx: Effects, rng: np.random.Generator) -> np.ndarray:
    h, w, _ = rgb.shape
    if fx.light > 0:
        gx, gy, vig = rng.uniform(-1, 1, 3)
        yy, xx = np.mgrid[-1 : 1 : h * 1j, -1 : 1 : w * 1j]
        gain = (
            1.0
            + fx.light * (gx * xx + gy * yy) / 2.0
            - fx.light * (0.5 + 0.5 * vig) * (xx**2 + yy**2) / 2.0
        )
        rgb = rgb * gain[..., None].astype(np.float32)
    if fx.blur:
        rgb = rgb.copy()
        rgb[1:-1] = 0.25 * rgb[:-2] + 0.5 * rgb[1:-1] + 0.25 * rgb[2:]
        rgb[:, 1:-1] = 0.25 * rgb[:, :-2] + 0.5 * rgb[:, 1:-1] + 0.25 * rgb[:, 2:]
    yuv = rgb_to_yuv(np.clip(rgb, 0, 255))
    if fx.noise > 0:
        yuv = yuv + rng.normal(0.0, fx.noise, yuv.shape).astype(np.float32)
    return yuv


def render(
    scene: Scene,
    robot_pose: tuple[float, float, float],
    camera_pose: np.ndarray,
    intrinsics: Intrinsics | None = None,
    effects: Effects | None = None,
    rng: np.random.Generator | None = None,
) -> Rendered:
    """One frame of the camera at ``camera_pose`` (camera -> robot ground frame, 4x4, from the
    kinematics) on the robot standing at ``robot_pose`` (x, y, heading in the field)."""
    rng = rng if rng is not None else np.random.default_rng(0)
    intrinsics = intrinsics if intrinsics is not None else Intrinsics()
    effects = effects if effects is not None else Effects()
    w, hgt = intrinsics.width, intrinsics.height
    cam_field = planar_pose(*robot_pose) @ np.asarray(camera_pose, dtype=float)
    cam_f = Camera(intrinsics, cam_field)
    d = cam_f.pixel_rays()
    o = cam_f.position
    hits = _Hits(w * hgt)
    _ground(hits, o, d, scene)
    _objects(hits, cam_f, o, d, scene, w, hgt)
    rgb = (_RGB[hits.mat] * hits.shade[:, None]).reshape(hgt, w, 3)
    frame = pack_yuyv(_effects(rgb, effects, rng))
    if effects.fault == "uv_swap":
        frame = swap_uv(frame)
    elif effects.fault == "black":
        frame[..., 0] = rng.integers(0, 3, frame.shape[:2], dtype=np.uint8)
        frame[..., 1] = 128
    return Rendered(frame, hits.ids.reshape(hgt, w), Camera(intrinsics, camera_pose), cam_field)
