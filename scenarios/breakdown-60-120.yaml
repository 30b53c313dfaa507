# A breakdown from 60 s to 120 s, then the network recovers: robots fall back to their backup
# positions, then resume role switching when teammates are heard again.
format: 1
name: breakdown-60-120
description: Total breakdown between 60 s and 120 s of a 4-minute match.
seed: 5
match: {minutes: 4}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network:
      send_rate_hz: 6
      timeline:
        - {from: 60, to: 120, breakdown: true}
  away: {policy: simple, players: 4}
