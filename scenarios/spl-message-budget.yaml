# Today's SPL rules: 1200 messages per team for a 10-minute game, counted in Ready, Set and
# Playing. Six robots talking six times a second would spend that in under a minute; even
# pacing spreads what is left over what is left of the game (B-Human style). Both teams play
# the `keeper` decider (docs/keeper-decider.md) with the default budget policy, `urgent`.
format: 1
name: spl-message-budget
description: SPL 7-a-side playbook, 5 robots a side, 1200-message team budget, the keeper decider, default send policy.
seed: 8
match: {minutes: 10}
teams:
  home:
    playbook: spl7
    players: 5
    decider: keeper
    network: {send_rate_hz: 6, budget: 1200, latency_s: 0.01}
  away:
    playbook: spl7
    players: 5
    decider: keeper
    network: {send_rate_hz: 6, budget: 1200, latency_s: 0.01}
