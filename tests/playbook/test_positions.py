import pytest

from playbook.field import NAO2008
from playbook.positions import BallOffset, PositionContext, Sample, Samples, model_type, triangulate

CTX = PositionContext(NAO2008, 0.0, lambda name: None)


def test_ball_offset_variants_follow_from_the_box():
    assert BallOffset((0, 0), (-1, 0), (-1, 0)).variant == "point"
    assert BallOffset((0, 0), (-1, -1), (-1, 1)).variant == "x_line"
    assert BallOffset((0, 0), (-1, 0.5), (1, 0.5)).variant == "y_line"
    assert BallOffset((0, 0), (-1, -1), (1, 1)).variant == "box"


def test_samples_reproduce_each_sample_and_blend_between():
    s = Samples(
        (
            Sample((0.0, 0.0), (-1.0, 0.0)),
            Sample((2.0, 0.0), (1.0, 0.0)),
            Sample((0.0, 1.0), (-1.0, 1.0)),
            Sample((2.0, 1.0), (1.0, 1.0)),
        )
    )
    for sample in s.samples:
        assert s.position(sample.ball, CTX) == pytest.approx(sample.target)
    # the drawn positions are ball x - 1 everywhere: linear data is reproduced exactly
    assert s.position((1.3, 0.4), CTX) == pytest.approx((0.3, 0.4))


def test_samples_mirror_y_adds_reflections():
    s = Samples(
        (
            Sample((1.0, 1.0), (0.0, 1.5)),
            Sample((0.0, 0.0), (-1.0, 0.0)),
            Sample((2.0, 0.0), (0.5, 0.0)),
        ),
        mirror_y=True,
    )
    assert len(s.effective) == 4  # the two on y = 0 mirror onto themselves
    assert s.position((1.0, -1.0), CTX) == pytest.approx((0.0, -1.5))


def test_triangulate_collinear_and_single_points():
    assert triangulate(((0.0, 0.0),)).edges == ()
    line = triangulate(((2.0, 2.0), (0.0, 0.0), (1.0, 1.0)))
    assert line.triangles == ()
    assert line.edges == ((1, 2), (2, 0))


def test_triangulate_is_deterministic():
    pts = ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (0.5, 0.4))
    assert triangulate(pts) == triangulate(pts)
    assert len(triangulate(pts).triangles) == 4


def test_unknown_model_type_names_the_known_ones():
    with pytest.raises(KeyError, match="ball_offset"):
        model_type("ballofset")
