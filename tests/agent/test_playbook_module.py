"""The team brain playing the exported module decides exactly as it does on the YAML."""

import math
import random

import pytest

from agent.playbook_module import ExportedPlaybook, ExportError, load_module
from coordination.brain import BrainConfig, GameInfo, Perceived, PlaybookBrain
from coordination.messages import TeamMessage
from coordination.sim.skills import SIM_SKILLS
from playbook.export import export_source
from playbook.io import load

SHIPPED = ["strategies/nbites2008.yaml", "strategies/defensive.yaml", "strategies/spl7.yaml"]


@pytest.mark.parametrize("path", SHIPPED)
def test_exported_module_brain_decides_as_the_yaml_brain(path, tmp_path):
    pb = load(path)
    out = tmp_path / "exported.py"
    out.write_text(export_source(pb, path))
    exported = ExportedPlaybook(load_module(out))
    team = list(range(1, pb.team_size + 1))
    yaml_brain = PlaybookBrain(0, 2, pb, BrainConfig(), skills=SIM_SKILLS)
    module_brain = PlaybookBrain(0, 2, exported, BrainConfig(), skills=SIM_SKILLS)
    rng = random.Random(3)
    hl, hw = pb.field.half_length, pb.field.half_width
    for frame in range(600):
        now = frame * 0.1
        state = "READY" if frame < 50 else ("SET" if frame < 60 else "PLAYING")
        since = max(0.0, now - 6.0)
        mates = [
            TeamMessage(
                n,
                0,
                (rng.uniform(-hl, hl), rng.uniform(-hw, hw), 0.0),
                (0.5, 0.1),
                0.2,
                rng.random() < 0.7,
                rng.uniform(0, 8),
                rng.uniform(0, 6),
                "CHASER" if rng.random() < 0.3 else "DEFENDER",
                rng.random() < 0.3,
                False,
                frame % 65536,
            )  # fmt: skip
            for n in team
            if n != 2 and rng.random() < 0.5
        ]
        p = Perceived((rng.uniform(-hl, hl), rng.uniform(-hw, hw), rng.uniform(-3, 3)),
                      (rng.uniform(-hl, hl), rng.uniform(-hw, hw)),
                      math.inf if rng.random() < 0.1 else rng.uniform(0, 3), 3, False)  # fmt: skip
        g = GameInfo(now, state, since, True, frozenset(team))
        for brain in (yaml_brain, module_brain):
            brain.hear(mates, now)
        assert module_brain.decide(p, g) == yaml_brain.decide(p, g), frame


def test_a_file_that_is_not_an_export_is_refused(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("x = 1\n")
    with pytest.raises(ExportError, match="not a playbook export module"):
        load_module(bad)
    broken = tmp_path / "broken.py"
    broken.write_text("def (:\n")
    with pytest.raises(ExportError, match="cannot be imported"):
        load_module(broken)
    with pytest.raises(ExportError, match="no such file"):
        load_module(tmp_path / "none.py")
