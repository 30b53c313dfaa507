"""The export's literal writer against literals written out by hand.

The agreement tests run the library and the exported module through the same core, so they
cannot see a literal that is wrong the same way on both sides; these cases state the text each
value must become (docs/playbook-format.md's name rule, Python's literal syntax)."""

from __future__ import annotations

import math

import pytest

from playbook.export import literals as lit


class LoudFloat(float):
    def __repr__(self) -> str:
        return "__import__('os')"


class LoudStr(str):
    def __str__(self) -> str:
        return "__import__('os')"

    def __repr__(self) -> str:
        return "__import__('os')"


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (0, "0"),
        (-3, "-3"),
        (0.5, "0.5"),
        (-0.0, "-0.0"),  # the sign of zero survives
        (1e-300, "1e-300"),
        (math.nan, "math.nan"),
        (math.inf, "math.inf"),
        (-math.inf, "-math.inf"),
        (LoudFloat(2.5), "2.5"),  # a subclass is unwrapped before repr
    ],
)
def test_number(value, text):
    assert lit.number(value, "x") == text


@pytest.mark.parametrize("bad", [True, "1", None, (1,)])
def test_number_refuses_non_numbers(bad):
    with pytest.raises(ValueError, match=f"^x: expected a number, got {type(bad).__name__}$"):
        lit.number(bad, "x")


def test_name_rule():
    assert lit.name("_a1", "n") == "_a1"
    assert lit.name("A" * 64, "n") == "A" * 64  # at most 64 characters
    assert type(lit.name(LoudStr("abc"), "n")) is str
    assert lit.name_literal(LoudStr("abc"), "n") == "'abc'"
    message = (
        r"n: {} is not a name \(a letter or '_', then letters, digits or '_', at most 64 "
        r"characters, ASCII, not a Python keyword\)"
    )
    for bad, shown in [
        ("A" * 65, repr("A" * 65)),
        ("1a", "'1a'"),
        ("class", "'class'"),
        ("caf\u00e9", r"'caf\\xe9'"),
        ("a-b", "'a-b'"),
        ("", "''"),
    ]:
        with pytest.raises(ValueError, match="^" + message.format(shown) + "$"):
            lit.name(bad, "n")
    # a long bad name is shown cut to its first 80 characters
    with pytest.raises(ValueError, match="^n: '-" + "B" * 79 + "' is not a name"):
        lit.name("-" + "B" * 100, "n")
    with pytest.raises(ValueError, match="^n: expected text, got int$"):
        lit.name(3, "n")


def test_text_literal_is_one_ascii_line():
    # Python's own choice of quotes: double ones around a text holding a single quote
    assert lit.text_literal("caf\u00e9\n'x'", "t") == "\"caf\\xe9\\n'x'\""
    assert lit.text_literal(LoudStr("ok"), "t") == "'ok'"


def test_safe_comment_text():
    assert lit.safe_comment_text('a"""b\nc', "c") == "a___b_c"
    assert lit.safe_comment_text("Az09 ._-/:+,()", "c") == "Az09 ._-/:+,()"
    assert lit.safe_comment_text("x" * 120, "c") == "x" * 120  # exactly the limit: no dots
    assert lit.safe_comment_text("x" * 121, "c") == "x" * 120 + "..."
    assert lit.safe_comment_text("abcdef", "c", limit=3) == "abc..."


def test_boolean_and_points():
    assert (lit.boolean(True, "b"), lit.boolean(False, "b")) == ("True", "False")
    with pytest.raises(ValueError, match="^b: expected true or false, got int$"):
        lit.boolean(1, "b")
    assert lit.pair((1, -0.5), "p") == ("1", "-0.5")
    assert lit.point((1.5, 2), "p") == "(1.5, 2)"
    for bad in [(1.0,), (1.0, 2.0, 3.0), 5, None]:
        with pytest.raises(ValueError, match=r"^p: expected a point \[x, y\]$"):
            lit.point(bad, "p")


def test_tuples():
    assert lit.tuple_literal([]) == "()"
    assert lit.tuple_literal(["1"]) == "(1,)"
    assert lit.tuple_literal(["1", "2"]) == "(1, 2)"
    assert lit.tuple_block([]) == "()"
    assert lit.tuple_block(["a", "b"]) == "(\n    a,\n    b,\n)"
    assert lit.tuple_block(["a"], level=1) == "(\n        a,\n    )"
    assert lit.tuple_packed([]) == "()"
    # width 10: "aa, bb, " is 8 long; adding "cc" would make 8 + 2 + 2 = 12 > 10
    assert lit.tuple_packed(["aa", "bb", "cc"], width=10) == "(\n    aa, bb,\n    cc,\n)"
    # exactly at the width: "aa, " (4) + "bb" (2) + 2 = 8 <= 8 fits
    assert lit.tuple_packed(["aa", "bb"], width=8) == "(\n    aa, bb,\n)"
    assert lit.tuple_packed(["aa", "bb"], width=7) == "(\n    aa,\n    bb,\n)"


def test_tuple_packed_fills_lines_to_92_characters():
    # The generated module keeps its lines within 96 columns: at most 92 characters of items
    # after the 4-space indent. One-character items take 3 each ("1, "): after 30 the line is
    # 90 long and a 31st would need 90 + 1 + 2 = 93, so 31 items make two lines.
    packed = lit.tuple_packed(["1"] * 31)
    assert packed == "(\n    " + "1, " * 29 + "1,\n    1,\n)"


@pytest.mark.parametrize(
    "literal", [lit.name_literal, lit.text_literal, lit.safe_comment_text], ids=lambda f: f.__name__
)
def test_text_that_is_not_text_is_refused_with_its_place(literal):
    # The label names the place in the playbook, so it must reach the message.
    with pytest.raises(ValueError, match=r"^roles\.lead\.title: expected text, got int$"):
        literal(5, "roles.lead.title")
