# 60 % loss in bursts (Gilbert-Elliott): a link spends 60 % of the time in a bad state that
# loses everything, in stretches of about ten packets (p_bad_to_good 0.1), so teammates go
# silent for seconds at a time rather than losing a packet here and there.
format: 1
name: burst-loss-60
description: Burst loss averaging 60 % per link, bad stretches of about 10 packets.
seed: 3
match: {minutes: 5}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network:
      send_rate_hz: 6
      burst: {p_good_to_bad: 0.15, p_bad_to_good: 0.1, loss_in_good: 0.0, loss_in_bad: 1.0}
  away: {policy: simple, players: 4}
