"""The warm-up that scripts/setup.sh runs leaves the fast path's machine code on disk."""

from __future__ import annotations

from pathlib import Path

import pytest

from coordination.fast import JIT_ENABLED, cache_dir

ROOT = Path(__file__).resolve().parents[4]


@pytest.mark.skipif(not JIT_ENABLED, reason="NBPLAYBOOK_NO_JIT=1: nothing is compiled")
def test_the_warm_up_caches_the_brain_plan_and_frame_kernels(capsys):
    from coordination.sim.fast import warm

    assert warm.main(["--scenarios", str(ROOT / "scenarios")]) == 0
    assert cache_dir() in capsys.readouterr().out
    cached = {p.name.split(".")[0] for p in Path(cache_dir()).rglob("*.nbi")}
    for module in ("brain", "plan", "arrays", "network"):
        assert any(name.startswith(module) for name in cached), (module, sorted(cached)[:20])


def test_an_unknown_option_is_refused():
    from coordination.sim.fast import warm

    with pytest.raises(SystemExit) as e:
        warm.main(["--nope"])
    assert e.value.code == 2
