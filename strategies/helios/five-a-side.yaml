# A five-a-side formation drawn for this project as whole-team samples (fedit2's model): the
# source of strategies/helios/five-a-side.json, the HELIOS example users can try. That file is
# what export-helios writes, 11 players (ours, then six spares on the own goal line), so
# helios-base and fedit2 open it too. Remake it after an edit here with
#   playbook export-helios strategies/helios/five-a-side.yaml --formation FiveASide \
#       -o strategies/helios/five-a-side.json
format: 1
name: HELIOS five-a-side example
description: Five robots drawn a situation at a time (ball and every robot); exported to HELIOS.
field: spl
team_size: 5
default_strategy: FiveASide

strategies:
  FiveASide:
    formations:
      - formation: FiveASide

formations:
  FiveASide:
    roles:
      - GOALIE
      - LEFT_BACK
      - RIGHT_BACK
      - MIDFIELDER
      - FORWARD
    samples:
      - {ball: [0, 0], positions: {GOALIE: [-4.114, 0], LEFT_BACK: [-2.571, 1.059], RIGHT_BACK: [-2.571, -1.059], MIDFIELDER: [-0.857, 0], FORWARD: [-0.171, 0]}}
      - {ball: [-3, 1.765], positions: {GOALIE: [-4.114, 0.441], LEFT_BACK: [-3.257, 1.324], RIGHT_BACK: [-3, 0], MIDFIELDER: [-2.143, 1.059], FORWARD: [-0.857, 0.441]}}
      - {ball: [-3, -1.765], positions: {GOALIE: [-4.114, -0.441], LEFT_BACK: [-3, 0], RIGHT_BACK: [-3.257, -1.324], MIDFIELDER: [-2.143, -1.059], FORWARD: [-0.857, -0.441]}}
      - {ball: [3, 1.765], positions: {GOALIE: [-3.429, 0.265], LEFT_BACK: [0, 1.588], RIGHT_BACK: [0, -0.441], MIDFIELDER: [1.714, 0.882], FORWARD: [2.571, 1.324]}}
      - {ball: [3, -1.765], positions: {GOALIE: [-3.429, -0.265], LEFT_BACK: [0, 0.441], RIGHT_BACK: [0, -1.588], MIDFIELDER: [1.714, -0.882], FORWARD: [2.571, -1.324]}}
      - {ball: [-4.286, 0], positions: {GOALIE: [-4.2, 0], LEFT_BACK: [-3.857, 0.706], RIGHT_BACK: [-3.857, -0.706], MIDFIELDER: [-3, 0], FORWARD: [-1.714, 0]}}
      - {ball: [4.286, 0], positions: {GOALIE: [-3.257, 0], LEFT_BACK: [0.857, 1.059], RIGHT_BACK: [0.857, -1.059], MIDFIELDER: [2.571, 0], FORWARD: [3.771, 0]}}
      - {ball: [0, 2.647], positions: {GOALIE: [-3.857, 0.265], LEFT_BACK: [-1.543, 1.941], RIGHT_BACK: [-1.543, -0.441], MIDFIELDER: [-0.429, 1.765], FORWARD: [0.686, 1.941]}}
      - {ball: [0, -2.647], positions: {GOALIE: [-3.857, -0.265], LEFT_BACK: [-1.543, 0.441], RIGHT_BACK: [-1.543, -1.941], MIDFIELDER: [-0.429, -1.765], FORWARD: [0.686, -1.941]}}

roles:
  GOALIE:
    sub_roles:
      - sub_role: GOALIE
  LEFT_BACK:
    sub_roles:
      - sub_role: LEFT_BACK
  RIGHT_BACK:
    sub_roles:
      - sub_role: RIGHT_BACK
  MIDFIELDER:
    sub_roles:
      - sub_role: MIDFIELDER
  FORWARD:
    sub_roles:
      - sub_role: FORWARD

sub_roles:
  GOALIE:
    position: {type: team_samples, formation: FiveASide}
  LEFT_BACK:
    position: {type: team_samples, formation: FiveASide}
  RIGHT_BACK:
    position: {type: team_samples, formation: FiveASide}
  MIDFIELDER:
    position: {type: team_samples, formation: FiveASide}
  FORWARD:
    position: {type: team_samples, formation: FiveASide}
