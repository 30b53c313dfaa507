# Perfect communication: every message arrives, at once. The baseline every other scenario
# is measured against: with the seed's thresholds there should be one chaser nearly all the
# time (2+ chasers and 0 chasers with the ball known each under 2 % of playing time).
format: 1
name: perfect-comm
description: Northern Bites 2008 (goalie + 3) against the all-chase opponent, lossless network.
seed: 1
match: {minutes: 5}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    decider: seed
    network: {send_rate_hz: 30, loss: 0.0, latency_s: 0.0}
  away:
    policy: simple
    players: 4
