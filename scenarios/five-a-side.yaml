# Five against five on today's field, both teams on the SPL 7-a-side playbook: the benchmark
# match (benchmarks/sim_realtime.py plays 10 minutes of it).
format: 1
name: five-a-side
description: SPL field, spl7 playbook both sides, 5 robots each, 6 messages a second.
seed: 12
match: {minutes: 10}
teams:
  home:
    playbook: spl7
    players: 5
    network: {send_rate_hz: 6, loss: 0.1}
  away:
    playbook: spl7
    players: 5
    network: {send_rate_hz: 6, loss: 0.1}
