# 30 % of packets lost, independently on every link: robots hear each teammate about four
# times a second instead of six.
format: 1
name: loss-30
description: Bernoulli loss of 30 % per packet and link, 6 messages a second per robot.
seed: 2
match: {minutes: 5}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network: {send_rate_hz: 6, loss: 0.3, latency_s: 0.02, jitter_s: 0.01}
  away: {policy: simple, players: 4}
