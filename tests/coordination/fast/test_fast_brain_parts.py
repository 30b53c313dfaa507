"""Parts of the compiled team brain (``coordination.fast.brain``) that the whole-brain
comparisons in test_fast_brain.py reach only with the few teams the scenarios field."""

import numpy as np


def test_the_field_players_are_counted_as_the_reference_counts_them():
    from coordination.fast.brain import MAX_PLAYERS, _count_active

    rng = np.random.default_rng(19)
    masks = [rng.random(MAX_PLAYERS) < p for p in rng.random(500)]
    masks += [np.zeros(MAX_PLAYERS, dtype=np.bool_), np.ones(MAX_PLAYERS, dtype=np.bool_)]
    for mask in masks:
        assert _count_active(mask) == sum(1 for m in range(MAX_PLAYERS) if mask[m])
