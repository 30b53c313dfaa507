"""A short agreement run on the rich playbook, with its own seed.

Besides widening the long run's sample, it is the agreement check the mutation pass of
`playbook/export/codegen.py` runs for every mutant (scripts/mutation.sh, module
export_codegen): a tenth of the long run's situations, which still reach every strategy,
formation and condition of the rich playbook, at a tenth of its cost.
"""

from __future__ import annotations

from export_fixture_playbooks import rich_playbook
from export_helpers import load_exported, random_situations
from test_export_agreement import assert_agree

from playbook.evaluate import evaluate
from playbook.export import export_source
from playbook.situation import Situation


def test_rich_playbook_agrees_on_a_short_run():
    assert_agree(rich_playbook(), 600, seed=23)


def test_short_run_reaches_every_strategy_and_formation():
    # The short run is worth its place only while it reaches every choice the long one does.
    pb = rich_playbook()
    module = load_exported(export_source(pb, "test.yaml"))
    seen = set()
    for ball, library, export in random_situations(pb, 600, 23):
        forced = {k: export[k] for k in ("strategy", "formation") if k in export}
        want = evaluate(pb, Situation(*ball, **library), **forced)
        seen.add((want.strategy, want.formation))
        assert module.decide(*ball, **export)[:2] == (want.strategy, want.formation)
    reached_by_long_run = set()
    for ball, library, export in random_situations(pb, 6000, 2008):
        forced = {k: export[k] for k in ("strategy", "formation") if k in export}
        want = evaluate(pb, Situation(*ball, **library), **forced)
        reached_by_long_run.add((want.strategy, want.formation))
    assert seen == reached_by_long_run
