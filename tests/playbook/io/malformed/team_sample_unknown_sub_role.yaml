# expect: 17:76: unknown sub-role 'RIGHT_WINGER' (did you mean 'RIGHT_WING'?)
format: 1
name: Team samples
field: nao2008
team_size: 4
goalie: {role: GOALIE}
default_strategy: sWin
strategies:
  sWin:
    formations:
      - formation: Spread
formations:
  Spread:
    roles: [FORWARD, LEFT, RIGHT]
    samples:
      - {ball: [0, 0], positions: {STRIKER: [0.5, 0], LEFT_WING: [-1, 1], RIGHT_WING: [-1, -1]}}
      - {ball: [2, 0], positions: {STRIKER: [2, 0.5], LEFT_WING: [1, 1.5], RIGHT_WINGER: [0, -1]}}
      - {ball: [0, 1.5], positions: {STRIKER: [0.3, 1.2], LEFT_WING: [-0.5, 1.8], RIGHT_WING: [-1.5, 0]}}
      - {ball: [-2, 0], positions: {STRIKER: [-1.5, 0], LEFT_WING: [-2, 1], RIGHT_WING: [-2, -1]}}
roles:
  GOALIE:
    sub_roles:
      - sub_role: KEEPER
  FORWARD:
    sub_roles:
      - sub_role: STRIKER
  LEFT:
    sub_roles:
      - sub_role: LEFT_WING
  RIGHT:
    sub_roles:
      - sub_role: RIGHT_WING
sub_roles:
  KEEPER:
    position: {type: ball_offset, offset: [0, 0], min: [-2.8, -0.7], max: [-2.8, 0.7]}
  STRIKER:
    position: {type: team_samples, formation: Spread}
  LEFT_WING:
    position: {type: team_samples, formation: Spread}
  RIGHT_WING:
    position: {type: team_samples, formation: Spread}
