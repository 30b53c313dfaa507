"""The colours the synthetic camera paints the 2008 field with (RGB 0..255), and the class each
one should be read as. The shipped colour table is generated from this palette."""

from __future__ import annotations

from agent.vision.colors import Color

#: material -> (RGB, class it stands for)
MATERIALS: dict[str, tuple[tuple[int, int, int], Color]] = {
    "carpet": ((45, 130, 50), Color.GREEN),
    "line": ((235, 235, 230), Color.WHITE),
    "ball": ((250, 105, 15), Color.ORANGE),
    "yellow": ((230, 205, 35), Color.YELLOW),
    "blue": ((35, 115, 215), Color.BLUE),
    "white_goal": ((240, 240, 240), Color.WHITE),
    "red": ((200, 20, 45), Color.RED),
    "navy": ((25, 30, 105), Color.NAVY),
    "robot": ((205, 205, 210), Color.WHITE),
    "robot_dark": ((75, 75, 80), Color.UNDEFINED),
    "wall": ((115, 95, 75), Color.UNDEFINED),
    "sky": ((80, 80, 90), Color.UNDEFINED),
}

TEAM_MATERIAL = {"red": "red", "blue": "navy"}
GOAL_MATERIAL = {"yellow": "yellow", "blue": "blue", "white": "white_goal"}
