# Robot 2 goes mute from 30 s to 90 s: it hears its teammates but they do not hear it, so
# after their teammate timeout they decide as if it were not there.
format: 1
name: mute-robot
description: Player 2 sends nothing between 30 s and 90 s.
seed: 7
match: {minutes: 3}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network:
      send_rate_hz: 6
      timeline:
        - {from: 30, to: 90, mute: 2}
  away: {policy: simple, players: 4}
