import numpy as np
import pytest

from agent.localization.resample import effective_size, low_variance_indices


@pytest.mark.parametrize(
    ("weights", "offset", "expected"),
    [
        # pointers 0.05, 0.30, 0.55, 0.80 on cumulative 0.1, 0.5, 0.6, 1.0
        ([0.1, 0.4, 0.1, 0.4], 0.05, [0, 1, 2, 3]),
        # pointers 0.2, 0.45, 0.7, 0.95: the same weights, the first particle skipped
        ([0.1, 0.4, 0.1, 0.4], 0.2, [1, 1, 3, 3]),
        # a particle of weight k/n is kept exactly k times whatever the offset
        ([0.5, 0.25, 0.25, 0.0], 0.0, [0, 0, 1, 2]),
        ([0.5, 0.25, 0.25, 0.0], 0.249, [0, 0, 1, 2]),
        ([0.0, 0.0, 1.0, 0.0], 0.1, [2, 2, 2, 2]),
    ],
)
def test_low_variance_indices_by_hand(weights, offset, expected):
    assert low_variance_indices(np.array(weights), offset).tolist() == expected


def test_rounding_never_runs_off_the_end():
    w = np.full(3, 1.0 / 3.0) * (1.0 - 1e-12)
    assert low_variance_indices(w, 1.0 / 3.0 - 1e-15).max() == 2


def test_effective_size():
    assert effective_size(np.full(4, 0.25)) == pytest.approx(4.0)
    assert effective_size(np.array([1.0, 0.0, 0.0])) == pytest.approx(1.0)
