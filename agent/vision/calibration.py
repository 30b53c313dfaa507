"""Colour calibration as in section 2.2: segment a frame where adjacent pixels differ by more
than a threshold (in Y, U or V), grow a clicked pixel's region up to the segment's edge or a
distance limit, and label the table bins of that region with the chosen colour. A bin that
already holds a conflicting class becomes the soft colour of the two, where the seed has one
(BlueGreen, YellowWhite, RedOrange, OrangeYellow). Every labelling can be undone.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from agent.vision.colors import SOFT, Color, soft_of
from agent.vision.table import ColorTable, index

_FOUR = ndimage.generate_binary_structure(2, 1)


def segment(yuv: np.ndarray, threshold: int) -> np.ndarray:
    """Edge mask (H, W): pixels that differ from a 4-neighbour by more than ``threshold`` in
    any of Y, U, V."""
    a = np.asarray(yuv, dtype=np.int16)
    edges = np.zeros(a.shape[:2], dtype=bool)
    dx = (np.abs(a[:, 1:] - a[:, :-1]) > threshold).any(axis=2)
    dy = (np.abs(a[1:] - a[:-1]) > threshold).any(axis=2)
    edges[:, 1:] |= dx
    edges[:, :-1] |= dx
    edges[1:] |= dy
    edges[:-1] |= dy
    return edges


def grow(edges: np.ndarray, row: int, col: int, limit: float) -> np.ndarray:
    """Region (H, W) bool of the pixel (row, col): the pixels reached from it through
    non-edge pixels without going further than ``limit`` pixels from it."""
    h, w = edges.shape
    if not (0 <= row < h and 0 <= col < w):
        raise ValueError(f"pixel ({col}, {row}) is outside the {w}x{h} frame")
    r = int(np.ceil(max(limit, 0)))
    r0, r1, c0, c1 = max(0, row - r), min(h, row + r + 1), max(0, col - r), min(w, col + r + 1)
    yy, xx = np.mgrid[r0:r1, c0:c1]
    near = (yy - row) ** 2 + (xx - col) ** 2 <= limit * limit
    allowed = near & ~edges[r0:r1, c0:c1]
    allowed[row - r0, col - c0] = True
    lab, _ = ndimage.label(allowed, structure=_FOUR)
    out = np.zeros((h, w), dtype=bool)
    out[r0:r1, c0:c1] = lab == lab[row - r0, col - c0]
    return out


def relabel(old: np.ndarray, colour: Color) -> np.ndarray:
    """New classes for bins holding ``old`` when labelled ``colour``: the soft colour of a
    conflicting pair the seed joins, a soft colour already holding ``colour`` kept, else
    ``colour``.

    >>> relabel(np.array([Color.BLUE, Color.RED, Color.BLUE_GREEN, 0]), Color.GREEN).tolist()
    [8, 1, 8, 1]
    """
    old = np.asarray(old, dtype=np.uint8)
    if colour == Color.UNDEFINED:
        return np.zeros_like(old)
    if colour in SOFT:
        return np.full_like(old, colour)
    lut = np.full(len(Color), int(colour), dtype=np.uint8)
    for c in Color:
        if c == Color.UNDEFINED or c == colour:
            continue
        if c in SOFT:
            if colour in SOFT[c]:
                lut[c] = c
        else:
            s = soft_of(c, colour)
            if s is not None:
                lut[c] = s
    return lut[old]


@dataclass(frozen=True, eq=False)
class _Step:
    bins: np.ndarray
    old: np.ndarray


class Calibrator:
    """A colour table being calibrated, with undo."""

    def __init__(self, table: ColorTable | None = None):
        base = table if table is not None else ColorTable.empty()
        self._data = base.data.copy()
        self._flat = self._data.reshape(-1)
        self._undo: list[_Step] = []

    @property
    def table(self) -> ColorTable:
        return ColorTable(self._data.copy())

    @property
    def can_undo(self) -> bool:
        return bool(self._undo)

    def label_pixels(self, yuv_pixels: np.ndarray, colour: Color) -> int:
        """Label the table bins of the given (N, 3) YUV values; returns how many bins changed."""
        px = np.asarray(yuv_pixels).reshape(-1, 3)
        bins = np.unique(index(px[:, 0], px[:, 1], px[:, 2]))
        old = self._flat[bins].copy()
        new = relabel(old, Color(colour))
        changed = new != old
        if not changed.any():
            return 0
        self._undo.append(_Step(bins[changed], old[changed]))
        self._flat[bins[changed]] = new[changed]
        return int(changed.sum())

    def click(self, yuv: np.ndarray, row: int, col: int, colour: Color, threshold: int,
              limit: float) -> tuple[np.ndarray, int]:  # fmt: skip
        """Label the region grown from (row, col) of a YUV frame (H, W, 3): (region, bins
        changed)."""
        region = grow(segment(yuv, threshold), row, col, limit)
        return region, self.label_pixels(np.asarray(yuv)[region], colour)

    def undo(self) -> bool:
        if not self._undo:
            return False
        step = self._undo.pop()
        self._flat[step.bins] = step.old
        return True

    def classify(self, yuv: np.ndarray) -> np.ndarray:
        """Classes (H, W) of every pixel of a YUV frame, for viewing the whole frame classified."""
        a = np.asarray(yuv)
        return self._flat[index(a[..., 0], a[..., 1], a[..., 2])]

    def save(self, path: str | os.PathLike) -> None:
        self.table.save(path)

    def load(self, path: str | os.PathLike) -> None:
        """Replace the table by the file's (undo history cleared). Raises ValueError."""
        t = ColorTable.load(path)
        self._data = t.data.copy()
        self._flat = self._data.reshape(-1)
        self._undo.clear()
