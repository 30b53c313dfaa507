"""Every shipped scenario, 30 s of game with a fixed seed, gives the report recorded in
``data/golden`` bit for bit (floats compared as their exact text). See ``sim_golden.py`` for
how and when to record them again."""

import pytest
from sim_golden import as_text, golden_path, play, shipped


@pytest.mark.parametrize("path", shipped(), ids=lambda p: p.stem)
def test_same_seed_same_report_as_recorded(path):
    recorded = golden_path(path)
    assert recorded.exists(), f"no golden report for {path.name}: record with sim_golden.py"
    assert as_text(play(path)) == recorded.read_text(encoding="utf-8")


def test_every_recorded_report_has_its_scenario():
    stems = {p.stem for p in shipped()}
    orphans = sorted(
        p.name for p in golden_path(shipped()[0]).parent.glob("*.json") if p.stem not in stems
    )
    assert orphans == []
