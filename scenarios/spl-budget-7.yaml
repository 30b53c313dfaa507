# Today's SPL at full size: seven robots a side, 1200 messages per team for a 10-minute game,
# counted in Ready, Set and Playing. Seven robots share the budget: about one message every
# 3.5 s per robot. No send policy is named, so the network uses the default for a budget
# (the event-driven, budget-paced `urgent`; see coordination/send_policy.py). Both teams play
# the `keeper` decider (docs/keeper-decider.md), the best at the budget.
format: 1
name: spl-budget-7
description: SPL 7-a-side playbook, 7 robots a side, 1200-message team budget, the keeper decider, default send policy.
seed: 8
match: {minutes: 10}
teams:
  home:
    playbook: spl7
    players: 7
    decider: keeper
    network: {send_rate_hz: 6, budget: 1200, latency_s: 0.01}
  away:
    playbook: spl7
    players: 7
    decider: keeper
    network: {send_rate_hz: 6, budget: 1200, latency_s: 0.01}
