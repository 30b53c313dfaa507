"""Hypothesis profiles: CI (the environment variable CI=true) runs a derandomized profile, so a
red run repeats exactly on the next try; a local run draws fresh examples each time, so over
many runs more of the input space gets tried. HYPOTHESIS_PROFILE picks one by name."""

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
settings.register_profile("dev", derandomize=False, deadline=None)
settings.load_profile(
    os.environ.get("HYPOTHESIS_PROFILE") or ("ci" if os.environ.get("CI") == "true" else "dev")
)


def pytest_ignore_collect(collection_path, config):
    """conftest.py files are plugins (pytest loads each for its folder), never doctest modules:
    collected as modules, two of them would both be named ``conftest`` and clash."""
    return True if collection_path.name == "conftest.py" else None
