"""Tunable numbers of the vision pipeline, with units. Pixel counts are for a 640-wide image
and scale with the width (``scaled``)."""

from __future__ import annotations

from dataclasses import dataclass
from dataclasses import field as dc_field

from agent.vision.objects import goal_colours
from playbook.field import NAO2008, FieldGeometry


@dataclass(frozen=True)
class VisionParams:
    field: FieldGeometry = NAO2008
    goals: dict[int, str] = dc_field(default_factory=goal_colours)  # colour by side, field frame
    goalie: bool = False  # the goalie extends lines (section 2.6.6)
    column_step: int = 4  # px between vertical scanlines
    line_column_step: int = 8  # px between the vertical scanlines searched for line points
    line_row_step: int = 12  # px between horizontal scanlines for line points
    edge_threshold: int = 18  # Y step of an uphill / downhill edge
    ball_min_pixels: int = 6  # scanline pixels of a ball blob worth a look
    ball_max_soft: float = 0.35  # largest share of soft orange in a large ball
    ball_small_radius: float = 6.0  # px: below this a ball is "small" and checked harder
    post_min_height: int = 10  # px
    post_bad_pixels: int = 4  # wrong pixels that stop a verticalScan / horizontalScan
    post_core_fraction: float = 0.6  # share of the right colour in a solid core column or row
    post_max_soft: float = 0.5
    line_min_points: int = 3
    line_fit_px: float = 3.0  # px off a line for a point to join it
    corner_angle_tolerance: float = 0.45  # rad off 90 degrees, measured on the ground
    corner_post_tolerance: float = 0.5  # m, or a quarter of the distance if larger
    robot_min_pixels: int = 8  # scanline pixels of a marking worth a look

    def scaled(self, width: int, px: float) -> float:
        return px * width / 640.0
