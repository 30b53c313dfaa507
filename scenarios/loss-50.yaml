# Half of all packets lost, independently on every link: each teammate is heard about three
# times a second, with gaps of a second or more now and then.
format: 1
name: loss-50
description: Bernoulli loss of 50 % per packet and link, 6 messages a second per robot.
seed: 3
match: {minutes: 10}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network: {send_rate_hz: 6, loss: 0.5, latency_s: 0.02, jitter_s: 0.01}
  away: {policy: simple, players: 4}
