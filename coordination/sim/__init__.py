"""The 2D simulator: a pymunk world seen from above, a referee, per-robot perception, and the
match loop that hosts every robot's team brain, with a seeded generator.

Modules, one job each: ``world`` (physics), ``walk`` (target pose to walk command),
``perception`` (sightings and each robot's own world model), ``referee`` (game states and
rules), ``skills`` (how a simulated robot plays the ball), ``opponents`` (teams without a
playbook), ``network`` (the lossy team network), ``match`` (the loop, ``Match``), ``metrics``
(what a scenario reports), ``replay`` (snapshots and the replay log), ``scenario`` (scenario
files) and ``sweep`` (parameter sweeps over scenarios). The team brain itself is
``coordination.brain``: pure team play, which never imports this package. Import from the
modules; this package imports nothing, so importing one module does not load pymunk.
"""
