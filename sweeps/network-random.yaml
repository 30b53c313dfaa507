# Random sampling over the network and the dead-teammate timeout, for the seed's rule at its
# default thresholds: 24 draws of send rate, message budget and timeout at 30 % loss, two
# one-minute matches each: about two minutes on two cores. A budget is for the match as
# played, so 120 messages in one minute is the SPL's 1200 per ten-minute game.
#   playbook sweep sweeps/network-random.yaml
format: 1
name: network-random
description: send rate, budget and dead-teammate timeout, drawn at random
seed: 2008
seeds: 2
minutes: 1
scenarios: [loss-30]
random:
  samples: 24
  send_rate_hz: {log_uniform: [0.5, 10]}
  budget: {choice: [null, 120, 60, 30]}
  mate_timeout_s: {uniform: [0.5, 5]}
plots: []
