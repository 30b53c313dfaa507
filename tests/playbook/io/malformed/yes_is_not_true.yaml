# expect: 35:41: mirror_y: expected true or false, got the text 'yes'
# schema: reject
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
    position: {type: ball_offset, offset: [0, 0]}
  DEFENDER_NORMAL:
    position: {type: samples, mirror_y: yes, samples: [{ball: [0, 0], at: [0, 0]}]}
