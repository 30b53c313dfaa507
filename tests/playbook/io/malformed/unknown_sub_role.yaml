# expect: 24:19: roles.CHASER.sub_roles[0].sub_role: unknown sub-role 'CHASEE' (did you mean 'CHASE'?)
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
      - sub_role: CHASEE
  DEFENDER:
    sub_roles:
      - sub_role: DEFENDER_NORMAL
sub_roles:
  KEEPER:
    position: {type: ball_offset, offset: [0, 0], min: [-2.8, -0.7], max: [-2.8, 0.7]}
  CHASE:
    position: {type: ball_offset, offset: [0, 0]}
  DEFENDER_NORMAL:
    position: {type: point, at: [-1.5, 0]}
