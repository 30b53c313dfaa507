# The full threshold grid: epsilon x delta (lambda = delta) at four loss levels, four
# three-minute matches per setting: 272 matches, about half an hour on two cores.
#   playbook sweep sweeps/thresholds-vs-loss.yaml
# Writes heat maps of the one-chaser fraction and of role switches per minute over
# (epsilon, delta), one panel per loss level, and recommends thresholds for 30 % loss.
format: 1
name: thresholds-vs-loss
description: the seed's chase-time thresholds against packet loss
seed: 2008
seeds: 4
minutes: 3
scenarios: [loss-30]
grid:
  decider: [seed]
  epsilon: [0.1, 0.25, 0.5, 1.0]
  delta: [0.5, 1.0, 1.5, 2.0, 3.0]
  lambda: [delta]
  loss: [0.0, 0.3, 0.6, 0.9]
plots: [heatmaps]
recommend: {target_loss: 0.3, decider: seed}
