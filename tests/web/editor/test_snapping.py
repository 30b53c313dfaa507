"""Snapping: to a grid and to the field's symmetry (the x axis, the centre line, mirror
images in the x axis of the other handles). Expected places worked out by hand."""

import pytest

from web.editor.snapping import SnapSettings, mirror_images, snap

GRID = SnapSettings(grid_on=True, grid=0.05)
SYM = SnapSettings(symmetry_on=True, reach=0.08)


def test_off_leaves_the_point_alone():
    assert snap((0.1234, -0.987), SnapSettings()) == (0.1234, -0.987)


@pytest.mark.parametrize(
    ("p", "expected"),
    [
        ((0.1234, -0.987), (0.10, -1.0)),
        ((0.126, 0.024), (0.15, 0.0)),
        ((-1.374, 2.0), (-1.35, 2.0)),
    ],
)
def test_grid_of_5_cm(p, expected):
    assert snap(p, GRID) == pytest.approx(expected, abs=1e-9)


def test_grid_of_25_cm():
    assert snap((0.37, -0.13), SnapSettings(grid_on=True, grid=0.25)) == (0.25, -0.25)


def test_symmetry_pulls_onto_the_axes_only_within_reach():
    assert snap((1.3, 0.05), SYM) == (1.3, 0.0)
    assert snap((-0.07, 1.1), SYM) == (0.0, 1.1)
    assert snap((1.3, 0.09), SYM) == (1.3, 0.09)


def test_symmetry_lands_on_the_mirror_image_of_a_partner():
    # A right back at (-1.8, -0.7): its image is (-1.8, 0.7).
    assert mirror_images([(-1.8, -0.7)]) == [(-1.8, 0.7)]
    assert snap((-1.76, 0.66), SYM, [(-1.8, -0.7)]) == (-1.8, 0.7)
    assert snap((-1.7, 0.6), SYM, [(-1.8, -0.7)]) == (-1.7, 0.6)  # 14 cm off: no pull


def test_symmetry_wins_over_the_grid():
    both = SnapSettings(grid_on=True, grid=0.05, symmetry_on=True)
    assert snap((-1.76, 0.66), both, [(-1.813, -0.702)]) == (-1.813, 0.702)
    assert snap((0.52, 0.06), both) == (0.5, 0.0)


def test_the_editor_snaps_every_dragged_handle_and_the_ball(tmp_path):
    """Wired in the app: the handles of the position, the team-sample robots and the ball."""
    import shutil

    from web.app import EditorApp
    from web.commands.edit import default_playbook
    from web.editor.state import Selection

    path = tmp_path / "nb.yaml"
    shutil.copy(default_playbook(), path)
    app = EditorApp(str(path), port=0, live=False)
    try:
        app.extras.snap.typed("0.25")
        app.extras.snap.grid_on.value = True
        app.extras.snap._toggled()
        app.state.select(Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))
        app.model_view.handles._dispatch("point")("start", (0.61, -0.38))
        app.model_view.handles._dispatch("point")("end", (0.61, -0.38))
        assert app.state.playbook.sub_roles["MIDFIELD_WAIT"].position.at == (0.5, -0.5)
        app.preview._on_ball_drag("update", (1.13, 0.88))
        assert app.preview.settings.ball == (1.25, 1.0)
        assert app.team.handles.snap is not None
        assert app.team.handles.snap("robot/X", (0.13, 0.2)) == (0.25, 0.25)
    finally:
        app.stop()
