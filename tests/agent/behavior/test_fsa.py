"""The FSA semantics of the seed's section 4.1, one sentence at a time."""

import importlib
import sys

import example_states
import pytest

from agent.behavior.fsa import FSA, FSAError


class Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def make(start="idle"):
    clock = Clock()
    fsa = FSA("test", clock)
    fsa.addStates(example_states)
    fsa.log, fsa.want = [], ""
    fsa.start(start)
    return fsa, clock


def test_add_states_takes_the_public_functions_of_the_module():
    fsa, _ = make()
    assert sorted(fsa.states) == ["broken", "idle", "walk", "walk_again"]


def test_stay_runs_the_same_state_next_frame_and_counts_frames():
    fsa, _ = make()
    for _ in range(3):
        fsa.run()
    assert fsa.log == [("idle", 0, True), ("idle", 1, False), ("idle", 2, False)]


def test_go_now_runs_the_new_state_in_the_same_frame():
    fsa, _ = make()
    fsa.want = "now"
    fsa.run()
    assert fsa.log == [("idle", 0, True), ("walk", 0, True)]
    assert fsa.currentState == "walk" and fsa.lastDiffState == "idle"
    assert fsa.frames == 1


def test_go_later_switches_at_the_next_frame():
    fsa, _ = make()
    fsa.want = "later"
    fsa.run()
    assert fsa.log == [("idle", 0, True)]
    assert fsa.currentState == "idle"
    fsa.want = ""
    fsa.run()
    assert fsa.log[-1] == ("walk", 0, True)
    assert fsa.lastState == "walk" and fsa.lastDiffState == "idle"


def test_switch_to_from_outside_takes_effect_at_the_next_run():
    fsa, _ = make()
    fsa.run()
    fsa.switchTo("walk")
    assert fsa.currentState == "idle"
    fsa.run()
    assert fsa.log[-1] == ("walk", 0, True)
    fsa.switchTo("walk")  # already there: the state carries on, its counter too
    fsa.run()
    assert fsa.log[-1] == ("walk", 1, False)
    assert [(t.source, t.target, t.how) for t in fsa.trace] == [
        ("", "idle", "start"),
        ("idle", "walk", "switchTo"),
    ]


def test_state_timer_runs_on_the_given_clock_and_restarts_on_entry():
    fsa, clock = make()
    fsa.run()
    clock.t = 0.75
    assert fsa.stateTime == pytest.approx(0.75)
    fsa.switchTo("walk")
    fsa.run()
    clock.t = 1.0
    assert fsa.stateTime == pytest.approx(0.25)


def test_last_state_and_last_different_state():
    fsa, _ = make()
    fsa.run()
    assert (fsa.lastState, fsa.lastDiffState) == ("idle", "")
    fsa.switchTo("walk")
    fsa.run()
    fsa.run()
    assert (fsa.lastState, fsa.lastDiffState) == ("walk", "idle")


def test_unknown_state_none_result_and_go_now_loops_are_errors():
    fsa, _ = make()
    with pytest.raises(FSAError, match="no state 'fly'"):
        fsa.switchTo("fly")
    fsa.switchTo("broken")
    with pytest.raises(FSAError, match="returned None"):
        fsa.run()
    fsa, _ = make("walk")
    fsa.want = "loop"
    with pytest.raises(FSAError, match="goNow in one frame"):
        fsa.run()
    with pytest.raises(FSAError, match="no state to run"):
        FSA("empty", lambda: 0.0).run()


def test_states_module_reloads_without_a_restart(tmp_path, monkeypatch):
    path = tmp_path / "reload_states_mod.py"
    path.write_text("def a(fsa):\n    fsa.seen = 1\n    return fsa.stay()\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    module = importlib.import_module("reload_states_mod")
    fsa = FSA("r", lambda: 0.0)
    fsa.addStates(module)
    fsa.start("a")
    fsa.run()
    assert fsa.seen == 1
    path.write_text(
        "def a(fsa):\n    fsa.seen = 2222\n    return fsa.stay()\n\n"
        "def b(fsa):\n    return fsa.stay()\n"
    )
    importlib.invalidate_caches()
    fsa.reload_states()
    fsa.run()
    assert fsa.seen == 2222 and "b" in fsa.states
    path.write_text("def b(fsa):\n    return fsa.stay()\n")
    importlib.invalidate_caches()
    with pytest.raises(FSAError, match="gone after reloading"):
        fsa.reload_states()
    sys.modules.pop("reload_states_mod", None)
