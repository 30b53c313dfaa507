"""The team-samples panel without a browser: robot drags as the drag callbacks post them,
then Record, also for robots the preview's slots do not show."""

import shutil
from pathlib import Path

import pytest

from web.app import EditorApp

TEAM = Path(__file__).resolve().parents[1] / "playbook" / "io" / "good" / "team_samples.yaml"


@pytest.fixture
def app(tmp_path):
    path = tmp_path / "team.yaml"
    shutil.copy(TEAM, path)
    a = EditorApp(str(path), port=0, live=False)
    yield a
    a.stop()


def drag_robot(app, sub_role: str, *points):
    handler = app.team.handles._dispatch(f"robot/{sub_role}")
    key = f"/edit/team/robot/{sub_role}"
    for phase, p in [("start", points[0]), *[("update", q) for q in points[1:]]]:
        app.dragger.post(key, phase, p, handler)
    app.dragger.post(key, "end", points[-1], handler)
    assert app.dragger.idle(5.0)


def test_a_dragged_robot_is_recorded_with_the_others_where_their_samples_put_them(app):
    app.preview.update(ball=(1.0, -1.0), players=1)  # the preview shows the forward only
    assert [t.sub_role for t in app.preview.plan.targets] == ["STRIKER", "KEEPER"]
    # By hand (the module docstring of test_browser_team_samples): LEFT_WING (0, 1.25),
    # RIGHT_WING (-0.5, -1) for this ball, though the preview shows neither.
    assert app.team.places() == {
        "STRIKER": (1.25, 0.25), "LEFT_WING": (0.0, 1.25), "RIGHT_WING": (-0.5, -1.0)
    }  # fmt: skip
    drag_robot(app, "RIGHT_WING", (-0.5, -1.0), (-0.2, -1.3), (-0.3, -1.4))
    assert app.team.handles.node("robot/RIGHT_WING").position[:2] == pytest.approx((-0.3, -1.4))
    assert len(app.state.playbook.formations["Spread"].samples) == 4  # not an edit yet
    app.team._record()
    new = app.state.playbook.formations["Spread"].samples[-1]
    assert new.ball == (1.0, -1.0)
    assert dict(new.positions) == {
        "STRIKER": (1.25, 0.25), "LEFT_WING": (0.0, 1.25), "RIGHT_WING": (-0.3, -1.4)
    }  # fmt: skip
    assert app.team.pending.places == {}
    # Moving the ball forgets a drag that was not recorded.
    drag_robot(app, "STRIKER", (1.25, 0.25), (1.5, 0.5))
    app.preview.update(ball=(0.5, 0.5))
    assert app.team.places()["STRIKER"] != (1.5, 0.5)


def test_off_field_drags_stay_on_the_field(app):
    drag_robot(app, "LEFT_WING", (-1.0, 1.0), (-1.0, 5.0))
    assert app.team.pending.places["LEFT_WING"] == (-1.0, 2.0)
