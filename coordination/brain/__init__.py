"""The per-robot team brain: one robot's team decisions from what it perceives, what it heard
from its teammates and what the game controller says, by its team's playbook.

Pure team play: it imports ``coordination``'s decision modules and ``playbook``, never the
simulator, ``agent`` or ``web``, so the simulator and a real robot run the same decisions.
Modules, one job each: ``frame`` (what goes in and out each frame), ``config``
(``BrainConfig``), ``plan`` (the playbook's answer, ``PlanView``), ``mates`` (the model of the
teammates heard), ``skills`` (the ball skills a body supplies), ``playbook_brain``
(``PlaybookBrain``).
"""

from coordination.brain.config import BrainConfig
from coordination.brain.frame import Decision, GameInfo, Perceived, Point, Pose
from coordination.brain.mates import Heard, Teammates
from coordination.brain.plan import PlanView
from coordination.brain.playbook_brain import BACKUP, GOALIE, ON_BALL_M, PlaybookBrain
from coordination.brain.skills import BallSkills

__all__ = [
    "BACKUP",
    "GOALIE",
    "ON_BALL_M",
    "BallSkills",
    "BrainConfig",
    "Decision",
    "GameInfo",
    "Heard",
    "Perceived",
    "PlanView",
    "PlaybookBrain",
    "Point",
    "Pose",
    "Teammates",
]
