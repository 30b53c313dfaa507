# Kick-offs: Kickoff set-up in Ready, then Kickoff Play holds the set-up roles for 10 s
# (robot B chases, A defends, C runs up the wing). Both teams play the Northern Bites
# playbook so each side kicks off after conceding; short Ready / Set keep kick-offs frequent.
format: 1
name: kickoff-play
description: Northern Bites 2008 against itself, quick Ready and Set, to watch kick-offs.
seed: 9
match: {minutes: 3, ready_seconds: 8, set_seconds: 1}
teams:
  home:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network: {send_rate_hz: 6}
  away:
    playbook: nbites2008
    players: [1, 2, 3, 4]
    network: {send_rate_hz: 6}
