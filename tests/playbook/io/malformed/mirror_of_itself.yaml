# expect: 32:34: mirror cycle: CHASE -> CHASE
format: 1
name: Corpus base
field: nao2008
team_size: 3
goalie: {role: GOALIE}
default_strategy: sWin
strategies:
  sWin:
    formations:
      - formation: Normal
formations:
  Normal:
    assign: chase_time
    roles:
      - CHASER
      - DEFENDER
roles:
  GOALIE:
    sub_roles:
      - sub_role: KEEPER
  CHASER:
    sub_roles:
      - sub_role: CHASE
  DEFENDER:
    sub_roles:
      - sub_role: DEFENDER_NORMAL
sub_roles:
  KEEPER:
    position: {type: ball_offset, offset: [0, 0], min: [-2.8, -0.7], max: [-2.8, 0.7]}
  CHASE:
    position: {type: mirror, of: CHASE}
  DEFENDER_NORMAL:
    position: {type: point, at: [-1.5, 0]}
