# Short-sighted robots (the ball is seen up to 1.8 m) and a ball put in a far corner: nobody
# has seen it for 5 s, so everyone switches to the Finder formation - two look-outs and a
# roamer on its path - until somebody spots it.
format: 1
name: lost-ball
description: Ball dropped in a corner at 20 s and 70 s with 1.8 m vision range; Finder should find it.
seed: 11
match: {minutes: 2}
perception: {max_range_m: 1.8}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network: {send_rate_hz: 6}
  away: {policy: simple, players: 1}
ball:
  - {at: 20, place: [2.6, 1.7]}
  - {at: 70, place: [1.8, -1.7]}
