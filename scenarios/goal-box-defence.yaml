# The ball keeps turning up in and around the home goal box (the referee puts it there), with
# the all-chase opponent pressing: the Goalbox formation should leave the box to the goalie,
# so illegal_defender_seconds stays near zero. Illegal defenders are timed, not penalised,
# so the measure counts every second of it.
format: 1
name: goal-box-defence
description: Balls dropped at the home goal box; Goalbox keeps field players out of the box.
seed: 10
match: {minutes: 2, penalize_illegal_defender: false}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network: {send_rate_hz: 6}
  away: {policy: simple, players: 4}
ball:
  - {at: 20, place: [-2.7, 0.5]}
  - {at: 40, place: [-2.5, -0.8]}
  - {at: 60, place: [-2.8, 1.2]}
  - {at: 80, place: [-2.6, 0.0]}
  - {at: 100, place: [-2.4, -1.3]}
