# A quick demo (under a minute on two cores): the seed's epsilon and delta on a 2 x 2
# grid, at no loss and at 50 % loss, two one-minute matches per setting.
#   playbook sweep sweeps/thresholds-small.yaml
format: 1
name: thresholds-small
description: tiny epsilon x delta grid at 0 % and 50 % packet loss
seed: 2008
seeds: 2
minutes: 1
scenarios: [loss-30]            # 6 messages/s, 20 ms latency; its loss is overridden below
grid:
  decider: [seed]
  epsilon: [0.25, 0.5]
  delta: [1.0, 2.0]
  lambda: [delta]               # lambda >= delta: two chasers cannot coexist on steady data
  loss: [0.0, 0.5]
plots: [heatmaps]
recommend: {target_loss: 0.5}
