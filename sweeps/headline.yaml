# The headline figure: fraction of playing time with exactly one chaser against packet loss
# (0-90 %), one curve per decider: the seed's rule (scenario thresholds), nearest-chases,
# time-to-reach-ball with a 1 s stay bonus, and 'forecast' (issue #10: the seed's thresholds
# on predicted chase times, respecting the chaser's claim; docs/forecast-decider.md).
# 80 two-minute matches, about ten minutes on one core:
#   playbook sweep sweeps/headline.yaml --workers 1   ->  sweep-results/headline/headline.png
format: 1
name: headline
description: one chaser vs packet loss, per decider
seed: 2008
seeds: 2
minutes: 2
scenarios: [loss-30]
grid:
  decider: [seed, nearest, stay_bonus, forecast]
  loss: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
plots: [headline]
