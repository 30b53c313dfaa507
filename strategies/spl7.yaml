# yaml-language-server: $schema=../playbook/playbook.schema.json
#
# The Northern Bites 2008 system (report section 4.2) grown to today's SPL game: seven robots
# a side (a goalie and six field players) on the 9 x 6 m field. The formations are the
# report's (Kickoff, Finder, Goalbox, KickoffPlay, Normal) with slots for one to six field
# players; robots drop out when penalised or broken, so every number has its own line-up.
#
# Field frame: metres, origin at the centre spot, +x toward the opponent goal, +y to the left.
# Outer lines at x = +-4.5, y = +-3. Own goal area (the report's "goal box") x in [-4.5, -3.9],
# y in [-1.1, 1.1]; own penalty area x in [-4.5, -2.85], y in [-2, 2]; centre circle radius
# 0.75 m; goal posts at y = +-0.75.
#
# Roles: the report's five (CHASER, DEFENDER, ATTACKER, SEARCHER, GOALIE) plus SUPPORTER, a
# midfielder who trails the ball. Three robots were enough for chaser, defender and attacker;
# with six, the space between the backs and the ball needs someone.

format: 1
name: SPL 7 a side
description: >
  The Northern Bites 2008 formations for a goalie and six field players on today's SPL field,
  with line-ups for one to six field players and a defensive strategy when only one or two
  field players are left.
field: spl
team_size: 7
goalie_number: 1
goalie: {role: GOALIE}
default_strategy: sWin7
# With one or two field players left, pressing upfield leaves our goal open: hold back, clear
# the ball out of our half and wait for the team to be whole again.
strategy_by_players:
  1: sHold
  2: sHold

strategies:
  sWin7:
    formations:
      - formation: Kickoff          # set-up before play
        when: {game_state: [INITIAL, READY, SET]}
      - formation: Finder           # "If no robot has seen a ball within the past five seconds"
        when: {ball_lost_for: 5}
      - formation: Goalbox          # ball more than 5 cm inside our goal area: the goalie's
        # (the goal area x -4.5..-3.9, y -1.1..1.1 less 5 cm on the sides a ball enters by)
        when: {ball_in_rect: {min: [-4.5, -1.05], max: [-3.95, 1.05]}}
      - formation: KickoffPlay      # roles kept for the first 10 s of play
        when: {since_kickoff_below: 10}
      - formation: Normal
  sHold:
    formations:
      - formation: Kickoff
        when: {game_state: [INITIAL, READY, SET]}
      - formation: Finder
        when: {ball_lost_for: 5}
      - formation: Goalbox
        when: {ball_in_rect: {min: [-4.5, -1.05], max: [-3.95, 1.05]}}
      - formation: Backline

formations:
  Kickoff:
    # The report's set-up ("one defends, one in the centre ready to chase, one on the wing")
    # for three; two backs replace the single defender from four robots on, a supporter and a
    # second wing come in at five and six. All in our half; the centre robot just outside the
    # centre circle, which is legal whichever team kicks off.
    assign: min_distance
    roles:
      - {role: CHASER, sub_role: KICKOFF_CENTRE}
      - {role: DEFENDER, sub_role: KICKOFF_LEFT_BACK}
      - {role: DEFENDER, sub_role: KICKOFF_RIGHT_BACK}
      - {role: SUPPORTER, sub_role: KICKOFF_SUPPORT}
      - {role: ATTACKER, sub_role: KICKOFF_LEFT_WING}
      - {role: ATTACKER, sub_role: KICKOFF_RIGHT_WING}
    roles_by_players:
      2:
        - {role: CHASER, sub_role: KICKOFF_CENTRE}
        - {role: DEFENDER, sub_role: KICKOFF_STOPPER}
      3:
        - {role: CHASER, sub_role: KICKOFF_CENTRE}
        - {role: DEFENDER, sub_role: KICKOFF_STOPPER}
        - {role: ATTACKER, sub_role: KICKOFF_LEFT_WING}
      4:
        - {role: CHASER, sub_role: KICKOFF_CENTRE}
        - {role: DEFENDER, sub_role: KICKOFF_LEFT_BACK}
        - {role: DEFENDER, sub_role: KICKOFF_RIGHT_BACK}
        - {role: ATTACKER, sub_role: KICKOFF_LEFT_WING}
      5:
        - {role: CHASER, sub_role: KICKOFF_CENTRE}
        - {role: DEFENDER, sub_role: KICKOFF_LEFT_BACK}
        - {role: DEFENDER, sub_role: KICKOFF_RIGHT_BACK}
        - {role: SUPPORTER, sub_role: KICKOFF_SUPPORT}
        - {role: ATTACKER, sub_role: KICKOFF_LEFT_WING}

  KickoffPlay:
    # As Normal, but the wing players run up the wing they set up on (the report's robot C
    # "will move up the wing ready to receive a pass"), and the roles are held for 10 s.
    assign: chase_time
    hold: 10
    roles:
      - CHASER
      - {role: DEFENDER, sub_role: LEFT_BACK}
      - {role: DEFENDER, sub_role: RIGHT_BACK}
      - {role: SUPPORTER, sub_role: SUPPORT_BEHIND}
      - {role: ATTACKER, sub_role: ATTACK_LEFT_WING}
      - {role: ATTACKER, sub_role: ATTACK_RIGHT_WING}
    roles_by_players:
      2: [CHASER, {role: DEFENDER, sub_role: STOPPER}]
      3:
        - CHASER
        - {role: DEFENDER, sub_role: STOPPER}
        - {role: ATTACKER, sub_role: ATTACK_LEFT_WING}
      4:
        - CHASER
        - {role: DEFENDER, sub_role: LEFT_BACK}
        - {role: DEFENDER, sub_role: RIGHT_BACK}
        - {role: ATTACKER, sub_role: ATTACK_LEFT_WING}
      5:
        - CHASER
        - {role: DEFENDER, sub_role: LEFT_BACK}
        - {role: DEFENDER, sub_role: RIGHT_BACK}
        - {role: SUPPORTER, sub_role: SUPPORT_BEHIND}
        - {role: ATTACKER, sub_role: ATTACK_LEFT_WING}

  Normal:
    # Chase-time role switching: the fastest robot to the ball chases, the one nearest our
    # goal takes the second slot, the rest share out the others by least distance.
    # Three robots play the report's chaser, defender (a central STOPPER) and attacker (on the
    # far wing); four get two backs; five a supporter; six an attacker on each wing.
    assign: chase_time
    roles:
      - CHASER
      - {role: DEFENDER, sub_role: LEFT_BACK}
      - {role: DEFENDER, sub_role: RIGHT_BACK}
      - {role: SUPPORTER, sub_role: SUPPORT_BEHIND}
      - {role: ATTACKER, sub_role: ATTACK_LEFT_WING}
      - {role: ATTACKER, sub_role: ATTACK_RIGHT_WING}
    roles_by_players:
      2: [CHASER, {role: DEFENDER, sub_role: STOPPER}]
      3: [CHASER, {role: DEFENDER, sub_role: STOPPER}, ATTACKER]
      4:
        - CHASER
        - {role: DEFENDER, sub_role: LEFT_BACK}
        - {role: DEFENDER, sub_role: RIGHT_BACK}
        - ATTACKER
      5:
        - CHASER
        - {role: DEFENDER, sub_role: LEFT_BACK}
        - {role: DEFENDER, sub_role: RIGHT_BACK}
        - {role: SUPPORTER, sub_role: SUPPORT_BEHIND}
        - ATTACKER

  Goalbox:
    # The report's Goalbox: two beside the goal area for the keeper's outlet pass, one near
    # midfield; then a supporter at the top of the penalty area and two wide outlets.
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: LEFT_DEEP_BACK}
      - {role: DEFENDER, sub_role: RIGHT_DEEP_BACK}
      - {role: ATTACKER, sub_role: MIDFIELD_WAIT}
      - {role: SUPPORTER, sub_role: GOALBOX_SUPPORT}
      - {role: ATTACKER, sub_role: GOALBOX_LEFT_OUTLET}
      - {role: ATTACKER, sub_role: GOALBOX_RIGHT_OUTLET}

  Finder:
    # The report's Finder: static look-outs plus a roamer. The roamer comes first (one robot
    # walking covers the most), then look-outs in our half, then in theirs, then the centre.
    assign: min_distance
    roles:
      - {role: SEARCHER, sub_role: SEARCH_ROAM}
      - {role: SEARCHER, sub_role: SEARCH_LEFT_BACK}
      - {role: SEARCHER, sub_role: SEARCH_RIGHT_BACK}
      - {role: SEARCHER, sub_role: SEARCH_LEFT_FRONT}
      - {role: SEARCHER, sub_role: SEARCH_RIGHT_FRONT}
      - {role: SEARCHER, sub_role: SEARCH_CENTRE}
    roles_by_players:
      2:
        - {role: SEARCHER, sub_role: SEARCH_ROAM}
        - {role: SEARCHER, sub_role: SEARCH_CENTRE_BACK}

  Backline:
    # sHold's play: like the report's fail-safe (4.2.6), "a defensive position, but still
    # chase and attempt to clear balls which came into the back third". Slots by least
    # distance, so whoever is nearest the ball clears it. Used with one or two field players;
    # it has line-ups up to six so that it can be shown for any team.
    assign: min_distance
    roles:
      - {role: DEFENDER, sub_role: CLEARER}
      - {role: DEFENDER, sub_role: STOPPER}
      - {role: DEFENDER, sub_role: LEFT_BACK}
      - {role: DEFENDER, sub_role: RIGHT_BACK}
      - {role: SUPPORTER, sub_role: SUPPORT_BEHIND}
      - ATTACKER

roles:
  CHASER:
    sub_roles:
      # the own goal area lies between the chaser and a ball in or near it
      - sub_role: CHASE_AROUND_BOX
        when: {ball_in: {region: own_goal_box, margin: 0.5}}
      - sub_role: CHASE_NORMAL
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: KICKOFF_CENTRE
  DEFENDER:
    sub_roles:
      - sub_role: STOPPER
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: LEFT_BACK
      - sub_role: RIGHT_BACK
      - sub_role: CLEARER
      - sub_role: LEFT_DEEP_BACK
      - sub_role: RIGHT_DEEP_BACK
      - sub_role: KICKOFF_STOPPER
      - sub_role: KICKOFF_LEFT_BACK
      - sub_role: KICKOFF_RIGHT_BACK
  SUPPORTER:
    sub_roles:
      - sub_role: SUPPORT_BEHIND
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: GOALBOX_SUPPORT
      - sub_role: KICKOFF_SUPPORT
  ATTACKER:
    # unpinned: the far wing from the ball
    sub_roles:
      - sub_role: ATTACK_RIGHT_WING
        when: {ball_side: left}
      - sub_role: ATTACK_LEFT_WING
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: MIDFIELD_WAIT
      - sub_role: GOALBOX_LEFT_OUTLET
      - sub_role: GOALBOX_RIGHT_OUTLET
      - sub_role: KICKOFF_LEFT_WING
      - sub_role: KICKOFF_RIGHT_WING
  SEARCHER:
    sub_roles:
      - sub_role: SEARCH_ROAM
      # pinned by formations only (listed after the default, so never chosen by condition):
      - sub_role: SEARCH_LEFT_BACK
      - sub_role: SEARCH_RIGHT_BACK
      - sub_role: SEARCH_CENTRE_BACK
      - sub_role: SEARCH_LEFT_FRONT
      - sub_role: SEARCH_RIGHT_FRONT
      - sub_role: SEARCH_CENTRE
  GOALIE:
    sub_roles:
      - sub_role: GOALIE_CHASE     # "within the area of his goalbox extended five centimeters"
        when: {ball_in: {region: own_goal_box, margin: 0.05}}
      - sub_role: GOALIE_NORMAL

sub_roles:
  CHASE_NORMAL:
    position: {type: ball_offset, offset: [0, 0]}
  CHASE_AROUND_BOX:
    position: {type: ball_offset, offset: [0, 0]}
    flags: [avoid_own_goal_box]

  # ---- backs. STOPPER, the lone central defender of small teams, stands on the line from
  # the ball to our goal, about halfway back (left half drawn, mirrored). LEFT_BACK holds the
  # left of our goal, shifting toward the ball's side and back as it comes nearer;
  # RIGHT_BACK is its mirror image. All stay out of the goal area.
  STOPPER:
    position:
      type: samples
      mirror_y: true
      samples:
        - {ball: [4.5, 0.0], at: [-1.8, 0.0]}
        - {ball: [4.5, 3.0], at: [-1.8, 0.6]}
        - {ball: [0.0, 0.0], at: [-2.6, 0.0]}
        - {ball: [0.0, 3.0], at: [-2.6, 1.2]}
        - {ball: [-2.25, 0.0], at: [-3.4, 0.0]}
        - {ball: [-2.25, 3.0], at: [-3.3, 1.5]}
        - {ball: [-4.5, 0.0], at: [-3.75, 0.0]}
        - {ball: [-4.5, 3.0], at: [-4.0, 1.8]}
    flags: [avoid_own_goal_box]
  LEFT_BACK:
    position:
      type: samples
      samples:
        - {ball: [4.5, 3.0], at: [-1.8, 1.2]}
        - {ball: [4.5, 0.0], at: [-1.8, 0.75]}
        - {ball: [4.5, -3.0], at: [-1.8, 0.3]}
        - {ball: [0.0, 3.0], at: [-2.55, 1.5]}
        - {ball: [0.0, 0.0], at: [-2.7, 0.75]}
        - {ball: [0.0, -3.0], at: [-2.85, 0.2]}
        - {ball: [-4.5, 3.0], at: [-3.9, 1.9]}
        - {ball: [-4.5, 0.0], at: [-3.7, 0.8]}
        - {ball: [-4.5, -3.0], at: [-3.7, 0.3]}
    flags: [avoid_own_goal_box]
  RIGHT_BACK:
    position: {type: mirror, of: LEFT_BACK}
    flags: [avoid_own_goal_box]
  # CLEARER (Backline): on the ball in our back third (x <= -1.5), else waiting on that line.
  CLEARER:
    position: {type: ball_offset, offset: [0, 0], min: [-4.5, -3.0], max: [-1.5, 3.0]}
    flags: [avoid_own_goal_box]

  # ---- supporter: 1.2 m behind the ball, to win back a lost ball or take a back pass; never
  # deeper than the top of our penalty area nor closer than 2 m to their goal line.
  SUPPORT_BEHIND:
    position: {type: ball_offset, offset: [-1.2, 0], min: [-2.7, -2.5], max: [2.5, 2.5]}

  # ---- attackers: 1.5 m upfield of the ball (between just inside our half and 1 m from
  # their goal line), 1.5 m in from the touch line. The unpinned ATTACKER takes the far wing.
  ATTACK_RIGHT_WING:
    position: {type: ball_offset, offset: [1.5, 0], min: [-0.75, -1.5], max: [3.5, -1.5]}
  ATTACK_LEFT_WING:
    position: {type: mirror, of: ATTACK_RIGHT_WING}

  # ---- Goalbox: beside the goal area (its side lines are at y = +-1.1), following the ball
  # 30 cm ahead of it; the others out of the keeper's way, ready for the outlet pass.
  RIGHT_DEEP_BACK:
    position: {type: ball_offset, offset: [0.3, 0], min: [-4.3, -1.5], max: [-3.7, -1.5]}
  LEFT_DEEP_BACK:
    position: {type: mirror, of: RIGHT_DEEP_BACK}
  MIDFIELD_WAIT:        # "waits near midfield"
    position: {type: point, at: [-0.3, 0.0]}
  GOALBOX_SUPPORT:      # the top of the penalty area, for a short pass
    position: {type: point, at: [-2.4, 0.0]}
  GOALBOX_LEFT_OUTLET:  # wide on the left for a long clearance
    position: {type: point, at: [-1.8, 2.4]}
  GOALBOX_RIGHT_OUTLET:
    position: {type: mirror, of: GOALBOX_LEFT_OUTLET}

  # ---- kick-off set-ups, all in our half
  KICKOFF_CENTRE:       # ready to chase, just outside the centre circle
    position: {type: point, at: [-0.9, 0.0]}
  KICKOFF_STOPPER:      # small teams: one defender in front of the penalty area
    position: {type: point, at: [-2.6, 0.0]}
  KICKOFF_LEFT_BACK:
    position: {type: point, at: [-3.0, 1.1]}
  KICKOFF_RIGHT_BACK:
    position: {type: mirror, of: KICKOFF_LEFT_BACK}
  KICKOFF_SUPPORT:
    position: {type: point, at: [-1.9, -0.6]}
  KICKOFF_LEFT_WING:
    position: {type: point, at: [-0.8, 2.0]}
  KICKOFF_RIGHT_WING:
    position: {type: mirror, of: KICKOFF_LEFT_WING}

  # ---- Finder: look-outs facing up the field or, in their half, facing ours, and a roamer
  # walking a loop round their penalty area at 0.3 m/s (a modern walk).
  SEARCH_LEFT_BACK:
    position: {type: point, at: [-2.5, 1.5]}
    heading: {type: face_opponent_goal}
  SEARCH_RIGHT_BACK:
    position: {type: mirror, of: SEARCH_LEFT_BACK}
    heading: {type: face_opponent_goal}
  SEARCH_CENTRE_BACK:
    position: {type: point, at: [-2.5, 0.0]}
    heading: {type: face_opponent_goal}
  SEARCH_LEFT_FRONT:
    position: {type: point, at: [1.5, 1.8]}
    heading: {type: fixed, angle: 3.14159}
  SEARCH_RIGHT_FRONT:
    position: {type: mirror, of: SEARCH_LEFT_FRONT}
    heading: {type: fixed, angle: 3.14159}
  SEARCH_CENTRE:
    position: {type: point, at: [-0.5, 0.0]}
    heading: {type: face_opponent_goal}
  SEARCH_ROAM:
    position:
      type: path
      waypoints: [[2.5, 1.2], [3.8, 1.2], [3.8, -1.2], [2.5, -1.2]]
      speed: 0.3

  # ---- goalie: 30 cm in front of the goal line, inside the posts; on the ball when it is
  # within 5 cm of the goal area.
  GOALIE_NORMAL:
    position: {type: ball_offset, offset: [0, 0], min: [-4.2, -0.6], max: [-4.2, 0.6]}
  GOALIE_CHASE:
    position: {type: ball_offset, offset: [0, 0], min: [-4.5, -1.15], max: [-3.85, 1.15]}
