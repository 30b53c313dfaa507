"""A small playbook built in code, so model tests do not depend on the YAML loader."""

import pytest

from playbook.conditions import BallIn, BallLostFor, BallSide, GameStateIs
from playbook.field import NAO2008
from playbook.model import (
    Formation,
    FormationChoice,
    Playbook,
    Role,
    Slot,
    Strategy,
    SubRole,
    SubRoleChoice,
)
from playbook.positions import BallOffset, FaceOpponentGoal, FixedHeading, FixedPoint, Mirror, Path


def build_small_playbook() -> Playbook:
    sub_roles = {
        "CHASE_NORMAL": SubRole("CHASE_NORMAL"),
        "CHASE_AROUND_BOX": SubRole("CHASE_AROUND_BOX", flags=frozenset({"avoid_own_goal_box"})),
        "DEFEND": SubRole("DEFEND", BallOffset((-1.5, 0.0), (-2.3, -1.0), (-1.0, 1.0))),
        "ATTACK_LEFT": SubRole("ATTACK_LEFT", BallOffset((1.0, 1.0), (0.0, 0.5), (2.0, 1.5))),
        "ATTACK_RIGHT": SubRole("ATTACK_RIGHT", Mirror("ATTACK_LEFT")),
        "RIGHT_DEEP_BACK": SubRole("RIGHT_DEEP_BACK", FixedPoint((-2.2, -1.8))),
        "LEFT_DEEP_BACK": SubRole("LEFT_DEEP_BACK", Mirror("RIGHT_DEEP_BACK")),
        "MIDFIELD": SubRole("MIDFIELD", FixedPoint((0.0, 0.0)), FaceOpponentGoal()),
        "SEARCH_ROAM": SubRole("SEARCH_ROAM", Path(((0.0, 0.0), (1.0, 0.0)), 0.5, False)),
        "KEEPER": SubRole("KEEPER", FixedPoint((-2.8, 0.0)), FixedHeading(0.0)),
    }
    roles = {
        "CHASER": Role(
            "CHASER",
            (
                SubRoleChoice("CHASE_AROUND_BOX", BallIn("own_penalty_area", 0.3)),
                SubRoleChoice("CHASE_NORMAL"),
            ),
        ),
        "DEFENDER": Role(
            "DEFENDER",
            (
                SubRoleChoice("DEFEND"),
                SubRoleChoice("LEFT_DEEP_BACK"),
                SubRoleChoice("RIGHT_DEEP_BACK"),
            ),
        ),
        "ATTACKER": Role(
            "ATTACKER",
            (
                SubRoleChoice("ATTACK_RIGHT", BallSide("left")),
                SubRoleChoice("ATTACK_LEFT"),
                SubRoleChoice("MIDFIELD"),
            ),
        ),
        "SEARCHER": Role("SEARCHER", (SubRoleChoice("SEARCH_ROAM"),)),
        "GOALIE": Role("GOALIE", (SubRoleChoice("KEEPER"),)),
    }
    formations = {
        "Normal": Formation(
            "Normal", (Slot("CHASER"), Slot("DEFENDER"), Slot("ATTACKER")), "chase_time"
        ),
        "Goalbox": Formation(
            "Goalbox",
            (
                Slot("DEFENDER", "LEFT_DEEP_BACK"),
                Slot("DEFENDER", "RIGHT_DEEP_BACK"),
                Slot("ATTACKER", "MIDFIELD"),
            ),
            roles_by_players={1: (Slot("DEFENDER", "LEFT_DEEP_BACK"),)},
        ),
        "Finder": Formation("Finder", (Slot("SEARCHER"), Slot("DEFENDER"), Slot("ATTACKER"))),
        "Ready": Formation("Ready", (Slot("DEFENDER"), Slot("ATTACKER"), Slot("ATTACKER"))),
    }
    strategies = {
        "sWin": Strategy(
            "sWin",
            (
                FormationChoice("Ready", GameStateIs(("READY", "SET"))),
                FormationChoice("Goalbox", BallIn("own_goal_box")),
                FormationChoice("Finder", BallLostFor(5.0)),
                FormationChoice("Normal"),
            ),
        ),
        "sSolo": Strategy("sSolo", (FormationChoice("Normal"),)),
    }
    return Playbook(
        name="small",
        field=NAO2008,
        team_size=4,
        strategies=strategies,
        formations=formations,
        roles=roles,
        sub_roles=sub_roles,
        default_strategy="sWin",
        strategy_by_players={1: "sSolo"},
        goalie=Slot("GOALIE"),
    )


@pytest.fixture
def small_playbook() -> Playbook:
    pb = build_small_playbook()
    assert pb.check_references() == []
    return pb
