"""The brain in the 'zones' fail-safe: with nothing heard for the comm timeout, a field player
plays the ball in its own zone, and looks for it there when it has lost it."""

from dataclasses import replace
from pathlib import Path

import pytest

from coordination.brain import GameInfo, Perceived, PlaybookBrain
from coordination.sim import scenario as scenarios
from coordination.sim.skills import SIM_SKILLS, search_turn
from coordination.situational import backup_position

ROOT = Path(__file__).resolve().parents[3]
POSE = (-1.0, 1.0, 0.3)


def _silent_brain(fail_safe: str) -> PlaybookBrain:
    """Robot 3 of the total-breakdown home team, after 6 s of PLAYING with nothing heard."""
    home = scenarios.load(ROOT / "scenarios" / "total-breakdown.yaml").home
    brain = PlaybookBrain(0, 3, home.playbook, replace(home.brain, fail_safe=fail_safe),
                          skills=SIM_SKILLS)  # fmt: skip
    seen = Perceived(POSE, (1.0, 1.5), 0.0, 5, False)
    for k in range(13):  # decisions 0.5 s apart: the silence is a breakdown, not a penalty
        brain.decide(seen, _game(0.5 * k))
    return brain


def _game(now: float) -> GameInfo:
    return GameInfo(now, "PLAYING", now, True, frozenset({1, 2, 3, 4}))


@pytest.mark.parametrize(
    ("name", "fail_safe", "ball", "age", "chasing"),
    [
        ("its zone, seen now: chases", "zones", (1.0, 1.5), 0.0, True),
        ("its zone, lost 6 s ago: looks for it", "zones", (1.0, 1.5), 6.0, True),
        ("another's zone, lost: its backup position", "zones", (1.0, 0.0), 6.0, False),
        ("another's zone, seen now: its backup position", "zones", (1.0, 0.0), 0.0, False),
        ("the seed's: outside the back third, never", "seed", (1.0, 1.5), 0.0, False),
    ],
)
def test_a_silent_field_player_by_its_zone(name, fail_safe, ball, age, chasing):
    brain = _silent_brain(fail_safe)
    d = brain.decide(Perceived(POSE, ball, age, 5 if age == 0.0 else 0, False), _game(6.5))
    assert d.backup and d.role == "BACKUP"
    assert d.chasing is chasing, name
    if chasing and age > brain.config.search_after_s:
        assert d.target == search_turn(POSE)  # turns on the spot, where it last had the ball
    elif not chasing:
        assert d.target[:2] == backup_position(3, brain.field)
