"""The exported module answers every situation exactly as the library does."""

from __future__ import annotations

import glob
import os

import pytest
from export_fixture_playbooks import goalless_playbook, rich_playbook
from export_helpers import load_exported, random_situations, yaml_loader

from playbook.evaluate import evaluate
from playbook.export import export_source
from playbook.situation import Situation

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
SHIPPED = sorted(glob.glob(os.path.join(REPO, "strategies", "*.yaml")))


def _exact(a: float, b: float) -> bool:
    # repr equality: same value and same sign of zero, the "last bit" of DESIGN.md.
    return repr(a) == repr(b)


def assert_agree(pb, n: int, seed: int) -> None:
    module = load_exported(export_source(pb, "test.yaml"))
    for ball, library, export in random_situations(pb, n, seed):
        forced = {k: export[k] for k in ("strategy", "formation") if k in export}
        want = evaluate(pb, Situation(*ball, **library), **forced)
        strategy, formation, got = module.decide(*ball, **export)
        where = f"ball={ball} {export}"
        assert (strategy, formation) == (want.strategy, want.formation), where
        assert got == module.plan(*ball, **export), where
        assert [(t["role"], t["sub_role"]) for t in got] == [
            (t.role, t.sub_role) for t in want.targets
        ], where
        for g, w in zip(got, want.as_dicts(), strict=True):
            assert list(g) == ["role", "sub_role", "x", "y", "heading"], where
            for key in ("x", "y", "heading"):
                assert abs(g[key] - w[key]) <= 1e-9, (where, key, g, w)
                assert _exact(g[key], w[key]), (where, key, g, w)


def test_rich_playbook_agrees():
    assert_agree(rich_playbook(), 6000, seed=2008)


def test_goalless_playbook_agrees():
    assert_agree(goalless_playbook(), 2000, seed=7)


def test_small_playbook_agrees(small_playbook):
    assert_agree(small_playbook, 2000, seed=11)


@pytest.mark.parametrize("path", SHIPPED, ids=os.path.basename)
def test_shipped_playbook_agrees(path):
    load = yaml_loader()
    assert_agree(load(path), 2000, seed=len(path))


def test_team_samples_playbook_agrees():
    # Whole-team samples: the export shares one triangulation literal among the formation's
    # sub-roles and must still answer as the library does.
    pb = yaml_loader()(os.path.join(REPO, "tests", "playbook", "io", "good", "team_samples.yaml"))
    source = export_source(pb, "team_samples.yaml")
    assert source.count("_TEAM_TRIANGLES_Spread = ") == 1
    assert_agree(pb, 3000, seed=15)
