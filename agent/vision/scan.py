"""Vertical scanlines (section 2.1, step 2): classify the pixels of every ``column_step``-th
column, bottom to top, find the field edge and collect runs of colour.

Only the scanline pixels are classified, never the whole frame (the seed's point: most of an
image carries nothing). Each scanline is one column of the arrays below; row 0 is the top of
the image, so "bottom up" is decreasing row.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from agent.vision.camera import Camera
from agent.vision.colors import Color, lut, scan_classes
from agent.vision.table import ColorTable

_GREENISH = lut(scan_classes(Color.GREEN))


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
    y = frame[rows, cols, 0].astype(np.uint16)
    words = _words(frame)
    yu = (words[rows, even] & 0xFF00) | y
    return table.classify_words(yu, words[rows, even + 1])


def classify_box(frame: np.ndarray, table: ColorTable, r0: int, r1: int, c0: int, c1: int):
    """Classes (r1-r0, c1-c0) of a rectangle of the frame (clipped to it by the caller)."""
    c0 &= ~1
    block = frame[r0:r1, c0 : c1 + (c1 - c0) % 2]
    y = block[..., 0]
    u = np.repeat(block[:, 0::2, 1], 2, axis=1)
    v = np.repeat(block[:, 1::2, 1], 2, axis=1)
    out = table.classify(y, u, v)
    return out[:, : c1 - c0], c0


def scan(frame: np.ndarray, camera: Camera, table: ColorTable, step: int) -> Scan:
    h, w, _ = frame.shape
    cols = np.arange(step // 2 & ~1, w, step)
    words = _words(frame)
    yu = words[:, cols]
    classes = table.classify_words(yu, words[:, cols + 1])
    horizon = camera.horizon_rows(cols + 0.5)
    return Scan(cols, classes, (yu & 0xFF).astype(np.int16), horizon, _field_edge(classes))


def _words(frame: np.ndarray) -> np.ndarray:
    """The frame as (H, W) little-endian 16-bit words: Y | U << 8 at even columns,
    Y | V << 8 at odd ones."""
    f = np.ascontiguousarray(frame)
    words = f.view("<u2").reshape(f.shape[0], f.shape[1])
    return words


def _field_edge(classes: np.ndarray, window: int = 8, need: int = 5) -> np.ndarray:
    """Topmost row at each scanline where ``need`` of ``window`` pixels below are green."""
    h = classes.shape[0]
    green = _GREENISH[classes].astype(np.int16)
    c = np.zeros((h + 1, classes.shape[1]), dtype=np.int16)
    np.cumsum(green, axis=0, out=c[1:])
    rows = np.arange(h - window + 1)
    count = c[rows + window] - c[rows]
    ok = (count >= need) & (green[rows] > 0)
    first = np.argmax(ok, axis=0)
    return np.where(ok.any(axis=0), first, h)


def runs(mask: np.ndarray, min_length: int = 1) -> Runs:
    """Runs of True down each column of ``mask`` (H, nc), one-pixel gaps bridged."""
    m = mask.copy()
    m[1:-1] |= mask[:-2] & mask[2:]
    t = m.T  # (nc, H): runs along rows of t
    padded = np.zeros((t.shape[0], t.shape[1] + 2), dtype=np.int8)
    padded[:, 1:-1] = t
    d = np.diff(padded, axis=1)
    sc, st = np.nonzero(d == 1)
    ec, en = np.nonzero(d == -1)
    keep = (en - st) >= min_length
    return Runs(sc[keep], st[keep], en[keep] - 1)
