"""The colour classes of the seed's section 2.2: hard colours and the four soft colours.

A hard colour is a pure class (Green, Blue, ...). A soft colour joins two hard colours
(BlueGreen, YellowWhite, RedOrange, OrangeYellow) and is used two ways, as the seed does:

- while *scanning* for an object a soft colour may stand in for either of its hard colours
  (``scan_classes``: a BlueGreen pixel continues a Blue post);
- in the *sanity checks* a soft pixel counts against the object (``strict_classes``: a post
  made mostly of BlueGreen is thrown away).

NAVY is the dark blue of robot markings, kept apart from the goals' sky blue.
"""

from __future__ import annotations

import enum

import numpy as np


class Color(enum.IntEnum):
    UNDEFINED = 0
    GREEN = 1
    WHITE = 2
    ORANGE = 3
    YELLOW = 4
    BLUE = 5
    RED = 6
    NAVY = 7
    BLUE_GREEN = 8
    YELLOW_WHITE = 9
    RED_ORANGE = 10
    ORANGE_YELLOW = 11


HARD: tuple[Color, ...] = tuple(c for c in Color if 0 < c < Color.BLUE_GREEN)

#: Each soft colour and the two hard colours it joins (the seed's four, no others).
SOFT: dict[Color, frozenset[Color]] = {
    Color.BLUE_GREEN: frozenset({Color.BLUE, Color.GREEN}),
    Color.YELLOW_WHITE: frozenset({Color.YELLOW, Color.WHITE}),
    Color.RED_ORANGE: frozenset({Color.RED, Color.ORANGE}),
    Color.ORANGE_YELLOW: frozenset({Color.ORANGE, Color.YELLOW}),
}

COUNT = len(Color)

#: RGB used to paint each class in classified views and overlays.
DISPLAY_RGB: dict[Color, tuple[int, int, int]] = {
    Color.UNDEFINED: (0, 0, 0),
    Color.GREEN: (0, 160, 0),
    Color.WHITE: (255, 255, 255),
    Color.ORANGE: (255, 128, 0),
    Color.YELLOW: (255, 230, 0),
    Color.BLUE: (60, 140, 255),
    Color.RED: (220, 0, 0),
    Color.NAVY: (20, 20, 120),
    Color.BLUE_GREEN: (0, 160, 160),
    Color.YELLOW_WHITE: (255, 255, 160),
    Color.RED_ORANGE: (255, 70, 40),
    Color.ORANGE_YELLOW: (255, 190, 60),
}


def soft_of(a: Color, b: Color) -> Color | None:
    """The soft colour joining hard colours ``a`` and ``b``, or None when the seed keeps
    that pair apart.

    >>> soft_of(Color.GREEN, Color.BLUE).name
    'BLUE_GREEN'
    >>> soft_of(Color.GREEN, Color.RED) is None
    True
    """
    pair = frozenset({a, b})
    for soft, parts in SOFT.items():
        if parts == pair:
            return soft
    return None


def scan_classes(target: Color) -> frozenset[Color]:
    """Classes that count as ``target`` while scanning: it and every soft colour holding it.

    >>> sorted(c.name for c in scan_classes(Color.ORANGE))
    ['ORANGE', 'ORANGE_YELLOW', 'RED_ORANGE']
    """
    return frozenset({target} | {s for s, parts in SOFT.items() if target in parts})


def strict_classes(target: Color) -> frozenset[Color]:
    """Classes that count as ``target`` in sanity checks: only the hard colour itself."""
    return frozenset({target})


def lut(classes: frozenset[Color] | set[Color]) -> np.ndarray:
    """A boolean lookup over class numbers, so ``lut(s)[class_array]`` is a membership mask."""
    table = np.zeros(COUNT, dtype=bool)
    table[[int(c) for c in classes]] = True
    return table


_BIT = (1 << np.arange(COUNT)).astype(np.uint16)


def member(classes: np.ndarray, table: np.ndarray) -> np.ndarray:
    """``table[classes]`` for a boolean ``lut`` over class numbers, by bit tests: on
    scanline-sized arrays a gather through the table takes some twenty times longer."""
    bits = np.uint16(_BIT[table].sum())
    return (np.left_shift(np.uint16(1), classes, dtype=np.uint16) & bits) != 0


def display_palette() -> np.ndarray:
    """(COUNT, 3) uint8: the display colour of each class number."""
    return np.array([DISPLAY_RGB[c] for c in Color], dtype=np.uint8)
