"""The colour lookup table of the seed's section 2.2: 128 x 128 x 128 classes, indexed by Y, U
and V with one bit dropped from each, so a calibration generalises to its neighbours.

The shipped default (``data/default_table.npz``) is generated from the renderer's palette by
``default_table()``: each palette colour under the light levels the renderer makes is a short
segment in YUV space, a bin takes the class of the nearest segment when it is near enough,
and a bin about equally near two colours the seed joins softly takes that soft colour.
``python -m agent.vision.table`` writes it again.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from agent.vision.colors import COUNT, Color, soft_of
from agent.vision.palette import MATERIALS
from agent.vision.yuv import rgb_to_yuv

SIZE = 128
SHIFT = 1
DEFAULT_PATH = Path(__file__).with_name("data") / "default_table.npz"
FORMAT = "nbplaybook-colour-table-1"


@dataclass(frozen=True, eq=False)
class ColorTable:
    """``data[y >> 1, u >> 1, v >> 1]`` is the class (``Color``) of pixel value (y, u, v)."""

    data: np.ndarray

    def __post_init__(self) -> None:
        d = np.ascontiguousarray(self.data, dtype=np.uint8)
        if d.shape != (SIZE, SIZE, SIZE):
            raise ValueError(f"a colour table is {SIZE}x{SIZE}x{SIZE}, not {d.shape}")
        if d.max(initial=0) >= COUNT:
            raise ValueError(f"a colour table holds class numbers below {COUNT}")
        object.__setattr__(self, "data", d)
        object.__setattr__(self, "_flat", d.reshape(-1))

    @classmethod
    def empty(cls) -> ColorTable:
        return cls(np.zeros((SIZE, SIZE, SIZE), dtype=np.uint8))

    def classify(self, y, u, v) -> np.ndarray:
        """Class numbers of pixel values (integer arrays of one shape, 0..255)."""
        return self._flat.take(index(y, u, v))

    def classify_words(self, yu: np.ndarray, yv: np.ndarray) -> np.ndarray:
        """Classes from a YUYV frame read as little-endian 16-bit words: ``yu`` the words at
        even columns (Y | U << 8), ``yv`` those at the odd column after (Y' | V << 8)."""
        # ``take`` rather than fancy indexing: the same gather, about twice as fast.
        return self._flat.take(_YU_INDEX.take(yu) | (yv >> 9))

    def swapped(self) -> ColorTable:
        """The table for a camera that delivers V where U belongs (section 2.7.2): reading the
        swapped frame through it gives what the true frame gives through this one."""
        return ColorTable(self.data.transpose(0, 2, 1))

    def to_bytes(self) -> bytes:
        buf = io.BytesIO()
        np.savez_compressed(buf, format=np.array(FORMAT), table=self.data)
        return buf.getvalue()

    @classmethod
    def from_bytes(cls, data: bytes, where: str = "<bytes>") -> ColorTable:
        """Raises ValueError naming ``where`` when ``data`` is not a colour table file."""
        try:
            with np.load(io.BytesIO(data), allow_pickle=False) as z:
                if str(z["format"]) != FORMAT:
                    raise ValueError(f"format {str(z['format'])!r}, expected {FORMAT!r}")
                return cls(z["table"])
        except (OSError, KeyError, ValueError, EOFError) as err:
            raise ValueError(f"{where}: not a colour table ({err})") from None

    def save(self, path: str | os.PathLike) -> None:
        from playbook.io import write_atomic

        write_atomic(path, self.to_bytes(), backup=False)

    @classmethod
    def load(cls, path: str | os.PathLike) -> ColorTable:
        try:
            data = Path(path).read_bytes()
        except OSError as err:
            raise ValueError(f"{path}: cannot read ({err.strerror})") from None
        return cls.from_bytes(data, os.fspath(path))


# Table index of (Y, U) from the word Y | U << 8: one gather instead of shifts per pixel.
_WORDS = np.arange(1 << 16, dtype=np.int32)
_YU_INDEX = (((_WORDS & 0xFF) >> SHIFT) << 14) | ((_WORDS >> (8 + SHIFT)) << 7)


def index(y, u, v) -> np.ndarray:
    """Flat table index of pixel values."""
    y = np.asarray(y, dtype=np.int32)
    u = np.asarray(u, dtype=np.int32)
    v = np.asarray(v, dtype=np.int32)
    return ((y >> SHIFT) << 14) | ((u >> SHIFT) << 7) | (v >> SHIFT)


# Light levels the renderer produces (its uneven light, shading and vignetting together).
_GAINS = (0.55, 1.3)
_MAX_DISTANCE = 26.0  # YUV units from the nearest palette segment
_SOFT_MARGIN = 5.0  # a bin this much nearer one colour than another of a soft pair is hard
_Y_WEIGHT = 0.5  # brightness varies with light more than chroma does


def _segment_distance(points: np.ndarray, rgb) -> np.ndarray:
    """Weighted distance from YUV points (N, 3) to the YUV segment of ``rgb`` under the gains."""
    lo = rgb_to_yuv(np.clip(np.array(rgb) * _GAINS[0], 0, 255)).astype(np.float32)
    hi = rgb_to_yuv(np.clip(np.array(rgb) * _GAINS[1], 0, 255)).astype(np.float32)
    w = np.array([_Y_WEIGHT, 1.0, 1.0], dtype=np.float32)
    a, b = lo * w, hi * w
    p = points * w
    ab = b - a
    t = np.clip(((p - a) @ ab) / max(float(ab @ ab), 1e-9), 0.0, 1.0)
    return np.linalg.norm(p - a - t[:, None] * ab, axis=1)


def default_table() -> ColorTable:
    """The table for the renderer's palette (deterministic: no randomness involved)."""
    centres = np.arange(SIZE, dtype=np.float32) * 2 + 0.5
    grid = np.stack(np.meshgrid(centres, centres, centres, indexing="ij"), axis=-1).reshape(-1, 3)
    classes = [MATERIALS[m][1] for m in MATERIALS]
    dist = np.stack([_segment_distance(grid, MATERIALS[m][0]) for m in MATERIALS], axis=1)
    # One distance per class: its nearest palette colour.
    kinds = sorted(set(classes))
    per_class = np.stack(
        [dist[:, [i for i, c in enumerate(classes) if c == k]].min(axis=1) for k in kinds], axis=1
    )
    order = np.argsort(per_class, axis=1)
    first, second = order[:, 0], order[:, 1]
    rows = np.arange(len(grid))
    d1, d2 = per_class[rows, first], per_class[rows, second]
    kinds_arr = np.array([int(k) for k in kinds], dtype=np.uint8)
    out = np.where(d1 <= _MAX_DISTANCE, kinds_arr[first], 0).astype(np.uint8)
    soft_lut = np.zeros((COUNT, COUNT), dtype=np.uint8)
    for a in Color:
        for b in Color:
            s = soft_of(a, b)
            if s is not None:
                soft_lut[a, b] = s
    soft = soft_lut[kinds_arr[first], kinds_arr[second]]
    is_soft = (soft > 0) & (d2 - d1 < _SOFT_MARGIN) & (d2 <= _MAX_DISTANCE)
    out[is_soft] = soft[is_soft]
    return ColorTable(out.reshape(SIZE, SIZE, SIZE))


@lru_cache(maxsize=1)
def shipped_table() -> ColorTable:
    """The default table shipped with the package."""
    return ColorTable.load(DEFAULT_PATH)


def main() -> int:
    default_table().save(DEFAULT_PATH)
    print(f"wrote {DEFAULT_PATH} ({DEFAULT_PATH.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
