"""The playbook: strategies, formations, roles and sub-roles as data, what they answer for a
game situation, and the standalone module robots run.

This is the base layer: it imports nothing of ``coordination``, ``agent`` or ``web``.
"""

from playbook.evaluate import Plan, Target, evaluate
from playbook.model import FORMAT_VERSION, Formation, Playbook, Role, Slot, Strategy, SubRole
from playbook.situation import Situation

__all__ = [
    "FORMAT_VERSION",
    "Formation",
    "Plan",
    "Playbook",
    "Role",
    "Situation",
    "Slot",
    "Strategy",
    "SubRole",
    "Target",
    "evaluate",
]
