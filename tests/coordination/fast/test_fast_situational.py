"""``coordination.fast.situational`` and ``fast.runtime`` against the reference rules."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import math

import numpy as np
import pytest
from fast_equal import check

from coordination import situational as ref
from coordination.fast import codes, runtime
from coordination.fast import situational as fast
from playbook.field import FIELDS
from playbook.runtime import push_out_of_rect

FIELD_NAMES = sorted(FIELDS)


def _ball(rng: np.random.Generator, field) -> tuple[float, float]:
    """Near the own goal box often (its edges and bands), anywhere on the field otherwise."""
    box = field.region("own_goal_box")
    r = rng.random()
    if r < 0.3:  # on or near an edge of the box, exactly at the margins sometimes
        m = float(rng.choice([0.0, 0.05, -0.05, 0.5, rng.uniform(-0.6, 0.6)]))
        x = float(rng.choice([box.x_max + m, rng.uniform(box.x_min, box.x_max)]))
        y = float(rng.choice([box.y_max + m, box.y_min - m, rng.uniform(box.y_min, box.y_max)]))
        return x, y
    if r < 0.35:
        return 0.0, 0.0
    if r < 0.38:
        return float(rng.choice([math.inf, math.nan])), 0.0
    return (float(rng.uniform(-field.half_length - 0.5, field.half_length)),
            float(rng.uniform(-field.half_width, field.half_width)))  # fmt: skip


@pytest.mark.parametrize("name", FIELD_NAMES)
def test_rules_equal_the_reference(name):
    field = FIELDS[name]
    packed = fast.pack_field(field)
    rng = np.random.default_rng(1604 + FIELD_NAMES.index(name))
    for _ in range(2000):
        bx, by = _ball(rng, field)
        claims = bool(rng.random() < 0.5)
        near = float(rng.choice([ref.GOALIE_NEAR_MARGIN_M, 0.0, -0.1, rng.uniform(0, 1)]))
        check(
            lambda: ref.goalie_should_chase(
                (bx, by),
                field,
                field_player_claims_chaser=claims,
                near_margin=near,
            ),
            lambda: fast.goalie_should_chase(bx, by, packed, claims, near),
            (bx, by, near),
        )
        check(
            lambda: ref.field_player_may_chase((bx, by), field),
            lambda: fast.field_player_may_chase(bx, by, packed),
            (bx, by),
        )
        number = int(rng.integers(1, 9))
        players = [int(v) for v in rng.integers(1, 8, int(rng.integers(0, 6)))]
        chasing, goalie = bool(rng.random() < 0.5), bool(rng.random() < 0.5)
        arr = np.array(players, dtype=np.int64)
        for kind in ref.FAIL_SAFES:
            code = codes.FAIL_SAFE_CODES[kind]
            check(lambda: ref.fail_safe_should_chase(kind, number, (bx, by), players, field,
                                                     chasing=chasing, goalie=goalie),
                  lambda: fast.fail_safe_should_chase(code, number, bx, by, arr, packed,
                                                      chasing, goalie),
                  (kind, number, bx, by, players, chasing, goalie))  # fmt: skip
        check(
            lambda: ref.backup_position(number, field),
            lambda: fast.backup_position(number, packed),
            number,
        )
        if players:
            check(
                lambda: ref.zone_owner((bx, by), players, field),
                lambda: fast.zone_owner(bx, by, arr, packed),
                (bx, by, players),
            )


def test_zone_ties_go_to_the_lower_number():
    field = FIELDS["spl"]
    packed = fast.pack_field(field)
    (x3, y3), (x4, y4) = ref.backup_position(3, field), ref.backup_position(4, field)
    mid = ((x3 + x4) / 2.0, (y3 + y4) / 2.0)  # on the line between mirror-image positions
    arr = np.array([4, 3], dtype=np.int64)
    assert fast.zone_owner(*mid, arr, packed) == ref.zone_owner(mid, [4, 3], field) == 3


def test_unknown_fail_safe_raises():
    with pytest.raises(ValueError):
        fast.fail_safe_should_chase(7, 2, 0.0, 0.0, np.array([2]), fast.pack_field(FIELDS["spl"]),
                                    False, False)  # fmt: skip


def test_circle_breakdown_hold_and_push_out():
    rng = np.random.default_rng(1605)
    for _ in range(3000):
        x, y = (float(v) for v in rng.choice([0.0, 1e-10, 0.3, -0.75, rng.normal()], 2))
        radius = float(rng.choice([0.0, 0.85, rng.uniform(0, 2)]))
        check(
            lambda: ref.outside_circle(x, y, radius),
            lambda: fast.outside_circle(x, y, radius),
            (x, y, radius),
        )
        s = float(rng.choice([0.0, 5.0, math.inf, -1.0, math.nan, rng.uniform(0, 10)]))
        t = float(rng.choice([0.0, 5.0, -1.0, rng.uniform(0, 10)]))
        check(lambda: ref.comm_breakdown(s, t), lambda: fast.comm_breakdown(s, t), (s, t))
        start, hold = float(rng.uniform(0, 5)), float(rng.choice([0.0, 10.0, rng.uniform(0, 9)]))
        ended = str(rng.choice(["", "time", "event"]))
        state = ref.KickoffHold(start, hold, ended == "", ended)
        now = float(rng.choice([start, start + hold, rng.uniform(0, 15)]))
        unexpected = bool(rng.random() < 0.2)
        after = ref.update_kickoff_hold(state, now, unexpected_event=unexpected)
        assert fast.update_kickoff_hold(start, hold, state.holding,
                                        codes.HOLD_ENDED_CODES[ended], now, unexpected) == (
            after.holding, codes.HOLD_ENDED_CODES[after.ended_by])  # fmt: skip
        rect = sorted(rng.uniform(-1, 1, 2)), sorted(rng.uniform(-1, 1, 2))
        (x0, x1), (y0, y1) = (tuple(float(v) for v in r) for r in rect)
        margin = float(rng.choice([0.0, 0.05, rng.uniform(0, 0.3)]))
        px = float(rng.choice([x0, x1, (x0 + x1) / 2.0, rng.uniform(-1.2, 1.2)]))
        py = float(rng.choice([y0, y1, (y0 + y1) / 2.0, rng.uniform(-1.2, 1.2)]))
        check(lambda: push_out_of_rect(px, py, x0, y0, x1, y1, margin),
              lambda: runtime.push_out_of_rect(px, py, x0, y0, x1, y1, margin),
              (px, py, x0, y0, x1, y1, margin))  # fmt: skip
