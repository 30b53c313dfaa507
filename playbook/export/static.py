"""The parts of an exported module that are the same for every playbook.

They mirror ``playbook.evaluate``, ``playbook.situation`` and the heading models of
``playbook.positions`` line for line; the tables they read (``_SUB_ROLES``, ``_ROLES``,
``_FORMATIONS``, ``_STRATEGIES`` and the constants) are generated per playbook. No playbook
text is ever put into these strings.
"""

HEADINGS = '''
def heading_face_ball(x, y, bx, by, angle):
    """Face the ball; standing on it (the chaser), face where it should go."""
    toward_goal = heading_to(x, y, HALF_LENGTH, 0.0, 0.0)
    return heading_to(x, y, bx, by, toward_goal)


def heading_fixed(x, y, bx, by, angle):
    return angle


def heading_face_opponent_goal(x, y, bx, by, angle):
    return heading_to(x, y, HALF_LENGTH, 0.0, 0.0)
'''

PLAN = '''
def _check_situation(ball_x, ball_y, game_state, field_players, since_kickoff, ball_lost_for,
                     game_time):
    # The same checks, in the same order, as playbook.situation.Situation.
    for name, value in (("ball_x", ball_x), ("ball_y", ball_y), ("game_time", game_time)):
        if not math.isfinite(value):
            raise ValueError(f"{name} must be a finite number of metres or seconds")
    if game_state not in GAME_STATES:
        raise ValueError(f"game_state must be one of {', '.join(GAME_STATES)}")
    if field_players < 0:
        raise ValueError("field_players must be >= 0")
    if math.isnan(since_kickoff) or since_kickoff < 0:
        raise ValueError("since_kickoff must be >= 0 seconds")
    if math.isnan(ball_lost_for) or ball_lost_for < 0:
        raise ValueError("ball_lost_for must be >= 0 seconds")


def _target(role, sub_role, bx, by, game_time, on_ball):
    position, heading, angle, avoid_own_goal_box = _SUB_ROLES[sub_role]
    if on_ball:
        x, y = bx, by
    else:
        x, y = position(bx, by, game_time)
    if avoid_own_goal_box:
        x0, y0, x1, y1 = REGION_OWN_GOAL_BOX
        x, y = push_out_of_rect(x, y, x0, y0, x1, y1, GOAL_BOX_CLEARANCE)
    h = heading(x, y, bx, by, angle)
    return {"role": role, "sub_role": sub_role, "x": float(x), "y": float(y), "heading": float(h)}


def decide(ball_x, ball_y, *, strategy=None, formation=None, field_players=None,
           game_state="PLAYING", goalie_active=True, since_kickoff=math.inf, ball_lost_for=0.0,
           game_time=0.0):
    """(strategy, formation, targets) for one situation; plan() returns the targets.

    strategy / formation force a choice by name (KeyError for an unknown one);
    field_players None (or 0) means the full team, MAX_FIELD_PLAYERS.
    """
    if field_players is None:
        field_players = 0
    _check_situation(ball_x, ball_y, game_state, field_players, since_kickoff, ball_lost_for,
                     game_time)
    if field_players == 0:
        field_players = MAX_FIELD_PLAYERS
    q = (ball_x, ball_y, game_state, field_players, goalie_active, since_kickoff, ball_lost_for)
    if strategy is None:
        strategy = STRATEGY_BY_PLAYERS.get(field_players, DEFAULT_STRATEGY)
    choose_formation = _STRATEGIES[strategy]
    if formation is None:
        formation = choose_formation(*q)
    slots, chase_time, goalie = _FORMATIONS[formation]
    targets = []
    for i, (role, sub_role) in enumerate(slots(field_players)):
        if sub_role is None:
            sub_role = _ROLES[role](*q)
        targets.append(_target(role, sub_role, ball_x, ball_y, game_time, on_ball(i, chase_time)))
    if goalie is not None and goalie_active:
        role, sub_role = goalie
        if sub_role is None:
            sub_role = _ROLES[role](*q)
        targets.append(_target(role, sub_role, ball_x, ball_y, game_time, False))
    return strategy, formation, targets


def plan(ball_x, ball_y, *, formation=None, field_players=None, strategy=None,
         game_state="PLAYING", goalie_active=True, since_kickoff=math.inf, ball_lost_for=0.0,
         game_time=0.0):
    """For each slot in priority order, then the goalie if active, a dict with the keys
    role, sub_role, x, y (m, field frame) and heading (rad): what `playbook show --json`
    answers for the same situation.
    """
    return decide(
        ball_x, ball_y, strategy=strategy, formation=formation, field_players=field_players,
        game_state=game_state, goalie_active=goalie_active, since_kickoff=since_kickoff,
        ball_lost_for=ball_lost_for, game_time=game_time,
    )[2]
'''
