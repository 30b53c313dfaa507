"""The U/V swap check at start (section 2.7.2): the 2008 Nao's camera often delivered V where
U belongs. With the robot looking at a ball when it starts, look for the ball through the
colour table as it is and through the table for swapped channels; whichever finds it tells
the order, kept for the rest of the half."""

from __future__ import annotations

from agent.vision.ball import find_ball
from agent.vision.camera import Camera
from agent.vision.params import VisionParams
from agent.vision.scan import scan
from agent.vision.table import ColorTable
from agent.vision.yuv import as_frame


def ball_seen(frame, camera: Camera, table: ColorTable, params: VisionParams) -> bool:
    step = max(2, int(round(params.scaled(frame.shape[1], params.column_step))) & ~1)
    s = scan(frame, camera, table, step)
    return find_ball(frame, camera, table, s, params)[0] is not None


def uv_swapped(image, camera: Camera, table: ColorTable, params: VisionParams | None = None):
    """True when the frame's U and V are swapped, False when they are in order, None when no
    ball is seen either way (look at a ball and ask again)."""
    frame = as_frame(image)
    p = params if params is not None else VisionParams()
    if ball_seen(frame, camera, table, p):
        return False
    if ball_seen(frame, camera, table.swapped(), p):
        return True
    return None
