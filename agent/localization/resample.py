"""Low-variance (systematic) resampling: one random offset, n evenly spaced pointers.

Compared with drawing n independent samples, it keeps a particle whose weight is k/n exactly
k times, so resampling alone never loses the diversity of an evenly weighted set.
"""

from __future__ import annotations

import numpy as np


def low_variance_indices(weights: np.ndarray, offset: float) -> np.ndarray:
    """Indices of the particles kept, for normalised ``weights`` and an ``offset`` in
    [0, 1/n): pointer k sits at offset + k/n on the cumulative weights.

    >>> low_variance_indices(np.array([0.1, 0.6, 0.3]), 0.2).tolist()
    [1, 1, 2]
    """
    n = len(weights)
    pointers = offset + np.arange(n) / n
    cumulative = np.cumsum(weights)
    cumulative[-1] = 1.0  # rounding must not let the last pointer run off the end
    return np.searchsorted(cumulative, pointers, side="right")


def effective_size(weights: np.ndarray) -> float:
    """Kish's effective sample size of normalised weights, 1 / sum(w^2)."""
    return float(1.0 / np.dot(weights, weights))
