import pytest

from playbook.field import FIELDS, NAO2008, REGION_NAMES, SPL


def test_spl_numbers_from_design():
    assert (SPL.length, SPL.width) == (9.0, 6.0)
    box = SPL.region("own_goal_box")
    assert (box.x_min, box.x_max) == pytest.approx((-4.5, -3.9))
    assert (box.y_min, box.y_max) == pytest.approx((-1.1, 1.1))
    pen = SPL.region("opponent_penalty_area")
    assert (pen.x_min, pen.x_max, pen.y_max) == pytest.approx((2.85, 4.5, 2.0))


def test_thirds_split_the_length():
    back = NAO2008.region("back_third")
    front = NAO2008.region("front_third")
    assert back.x_max == pytest.approx(-1.0)
    assert front.x_min == pytest.approx(1.0)


def test_every_region_is_inside_the_field():
    for f in FIELDS.values():
        for name in REGION_NAMES:
            r = f.region(name)
            assert f.bounds.contains(r.x_min, r.y_min) and f.bounds.contains(r.x_max, r.y_max)


def test_unknown_region_raises():
    with pytest.raises(KeyError):
        SPL.region("own_goalbox")


def test_contains_with_margin():
    box = SPL.region("own_goal_box")
    assert box.contains(-3.86, 0.0, margin=0.05)
    assert not box.contains(-3.84, 0.0, margin=0.05)
    assert not box.contains(-3.94, 0.0, margin=-0.05)
