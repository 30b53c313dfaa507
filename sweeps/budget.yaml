# The second headline figure (issue #10): team play against today's SPL message budget. The
# exactly-one-chaser fraction of the time the ball is known, and decision-caused role
# switches per minute, against the team's budget per 10-minute game (300, 600, 1200, 2400,
# unlimited), one curve per decider and send policy, on the 5-a-side budget scenario. The
# matches last 2 minutes, so each gets its share of the budget (1200 per 10 minutes -> 240).
# 80 two-minute matches, about 15 minutes on one core:
#   playbook sweep sweeps/budget.yaml --workers 1   ->  sweep-results/budget/budget.png
format: 1
name: budget
description: one chaser and role switches vs message budget, per decider and send policy
seed: 2026
seeds: 2
minutes: 2
scenarios: [spl-message-budget]
grid:
  decider: [seed, nearest, stay_bonus, keeper]
  pacing: [even, urgent]
  budget: [300, 600, 1200, 2400, null]
plots: [budget]
