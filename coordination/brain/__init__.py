"""The per-robot team brain: one robot's team decisions from what it perceives, what it heard
from its teammates and what the game controller says, by its team's playbook.

Pure team play: it imports ``coordination``'s decision modules and ``playbook``, never the
simulator, ``agent`` or ``web``, so the simulator and a real robot run the same decisions.
Modules, one job each: ``frame`` (what goes in and out each frame), ``config``
(``BrainConfig``), ``plan`` (what the brain asks of its playbook, ``PlaybookSource``, and the
library's answer), ``mates`` (the model of the
teammates heard), ``skills`` (the ball skills a body supplies), ``playbook_brain``
(``PlaybookBrain``).

The seam to the playbook: the brain asks only ``PlaybookSource`` (field, goalie number,
``plan(situation, formation=None)``). Give ``PlaybookBrain`` a library ``Playbook`` and it
wraps it in ``LibraryPlaybook``; on a robot, an adapter over the exported standalone module's
``plan`` answers the same protocol, and the brain runs unchanged without the library's
evaluation.
"""

from coordination.brain.config import BrainConfig
from coordination.brain.frame import Decision, GameInfo, Perceived, Point, Pose
from coordination.brain.mates import Heard, Teammates
from coordination.brain.plan import (
    LibraryPlaybook,
    PlanAnswer,
    PlaybookSource,
    SlotTarget,
)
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
    "LibraryPlaybook",
    "Perceived",
    "PlanAnswer",
    "PlaybookSource",
    "PlaybookBrain",
    "Point",
    "Pose",
    "SlotTarget",
    "Teammates",
]
