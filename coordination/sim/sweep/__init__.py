"""Parameter sweeps over simulated matches: ``playbook sweep SWEEP.yaml``.

spec (the sweep file) -> points (expanded, seeded) -> backends (where they run, via
adapter.compute, the one call into the simulator) -> store (results.csv, resumable) ->
recommend / summary / plots. runner ties them together.

Nothing here imports the simulator, Dask or matplotlib at import time.
"""
