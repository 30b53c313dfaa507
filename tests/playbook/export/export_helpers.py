"""Loading an exported module in-process and drawing random situations for it."""

from __future__ import annotations

import math
import random
import types

from playbook.model import Playbook
from playbook.positions import Mirror, Samples
from playbook.situation import GAME_STATES


def load_exported(source: str, name: str = "exported_playbook") -> types.ModuleType:
    module = types.ModuleType(name)
    exec(compile(source, f"<{name}>", "exec"), module.__dict__)
    return module


def special_balls(pb: Playbook) -> list[tuple[float, float]]:
    """Ball positions on edges and sample points, where off-by-one-ulp disagreements show."""
    f = pb.field
    hl, hw = f.half_length, f.half_width
    out = [(0.0, 0.0), (0.0, -0.0), (hl, 0.0), (-hl, 0.0), (hl, hw), (-hl, -hw), (1.0, 0.0)]
    for region in ("own_goal_box", "own_penalty_area", "opponent_goal_box", "middle_third"):
        r = f.region(region)
        for x in (r.x_min, r.x_max):
            for y in (r.y_min, r.y_max, 0.0):
                out += [(x, y), (math.nextafter(x, 0.0), y), (x + 0.05, y), (x - 0.3, y)]
    for sub in pb.sub_roles.values():
        if isinstance(sub.position, Samples):
            for s in sub.position.effective:
                out.append(s.ball)
                out.append((s.ball[0], -s.ball[1]))
        if isinstance(sub.position, Mirror):
            out.append((0.5, 0.0))
    return [(float(x), float(y)) for x, y in out]


def random_situations(pb: Playbook, n: int, seed: int) -> list[tuple[tuple, dict, dict]]:
    """n situations as (ball, library keywords, export keywords): balls on and off the field,
    every game state, 0 .. max+1 field players (None in the export for the full team),
    goalie on / off, since_kickoff and ball_lost_for including inf, game time, and now and
    then a forced strategy or formation."""
    rng = random.Random(seed)
    f = pb.field
    hl, hw = f.half_length + 1.5, f.half_width + 1.5
    specials = special_balls(pb)
    strategies, formations = list(pb.strategies), list(pb.formations)
    out = []
    for i in range(n):
        if i % 5 == 0:
            ball = rng.choice(specials)
        else:
            ball = (rng.uniform(-hl, hl), rng.uniform(-hw, hw))
        players = rng.choice([None, 0, *range(1, pb.max_field_players + 2)])
        situation = {
            "game_state": rng.choice(GAME_STATES),
            "goalie_active": rng.random() < 0.6,
            "since_kickoff": rng.choice([math.inf, 0.0, rng.uniform(0.0, 30.0)]),
            "ball_lost_for": rng.choice([0.0, math.inf, rng.uniform(0.0, 25.0)]),
            "game_time": rng.choice([0.0, rng.uniform(0.0, 1200.0)]),
        }
        forced = {}
        if rng.random() < 0.1:
            forced["strategy"] = rng.choice(strategies)
        if rng.random() < 0.1:
            forced["formation"] = rng.choice(formations)
        library = dict(situation, field_players=players or 0)
        export = dict(situation, field_players=players, **forced)
        out.append((ball, library, export))
    return out


def yaml_loader():
    """``playbook.io.load``: a broken loader must fail these tests, not skip them."""
    from playbook.io import load

    return load
