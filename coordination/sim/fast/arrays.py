"""The fast frame's state in two flat arrays, so that a phase is one compiled call with a
handful of arguments (numba's dispatcher costs about half a microsecond per argument, and
boxing an array it returns more): ``F`` (float64) and ``I`` (int64) hold, in blocks, every
per-robot array the frame's kernels read or write. The Python side works on views into them
(``Blocks``), the kernels on the same blocks by offset (``ix[HEAD + k]`` is where block ``k``
of its array starts), so both see the same memory.

``start`` is a frame up to the robots' decisions (the world read, the referee's quiet check,
perception and ball filters, the robots' views), ``finish`` the walk and the drive after
them; each calls the per-phase kernels of this package, which mirror the reference one
function each and are tested one by one."""

from __future__ import annotations

import numpy as np

from coordination.fast import jit
from coordination.sim.fast.perception import P_SIGMA_TH, T_HY, perceive_into
from coordination.sim.fast.referee import R_BOX_LIMIT, quiet
from coordination.sim.fast.walk import W_ARRIVE_RAD
from coordination.sim.fast.world import drive, state_into

# Per-frame scalars (block "scalars" of F), written by Python before each call.
S_NOW, S_DT, S_WORLD_TIME, S_CODE, S_SINCE, S_PENDING, S_ILL0, S_ILL1, S_BVX, S_BVY = range(10)
# (name, rows, columns): columns 0 means "a fixed number of entries, rows of them".
_F_BLOCKS = (
    ("scalars", 1, 10), ("referee", 1, R_BOX_LIMIT + 1), ("perception", 1, P_SIGMA_TH + 1),
    ("tracker", 1, T_HY + 1), ("walk", 1, W_ARRIVE_RAD + 1),
    ("penalized", "n", 1), ("pose_error", "n", 3), ("ball_xy", "n", 2), ("velocity_xy", "n", 2),
    ("seen_at", "n", 1), ("command", "n", 3), ("fallen_until", "n", 1), ("busy_until", "n", 1),
    ("asked", "n", 3), ("poses", "n", 3), ("velocities", "n", 2), ("ball", 1, 2),
    ("ball_velocity", 1, 2), ("estimate", "n", 3), ("views", "n", 6), ("drive", "r", 3),
)  # fmt: skip
_I_BLOCKS = (
    ("records", "b", 1), ("bodies", "b", 1), ("drive_rows", "r", 1), ("teams", "n", 1),
    ("on", "n", 1), ("frames", "n", 1), ("mode", "n", 1),
)  # fmt: skip
F_NAMES = tuple(b[0] for b in _F_BLOCKS)
I_NAMES = tuple(b[0] for b in _I_BLOCKS)
HEAD = 2  # I[0]: robots, I[1]: batch records; then the offsets of F's blocks, then I's
(FB_SCALARS, FB_REFEREE, FB_PERCEPTION, FB_TRACKER, FB_WALK, FB_PENALIZED, FB_POSE_ERROR,
 FB_BALL_XY, FB_VELOCITY_XY, FB_SEEN_AT, FB_COMMAND, FB_FALLEN_UNTIL, FB_BUSY_UNTIL, FB_ASKED,
 FB_POSES, FB_VELOCITIES, FB_BALL, FB_BALL_VELOCITY, FB_ESTIMATE, FB_VIEWS,
 FB_DRIVE) = range(len(_F_BLOCKS))  # fmt: skip
_I_AT = HEAD + len(_F_BLOCKS) + len(_I_BLOCKS)  # where I's first block starts
(IB_RECORDS, IB_BODIES, IB_DRIVE_ROWS, IB_TEAMS, IB_ON, IB_FRAMES,
 IB_MODE) = range(HEAD + len(_F_BLOCKS), _I_AT)  # fmt: skip


class Blocks:
    """``F`` and ``I`` for ``n`` robots and ``r`` batch records, and a view of every block
    by name (2-D where a block of robots has columns)."""

    def __init__(self, n: int, r: int) -> None:
        sizes = {"n": n, "r": r, "b": n + 1, 1: 1}
        self.views: dict[str, np.ndarray] = {}
        arrays = []
        for blocks, first, dtype in ((_F_BLOCKS, 0, np.float64), (_I_BLOCKS, _I_AT, np.int64)):
            at, offsets = first, []
            for _, rows, cols in blocks:
                offsets.append(at)
                at += sizes[rows] * cols
            whole = np.zeros(at, dtype=dtype)
            arrays.append((whole, offsets))
            for (name, rows, cols), start_at in zip(blocks, offsets, strict=True):
                view = whole[start_at : start_at + sizes[rows] * cols]
                self.views[name] = (
                    view.reshape(sizes[rows], cols) if rows != 1 and cols > 1 else view
                )
        (self.F, f_at), (self.I, i_at) = arrays
        self.I[0], self.I[1] = n, r
        self.I[HEAD:_I_AT] = f_at + i_at

    def __getitem__(self, name: str) -> np.ndarray:
        return self.views[name]


@jit
def _f(fl, ix, k, rows, cols):
    at = ix[HEAD + k]
    return fl[at : at + rows * cols].reshape((rows, cols))


@jit
def _v(fl, ix, k, size):
    at = ix[HEAD + k]
    return fl[at : at + size]


@jit
def _i(ix, k, size):
    at = ix[k]
    return ix[at : at + size]


@jit
def read(fl, ix, rec):
    """``World.state`` from the batch records ``rec`` into the blocks."""
    n = ix[0]
    state_into(rec, _i(ix, IB_RECORDS, n + 1), _i(ix, IB_BODIES, n + 1), n,
               _f(fl, ix, FB_POSES, n, 3), _f(fl, ix, FB_VELOCITIES, n, 2),
               _v(fl, ix, FB_BALL, 2), _v(fl, ix, FB_BALL_VELOCITY, 2))  # fmt: skip


@jit
def start(fl, ix, fallen, rec, normal, uniform, from_records):
    """A frame up to the decisions. With ``from_records``: the bodies from the batch records ``rec``
    (``World.state``), then the referee's quiet check; if the frame is quiet (or without
    ``from_records``: the world state is in its blocks already, the referee has acted), perception,
    the ball filters and the robots' views (``fallen``: who has fallen). Returns whether it was
    quiet."""
    n = ix[0]
    s = _v(fl, ix, FB_SCALARS, 10)
    poses = _f(fl, ix, FB_POSES, n, 3)
    ball = _v(fl, ix, FB_BALL, 2)
    on = _i(ix, IB_ON, n)
    teams = _i(ix, IB_TEAMS, n)
    if from_records:
        state_into(rec, _i(ix, IB_RECORDS, n + 1), _i(ix, IB_BODIES, n + 1), n, poses,
                   _f(fl, ix, FB_VELOCITIES, n, 2), ball,
                   _v(fl, ix, FB_BALL_VELOCITY, 2))  # fmt: skip
        if not quiet(s[S_NOW], s[S_CODE], s[S_SINCE], s[S_PENDING], s[S_ILL0], s[S_ILL1],
                     _v(fl, ix, FB_REFEREE, R_BOX_LIMIT + 1), ball[0], ball[1], poses, on,
                     _v(fl, ix, FB_PENALIZED, n), teams):  # fmt: skip
            return False
    perceive_into(s[S_NOW], s[S_DT], s[S_WORLD_TIME], poses, _v(fl, ix, FB_FALLEN_UNTIL, n), on,
                  ball[0], ball[1], _f(fl, ix, FB_POSE_ERROR, n, 3), normal, uniform,
                  _v(fl, ix, FB_PERCEPTION, P_SIGMA_TH + 1), _f(fl, ix, FB_BALL_XY, n, 2),
                  _f(fl, ix, FB_VELOCITY_XY, n, 2), _v(fl, ix, FB_SEEN_AT, n),
                  _i(ix, IB_FRAMES, n), _v(fl, ix, FB_TRACKER, T_HY + 1), teams,
                  _f(fl, ix, FB_ESTIMATE, n, 3), _f(fl, ix, FB_VIEWS, n, 6), fallen)  # fmt: skip
    return True


@jit
def finish(fl, ix, kicked):
    """``Match._walk`` and ``World.drive`` for every robot (``drive``) over the blocks. The
    ball's velocity is the one read at the start of the frame unless ``kicked`` (then the
    scalars hold the body's)."""
    n, r = ix[0], ix[1]
    s = _v(fl, ix, FB_SCALARS, 10)
    if not kicked:
        bv = _v(fl, ix, FB_BALL_VELOCITY, 2)
        s[S_BVX], s[S_BVY] = bv[0], bv[1]
    drive(_i(ix, IB_MODE, n), _f(fl, ix, FB_ASKED, n, 3), _f(fl, ix, FB_ESTIMATE, n, 3),
          _i(ix, IB_TEAMS, n), _f(fl, ix, FB_COMMAND, n, 3), _v(fl, ix, FB_FALLEN_UNTIL, n),
          _v(fl, ix, FB_BUSY_UNTIL, n), _i(ix, IB_ON, n), s[S_WORLD_TIME],
          _v(fl, ix, FB_WALK, W_ARRIVE_RAD + 1), s[S_DT], _f(fl, ix, FB_POSES, n, 3), s[S_BVX],
          s[S_BVY], _i(ix, IB_DRIVE_ROWS, r), _f(fl, ix, FB_DRIVE, r, 3))  # fmt: skip
