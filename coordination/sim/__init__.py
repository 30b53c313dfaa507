"""The 2D simulator: a pymunk world seen from above, a referee, per-robot perception and
team decisions, and the match loop that ties them together with a seeded generator.

Modules, one job each: ``world`` (physics), ``walk`` (target pose to walk command),
``perception`` (sightings and each robot's own world model), ``referee`` (game states and
rules), ``brain`` (one robot's team decisions), ``match`` (the loop, ``Match``), ``metrics``
(what a scenario reports), ``replay`` (snapshots and the replay log). Import from the modules;
this package imports nothing, so ``import coordination.sim.brain`` does not load pymunk.
"""
