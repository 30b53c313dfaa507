"""Captions of robots standing close are placed so they do not stack."""

import itertools

from web.captions import CHAR_WIDTH, caption_box, place
from web.markers import ROBOT_RADIUS

R = ROBOT_RADIUS


def boxes(centres, placements):
    return [
        caption_box(c, p.text, p.spot, R)
        for c, p in zip(centres, placements, strict=True)
        if p.text
    ]


def test_robots_far_apart_keep_their_captions_under_them():
    centres = [(-2.0, 0.0), (0.0, 1.0), (2.0, -1.0)]
    ps = place(centres, ["CHASER · CHASE_NORMAL"] * 3, R)
    assert [p.spot for p in ps] == ["below"] * 3
    assert all(p.text == "CHASER · CHASE_NORMAL" for p in ps)


def test_two_robots_side_by_side_share_the_space():
    # 10 characters are 10 * CHAR_WIDTH wide, more than the 0.5 m between the robots, so
    # both cannot go under: the second goes above.
    assert 10 * CHAR_WIDTH > 0.5
    ps = place([(0.0, 0.0), (0.5, 0.0)], ["ABCDEFGHIJ", "KLMNOPQRST"], R)
    assert [p.spot for p in ps] == ["below", "above"]


def test_a_bunch_never_overlaps_and_the_ringed_robot_is_placed_first():
    centres = [(x * 0.5, y * 0.5) for x in range(3) for y in range(3)]
    texts = [f"ROLE{i} · SUB_ROLE_{i}" for i in range(9)]
    ps = place(centres, texts, R, first=4)
    assert ps[4].text == texts[4]  # the middle one, ringed, keeps its whole caption
    placed = boxes(centres, ps)
    for a, b in itertools.combinations(placed, 2):
        assert not a.overlaps(b)
    discs = [(c[0] - R, c[1] - R, c[0] + R, c[1] + R) for c in centres]
    for box in placed:
        for d in discs:
            assert not (box.x0 < d[2] and d[0] < box.x1 and box.y0 < d[3] and d[1] < box.y1)
    # Some are shortened to the sub-role or left out: nine captions do not fit there.
    assert any(p.text != t for p, t in zip(ps, texts, strict=True))


def test_a_robot_keeps_its_spot_while_it_is_free():
    centres = [(0.0, 0.0), (3.0, 0.0)]
    ps = place(centres, ["A · B", "C · D"], R, previous=["right", "left"])
    assert [p.spot for p in ps] == ["right", "left"]


def test_captions_stay_on_the_carpet():
    from web.captions import Box

    carpet = Box(-3.7, -2.7, 3.7, 2.7)
    # At the left edge: to the left would leave the carpet, so the caption goes elsewhere.
    ps = place([(-3.5, 0.0)], ["GOALIE · GOALIE_NORMAL"], R, previous=["left"], area=carpet)
    assert ps[0].spot != "left" and carpet.holds(
        caption_box((-3.5, 0.0), ps[0].text, ps[0].spot, R)
    )
