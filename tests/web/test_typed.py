"""Typed numbers are read strictly: one decimal number inside its range, or a refusal that
names the field and what was wrong."""

import pytest

from web.typed import Bound, parse_number, parse_pair


@pytest.mark.parametrize(
    "text, want",
    [("0.25", 0.25), ("-3", -3.0), (" 1e-1 ", 0.1), ("+.5", 0.5), ("2.", 2.0)],
)
def test_plain_numbers_are_read(text, want):
    assert parse_number(text, -3.0, 3.0, "x") == want


@pytest.mark.parametrize("text", ["0.3.4", "abc", "nan", "inf", "-inf", "", "1_0", "0x1", "1,5"])
def test_what_is_not_one_number_is_refused(text):
    with pytest.raises(ValueError, match="x: .* is not a number"):
        parse_number(text, -3.0, 3.0, "x")


@pytest.mark.parametrize("text", ["1e9", "-100", "3.0001", "1e400"])
def test_out_of_range_is_refused_not_clamped(text):
    with pytest.raises(ValueError, match=r"outside -3 \.\. 3"):
        parse_number(text, -3.0, 3.0, "x")


def test_a_pair_needs_two_numbers_each_in_its_own_range():
    b = (Bound(-4.5, 4.5), Bound(-3.0, 3.0))
    assert parse_pair("4.5, -3", *b, "ball") == (4.5, -3.0)
    assert parse_pair("1 2", *b, "ball") == (1.0, 2.0)
    with pytest.raises(ValueError, match="ball y: 3.5 is outside"):
        parse_pair("4, 3.5", *b, "ball")
    with pytest.raises(ValueError, match="expected two numbers"):
        parse_pair("0.3.4", *b, "ball")
    with pytest.raises(ValueError, match="expected two numbers"):
        parse_pair("1, 2, 3", *b, "ball")
