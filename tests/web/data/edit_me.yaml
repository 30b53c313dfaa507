# A small playbook for the editor's tests: one of each position type, and comments that an
# edit must keep.
format: 1
name: editor test
field: nao2008
team_size: 4
goalie: {role: GOALIE}
default_strategy: sMain

strategies:
  sMain:
    formations:
      - formation: Back
        when: {ball_in: own_goal_box}
      - formation: Normal   # the fallback
  sSpare:
    formations:
      - formation: Normal

formations:
  Normal:
    assign: chase_time
    roles: [CHASER, DEFENDER, ATTACKER]
  Back:
    roles:
      - {role: DEFENDER, sub_role: LEFT_BACK}
      - {role: DEFENDER, sub_role: RIGHT_BACK}
      - ATTACKER

roles:
  CHASER:
    sub_roles:
      - sub_role: CHASE
  DEFENDER:
    sub_roles:
      - sub_role: DEFEND
      - sub_role: LEFT_BACK
      - sub_role: RIGHT_BACK
  ATTACKER:
    sub_roles:
      - sub_role: SUPPORT
        when: {ball_side: left}
      - sub_role: WAIT
  GOALIE:
    sub_roles:
      - sub_role: KEEP

sub_roles:
  CHASE:
    position: {type: ball_offset, offset: [0, 0]}
  DEFEND:   # drawn for four balls
    position:
      type: samples
      samples:
        - {ball: [0.0, 0.0], at: [-1.5, 0.0]}
        - {ball: [2.0, 1.0], at: [-1.0, 0.5]}
        - {ball: [-2.0, 1.0], at: [-2.2, 0.6]}
        - {ball: [0.0, -1.5], at: [-1.5, -0.6]}
  RIGHT_BACK:
    position: {type: ball_offset, offset: [0.3, 0], min: [-2.8, -1.8], max: [-2.4, -1.8]}
  LEFT_BACK:
    position: {type: mirror, of: RIGHT_BACK}
  SUPPORT:
    position: {type: ball_offset, offset: [1.0, -1.0], min: [-0.5, -1.5], max: [2.0, 0.0]}
  WAIT:
    position: {type: point, at: [-0.2, 0.0]}   # near the centre spot
  KEEP:
    position:
      type: path
      waypoints: [[-2.8, -0.5], [-2.8, 0.5]]
      speed: 0.1
      closed: false
