"""Colour classes, the soft-colour rules of section 2.2, the lookup table and YUYV layout."""

import numpy as np
import pytest

from agent.vision.calibration import relabel
from agent.vision.colors import SOFT, Color, lut, member, scan_classes, soft_of, strict_classes
from agent.vision.scan import classify_box, classify_points, classify_rows
from agent.vision.table import SIZE, ColorTable, default_table, index, shipped_table
from agent.vision.yuv import as_frame, pack_yuyv, swap_uv, unpack_yuyv

C = Color


@pytest.mark.parametrize(
    ("a", "b", "soft"),
    [
        (C.BLUE, C.GREEN, C.BLUE_GREEN),
        (C.GREEN, C.BLUE, C.BLUE_GREEN),
        (C.YELLOW, C.WHITE, C.YELLOW_WHITE),
        (C.RED, C.ORANGE, C.RED_ORANGE),
        (C.ORANGE, C.YELLOW, C.ORANGE_YELLOW),
        (C.GREEN, C.WHITE, None),  # the seed joins only its four pairs
        (C.RED, C.NAVY, None),
        (C.ORANGE, C.WHITE, None),
    ],
)
def test_soft_colours_are_exactly_the_seeds_four(a, b, soft):
    assert soft_of(a, b) == soft
    assert len(SOFT) == 4


def test_soft_colour_stands_in_while_scanning_but_not_in_sanity_checks():
    # "when looking for a Blue goalpost we treat BlueGreen pixels as being Blue"
    assert C.BLUE_GREEN in scan_classes(C.BLUE)
    assert C.BLUE_GREEN in scan_classes(C.GREEN)
    assert C.YELLOW_WHITE not in scan_classes(C.BLUE)
    # "when we are doing sanity checks ... we normally treat these pixels as not being the right colour"
    assert strict_classes(C.BLUE) == {C.BLUE}
    # "we treat Soft colors with Orange (e.g. OrangeRed) as being Orange"
    assert scan_classes(C.ORANGE) == {C.ORANGE, C.RED_ORANGE, C.ORANGE_YELLOW}


@pytest.mark.parametrize(
    ("old", "new", "result"),
    [
        (C.UNDEFINED, C.GREEN, C.GREEN),  # unlabelled: takes the colour
        (C.GREEN, C.GREEN, C.GREEN),
        (C.BLUE, C.GREEN, C.BLUE_GREEN),  # at odds, and a soft pair: becomes soft
        (C.WHITE, C.YELLOW, C.YELLOW_WHITE),
        (C.ORANGE, C.RED, C.RED_ORANGE),
        (C.YELLOW, C.ORANGE, C.ORANGE_YELLOW),
        (C.BLUE_GREEN, C.BLUE, C.BLUE_GREEN),  # already soft with it: stays
        (C.RED, C.GREEN, C.GREEN),  # at odds, no soft colour for the pair: the new one wins
        (C.BLUE_GREEN, C.WHITE, C.WHITE),
        (C.GREEN, C.UNDEFINED, C.UNDEFINED),  # labelling as undefined erases
    ],
)
def test_relabel_rules(old, new, result):
    assert relabel(np.array([old]), new).tolist() == [result]


def test_table_index_drops_one_bit_per_channel():
    assert index(0, 0, 0) == 0
    assert index(1, 1, 1) == 0  # the dropped bit
    assert index(2, 0, 0) == 1 << 14
    assert index(0, 2, 0) == 1 << 7
    assert index(255, 255, 255) == SIZE**3 - 1


def test_shipped_table_is_the_generated_default():
    assert np.array_equal(shipped_table().data, default_table().data)


def test_table_round_trips_and_bad_files_are_named(tmp_path):
    t = ColorTable.empty()
    t.data[10, 20, 30] = C.ORANGE
    path = tmp_path / "t.npz"
    t.save(path)
    assert np.array_equal(ColorTable.load(path).data, t.data)
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a table")
    with pytest.raises(ValueError, match="bad.npz"):
        ColorTable.load(bad)
    with pytest.raises(ValueError, match="cannot read"):
        ColorTable.load(tmp_path / "missing.npz")
    with pytest.raises(ValueError):
        ColorTable(np.zeros((64, 128, 128), dtype=np.uint8))


def test_swapped_table_reads_a_swapped_frame_as_the_table_reads_the_true_one():
    rng = np.random.default_rng(3)
    t = ColorTable(rng.integers(0, len(Color), (SIZE, SIZE, SIZE), dtype=np.uint8))
    y, u, v = (rng.integers(0, 256, 500) for _ in range(3))
    assert np.array_equal(t.swapped().classify(y, v, u), t.classify(y, u, v))


def test_yuyv_layout():
    yuv = np.zeros((2, 4, 3), dtype=np.float32)
    yuv[..., 0] = [[10, 20, 30, 40], [50, 60, 70, 80]]
    yuv[..., 1] = 100  # U
    yuv[..., 2] = 200  # V
    f = pack_yuyv(yuv)
    assert f.shape == (2, 4, 2)
    # the camera's bytes: Y0 U0 Y1 V0 Y2 U2 Y3 V2
    assert f.reshape(2, 8)[0].tolist() == [10, 100, 20, 200, 30, 100, 40, 200]
    assert np.array_equal(unpack_yuyv(f), yuv.astype(np.uint8))
    assert as_frame(f.reshape(2, 8)).shape == (2, 4, 2)
    s = swap_uv(f)
    assert s.reshape(2, 8)[0].tolist() == [10, 200, 20, 100, 30, 200, 40, 100]
    assert np.array_equal(swap_uv(s), f)
    with pytest.raises(ValueError):
        as_frame(np.zeros((2, 6), dtype=np.uint8))
    with pytest.raises(ValueError):
        as_frame(np.zeros((2, 4, 2), dtype=np.float32))


def test_membership_by_bits_is_the_lookup():
    classes = np.random.default_rng(3).integers(0, len(Color), (40, 9)).astype(np.uint8)
    for c in Color:
        table = lut(scan_classes(c))
        assert np.array_equal(member(classes, table), table[classes])


def test_blocks_and_points_classify_as_the_pixel_values_say():
    """Pixel (r, c) of a YUYV frame is (Y[r, c], U of its pair, V of its pair); the frame's
    reading by blocks (any column to start from) and by points gives the table's class of it."""
    rng = np.random.default_rng(4)
    frame = rng.integers(0, 256, (6, 10, 2)).astype(np.uint8)
    y = frame[..., 0].astype(int)
    u = np.repeat(frame[:, 0::2, 1], 2, axis=1).astype(int)
    v = np.repeat(frame[:, 1::2, 1], 2, axis=1).astype(int)
    data = np.random.default_rng(5).integers(0, len(Color), (SIZE,) * 3).astype(np.uint8)
    t = ColorTable(data)
    want = data[y >> 1, u >> 1, v >> 1]
    assert np.array_equal(classify_rows(frame, t), want)
    block, c0 = classify_box(frame, t, 1, 5, 3, 8)
    assert c0 == 2 and np.array_equal(block, want[1:5, 2:8])
    rows, cols = np.nonzero(np.ones((6, 10), dtype=bool))
    assert np.array_equal(classify_points(frame, t, rows, cols), want[rows, cols])
