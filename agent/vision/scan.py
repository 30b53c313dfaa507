"""Vertical scanlines (section 2.1, step 2): classify the pixels of every ``column_step``-th
column, bottom to top, find the field edge and collect runs of colour.

Only the scanline pixels are classified, never the whole frame (the seed's point: most of an
image carries nothing). Each scanline is one column of the arrays below; row 0 is the top of
the image, so "bottom up" is decreasing row.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from agent.vision.camera import Camera
from agent.vision.colors import Color, lut, member, scan_classes
from agent.vision.table import ColorTable

_GREENISH = lut(scan_classes(Color.GREEN))
_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True, eq=False)
class Scan:
    cols: np.ndarray  # (nc,) pixel column of each scanline
    classes: np.ndarray  # (H, nc) uint8 class of each scanline pixel
    luma: np.ndarray  # (H, nc) int16 Y of each scanline pixel
    horizon: np.ndarray  # (nc,) row of the horizon at each scanline (may be off the image)
    field_edge: np.ndarray  # (nc,) topmost row of the field at each scanline (H: no field)

    @property
    def height(self) -> int:
        return self.classes.shape[0]


@dataclass(frozen=True, eq=False)
class Runs:
    """Runs of one mask along the scanlines: scanline index, top row, bottom row (inclusive)."""

    col: np.ndarray
    top: np.ndarray
    bottom: np.ndarray

    @property
    def length(self) -> np.ndarray:
        return self.bottom - self.top + 1

    def __len__(self) -> int:
        return len(self.col)


def classify_points(frame: np.ndarray, table: ColorTable, rows, cols) -> np.ndarray:
    """Classes of pixels (rows, cols) of a YUYV frame (index arrays of one shape)."""
    rows = np.asarray(rows)
    cols = np.asarray(cols)
    even = cols & ~1
    words = _words(frame)
    yu = (words[rows, even] & 0xFF00) | (words[rows, cols] & 0xFF)
    return table.classify_words(yu, words[rows, even + 1])


def classify_box(frame: np.ndarray, table: ColorTable, r0: int, r1: int, c0: int, c1: int):
    """Classes of a rectangle of the frame (clipped to it by the caller) and the rectangle's
    first column: rows r0..r1-1, columns from c0 rounded down to even up to c1-1."""
    c0 &= ~1
    out = classify_rows(frame[r0:r1, c0 : c1 + (c1 - c0) % 2], table)
    return out[:, : c1 - c0], c0


def classify_rows(frame: np.ndarray, table: ColorTable) -> np.ndarray:
    """Classes of every pixel of a YUYV frame (or a block of it starting at an even column):
    an even column's pixel is its own word (Y | U << 8) with the next word's V, an odd
    column's is its Y with the U before it."""
    words = _words(frame)
    even, odd = words[:, 0::2], words[:, 1::2]
    out = np.empty(words.shape, dtype=np.uint8)
    out[:, 0::2] = table.classify_words(even, odd)
    out[:, 1::2] = table.classify_words((even & 0xFF00) | (odd & 0xFF), odd)
    return out


def scan(frame: np.ndarray, camera: Camera, table: ColorTable, step: int) -> Scan:
    h, w, _ = frame.shape
    first = step // 2 & ~1
    cols = np.arange(first, w, step)
    words = _words(frame)
    yu = words[:, first::step]  # slices, not gathers: the scanlines are evenly spaced
    classes = table.classify_words(yu, words[:, first + 1 :: step])
    horizon = camera.horizon_rows(cols + 0.5)
    return Scan(cols, classes, (yu & 0xFF).astype(np.int16), horizon, _field_edge(classes))


def _words(frame: np.ndarray) -> np.ndarray:
    """The frame as (H, W) little-endian 16-bit words: Y | U << 8 at even columns,
    Y | V << 8 at odd ones."""
    if frame.strides[1:] != (2, 1):  # a view the words cannot be read from in place
        frame = np.ascontiguousarray(frame)
    return frame.view("<u2").reshape(frame.shape[0], frame.shape[1])


def _field_edge(classes: np.ndarray, window: int = 8, need: int = 5) -> np.ndarray:
    """Topmost row at each scanline where ``need`` of ``window`` pixels below are green."""
    h = classes.shape[0]
    green = member(classes, _GREENISH).view(np.uint8)
    n = h - window + 1
    count = green[:n].copy()  # green pixels in rows r .. r + window - 1, by shifted sums
    for k in range(1, window):  # (a cumulative sum down the columns is several times slower)
        count += green[k : k + n]
    ok = (count >= need) & green[:n].view(bool)
    first = np.argmax(ok, axis=0)
    return np.where(ok[first, np.arange(ok.shape[1])], first, h)


def nonzero(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.nonzero`` of a 2-D mask, from the flat indices: several times faster."""
    return np.divmod(np.flatnonzero(mask), mask.shape[1])


def box_of(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    """(r0, r1, c0, c1): the smallest block ``mask[r0:r1, c0:c1]`` holding all its True, or
    None. Objects cover a little of a frame; their work is done on this block."""
    rows = np.flatnonzero(mask.any(axis=1))
    if len(rows) == 0:
        return None
    cols = np.flatnonzero(mask[rows[0] : rows[-1] + 1].any(axis=0))
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def label(mask: np.ndarray) -> tuple[np.ndarray, int]:
    """8-connected blobs of ``mask`` (``scipy.ndimage.label``), labelled on the block that
    holds them: (labels of mask's shape, count)."""
    labels = np.zeros(mask.shape, dtype=np.int32)
    box = box_of(mask)
    if box is None:
        return labels, 0
    r0, r1, c0, c1 = box
    n = ndimage.label(mask[r0:r1, c0:c1], structure=_EIGHT, output=labels[r0:r1, c0:c1])
    return labels, int(n)


def runs(mask: np.ndarray, min_length: int = 1) -> Runs:
    """Runs of True down each column of ``mask`` (H, nc), one-pixel gaps bridged."""
    box = box_of(mask)
    if box is None:
        empty = np.zeros(0, dtype=np.intp)
        return Runs(empty, empty, empty)
    r0, r1, c0, c1 = box
    sub = mask[r0:r1, c0:c1]
    # Padded by a row of False above and below, so every run has a start and an end.
    m = np.zeros((c1 - c0, r1 - r0 + 2), dtype=np.int8)  # (scanline, row): runs along rows
    m[:, 1:-1] = sub.T
    m[:, 2:-2] |= sub[:-2].T & sub[2:].T
    d = np.diff(m, axis=1)
    sc, st = nonzero(d == 1)
    _, en = nonzero(d == -1)
    keep = (en - st) >= min_length
    return Runs(sc[keep] + c0, st[keep] + r0, en[keep] - 1 + r0)
