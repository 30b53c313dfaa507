"""Calibration (section 2.2): segmentation by adjacent-pixel variation, region growing up to
the segment's edge or the distance limit, labelling with soft colours, undo; the overlay."""

import numpy as np
import pytest
from vision_kit import view

from agent.vision.calibration import Calibrator, grow, segment
from agent.vision.colors import Color
from agent.vision.overlay import draw
from agent.vision.process import process
from agent.vision.render import Scene
from agent.vision.table import ColorTable


def _two_halves(step: int) -> np.ndarray:
    """A 20x20 YUV image: left half Y=100, right half Y=100+step, U=V=128."""
    yuv = np.full((20, 20, 3), 128, dtype=np.uint8)
    yuv[:, :10, 0] = 100
    yuv[:, 10:, 0] = 100 + step
    return yuv


def test_segmentation_marks_the_step_only_above_the_threshold():
    yuv = _two_halves(30)
    edges = segment(yuv, 20)
    assert edges[:, 9].all() and edges[:, 10].all()  # both sides of the step
    assert not edges[:, :9].any() and not edges[:, 11:].any()
    assert not segment(yuv, 30).any()  # a variation of 30 is not "more than 30"
    # U and V count as well as Y
    uv = np.full((4, 4, 3), 128, dtype=np.uint8)
    uv[2:, :, 2] = 180
    assert segment(uv, 20)[1:3].all()


def test_region_grows_to_the_segment_edge():
    edges = segment(_two_halves(30), 20)
    region = grow(edges, 5, 3, limit=30)
    assert region[:, :9].all()  # everything left of the edge, within reach
    assert not region[:, 9:].any()  # never across it


def test_region_grows_no_further_than_the_limit():
    edges = np.zeros((30, 30), dtype=bool)
    region = grow(edges, 15, 15, limit=4)
    yy, xx = np.nonzero(region)
    assert np.max(np.hypot(yy - 15, xx - 15)) <= 4
    assert region.sum() == sum(
        1 for y in range(30) for x in range(30) if (y - 15) ** 2 + (x - 15) ** 2 <= 16
    )
    with pytest.raises(ValueError, match="outside"):
        grow(edges, 40, 2, 3)


def test_a_click_on_the_edge_grows_into_its_own_segment_only():
    edges = segment(_two_halves(30), 20)
    region = grow(edges, 5, 9, limit=5)
    assert region[5, 9] and region[5, 8]
    assert not region[:, 10:].any()


def test_calibrator_labels_softens_and_undoes():
    yuv = _two_halves(60)
    cal = Calibrator(ColorTable.empty())
    cal.click(yuv, 5, 3, Color.BLUE, 20, 30)
    left = cal.classify(yuv)[:, :9]
    assert (left == Color.BLUE).all()
    assert (cal.classify(yuv)[:, 10:] == Color.UNDEFINED).all()
    cal.click(yuv, 5, 3, Color.GREEN, 20, 30)  # at odds with BLUE: eligible for BlueGreen
    assert (cal.classify(yuv)[:, :9] == Color.BLUE_GREEN).all()
    cal.click(yuv, 5, 3, Color.RED, 20, 30)  # no soft colour joins red and blue-green
    assert (cal.classify(yuv)[:, :9] == Color.RED).all()
    assert cal.undo() and (cal.classify(yuv)[:, :9] == Color.BLUE_GREEN).all()
    assert cal.undo() and cal.undo() and not cal.can_undo
    assert (cal.classify(yuv) == Color.UNDEFINED).all()


def test_overlay_marks_what_was_found():
    r = view(Scene(ball=(1.2, 0.0)), pitch=0.3)
    res = process(r.frame, r.camera)
    img = draw(r.frame, res)
    assert img.shape == (480, 640, 3)
    cu, cv = res.ball.centre
    ring = img[int(cv), int(cu + res.ball.radius) - 1 : int(cu + res.ball.radius) + 2]
    assert (ring == (255, 0, 0)).all(axis=1).any()  # the ball's circle in red
