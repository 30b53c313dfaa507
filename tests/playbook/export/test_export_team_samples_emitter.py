"""The team-samples emitter against the code written out by hand: the names of the literals
a formation's sub-roles share, the sub-role's own targets, its docstring, and the located
error for a sample that is not numbers."""

from __future__ import annotations

import ast

import pytest

from playbook.export.positions_code import position_code
from playbook.positions import Sample, TeamSamples


def test_a_triangle_of_team_samples():
    # Three samples with the ball at (0, 1), (1, 1) and (0, 2): one Delaunay triangle, whose
    # three sides are the hull.
    model = TeamSamples(
        (Sample((0, 1), (0, 0)), Sample((1, 1), (1, 0)), Sample((0, 2), (0, 1))), formation="F"
    )
    code = position_code(model, "S")
    assert code.doc == (
        "team_samples: this sub-role's place in the 3 whole-team samples of formation F, "
        "blended over their 1 Delaunay triangles."
    )
    assert code.body == (
        "return interpolate(",
        "    bx, by, _TEAM_BALLS_F, _TARGETS_S, _TEAM_TRIANGLES_F, _TEAM_EDGES_F",
        ")",
    )
    balls, triangles, edges, targets = code.data
    assert balls == "_TEAM_BALLS_F = (\n    (0, 1),\n    (1, 1),\n    (0, 2),\n)"
    assert targets == "_TARGETS_S = (\n    (0, 0),\n    (1, 0),\n    (0, 1),\n)"
    name, _, value = triangles.partition(" = ")
    assert name == "_TEAM_TRIANGLES_F"
    assert [sorted(t) for t in ast.literal_eval(value)] == [[0, 1, 2]]
    name, _, value = edges.partition(" = ")
    assert name == "_TEAM_EDGES_F"
    assert sorted(tuple(sorted(e)) for e in ast.literal_eval(value)) == [(0, 1), (0, 2), (1, 2)]


def _with_samples(samples: tuple[Sample, ...]) -> TeamSamples:
    # The loader refuses such a sample; the emitter must still say where it is.
    model = TeamSamples((Sample((0, 0), (0, 0)),), formation="F")
    object.__setattr__(model, "samples", samples)
    model.__dict__.pop("triangulation", None)
    return model


@pytest.mark.parametrize(
    "sample",
    [Sample((0, 0), ("a", 0)), Sample(("a", 0), (0, 0))],
    ids=["target", "ball"],
)
def test_a_sample_that_is_not_numbers_is_located(sample):
    # One sample: the triangulation does not read its ball, so the emitter is the first to.
    with pytest.raises(ValueError, match="^S.position: expected a number, got str$"):
        position_code(_with_samples((sample,)), "S")
