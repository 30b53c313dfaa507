"""Robots (section 2.7.1): blobs of a uniform marking colour (red, or navy for blue), with
the distance from where the robot's feet meet the field below the marking or, when they are
not in view, from the marking band's known height; bearing from the blob's centre."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from agent.vision.camera import Camera
from agent.vision.colors import Color, lut
from agent.vision.geometry import point_on_plane
from agent.vision.objects import ROBOT_BAND, ROBOT_RADIUS
from agent.vision.params import VisionParams
from agent.vision.scan import Scan, box_of, classify_points
from agent.vision.table import ColorTable

TEAMS = {"red": Color.RED, "blue": Color.NAVY}
_GREEN = lut({Color.GREEN, Color.BLUE_GREEN})
_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class RobotPercept:
    team: str  # "red" or "blue"
    distance: float  # m, to the robot's centre
    bearing: float  # rad
    position: tuple[float, float]  # robot ground frame
    box: tuple[int, int, int, int]  # marking: left, top, right, bottom (px)
    distance_from: str  # "feet" or "band"


def find_robots(frame, camera: Camera, table: ColorTable, scan: Scan, p: VisionParams):
    out = []
    h = frame.shape[0]
    for team, colour in TEAMS.items():
        mask = scan.classes == colour
        box = box_of(mask)
        if box is None:
            continue
        br, _, bc, _ = box  # the blobs are found in the block of the mask that holds them
        labels, n = ndimage.label(mask[box[0] : box[1], box[2] : box[3]], structure=_EIGHT)
        sizes = np.bincount(labels.ravel())[1:]
        for k, sl in enumerate(ndimage.find_objects(labels)):
            if sizes[k] < p.robot_min_pixels:
                continue
            top, bottom = br + sl[0].start, br + sl[0].stop - 1
            left = int(scan.cols[bc + sl[1].start])
            right = int(scan.cols[bc + sl[1].stop - 1])
            u = (left + right) / 2.0 + 0.5
            feet = _feet_row(frame, table, int(u), bottom, h)
            if feet is not None:
                at = point_on_plane(camera, u, feet + 0.5, 0.0)
                how = "feet"
            else:
                at = point_on_plane(camera, u, bottom + 1.0, ROBOT_BAND[0])
                how = "band"
            if at is None:
                continue
            d = math.hypot(*at)
            at = (at[0] * (d + ROBOT_RADIUS) / d, at[1] * (d + ROBOT_RADIUS) / d)
            out.append(RobotPercept(team, math.hypot(*at), math.atan2(at[1], at[0]), at,
                                    (left, top, right, bottom), how))  # fmt: skip
    return tuple(out)


def _feet_row(frame, table, u: int, bottom: int, h: int) -> int | None:
    """First row below the marking where the field shows (three green pixels in a row)."""
    rows = np.arange(bottom + 1, h)
    if len(rows) < 3:
        return None
    green = _GREEN[classify_points(frame, table, rows, np.full(len(rows), u))]
    three = green[:-2] & green[1:-1] & green[2:]
    idx = np.flatnonzero(three)
    if len(idx) == 0:
        return None
    return int(rows[idx[0]]) - 1
