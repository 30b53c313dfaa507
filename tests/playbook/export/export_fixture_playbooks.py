"""Playbooks built in code for the export tests and the plan-cost benchmark.

``rich_playbook`` touches every position model (every ball_offset variant, samples with and
without mirror_y, on one line and single, paths closed / open / still, mirrors of mirrors),
every heading, every condition (nested, empty all / any), the flag, roles_by_players,
strategy_by_players, pinned sub-roles, both assignments and a goalie given by the playbook
and overridden by a formation. Integer coordinates are kept on purpose: the export must keep
them integers so signed zeros come out as the library's.
"""

from __future__ import annotations

import math

from playbook.conditions import (
    ALWAYS,
    All,
    Any,
    BallIn,
    BallInRect,
    BallLostFor,
    BallSide,
    FieldPlayers,
    GameStateIs,
    GoalieActive,
    Not,
    SinceKickoffBelow,
)
from playbook.field import NAO2008, SPL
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
from playbook.positions import (
    BallOffset,
    FaceBall,
    FaceOpponentGoal,
    FixedHeading,
    FixedPoint,
    Mirror,
    Path,
    Sample,
    Samples,
)

AVOID = frozenset({"avoid_own_goal_box"})


def _samples(pairs, mirror_y=False) -> Samples:
    return Samples(tuple(Sample(b, t) for b, t in pairs), mirror_y)


def rich_playbook() -> Playbook:
    sub_roles = [
        SubRole("CHASE_NORMAL"),
        SubRole("CHASE_AROUND_BOX", BallOffset((0, 0), (-4.5, -3), (4.5, 3)), flags=AVOID),
        SubRole("DEF_BOX", BallOffset((-1.5, 0.0), (-4.5, -1.0), (-3.5, 1.0)), flags=AVOID),
        SubRole("XLINE", BallOffset((0, 0), (-2.0, -3.0), (-2.0, 3.0)), FixedHeading(0.5)),
        SubRole("YLINE", BallOffset((1.0, 0.0), (-4.5, 1.0), (4.5, 1.0)), FaceOpponentGoal()),
        SubRole("OFFPOINT", BallOffset((1.0, 1.0), (-1.0, -1.0), (-1.0, -1.0))),
        SubRole("POINT_INT", FixedPoint((0, 0))),
        SubRole("MIRROR_INT", Mirror("POINT_INT"), FaceOpponentGoal()),
        SubRole(
            "SAMPLED",
            _samples(
                [
                    ((-4.0, 0.0), (-3.6, 0.0)),
                    ((-2.0, 2.0), (-3.0, 1.0)),
                    ((0.0, 1.0), (-2.0, 0.5)),
                    ((2.0, 2.5), (-1.0, 1.5)),
                    ((4.0, 0.0), (0.0, 0.0)),
                    ((0.0, 0.0), (-2.5, 0.0)),
                    ((-2.0, -2.0), (-3.0, -1.2)),  # mirrors (-2, 2): kept, not repeated
                ],
                mirror_y=True,
            ),
            flags=AVOID,
        ),
        SubRole(
            "SAMPLED_LINE",
            _samples([((-3, -1), (1, 2)), ((0, 0), (2, 0)), ((3, 1), (3.5, -2))]),
        ),
        SubRole("SAMPLED_ONE", _samples([((1.0, 1.0), (0.5, -0.5))]), FixedHeading(-2)),
        SubRole("SAMPLED_TWO", _samples([((-1.0, 0.0), (-2.0, 1.0)), ((1.0, 0.0), (2.0, -1.0))])),
        SubRole("MIRROR_SAMPLED", Mirror("SAMPLED")),
        SubRole("MIRROR_OF_MIRROR", Mirror("MIRROR_SAMPLED"), FaceOpponentGoal()),
        SubRole("ROAM_CLOSED", Path(((-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)), 0.3)),
        SubRole("ROAM_OPEN", Path(((-3.0, 0.0), (0.0, 1.5), (3.0, 0.0)), 0.25, closed=False)),
        SubRole("ROAM_STILL", Path(((1.0, -1.0),), 0.2)),
        SubRole("KEEPER", BallOffset((0.0, 0.0), (-4.3, -0.7), (-4.3, 0.7))),
        SubRole("KEEPER_OUT", FixedPoint((-3.9, 0.0)), FixedHeading(0)),
        SubRole("KEEPER_LINE", FixedPoint((-4.5, 0.0)), FaceBall()),
    ]
    roles = [
        Role(
            "CHASER",
            (
                SubRoleChoice("CHASE_AROUND_BOX", BallIn("own_penalty_area", 0.3)),
                SubRoleChoice("CHASE_NORMAL"),
            ),
        ),
        Role(
            "DEFENDER",
            (
                SubRoleChoice("DEF_BOX", All((BallIn("own_half"), Not(BallSide("right"))))),
                SubRoleChoice(
                    "XLINE", Any((BallInRect(-1.0, -3.0, 1.0, -1.0), GoalieActive(False)))
                ),
                SubRoleChoice("SAMPLED"),
            ),
        ),
        Role(
            "ATTACKER",
            (
                SubRoleChoice("YLINE", BallIn("opponent_half", -0.2)),
                SubRoleChoice("MIRROR_SAMPLED", BallSide("left")),
                SubRoleChoice("MIRROR_OF_MIRROR", FieldPlayers(1, 2)),
                SubRoleChoice("SAMPLED_LINE", BallIn("right_half")),  # last: taken anyway
            ),
        ),
        Role(
            "SUPPORTER",
            (
                SubRoleChoice("POINT_INT", Any(())),  # never holds
                SubRoleChoice("SAMPLED_ONE", GameStateIs(("READY", "SET"))),
                SubRoleChoice("SAMPLED_TWO", SinceKickoffBelow(5.0)),
                SubRoleChoice("MIRROR_INT", BallIn("middle_third", 0.1)),
                SubRoleChoice("OFFPOINT", All(())),  # always holds
                SubRoleChoice("ROAM_STILL"),  # never reached
            ),
        ),
        Role(
            "SEARCHER",
            (
                SubRoleChoice(
                    "ROAM_STILL", All((BallLostFor(20.0), Not(FieldPlayers(1, 1)), ALWAYS))
                ),
                SubRoleChoice("ROAM_OPEN", BallLostFor(10.0)),
                SubRoleChoice("ROAM_CLOSED"),
            ),
        ),
        Role(
            "GOALIE",
            (
                SubRoleChoice("KEEPER_OUT", Any((BallIn("own_goal_box"), BallIn("back_third")))),
                SubRoleChoice("KEEPER"),
            ),
        ),
        Role("GOALIE2", (SubRoleChoice("KEEPER_LINE", ALWAYS), SubRoleChoice("KEEPER"))),
    ]
    formations = [
        Formation(
            "Normal",
            (
                Slot("CHASER"),
                Slot("DEFENDER"),
                Slot("ATTACKER"),
                Slot("SUPPORTER"),
                Slot("SEARCHER"),
            ),
            "chase_time",
            roles_by_players={
                1: (Slot("CHASER"),),
                2: (Slot("CHASER"), Slot("DEFENDER", "DEF_BOX")),
            },
        ),
        Formation(
            "Defend",
            (
                Slot("DEFENDER", "XLINE"),
                Slot("DEFENDER", "MIRROR_INT"),
                Slot("ATTACKER"),
                Slot("SUPPORTER", "SAMPLED_ONE"),
                Slot("CHASER"),
            ),
            goalie=Slot("GOALIE2"),
        ),
        Formation(
            "Search",
            (
                Slot("SEARCHER"),
                Slot("SEARCHER"),
                Slot("DEFENDER"),
                Slot("ATTACKER"),
                Slot("SUPPORTER"),
            ),
        ),
        Formation(
            "Kickoff",
            (
                Slot("CHASER"),
                Slot("SUPPORTER"),
                Slot("SUPPORTER"),
                Slot("DEFENDER"),
                Slot("ATTACKER"),
            ),
            "chase_time",
            roles_by_players={3: (Slot("CHASER"), Slot("ATTACKER", "YLINE"), Slot("GOALIE"))},
            hold=10.0,
            goalie=Slot("GOALIE", "KEEPER_LINE"),
        ),
        Formation("Short", (Slot("CHASER"), Slot("ATTACKER")), "chase_time"),
    ]
    strategies = [
        Strategy(
            "sMain",
            (
                FormationChoice(
                    "Kickoff", All((SinceKickoffBelow(10.0), GameStateIs(("PLAYING",))))
                ),
                FormationChoice("Search", BallLostFor(3.0)),
                FormationChoice(
                    "Defend", Any((BallIn("back_third"), BallIn("own_penalty_area", 0.5)))
                ),
                FormationChoice("Normal"),
            ),
        ),
        Strategy(
            "sLast",  # the last one is taken when none holds, even with a condition of its own
            (
                FormationChoice("Defend", GoalieActive(False)),
                FormationChoice("Search", Not(ALWAYS)),
                FormationChoice("Short", BallIn("front_third")),
            ),
        ),
        Strategy("sAll", (FormationChoice("Normal", ALWAYS), FormationChoice("Defend"))),
        Strategy(
            "sState",
            (
                FormationChoice("Kickoff", GameStateIs(("INITIAL", "READY", "SET"))),
                FormationChoice("Search", BallIn("opponent_goal_box", 0.2)),
                FormationChoice("Defend", BallIn("opponent_penalty_area")),
                FormationChoice("Normal", BallIn("left_half", -0.5)),
                FormationChoice("Short", Not(BallIn("field"))),
                FormationChoice("Normal"),
            ),
        ),
    ]
    pb = Playbook(
        name="rich 'test' playbook",
        field=SPL,
        team_size=6,
        strategies={s.name: s for s in strategies},
        formations={f.name: f for f in formations},
        roles={r.name: r for r in roles},
        sub_roles={s.name: s for s in sub_roles},
        default_strategy="sMain",
        strategy_by_players={1: "sLast", 2: "sAll", 4: "sState"},
        goalie=Slot("GOALIE"),
    )
    assert pb.check_references() == []
    return pb


def goalless_playbook() -> Playbook:
    """No playbook goalie, but one formation brings its own; the 2008 field."""
    sub_roles = [
        SubRole("CHASE", BallOffset((0.0, 0.0), (-3.0, -2.0), (3.0, 2.0))),
        SubRole("BACK", BallOffset((-1.0, 0.5), (-2.5, -1.5), (-0.5, 1.5)), flags=AVOID),
        SubRole("WING", Mirror("BACK"), FixedHeading(math.pi)),
        SubRole("KEEP", FixedPoint((-2.9, 0.0)), FaceBall()),
    ]
    roles = [
        Role("CHASER", (SubRoleChoice("CHASE"),)),
        Role("BACK", (SubRoleChoice("WING", BallSide("left")), SubRoleChoice("BACK"))),
        Role("KEEPER", (SubRoleChoice("KEEP"),)),
    ]
    formations = [
        Formation("Plain", (Slot("CHASER"), Slot("BACK"), Slot("BACK", "WING"))),
        Formation(
            "Guarded",
            (Slot("BACK"), Slot("CHASER"), Slot("BACK")),
            "chase_time",
            goalie=Slot("KEEPER"),
        ),  # fmt: skip
    ]
    strategies = [
        Strategy(
            "sOnly",
            (
                FormationChoice("Guarded", BallIn("own_half", 0.25)),
                FormationChoice("Plain"),
            ),
        )
    ]
    pb = Playbook(
        name="goalless",
        field=NAO2008,
        team_size=3,
        strategies={s.name: s for s in strategies},
        formations={f.name: f for f in formations},
        roles={r.name: r for r in roles},
        sub_roles={s.name: s for s in sub_roles},
        default_strategy="sOnly",
    )
    assert pb.check_references() == []
    return pb
