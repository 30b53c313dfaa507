# Robot 3 goes deaf at 30 s: it still sends, so its teammates know what it does, but it
# hears nobody, so it runs the fail-safe on its own while the others play on.
format: 1
name: deaf-robot
description: Player 3 hears nothing from 30 s on; the others hear everything.
seed: 6
match: {minutes: 3}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network:
      send_rate_hz: 6
      timeline:
        - {from: 30, deaf: 3}
  away: {policy: simple, players: 4}
