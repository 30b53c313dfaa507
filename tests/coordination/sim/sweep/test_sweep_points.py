"""Expanding a sweep: the same file gives the same points, ids and seeds, whatever runs them."""

from dataclasses import replace
from pathlib import Path

from coordination.sim.sweep.points import draw, expand, match_seed, point_id
from coordination.sim.sweep.spec import loads

DATA = Path(__file__).parent / "data"

TEXT = """\
format: 1
seed: 9
seeds: 2
scenarios: [tiny.yaml]
grid:
  epsilon: [0.5, 1.0]
  delta: [1.0, 2.0]
  lambda: [delta]
"""


def spec(text: str = TEXT):
    return loads(text, "s.yaml", base=DATA)


def test_grid_points_cross_every_axis_and_replicate_and_skip_epsilon_not_below_delta():
    points, skipped = expand(spec())
    combos = {(p.param("epsilon"), p.param("delta"), p.param("lambda")) for p in points}
    assert combos == {(0.5, 1.0, 1.0), (0.5, 2.0, 2.0), (1.0, 2.0, 2.0)}
    assert len(points) == 3 * 2
    assert [s.params for s in skipped] == [(("epsilon", 1.0), ("delta", 1.0), ("lambda", 1.0))]
    assert "epsilon < delta" in skipped[0].reason


def test_ids_and_seeds_are_stable_and_distinct():
    a, _ = expand(spec())
    b, _ = expand(spec())
    assert a == b
    assert len({p.point_id for p in a}) == len(a)
    # Common random numbers: replicate r of a scenario plays the same seed in every setting.
    assert {p.seed for p in a if p.replicate == 0} == {match_seed(9, "tiny.yaml", 0)}
    assert match_seed(9, "tiny.yaml", 0) != match_seed(9, "tiny.yaml", 1)
    assert match_seed(9, "tiny.yaml", 0) != match_seed(10, "tiny.yaml", 0)
    # Golden value, from `printf '%s' '["tiny.yaml",[["epsilon","0.5"]],0,"None",1]' |
    # sha256sum`: ids must not change between versions, or every results file goes stale.
    assert point_id("tiny.yaml", (("epsilon", 0.5),), 0, None, 1) == "709e96b799c439bb"


def test_ids_change_with_anything_that_changes_the_match():
    base = point_id("s", (("epsilon", 0.5),), 0, 0.5, 1)
    assert base != point_id("s", (("epsilon", 0.25),), 0, 0.5, 1)
    assert base != point_id("s", (("epsilon", 0.5),), 1, 0.5, 1)
    assert base != point_id("s", (("epsilon", 0.5),), 0, 1.0, 1)
    assert base != point_id("s", (("epsilon", 0.5),), 0, 0.5, 2)
    assert base != point_id("t", (("epsilon", 0.5),), 0, 0.5, 1)


def test_random_draws_are_reproducible_rounded_and_in_range():
    s = spec("""\
format: 1
seed: 3
scenarios: [tiny.yaml]
random:
  samples: 50
  epsilon: {uniform: [0.1, 0.5]}
  delta: {log_uniform: [0.6, 3.0]}
  budget: {choice: [null, 600]}
""")
    assert s.random is not None
    a = draw(s.random, 3)
    assert a == draw(s.random, 3) and a != draw(s.random, 4)
    for sample in a:
        d = dict(sample)
        assert 0.1 <= d["epsilon"] <= 0.5 and 0.6 <= d["delta"] <= 3.0
        assert d["budget"] in (None, 600)
        assert float(repr(d["epsilon"])) == d["epsilon"] and len(repr(d["epsilon"])) <= 8
    assert {dict(x)["budget"] for x in a} == {None, 600}


def test_random_draws_cross_the_grid():
    s = spec("""\
format: 1
scenarios: [tiny.yaml]
grid: {decider: [seed, nearest]}
random:
  samples: 3
  loss: {uniform: [0, 0.9]}
""")
    points, _ = expand(s)
    assert len(points) == 6
    losses = {p.param("loss") for p in points}
    assert len(losses) == 3
    assert {(p.param("decider"), p.param("loss")) for p in points} == {
        (d, x) for d in ("seed", "nearest") for x in losses
    }


def test_a_lambda_naming_an_unset_threshold_is_skipped_not_crashed():
    points, skipped = expand(spec("format: 1\nscenarios: [tiny.yaml]\ngrid: {lambda: [delta]}\n"))
    assert points == [] and "needs delta set" in skipped[0].reason


def test_minutes_are_part_of_a_point():
    s = spec()
    a, _ = expand(s)
    b, _ = expand(replace(s, minutes=0.5))
    assert {p.point_id for p in a}.isdisjoint({p.point_id for p in b})
    assert all(p.minutes == 0.5 for p in b)


def test_the_order_of_keys_under_random_changes_no_draw():
    head = "format: 1\nseed: 5\nscenarios: [tiny.yaml]\nrandom:\n"
    keys = ["  samples: 6", "  loss: {uniform: [0, 0.9]}", "  epsilon: {uniform: [0.1, 0.5]}",
            "  budget: {choice: [null, 600, 1200]}", "  delta: {log_uniform: [0.6, 3.0]}"]  # fmt: skip
    a = spec(head + "\n".join(keys) + "\n")
    b = spec(head + "\n".join(reversed(keys)) + "\n")
    assert expand(a) == expand(b)
    # And for a RandomSpec built in code, whatever order its draws are listed in.
    assert a.random is not None
    backwards = replace(a.random, draws=tuple(reversed(a.random.draws)))
    assert draw(backwards, 5) == draw(a.random, 5)
