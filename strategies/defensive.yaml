# yaml-language-server: $schema=../playbook/playbook.schema.json
#
# sDefensive, the example strategy of the Northern Bites 2008 report (section 4.2.1): "We could
# define a strategy sDefensive which would require that every formation within it had two
# defenders." Same team and field as nbites2008.yaml (a goalie and three field players on the
# 6 x 4 m Nao field); the formations are those of sWin, each rebuilt around two defenders.
#
# Field frame: metres, origin at the centre spot, +x toward the opponent goal, +y to the left;
# outer lines at x = +-3, y = +-2; own goal box x in [-3, -2.4], y in [-1.5, 1.5].
#
# With three field players every formation has two DEFENDER slots. With two, Normal and
# KickoffPlay could not keep a chaser and two defenders, so the strategy switches to TwoBacks,
# where both are defenders and the one nearer the ball steps out to clear it from our half.

format: 1
name: Northern Bites 2008, defensive
description: >
  sDefensive: every formation has two defenders (Northern Bites 2008 report, 4.2.1), for a
  goalie and three field players on the 2008 Nao field.
field: nao2008
team_size: 4
goalie_number: 1
goalie: {role: GOALIE}
default_strategy: sDefensive

strategies:
  sDefensive:
    formations:
      - formation: Kickoff                 # set-up before play
        when: {game_state: [INITIAL, READY, SET]}
      - formation: Finder                  # nobody has seen the ball for 5 s
        when: {ball_lost_for: 5}
      - formation: Goalbox                 # ball 5 cm inside our goal box: the goalie's
        # (the box x -3..-2.4, y -1.5..1.5 less 5 cm on the sides a ball enters by)
        when: {ball_in_rect: {min: [-3.0, -1.45], max: [-2.45, 1.45]}}
      - formation: TwoBacks                # one or two field players left: both defend
        when: {field_players: {max: 2}}
      - formation: KickoffPlay             # roles kept for 10 s after the kick-off
        when: {since_kickoff_below: 10}
      - formation: Normal

formations:
  Kickoff:
    # Two backs instead of sWin's single defender and wing; the third robot still stands in
    # the centre ready to chase. With one field player it sets up to defend.
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: KICKOFF_LEFT_BACK}
      - {role: DEFENDER, sub_role: KICKOFF_RIGHT_BACK}
      - {role: CHASER, sub_role: KICKOFF_CENTRE}
    roles_by_players:
      1: [{role: DEFENDER, sub_role: KICKOFF_DEFENDER}]

  KickoffPlay:
    # sWin's Kickoff Play with the attacker replaced by a second defender: the chaser plays
    # the kick-off alone while both backs drop to their positions.
    assign: chase_time
    hold: 10
    roles:
      - CHASER
      - {role: DEFENDER, sub_role: DEFEND_LEFT}
      - {role: DEFENDER, sub_role: DEFEND_RIGHT}

  Goalbox:
    # Already two defenders in the report's own Goalbox: "DEFENDER, DEFENDER, and ATTACKER",
    # left and right deep backs beside the box and the attacker near midfield.
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: LEFT_DEEP_BACK}
      - {role: DEFENDER, sub_role: RIGHT_DEEP_BACK}
      - {role: ATTACKER, sub_role: MIDFIELD_WAIT}

  Finder:
    # The report's Finder has "two robots ... placed in static positions": here those two are
    # defenders standing guard in our half while they look; the third roams the opponent
    # half. A lone player roams.
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: SEARCH_LEFT_BACK}
      - {role: DEFENDER, sub_role: SEARCH_RIGHT_BACK}
      - {role: SEARCHER, sub_role: SEARCH_ROAM}
    roles_by_players:
      1: [{role: SEARCHER, sub_role: SEARCH_ROAM}]

  TwoBacks:
    # The report's fail-safe ("System Breakdown", 4.2.6) plays "a defensive position, but
    # still chase[s] and attempt[s] to clear balls which came into the back third": the
    # CLEARER does that, the COVER stays between the ball and our goal. Slots go by least
    # distance, so whoever is nearer the ball clears. (Chosen for two players or one; a
    # third would wait near midfield for the clearance.)
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: CLEARER}
      - {role: DEFENDER, sub_role: DEFEND_COVER}
      - {role: ATTACKER, sub_role: MIDFIELD_WAIT}

  Normal:
    # Chase-time role switching as in sWin, with two defenders, one per side of our goal.
    assign: chase_time
    roles:
      - CHASER
      - {role: DEFENDER, sub_role: DEFEND_LEFT}
      - {role: DEFENDER, sub_role: DEFEND_RIGHT}

roles:
  CHASER:
    sub_roles:
      # the own goal box lies between the chaser and a ball in or near it (see nbites2008)
      - sub_role: CHASE_AROUND_BOX
        when: {ball_in: {region: own_goal_box, margin: 0.4}}
      - sub_role: CHASE_NORMAL
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: KICKOFF_CENTRE
  DEFENDER:
    # Formations pin their defenders to a side; an unpinned defender covers the middle.
    sub_roles:
      - sub_role: DEFEND_COVER
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: DEFEND_LEFT
      - sub_role: DEFEND_RIGHT
      - sub_role: CLEARER
      - sub_role: LEFT_DEEP_BACK
      - sub_role: RIGHT_DEEP_BACK
      - sub_role: KICKOFF_LEFT_BACK
      - sub_role: KICKOFF_RIGHT_BACK
      - sub_role: KICKOFF_DEFENDER
      - sub_role: SEARCH_LEFT_BACK
      - sub_role: SEARCH_RIGHT_BACK
  ATTACKER:
    sub_roles:
      - sub_role: MIDFIELD_WAIT
  SEARCHER:
    sub_roles:
      - sub_role: SEARCH_ROAM
  GOALIE:
    sub_roles:
      - sub_role: GOALIE_CHASE           # within 5 cm of the box: the goalie's ball
        when: {ball_in: {region: own_goal_box, margin: 0.05}}
      - sub_role: GOALIE_NORMAL

sub_roles:
  CHASE_NORMAL:
    position: {type: ball_offset, offset: [0, 0]}
  CHASE_AROUND_BOX:
    position: {type: ball_offset, offset: [0, 0]}
    flags: [avoid_own_goal_box]

  # ---- the two defenders of Normal and KickoffPlay: the left back is drawn for nine ball
  # positions; the right back is its mirror image, so the pair stays symmetric. Each holds
  # its own side of the goal, shifting toward the ball's side and falling back as the ball
  # comes nearer. Flagged to stay out of the goal box (illegal defender).
  DEFEND_LEFT:
    position:
      type: samples
      samples:
        - {ball: [3.0, 2.0], at: [-1.2, 0.8]}     # ball far upfield: hold the edge of our third
        - {ball: [3.0, 0.0], at: [-1.2, 0.5]}
        - {ball: [3.0, -2.0], at: [-1.2, 0.2]}
        - {ball: [0.0, 2.0], at: [-1.7, 1.0]}     # ball at midfield on our side: mark it
        - {ball: [0.0, 0.0], at: [-1.8, 0.5]}
        - {ball: [0.0, -2.0], at: [-1.9, 0.1]}    # on the far side: tuck in toward the middle
        - {ball: [-3.0, 2.0], at: [-2.6, 1.7]}    # ball at our goal line: beside the box
        - {ball: [-3.0, 0.0], at: [-2.25, 0.6]}   # just in front of the box
        - {ball: [-3.0, -2.0], at: [-2.25, 0.2]}
    flags: [avoid_own_goal_box]
  DEFEND_RIGHT:
    position: {type: mirror, of: DEFEND_LEFT}
    flags: [avoid_own_goal_box]

  # ---- TwoBacks. CLEARER: on the ball while it is in our back third (x <= -1), else waiting
  # on the third's front line at the ball's y. COVER: deeper, on the line from the ball to
  # our goal (drawn for the left half, mirrored).
  CLEARER:
    position: {type: ball_offset, offset: [0, 0], min: [-3.0, -2.0], max: [-1.0, 2.0]}
    flags: [avoid_own_goal_box]
  DEFEND_COVER:
    position:
      type: samples
      mirror_y: true
      samples:
        - {ball: [3.0, 0.0], at: [-2.0, 0.0]}
        - {ball: [3.0, 2.0], at: [-2.0, 0.4]}
        - {ball: [-1.0, 0.0], at: [-2.2, 0.0]}
        - {ball: [-1.0, 2.0], at: [-2.2, 0.7]}
        - {ball: [-3.0, 0.0], at: [-2.25, 0.0]}
        - {ball: [-3.0, 2.0], at: [-2.6, 1.7]}
    flags: [avoid_own_goal_box]

  # ---- Goalbox (as in nbites2008): beside the box for the keeper's outlet pass, and one
  # near midfield.
  RIGHT_DEEP_BACK:
    position: {type: ball_offset, offset: [0.3, 0], min: [-2.8, -1.8], max: [-2.4, -1.8]}
  LEFT_DEEP_BACK:
    position: {type: mirror, of: RIGHT_DEEP_BACK}
  MIDFIELD_WAIT:
    position: {type: point, at: [-0.2, 0.0]}

  # ---- kick-off set-ups, in our half
  KICKOFF_LEFT_BACK:
    position: {type: point, at: [-1.9, 0.7]}
  KICKOFF_RIGHT_BACK:
    position: {type: mirror, of: KICKOFF_LEFT_BACK}
  KICKOFF_CENTRE:      # just outside the centre circle (radius 0.6)
    position: {type: point, at: [-0.65, 0.0]}
  KICKOFF_DEFENDER:    # a lone field player, in front of our box
    position: {type: point, at: [-1.9, 0.0]}

  # ---- Finder: two look-outs in our half facing up the field, a roamer at 0.2 m/s.
  SEARCH_LEFT_BACK:
    position: {type: point, at: [-1.5, 1.0]}
    heading: {type: face_opponent_goal}
  SEARCH_RIGHT_BACK:
    position: {type: mirror, of: SEARCH_LEFT_BACK}
    heading: {type: face_opponent_goal}
  SEARCH_ROAM:
    position:
      type: path
      waypoints: [[0.5, 1.3], [2.2, 1.3], [2.2, -1.3], [0.5, -1.3]]
      speed: 0.2

  # ---- goalie: 20 cm in front of the goal line inside the posts; on the ball near the box.
  GOALIE_NORMAL:
    position: {type: ball_offset, offset: [0, 0], min: [-2.8, -0.6], max: [-2.8, 0.6]}
  GOALIE_CHASE:
    position: {type: ball_offset, offset: [0, 0], min: [-3.0, -1.55], max: [-2.35, 1.55]}
