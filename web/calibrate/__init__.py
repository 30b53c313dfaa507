"""Colour calibration in the browser (``playbook calibrate``), section 2.2 of the seed."""
