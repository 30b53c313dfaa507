"""The live view: a simulated match played in the browser at real time (``view``), stepped and
interpolated between decision frames by ``runner``."""
