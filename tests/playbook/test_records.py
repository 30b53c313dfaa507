"""``playbook.records.quick``: a frozen dataclass with the quick ``__init__`` is the same
record as the dataclass makes, in every respect a caller can see."""

from __future__ import annotations

import dataclasses
import inspect
import math

import pytest

from playbook.records import QUICKENED, quick


@dataclasses.dataclass(frozen=True)
class Plain:
    x: float
    y: float = 2.0
    name: str = "p"

    def __post_init__(self) -> None:
        if not math.isfinite(self.x):
            raise ValueError(f"x must be finite, got {self.x}")


Quick = quick(
    dataclasses.make_dataclass(
        "Quick",
        [
            ("x", float),
            ("y", float, dataclasses.field(default=2.0)),
            ("name", str, dataclasses.field(default="p")),
        ],  # fmt: skip
        namespace={"__post_init__": Plain.__post_init__},
        frozen=True,
    )
)


def _as_plain(q) -> Plain:
    return Plain(q.x, q.y, q.name)


@pytest.mark.parametrize(
    "args, kwargs",
    [((1.0,), {}), ((1.0, 3.0), {}), ((1.0,), {"name": "n"}), ((), {"x": -1.0, "y": 0.5})],
)
def test_same_fields_defaults_and_keywords_as_the_dataclass(args, kwargs):
    q, p = Quick(*args, **kwargs), Plain(*args, **kwargs)
    assert dataclasses.astuple(q) == dataclasses.astuple(p)
    assert vars(q) == vars(p)


def test_equality_hash_replace_and_immutability_are_the_dataclass_own():
    a, b = Quick(1.0, 3.0), Quick(1.0, 3.0)
    assert a == b and hash(a) == hash(b) and a != Quick(1.0, 4.0)
    assert dataclasses.replace(a, y=5.0) == Quick(1.0, 5.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.x = 2.0  # type: ignore[misc]
    assert repr(a) == "Quick(x=1.0, y=3.0, name='p')"


def test_post_init_still_checks():
    with pytest.raises(ValueError, match="x must be finite"):
        Quick(math.nan)
    with pytest.raises(TypeError):
        Quick()  # a required field missing, as the dataclass would say


def test_signature_is_kept_and_the_original_init_is_remembered():
    assert list(inspect.signature(Quick).parameters) == ["x", "y", "name"]
    own, fast = QUICKENED[Quick]
    assert fast is Quick.__init__ and own is not fast
    # The dataclass's own __init__, put back, makes the same record.
    r = Quick.__new__(Quick)
    own(r, 1.0, 3.0)
    assert r == Quick(1.0, 3.0)


@dataclasses.dataclass
class _Mutable:
    x: float


@dataclasses.dataclass(frozen=True, slots=True)
class _Slotted:
    x: float


@dataclasses.dataclass(frozen=True)
class _Factory:
    xs: list = dataclasses.field(default_factory=list)


@dataclasses.dataclass(frozen=True)
class _KeywordOnly:
    x: float = dataclasses.field(default=0.0, kw_only=True)


@pytest.mark.parametrize("cls", [_Mutable, _Slotted, _Factory, _KeywordOnly, int])
def test_refuses_what_it_cannot_make_the_same(cls):
    with pytest.raises(TypeError):
        quick(cls)


def test_every_quick_record_of_the_simulator_keeps_its_dataclass_signature():
    import coordination.sim.match  # noqa: F401  (defines every record the simulator makes)

    simulator = [c for c in QUICKENED if c.__module__.startswith(("coordination", "playbook."))]
    assert len(simulator) >= 10
    for cls in simulator:
        own, fast = QUICKENED[cls]
        assert cls.__init__ is fast
        assert inspect.signature(fast) == inspect.signature(own), cls.__name__
