"""Whole-team samples (a formation's ``samples:``): loaded into each sub-role's position,
written back by the dumper, and the same numbers as a per-sub-role ``samples`` model."""

from pathlib import Path

from playbook.io import dumps_playbook, load, loads
from playbook.positions import Sample, Samples, TeamSamples

GOOD = Path(__file__).parent / "good" / "team_samples.yaml"


def test_each_sub_role_gets_its_column_of_the_formation_samples():
    pb = load(GOOD)
    wing = pb.sub_roles["LEFT_WING"].position
    assert isinstance(wing, TeamSamples) and wing.formation == "Spread"
    assert [s.ball for s in wing.samples] == [(0, 0), (2, 0), (0, 1.5), (-2, 0)]
    assert [s.target for s in wing.samples] == [(-1, 1), (1, 1.5), (-0.5, 1.8), (-2, 1)]
    f = pb.formations["Spread"]
    assert [dict(s.positions) for s in f.samples][1] == {
        "STRIKER": (2, 0.5),
        "LEFT_WING": (1, 1.5),
        "RIGHT_WING": (0, -1),
    }


def test_same_numbers_as_a_per_sub_role_samples_model():
    pb = load(GOOD)
    team = pb.sub_roles["RIGHT_WING"].position
    alone = Samples(tuple(Sample(s.ball, s.target) for s in team.samples))
    for ball in [(0.3, 0.2), (1.9, -1.5), (-2.9, 1.9), (0.0, 1.5), (1.0, 0.7)]:
        assert team.position(ball, None) == alone.position(ball, None)


def test_dump_and_load_give_the_same_playbook():
    pb = load(GOOD)
    text = dumps_playbook(pb)
    assert "{type: team_samples, formation: Spread}" in text
    assert "positions: {STRIKER: [0.5, 0], LEFT_WING: [-1, 1], RIGHT_WING: [-1, -1]}" in text
    again = loads(text, "<dumped>")
    assert again.formations["Spread"].samples == pb.formations["Spread"].samples
    assert again.sub_roles == pb.sub_roles


def test_the_formation_sub_roles_share_one_triangulation():
    pb = load(GOOD)
    tris = [pb.sub_roles[n].position.triangulation for n in ("STRIKER", "LEFT_WING", "RIGHT_WING")]
    assert tris[0] is tris[1] is tris[2]
    # (0, 0), (2, 0), (0, 1.5) and (-2, 0): two triangles sharing the edge (0, 0)-(0, 1.5).
    assert {frozenset(t) for t in tris[0].triangles} == {frozenset((0, 1, 2)), frozenset((0, 2, 3))}
