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


def test_nao2008_landmarks_from_the_6x4_layout():
    """The 2008 field: posts 0.7 + 0.05 m off the axis on x = +-3; one 0.6 x 3.0 m box per
    goal. Six T corners (the seed: "if the corner is a T, then there are 6 possible corners")."""
    from playbook.field import NAO2008

    posts = {(p.side, p.x, p.y) for p in NAO2008.goal_posts}
    assert posts == {(-1, -3.0, 0.75), (-1, -3.0, -0.75), (1, 3.0, 0.75), (1, 3.0, -0.75)}
    corners = {(c.kind, c.x, c.y) for c in NAO2008.concrete_corners}
    t = {(x, y) for k, x, y in corners if k == "T"}
    ls = {(x, y) for k, x, y in corners if k == "L"}
    assert t == {(-3.0, 1.5), (-3.0, -1.5), (3.0, 1.5), (3.0, -1.5), (0.0, 2.0), (0.0, -2.0)}
    assert ls == {(sx * 3.0, sy * 2.0) for sx in (-1, 1) for sy in (-1, 1)} | {
        (sx * 2.4, sy * 1.5) for sx in (-1, 1) for sy in (-1, 1)
    }
    # 2 side lines, 2 goal lines, the centre line, 3 lines per box.
    assert len(NAO2008.concrete_lines) == 11


def test_spl_has_goal_area_and_penalty_area_corners():
    from playbook.field import SPL

    kinds = [c.kind for c in SPL.concrete_corners]
    assert kinds.count("T") == 2 + 2 * 2 * 2 and kinds.count("L") == 4 + 2 * 2 * 2
    assert ("L", 4.5 - 1.65, 2.0) in {(c.kind, c.x, c.y) for c in SPL.concrete_corners}


def test_corner_lines_and_arms_from_the_spl_layout():
    """DESIGN.md: 9 x 6 m, goal area 0.6 x 2.2 m, penalty area 1.65 x 4.0 m. Each corner names
    the two lines that meet there and the directions along them away from the corner, worked
    out by hand from that layout; a T's stem comes first."""
    by_name = {c.name: c for c in SPL.concrete_corners}
    expected = {
        # The field corner at the own goal's +y end: the side line runs on toward +x, the
        # goal line back toward -y.
        "own_field_plus_y": ("L", (-4.5, 3.0), ("side_line_plus_y", "own_goal_line"),
                             ((1.0, 0.0), (0.0, -1.0))),
        # The penalty area's front +y corner of the opponent end, x = 4.5 - 1.65.
        "opponent_penalty_area_front_plus_y": (
            "L", (2.85, 2.0), ("opponent_penalty_area_front", "opponent_penalty_area_side_plus_y"),
            ((0.0, -1.0), (1.0, 0.0))),
        # The goal area's side meets the own goal line at y = -1.1: the stem runs into the field.
        "own_goal_area_goal_line_minus_y": (
            "T", (-4.5, -1.1), ("own_goal_area_side_minus_y", "own_goal_line"),
            ((1.0, 0.0), (0.0, -1.0))),
        # The centre line meets the -y side line: the stem runs toward +y.
        "centre_line_minus_y": ("T", (0.0, -3.0), ("centre_line", "side_line_minus_y"),
                                ((0.0, 1.0), (-1.0, 0.0))),
    }  # fmt: skip
    for name, (kind, at, lines, arms) in expected.items():
        c = by_name[name]
        assert (c.kind, c.lines) == (kind, lines)
        assert c.position == pytest.approx(at)
        assert [a for arm in c.arms for a in arm] == pytest.approx([a for arm in arms for a in arm])


def test_every_corner_arm_runs_along_its_line():
    for f in FIELDS.values():
        lines = {ln.name: ln for ln in f.concrete_lines}
        for c in f.concrete_corners:
            (ax, ay), (bx, by) = c.arms
            assert abs(ax * bx + ay * by) < 1e-12  # the field's lines meet at right angles
            for name, (dx, dy) in zip(c.lines, c.arms, strict=True):
                ln = lines[name]
                px, py = c.x + 0.1 * dx, c.y + 0.1 * dy  # 10 cm along the arm: still on the line
                cross = (ln.x2 - ln.x1) * (py - ln.y1) - (ln.y2 - ln.y1) * (px - ln.x1)
                assert abs(cross) < 1e-9
                assert min(ln.x1, ln.x2) - 1e-9 <= px <= max(ln.x1, ln.x2) + 1e-9
                assert min(ln.y1, ln.y2) - 1e-9 <= py <= max(ln.y1, ln.y2) + 1e-9


def test_the_post_seen_on_the_left_facing_each_goal():
    # Facing the opponent goal (+x) a robot's left is +y; facing its own goal (-x), -y. The
    # posts' centres are 0.7 + 0.05 m off the axis on the 2008 field.
    assert NAO2008.goal_post_seen(1, "left") == (3.0, 0.75)
    assert NAO2008.goal_post_seen(1, "right") == (3.0, -0.75)
    assert NAO2008.goal_post_seen(-1, "left") == (-3.0, -0.75)
    assert NAO2008.goal_post_seen(-1, "right") == (-3.0, 0.75)
    with pytest.raises(ValueError, match="'left' or 'right'"):
        NAO2008.goal_post_seen(1, "middle")
