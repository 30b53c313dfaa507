# yaml-language-server: $schema=../../../../playbook/playbook.schema.json
format: 1                      # the format version
name: Northern Bites 2008 (test)
description: |
  A goalie and three field players on the 2008 field, using every position model, heading
  and condition of the format at least once.
field: nao2008
team_size: 4
goalie_number: 1
goalie: {role: GOALIE}
default_strategy: sWin
strategy_by_players:
  1: sSurvive
  2: sWin

strategies:
  sWin:
    formations:
      - formation: KickoffPlay
        when: {since_kickoff_below: 10, game_state: PLAYING}
      - formation: Goalbox
        when: {ball_in: {region: own_goal_box, margin: 0.3}}
      - formation: Search
        when: {ball_lost_for: 5}
      - formation: Normal
  sSurvive:
    formations:
      - formation: Normal
        when:
          any:
            - {field_players: {min: 1, max: 2}}
            - {not: {goalie_active: true}}
            - {ball_in_rect: {min: [-3, -2], max: [0, 2]}}
            - {game_state: [READY, SET]}
            - {all: [{ball_side: left}, {always: true}]}
      - formation: Normal

formations:
  Normal:
    assign: chase_time
    roles:
      - CHASER
      - DEFENDER
      - ATTACKER
  KickoffPlay:
    assign: min_distance
    hold: 10                   # keep the kick-off roles for ten seconds
    roles:
      - CHASER
      - {role: DEFENDER, sub_role: LEFT_DEEP_BACK}
      - ATTACKER
    roles_by_players:
      1: [CHASER]
      2: [CHASER, DEFENDER]
  Goalbox:
    assign: chase_time
    roles:
      - CHASER
      - {role: DEFENDER, sub_role: LEFT_DEEP_BACK}
      - {role: DEFENDER, sub_role: RIGHT_DEEP_BACK}
    goalie: {role: GOALIE, sub_role: GOALIE_NORMAL}
  Search:
    roles:
      - SEARCHER
      - DEFENDER
      - ATTACKER

roles:
  GOALIE:
    sub_roles:
      - sub_role: GOALIE_NORMAL
  CHASER:
    sub_roles:
      - sub_role: CHASE_AROUND_BOX
        when: {ball_in: own_goal_box}
      - sub_role: CHASE_NORMAL
  DEFENDER:
    sub_roles:
      - sub_role: LEFT_DEEP_BACK
        when: {ball_side: left}
      - sub_role: RIGHT_DEEP_BACK
      - sub_role: DEFENDER_NORMAL
  ATTACKER:
    sub_roles:
      - sub_role: ATTACKER_NORMAL
  SEARCHER:
    sub_roles:
      - sub_role: ROAM

sub_roles:
  GOALIE_NORMAL:
    position: {type: ball_offset, offset: [0, 0], min: [-2.9, -0.7], max: [-2.9, 0.7]}
    heading: {type: face_ball}
  CHASE_NORMAL:
    position: {type: ball_offset, offset: [0, 0], min: [-3, -2], max: [3, 2]}
  CHASE_AROUND_BOX:
    position: {type: ball_offset, offset: [0, 0]}
    flags: [avoid_own_goal_box]
  RIGHT_DEEP_BACK:
    position:
      type: samples
      samples:
        - {ball: [0, 0], at: [-2, -0.5]}
        - {ball: [-2, -1.5], at: [-2.4, -1.0]}
        - {ball: [2, 1.5], at: [-1.2, 0.2]}
        - {ball: [-2, 1.5], at: [-2.4, -0.2]}
  LEFT_DEEP_BACK:
    position: {type: mirror, of: RIGHT_DEEP_BACK}
  DEFENDER_NORMAL:
    position:
      type: samples
      mirror_y: true
      samples:
        - {ball: [0, 1], at: [-1.5, 0.5]}
        - {ball: [2, 1], at: [-0.5, 0.5]}
        - {ball: [-2, 1], at: [-2.2, 0.3]}
    heading: {type: fixed, angle: 0}
  ATTACKER_NORMAL:
    position: {type: point, at: [1.5, 0]}
    heading: {type: face_opponent_goal}
  ROAM:
    position:
      type: path
      speed: 0.25
      closed: false
      waypoints:
        - [-1, -1.5]
        - [1, -1.5]
        - [1, 1.5]
