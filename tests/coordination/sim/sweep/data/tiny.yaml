# A short match for sweep tests: the shipped playbook against simple opponents, with the
# READY and SET phases cut short so that most of a 15 s match is play.
format: 1
name: tiny
seed: 1
match: {minutes: 0.25, ready_seconds: 2, set_seconds: 1}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    decider: seed
    network: {send_rate_hz: 6, loss: 0.0}
  away: {policy: simple, players: 4}
