"""Helpers for the agent tests: a Brain on the shipped playbook, GameController packets."""

import pytest

from agent.brain import Brain, FrameInput
from agent.comm.gamecontroller import encode
from agent.gamecontroller.core import GameControllerCore, GCConfig
from agent.playbook_module import ExportedPlaybook, load_module

TEAM = 17


def brain(exported_path, player=2, **config):
    from agent.brain import AgentConfig

    return Brain(TEAM, player, ExportedPlaybook(load_module(exported_path)), AgentConfig(**config))


class GC:
    """The project's GameController core, giving packets of the team's game."""

    def __init__(self, players=4):
        self.core = GameControllerCore(GCConfig(teams=(TEAM, 4), players_per_team=players))

    def to(self, *commands):
        for c in commands:
            self.core.command(c)
        return (encode(self.core.data()),)


def frame(t, pose=(-1.0, 0.0, 0.0), ball=(0.0, 0.0), age=0.0, team=(), gc=()):
    return FrameInput(t, (pose, ball, age, 5, False), tuple(team), tuple(gc))


@pytest.fixture(scope="session", name="exported_nbites")
def exported_nbites_fixture(tmp_path_factory):
    """strategies/nbites2008.yaml exported, as the robot would get it."""
    from playbook.export import export_source
    from playbook.io import load

    path = "strategies/nbites2008.yaml"
    out = tmp_path_factory.mktemp("export") / "nbites2008.py"
    out.write_text(export_source(load(path), path))
    return out
