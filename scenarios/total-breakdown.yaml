# The network dies 20 s into the match and never comes back. After the fail-safe timeout
# every field player walks to its own backup position, chosen by player number so no two
# collide (seed 4.2.6), and only clears balls that come into the back third.
format: 1
name: total-breakdown
description: Everything lost from 20 s on; every field robot should reach a distinct backup position.
seed: 4
match: {minutes: 3}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network:
      send_rate_hz: 6
      timeline:
        - {from: 20, breakdown: true}
  away: {policy: simple, players: 4}
