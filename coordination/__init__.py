"""Team decisions of the Northern Bites 2008 coordination system (seed section 4.2), on two
floors.

Pure team play: roles, deciders, assignment, chase time, the situational rules, team
messages and the per-robot team brain (``coordination.brain``). Everything there is a pure
function of one robot's own view plus the last message heard from each teammate, so the
simulator and the robot call the same code; it imports only ``playbook`` (and numpy / scipy).

The simulator (``coordination.sim``) stands on it: world, perception, walk, referee, ball
skills, opponents, match, metrics, replay, network, scenarios and sweeps. Nothing of the
pure floor imports it.
"""
