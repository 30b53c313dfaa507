"""Localization: Monte Carlo localization and the seed's earlier EKF behind one interface,
over observation types of their own (``observations``), with an adapter from vision."""
