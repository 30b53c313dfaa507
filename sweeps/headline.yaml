# The headline figure: fraction of playing time with exactly one chaser against packet loss
# (0-80 %), one curve per decider: the seed's rule (scenario thresholds), nearest-chases,
# time-to-reach-ball with a 1 s stay bonus, and 'keeper' (issue #10: the claim is kept until
# a teammate beats it by a wide margin; docs/keeper-decider.md).
# 10-minute games (a whole SPL game: in a 2-minute match one penalty that leaves the goalie
# alone for 45 s moves a point by 0.05), two seeds per point: 48 matches, 480 match-minutes,
# about 4 minutes on an idle 2-core laptop:
#   playbook sweep sweeps/headline.yaml --workers 2   ->  sweep-results/headline/headline.png
format: 1
name: headline
description: one chaser vs packet loss, per decider
seed: 2008
seeds: 2
minutes: 10
scenarios: [loss-30]
grid:
  decider: [seed, nearest, stay_bonus, keeper]
  loss: [0.0, 0.2, 0.4, 0.5, 0.6, 0.8]
plots: [headline]
