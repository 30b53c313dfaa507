# expect: 9:3: strategy_by_players.7: 7 field players: this team fields 1 to 2
format: 1
name: Corpus base
field: nao2008
team_size: 3
goalie: {role: GOALIE}
default_strategy: sWin
strategy_by_players:
  7: sWin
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
    position: {type: point, at: [-1.5, 0]}
