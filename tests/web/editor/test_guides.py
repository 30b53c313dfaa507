"""The triangulation of sample balls does not look like a field line: another colour, and
dashed where the field's lines are solid."""

import math

from web.editor.model_view import DASH, DASH_GAP, TRIANGULATION, dashed
from web.field_view import LINE


def test_triangulation_is_not_drawn_in_the_field_lines_colour():
    assert TRIANGULATION != LINE
    assert math.dist(TRIANGULATION, LINE) > 100  # far apart in RGB, not a shade of white


def test_a_one_metre_edge_becomes_dashes_with_gaps():
    pieces = dashed([((0.0, 0.0), (1.0, 0.0))])
    # Dashes start every DASH + DASH_GAP = 0.14 m: at 0, 0.14, ... 0.98, so 8 of them.
    assert len(pieces) == math.ceil(1.0 / (DASH + DASH_GAP))
    for (a, b), start in zip(pieces, [i * (DASH + DASH_GAP) for i in range(8)], strict=True):
        assert abs(a[0] - start) < 1e-9
        assert b[0] - a[0] <= DASH + 1e-9 and a[1] == b[1] == 0.0
    assert pieces[-1][1] == (1.0, 0.0)  # the last dash ends at the edge's end


def test_a_short_edge_stays_whole():
    assert dashed([((0.0, 0.0), (0.05, 0.0))]) == [((0.0, 0.0), (0.05, 0.0))]
