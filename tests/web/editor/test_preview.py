"""The preview asks what `playbook show` asks: same targets, digit for digit."""

import json
from pathlib import Path

import pytest

from playbook.cli import main as playbook
from playbook.io import load
from web.commands.edit import default_playbook
from web.editor.preview import PreviewSettings, plan_for, plan_markdown, player_numbers

SHIPPED = default_playbook()
BALLS = [(0.0, 0.0), (-2.8, 0.2), (1.7, -1.3), (-1.0, 1.9), (2.9, 1.9)]


def show(capsys, path: Path, *args: str) -> list[dict]:
    capsys.readouterr()
    assert playbook(["show", str(path), "--json", *args]) == 0
    return json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("ball", BALLS)
def test_preview_equals_show(capsys, ball):
    pb = load(SHIPPED)
    plan = plan_for(pb, PreviewSettings(ball=ball))
    assert plan.as_dicts() == show(capsys, SHIPPED, f"--ball={ball[0]},{ball[1]}")


@pytest.mark.parametrize(
    ("players", "formation", "state"),
    [(2, None, "PLAYING"), (1, "Goalbox", "PLAYING"), (3, None, "READY")],
)
def test_preview_equals_show_with_options(capsys, players, formation, state):
    pb = load(SHIPPED)
    settings = PreviewSettings(
        ball=(-1.0, 0.5), formation=formation, players=players, game_state=state
    )
    args = ["--ball=-1.0,0.5", "--players", str(players), "--state", state]
    if formation:
        args += ["--formation", formation]
    assert plan_for(pb, settings).as_dicts() == show(capsys, SHIPPED, *args)


def test_numbers_give_the_goalie_its_number_and_the_rest_in_order():
    pb = load(SHIPPED)
    plan = plan_for(pb, PreviewSettings())
    numbers = player_numbers(pb, plan, True)
    assert numbers[-1] == pb.goalie_number
    assert sorted(numbers) == list(range(1, pb.team_size + 1))
    assert player_numbers(pb, plan_for(pb, PreviewSettings(goalie_active=False)), False) == [
        2,
        3,
        4,
    ]


def test_table_prints_three_decimals_like_show():
    pb = load(SHIPPED)
    plan = plan_for(pb, PreviewSettings(ball=(1.7, -1.3)))
    table = plan_markdown(plan, player_numbers(pb, plan, True), (1.7, -1.3))
    assert table.startswith("ball (1.700, -1.300): strategy **sWin**")
    for t in plan.targets:
        assert f"| {t.x:.3f} | {t.y:.3f} | {t.heading:.3f} |" in table


def test_names_that_disappear_fall_back_to_the_playbooks_choice():
    pb = load(SHIPPED)
    s = PreviewSettings(strategy="gone", formation="gone", players=99, ball=(50.0, -50.0)).fitted(
        pb
    )
    assert s.strategy is None and s.formation is None and s.players == pb.max_field_players
    assert s.ball == (pb.field.carpet.x_max, pb.field.carpet.y_min)
