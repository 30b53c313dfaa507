"""Frozen dataclasses that are quick to make.

A frozen dataclass's generated ``__init__`` stores each field through ``object.__setattr__``
(its own ``__setattr__`` refuses), about a tenth of a microsecond a field; the simulator makes
hundreds of thousands of these records a match (decisions, perceptions, candidates,
situations). ``quick`` gives a frozen dataclass an ``__init__`` with the same signature,
defaults and ``__post_init__`` call that writes the fields straight into the instance's
``__dict__``: the same object, made in a half to two thirds of the time (0.4-0.6 µs less a
record, some 2-3 % of a simulated match). The class stays a frozen dataclass in every other
respect (equality, hashing, ``repr``, ``dataclasses.replace``, immutability).
"""

from __future__ import annotations

import dataclasses
from typing import TypeVar

T = TypeVar("T")


def quick(cls: type[T]) -> type[T]:
    """``cls`` (a frozen dataclass without slots, init-only variables or default factories)
    with the quick ``__init__``; a ``TypeError`` for any other class."""
    params = getattr(cls, "__dataclass_params__", None)
    if params is None or not params.frozen or not params.init:
        raise TypeError(f"{cls.__name__} is not a frozen dataclass with an __init__")
    if "__slots__" in cls.__dict__:
        raise TypeError(f"{cls.__name__} has slots: its fields have no __dict__ to fill")
    fields = dataclasses.fields(cls)
    if cls.__dataclass_fields__.keys() != {f.name for f in fields} or not all(
        f.init and not f.kw_only and f.default_factory is dataclasses.MISSING for f in fields
    ):
        raise TypeError(
            f"{cls.__name__}: every field must be a positional __init__ parameter without a "
            "default factory (no init-only, class or keyword-only variables)"
        )
    defaults = {f"_d_{f.name}": f.default for f in fields if f.default is not dataclasses.MISSING}
    args = ", ".join(
        f"{f.name}=_d_{f.name}" if f.default is not dataclasses.MISSING else f.name for f in fields
    )
    body = ["    _record_dict_ = self.__dict__"]
    body += [f"    _record_dict_[{f.name!r}] = {f.name}" for f in fields]
    if hasattr(cls, "__post_init__"):
        body.append("    self.__post_init__()")
    source = f"def __init__(self, {args}):\n" + "\n".join(body) + "\n"
    namespace: dict = {}
    # The text is made from the class's own field names (identifiers), nothing from input.
    exec(source, dict(defaults), namespace)  # noqa: S102
    init = namespace["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    init.__doc__ = cls.__init__.__doc__
    init.__annotations__ = dict(cls.__init__.__annotations__)
    QUICKENED[cls] = (cls.__init__, init)
    cls.__init__ = init
    return cls


# Every class ``quick`` has given the quick ``__init__``: (the dataclass's own, the quick one),
# so that a reference run can put the dataclass's own back (coordination.sim.reference).
QUICKENED: dict[type, tuple[object, object]] = {}
