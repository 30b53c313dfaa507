"""The fast frame's state in three arrays, so that a phase is one compiled call with a
handful of arguments (numba's dispatcher costs about half a microsecond per argument, and
boxing an array it returns more): ``P`` (float64, 1-D: the frame's scalars, the packed
configurations and the per-robot clocks), ``F`` (float64, rows of ``WIDTH``: the per-robot
vectors) and ``I`` (int64, 1-D: the row maps and per-robot codes). The Python side works on
views into them (``Blocks``), the kernels on the same blocks by offset (``I[HEAD + k]`` is
where block ``k`` starts in its array), so both see the same memory. Blocks are taken by
slicing only (a reshape would compile numba's whole error-message machinery).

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

WIDTH = 6  # columns of F
# Per-frame scalars (block "scalars" of P), written by Python before each call.
S_NOW, S_DT, S_WORLD_TIME, S_CODE, S_SINCE, S_PENDING, S_ILL0, S_ILL1, S_BVX, S_BVY = range(10)
# (name, array, rows, columns); rows "n": one per robot, "b": one per body (robots, ball).
_BLOCKS = (
    ("scalars", "P", 1, 10), ("referee", "P", 1, R_BOX_LIMIT + 1),
    ("perception", "P", 1, P_SIGMA_TH + 1), ("tracker", "P", 1, T_HY + 1),
    ("walk", "P", 1, W_ARRIVE_RAD + 1), ("penalized", "P", "n", 1), ("seen_at", "P", "n", 1),
    ("fallen_until", "P", "n", 1), ("busy_until", "P", "n", 1), ("ball", "P", 1, 2),
    ("ball_velocity", "P", 1, 2),
    ("pose_error", "F", "n", 3), ("ball_xy", "F", "n", 2), ("velocity_xy", "F", "n", 2),
    ("command", "F", "n", 3), ("asked", "F", "n", 3), ("poses", "F", "n", 3),
    ("velocities", "F", "n", 2), ("estimate", "F", "n", 3), ("views", "F", "n", 6),
    ("records", "I", "b", 1), ("bodies", "I", "b", 1), ("teams", "I", "n", 1),
    ("on", "I", "n", 1), ("frames", "I", "n", 1), ("mode", "I", "n", 1),
)  # fmt: skip
NAMES = tuple(b[0] for b in _BLOCKS)
HEAD = 1  # I[0]: robots; then the offsets of the blocks, then I's own blocks
(B_SCALARS, B_REFEREE, B_PERCEPTION, B_TRACKER, B_WALK, B_PENALIZED, B_SEEN_AT,
 B_FALLEN_UNTIL, B_BUSY_UNTIL, B_BALL, B_BALL_VELOCITY, B_POSE_ERROR, B_BALL_XY,
 B_VELOCITY_XY, B_COMMAND, B_ASKED, B_POSES, B_VELOCITIES, B_ESTIMATE, B_VIEWS, B_RECORDS,
 B_BODIES, B_TEAMS, B_ON, B_FRAMES, B_MODE) = range(len(_BLOCKS))  # fmt: skip


class Blocks(dict):
    """``P``, ``F`` and ``I`` for ``n`` robots, and a view of every block by name (a dict:
    the frame looks blocks up some twenty times a frame, and a dict's own lookup is a
    fraction of a method call's cost)."""

    def __init__(self, n: int) -> None:
        super().__init__()
        sizes = {"n": n, "b": n + 1, 1: 1}
        at = {"P": 0, "F": 0, "I": HEAD + len(_BLOCKS)}
        offsets = []
        for _, array, rows, cols in _BLOCKS:
            offsets.append(at[array])
            at[array] += sizes[rows] * (1 if array == "F" else cols)
        self.P = np.zeros(at["P"])
        self.F = np.zeros((at["F"], WIDTH))
        self.I = np.zeros(at["I"], dtype=np.int64)
        self.I[0] = n
        self.I[HEAD : HEAD + len(_BLOCKS)] = offsets
        whole = {"P": self.P, "F": self.F, "I": self.I}
        for (name, array, rows, cols), start_at in zip(_BLOCKS, offsets, strict=True):
            k = sizes[rows]
            if array == "F":
                self[name] = self.F[start_at : start_at + k, :cols]
            else:
                self[name] = whole[array][start_at : start_at + k * cols]


@jit
def _blocks(pl, fl, ix):
    """Every block as its view, in ``_BLOCKS`` order (one function: a helper per block kind
    would be compiled again for every block index, numba typing constants as literals)."""
    n = ix[0]
    o = ix[HEAD : HEAD + B_MODE + 1]
    return (
        pl[o[B_SCALARS] : o[B_SCALARS] + 10],
        pl[o[B_REFEREE] : o[B_REFEREE] + R_BOX_LIMIT + 1],
        pl[o[B_PERCEPTION] : o[B_PERCEPTION] + P_SIGMA_TH + 1],
        pl[o[B_TRACKER] : o[B_TRACKER] + T_HY + 1],
        pl[o[B_WALK] : o[B_WALK] + W_ARRIVE_RAD + 1],
        pl[o[B_PENALIZED] : o[B_PENALIZED] + n],
        pl[o[B_SEEN_AT] : o[B_SEEN_AT] + n],
        pl[o[B_FALLEN_UNTIL] : o[B_FALLEN_UNTIL] + n],
        pl[o[B_BUSY_UNTIL] : o[B_BUSY_UNTIL] + n],
        pl[o[B_BALL] : o[B_BALL] + 2],
        pl[o[B_BALL_VELOCITY] : o[B_BALL_VELOCITY] + 2],
        fl[o[B_POSE_ERROR] : o[B_POSE_ERROR] + n, :3],
        fl[o[B_BALL_XY] : o[B_BALL_XY] + n, :2],
        fl[o[B_VELOCITY_XY] : o[B_VELOCITY_XY] + n, :2],
        fl[o[B_COMMAND] : o[B_COMMAND] + n, :3],
        fl[o[B_ASKED] : o[B_ASKED] + n, :3],
        fl[o[B_POSES] : o[B_POSES] + n, :3],
        fl[o[B_VELOCITIES] : o[B_VELOCITIES] + n, :2],
        fl[o[B_ESTIMATE] : o[B_ESTIMATE] + n, :3],
        fl[o[B_VIEWS] : o[B_VIEWS] + n, :6],
        ix[o[B_RECORDS] : o[B_RECORDS] + n + 1],
        ix[o[B_BODIES] : o[B_BODIES] + n + 1],
        ix[o[B_TEAMS] : o[B_TEAMS] + n],
        ix[o[B_ON] : o[B_ON] + n],
        ix[o[B_FRAMES] : o[B_FRAMES] + n],
        ix[o[B_MODE] : o[B_MODE] + n],
    )


@jit
def read(pl, fl, ix, rec):
    """``World.state`` from the batch records ``rec`` into the blocks."""
    b = _blocks(pl, fl, ix)
    state_into(rec, b[B_RECORDS], b[B_BODIES], ix[0], b[B_POSES], b[B_VELOCITIES], b[B_BALL],
               b[B_BALL_VELOCITY])  # fmt: skip


@jit
def start(pl, fl, ix, fallen, rec, normal, uniform, from_records):
    """A frame up to the decisions. With ``from_records``: the bodies from the batch records
    ``rec`` (``World.state``), then the referee's quiet check; if the frame is quiet (or
    without ``from_records``: the world state is in its blocks already, the referee has
    acted), perception, the ball filters and the robots' views (``fallen``: who has fallen).
    Returns whether it was quiet."""
    b = _blocks(pl, fl, ix)
    s, poses, ball, on, teams = b[B_SCALARS], b[B_POSES], b[B_BALL], b[B_ON], b[B_TEAMS]
    if from_records:
        state_into(rec, b[B_RECORDS], b[B_BODIES], ix[0], poses, b[B_VELOCITIES], ball,
                   b[B_BALL_VELOCITY])  # fmt: skip
        if not quiet(s[S_NOW], s[S_CODE], s[S_SINCE], s[S_PENDING], s[S_ILL0], s[S_ILL1],
                     b[B_REFEREE], ball[0], ball[1], poses, on, b[B_PENALIZED],
                     teams):  # fmt: skip
            return False
    perceive_into(s[S_NOW], s[S_DT], s[S_WORLD_TIME], poses, b[B_FALLEN_UNTIL], on, ball[0],
                  ball[1], b[B_POSE_ERROR], normal, uniform, b[B_PERCEPTION], b[B_BALL_XY],
                  b[B_VELOCITY_XY], b[B_SEEN_AT], b[B_FRAMES], b[B_TRACKER], teams,
                  b[B_ESTIMATE], b[B_VIEWS], fallen)  # fmt: skip
    return True


@jit
def finish(pl, fl, ix, drive_rows, out, kicked):
    """``Match._walk`` and ``World.drive`` for every robot (``drive``) over the blocks, the
    batch records into ``out`` by ``drive_rows``. The ball's velocity is the one read at the
    start of the frame unless ``kicked`` (then the scalars hold the body's)."""
    b = _blocks(pl, fl, ix)
    s = b[B_SCALARS]
    if not kicked:
        s[S_BVX], s[S_BVY] = b[B_BALL_VELOCITY][0], b[B_BALL_VELOCITY][1]
    drive(b[B_MODE], b[B_ASKED], b[B_ESTIMATE], b[B_TEAMS], b[B_COMMAND], b[B_FALLEN_UNTIL],
          b[B_BUSY_UNTIL], b[B_ON], s[S_WORLD_TIME], b[B_WALK], s[S_DT], b[B_POSES], s[S_BVX],
          s[S_BVY], drive_rows, out)  # fmt: skip
