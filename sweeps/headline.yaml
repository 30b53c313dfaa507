# The headline figure: fraction of playing time with exactly one chaser against packet loss
# (0-80 %), one curve per decider: the seed's rule (scenario thresholds), nearest-chases,
# time-to-reach-ball with a 1 s stay bonus, and 'keeper' (issue #10: the claim is kept until
# a teammate beats it by a wide margin; docs/keeper-decider.md).
# 48 two-minute matches, about ten minutes on one core:
#   playbook sweep sweeps/headline.yaml --workers 1   ->  sweep-results/headline/headline.png
format: 1
name: headline
description: one chaser vs packet loss, per decider
seed: 2008
seeds: 2
minutes: 2
scenarios: [loss-30]
grid:
  decider: [seed, nearest, stay_bonus, keeper]
  loss: [0.0, 0.2, 0.4, 0.5, 0.6, 0.8]
plots: [headline]
