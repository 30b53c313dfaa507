"""Team decisions of the Northern Bites 2008 coordination system (seed section 4.2).

Everything here is a pure function of one robot's own view plus the last message heard from
each teammate, so the simulator and the robot call the same code. This layer imports only
``playbook`` (and numpy / scipy), never the simulator.
"""
