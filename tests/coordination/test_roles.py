"""The seed's CHASER / DEFENDER rules (section 4.2.5), table-driven from its own sentences."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coordination.roles import (
    ATTACKER,
    CHASER,
    DEFAULT_CHASER_THRESHOLDS,
    DEFAULT_DEFENDER_THRESHOLDS,
    DEFENDER,
    Candidate,
    Claim,
    DefenderCandidate,
    FieldPlayerView,
    Thresholds,
    decide_chaser,
    decide_defender,
    distance_to_own_goal,
    field_role,
    tiered_claim,
)

T = Thresholds(epsilon=0.5, delta=1.5, lambda_=1.0)


def c(number: int, chase_time: float, calling: bool = False) -> Candidate:
    return Candidate(number, chase_time, calling)


# (seed sentence, me, mates, was_chasing, expected)
CHASER_TABLE = [
    (
        "1. chasetime(A) - min < epsilon and no higher robot is calling off A",
        c(2, 3.2),
        [c(3, 3.0), c(4, 5.0)],
        False,
        True,
    ),
    ("A alone is its own minimum and chases", c(2, 7.0), [], False, True),
    ("outside epsilon, not already chasing: does not start", c(2, 3.8), [c(3, 3.0)], False, False),
    (
        "2. chasetime(A) - min < delta and it was already chasing and no higher robot is calling "
        "off A",
        c(2, 3.8),
        [c(3, 3.0)],
        True,
        True,
    ),
    (
        "It cannot stop chasing and calling the ball until its chase time is outside a larger "
        "threshold delta",
        c(2, 4.6),
        [c(3, 3.0)],
        True,
        False,
    ),
    (
        "the higher player number can call off a lower player number",
        c(2, 3.0),
        [c(3, 3.4, calling=True)],
        True,
        False,
    ),
    (
        "3. chasetime(A) < chasetime(B) - lambda where the Robot B is the higher ranked robot "
        "calling off A",
        c(2, 2.0),
        [c(3, 3.5, calling=True)],
        False,
        True,
    ),
    (
        "3. is strict: beating the caller by exactly lambda is not enough",
        c(2, 2.5),
        [c(3, 3.5, calling=True)],
        True,
        False,
    ),
    (
        "lower ranked robots receiving Robot A's call discontinue chasing: a lower caller does "
        "not call A off",
        c(3, 3.2),
        [c(2, 3.0, calling=True)],
        False,
        True,
    ),
    (
        "several higher callers: A must beat every one of them by lambda",
        c(2, 1.0),
        [c(3, 2.5, calling=True), c(4, 1.5, calling=True)],
        False,
        False,
    ),
    (
        "several higher callers, all beaten by lambda",
        c(2, 1.0),
        [c(3, 2.5, calling=True), c(4, 2.1, calling=True)],
        False,
        True,
    ),
    (
        "3. taken literally does not ask A to be near the minimum",
        c(3, 5.0),
        [c(2, 1.0), c(4, 7.0, calling=True)],
        False,
        True,
    ),
    (
        "a higher caller A cannot beat holds A back even within epsilon of min",
        c(2, 3.0),
        [c(4, 3.1, calling=True), c(1, 9.0, calling=True)],
        False,
        False,
    ),
    ("a robot that cannot reach the ball (inf) never chases", c(2, math.inf), [], True, False),
]


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [row[1:] for row in CHASER_TABLE],
    ids=[row[0] for row in CHASER_TABLE],
)
def test_chaser_rule(me, mates, was_chasing, expected):
    assert decide_chaser(me, mates, was_chasing=was_chasing, thresholds=T) is expected


def test_a_non_calling_higher_robot_does_not_call_off():
    # "no higher robot is calling off A": being higher is not enough, it must be calling.
    assert decide_chaser(c(2, 3.0), [c(3, 2.9, calling=False)], was_chasing=False, thresholds=T)


def test_my_own_calling_flag_is_not_read():
    for calling in (False, True):
        me = c(2, 3.8, calling=calling)
        assert not decide_chaser(me, [c(3, 3.0)], was_chasing=False, thresholds=T)


@pytest.mark.parametrize(
    ("epsilon", "delta", "lambda_"),
    [
        (1.0, 1.0, 1.0),  # "delta > epsilon"
        (1.5, 1.0, 1.0),
        (-0.1, 1.0, 1.0),
        (0.5, 1.0, -1.0),
        (math.nan, 1.0, 1.0),
        (0.5, math.inf, 1.0),
    ],
)
def test_bad_thresholds_raise(epsilon, delta, lambda_):
    with pytest.raises(ValueError):
        Thresholds(epsilon, delta, lambda_)


def test_defaults_are_valid_and_ordered():
    for t in (DEFAULT_CHASER_THRESHOLDS, DEFAULT_DEFENDER_THRESHOLDS):
        assert 0 < t.epsilon < t.delta <= t.lambda_


def test_duplicate_player_numbers_raise():
    with pytest.raises(ValueError):
        decide_chaser(c(2, 1.0), [c(2, 2.0)], was_chasing=False, thresholds=T)


def test_nan_chase_time_raises():
    with pytest.raises(ValueError):
        decide_chaser(c(2, math.nan), [], was_chasing=False, thresholds=T)


# ---- DEFENDER: "the same ... only the determining metric is distance to own goal" -----------


def d(number: int, distance: float, claims: bool = False) -> DefenderCandidate:
    return DefenderCandidate(number, distance, claims)


@pytest.mark.parametrize(
    ("me", "mates", "was_defending", "expected"),
    [
        (d(2, 1.1), [d(3, 1.0)], False, True),  # within epsilon of the closest to goal
        (d(2, 1.4), [d(3, 1.0)], False, False),
        (d(2, 1.4), [d(3, 1.0)], True, True),  # hysteresis within delta
        (d(2, 1.0), [d(3, 1.1, claims=True)], False, False),  # called off by a higher number
        (d(2, 0.2), [d(3, 1.5, claims=True)], False, True),  # beats the caller by lambda
        (d(3, 1.1), [d(2, 1.0, claims=True)], False, True),  # a lower claimer is ignored
    ],
)
def test_defender_rule(me, mates, was_defending, expected):
    t = Thresholds(epsilon=0.3, delta=0.6, lambda_=0.6)
    assert decide_defender(me, mates, was_defending=was_defending, thresholds=t) is expected


def test_chaser_and_defender_share_one_rule():
    # The same numbers through either wrapper give the same answers as the generic function.
    me, mates = Claim(2, 3.0, False), [Claim(3, 3.4, True), Claim(4, 2.0, False)]
    expected = tiered_claim(me, mates, holding=True, thresholds=T)
    as_chaser = decide_chaser(
        c(2, 3.0), [c(3, 3.4, True), c(4, 2.0)], was_chasing=True, thresholds=T
    )
    as_defender = decide_defender(
        d(2, 3.0), [d(3, 3.4, True), d(4, 2.0)], was_defending=True, thresholds=T
    )
    assert as_chaser == as_defender == expected


def view(number, chase, calling=False, dist=2.0, defends=False) -> FieldPlayerView:
    return FieldPlayerView(number, chase, calling, dist, defends)


def test_field_role_excludes_calling_mates_from_the_defender_pool():
    # Robot 3 is calling (it is CHASER) and nearest the goal; robot 2 must still defend.
    me = view(2, chase=6.0, dist=2.0)
    mates = [view(3, chase=1.0, calling=True, dist=0.5), view(4, chase=5.0, dist=4.0)]
    assert field_role(me, mates, previous_role=ATTACKER) == DEFENDER


def test_field_role_attacker_when_another_defends():
    me = view(4, chase=5.0, dist=4.0)
    mates = [view(3, chase=1.0, calling=True), view(2, chase=6.0, dist=2.0, defends=True)]
    assert field_role(me, mates, previous_role=ATTACKER) == ATTACKER


def test_field_role_chaser():
    assert field_role(view(2, 1.0), [view(3, 4.0)], previous_role=DEFENDER) == CHASER


def test_the_goalie_takes_no_part_in_field_role_switching():
    with pytest.raises(ValueError):
        field_role(view(1, 0.0), [], previous_role=CHASER)
    # The goalie is nearest the ball and calling, yet robot 2 still chases.
    mates = [view(1, chase=0.1, calling=True), view(3, chase=5.0)]
    assert field_role(view(2, 1.0), mates, previous_role=ATTACKER) == CHASER


def test_distance_to_own_goal():
    assert distance_to_own_goal((-1.5, 4.0), (-4.5, 0.0)) == 5.0


# ---- Team-level properties: every robot runs the rule on the same shared information --------

# Values on a quarter-second grid make the arithmetic exact and ties frequent.
grid = st.integers(min_value=0, max_value=40).map(lambda k: k / 4)
step = st.integers(min_value=1, max_value=8).map(lambda k: k / 4)


def team_round(values, flags, thresholds, heard=None):
    """One synchronous round: robot i (player number i + 1) decides from last round's flags."""
    n = len(values)
    out = []
    for i in range(n):
        mates = [
            Claim(j + 1, values[j], flags[j])
            for j in range(n)
            if j != i and (heard is None or heard[i][j])
        ]
        me = Claim(i + 1, values[i], flags[i])
        out.append(tiered_claim(me, mates, holding=flags[i], thresholds=thresholds))
    return out


@settings(max_examples=300, deadline=None)
@given(
    values=st.lists(grid, min_size=1, max_size=7),
    epsilon=step,
    spread=step,
    extra=st.integers(min_value=0, max_value=8).map(lambda k: k / 4),
)
def test_from_a_quiet_start_one_chaser_after_two_rounds(values, epsilon, spread, extra):
    # "one, and only one, robot chase the ball at any given time": with shared information,
    # nobody calling at first and lambda >= epsilon, round 1 puts everyone within epsilon of
    # min on the ball; round 2 leaves only the highest-numbered of them, and it stays.
    t = Thresholds(epsilon, epsilon + spread, epsilon + extra)
    flags = [False] * len(values)
    flags = team_round(values, flags, t)
    flags = team_round(values, flags, t)
    best = min(values)
    winner = max(i for i, v in enumerate(values) if v - best < epsilon)
    assert flags == [i == winner for i in range(len(values))]
    assert team_round(values, flags, t) == flags


@settings(max_examples=300, deadline=None)
@given(
    values=st.lists(grid, min_size=1, max_size=7),
    start=st.lists(st.booleans(), min_size=7, max_size=7),
    epsilon=step,
    spread=step,
    extra=st.integers(min_value=0, max_value=8).map(lambda k: k / 4),
)
def test_from_any_start_one_chaser_within_n_rounds_when_lambda_covers_delta(
    values, start, epsilon, spread, extra
):
    # After any history of faults (arbitrary calling flags), perfect information settles on a
    # single chaser within as many rounds as there are robots, provided lambda >= delta.
    t = Thresholds(epsilon, epsilon + spread, epsilon + spread + extra)
    flags = start[: len(values)]
    for _ in range(len(values)):
        flags = team_round(values, flags, t)
    assert sum(flags) == 1
    assert team_round(values, flags, t) == flags


def test_with_lambda_below_delta_two_chasers_can_persist():
    # Robot 3 chased and stays within delta (rule 2, nobody higher calls it off); robot 1 beats
    # it by more than lambda (rule 3). On steady data both chase for ever.
    t = Thresholds(epsilon=0.5, delta=1.5, lambda_=1.0)
    values, flags = [1.0, 4.0, 2.2], [True, False, True]
    for _ in range(5):
        flags = team_round(values, flags, t)
    assert flags == [True, False, True]


@settings(max_examples=200, deadline=None)
@given(
    values=st.lists(grid, min_size=2, max_size=7),
    flags=st.lists(st.booleans(), min_size=7, max_size=7),
    was=st.booleans(),
    better=grid,
)
def test_a_lower_chase_time_never_stops_a_chaser(values, flags, was, better):
    me_value, others = values[0], values[1:]
    mates = [Claim(i + 2, v, f) for i, (v, f) in enumerate(zip(others, flags, strict=False))]
    me = Claim(1, me_value, False)
    faster = Claim(1, max(0.0, me_value - better), False)
    if tiered_claim(me, mates, holding=was, thresholds=T):
        assert tiered_claim(faster, mates, holding=was, thresholds=T)


@settings(max_examples=200, deadline=None)
@given(
    values=st.lists(grid, min_size=2, max_size=7),
    flags=st.lists(st.booleans(), min_size=7, max_size=7),
    was=st.booleans(),
    me_index=st.integers(min_value=0, max_value=6),
)
def test_lower_numbered_callers_never_change_the_decision(values, flags, was, me_index):
    me_index %= len(values)
    me = Claim(me_index + 1, values[me_index], False)

    def mates(lower_calling: bool):
        out = []
        for j, v in enumerate(values):
            if j == me_index:
                continue
            calling = lower_calling if j < me_index else flags[j]
            out.append(Claim(j + 1, v, calling))
        return out

    a = tiered_claim(me, mates(False), holding=was, thresholds=T)
    b = tiered_claim(me, mates(True), holding=was, thresholds=T)
    assert a == b


@settings(max_examples=200, deadline=None)
@given(
    values=st.lists(grid, min_size=1, max_size=7),
    flags=st.lists(st.booleans(), min_size=7, max_size=7),
    was=st.booleans(),
    newcomer=grid,
)
def test_hearing_one_more_quiet_teammate_never_makes_a_robot_chase(values, flags, was, newcomer):
    me = Claim(1, values[0], False)
    mates = [Claim(j + 2, v, f) for j, (v, f) in enumerate(zip(values[1:], flags, strict=False))]
    more = [*mates, Claim(99, newcomer, False)]
    if tiered_claim(me, more, holding=was, thresholds=T):
        assert tiered_claim(me, mates, holding=was, thresholds=T)


@settings(max_examples=300, deadline=None)
@given(
    values=st.lists(grid, min_size=1, max_size=7),
    flags=st.lists(st.booleans(), min_size=7, max_size=7),
    heard=st.lists(st.lists(st.booleans(), min_size=7, max_size=7), min_size=7, max_size=7),
)
def test_under_message_loss(values, flags, heard):
    # Each robot hears a random subset of its teammates (stale flags included).
    n = len(values)
    flags = flags[:n]
    after = team_round(values, flags, T, heard=heard)
    for i in range(n):
        heard_from = [j for j in range(n) if j != i and heard[i][j]]
        if not heard_from:
            # Nothing heard: the robot is its own minimum and chases, so the ball is never
            # abandoned by a robot cut off from the team.
            assert after[i]
        higher_callers = [j for j in heard_from if j > i and flags[j]]
        if values[i] == min(values) and not higher_callers:
            assert after[i]  # the truly fastest robot chases unless a higher one calls it off


# ---- DEFENDER exists when messages deteriorate --------------------------------------------


@settings(max_examples=200, deadline=None)
@given(chase=st.lists(grid, min_size=1, max_size=6), dist=st.lists(grid, min_size=7, max_size=7))
def test_a_non_chaser_that_hears_only_chasers_defends(chase, dist):
    # "to ensure there is always a DEFENDER when communicated data deteriorates": a robot that
    # is not chasing and hears no quiet teammate (only callers, or nobody) claims DEFENDER.
    me = view(2, chase=100.0, dist=dist[0])
    mates = [view(10 + j, chase=v, calling=True, dist=dist[j + 1]) for j, v in enumerate(chase)]
    assert field_role(me, mates, previous_role=ATTACKER) == DEFENDER


@settings(max_examples=200, deadline=None)
@given(
    chase=st.lists(grid, min_size=2, max_size=6),
    dist=st.lists(grid, min_size=6, max_size=6),
)
def test_full_information_settles_on_one_chaser_and_one_defender(chase, dist):
    n = len(chase)
    numbers = list(range(2, n + 2))  # player 1 is the goalie
    roles = ["NONE"] * n
    for _ in range(n + 3):
        views = [
            view(numbers[i], chase[i], roles[i] == CHASER, dist[i], roles[i] == DEFENDER)
            for i in range(n)
        ]
        roles = [
            field_role(views[i], views[:i] + views[i + 1 :], previous_role=roles[i])
            for i in range(n)
        ]
    assert roles.count(CHASER) == 1
    assert roles.count(DEFENDER) == 1
    assert roles.count(ATTACKER) == n - 2
