"""The compiled copies on the inputs the team brain really gives its pure functions: every
shipped scenario played for 30 s of game (into Playing) by the reference ``PlaybookBrain``, each
call of a mirrored function recorded (its arguments and its answer), then the compiled copy
asked the same and held to the same answer with ``==``."""

from __future__ import annotations

import functools
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest
from fast_equal import same

from coordination.brain import mates, playbook_brain
from coordination.fast import assignment as f_assign
from coordination.fast import chase_time as f_chase
from coordination.fast import codes, runtime
from coordination.fast import deciders as f_dec
from coordination.fast import messages as f_msg
from coordination.fast import roles as f_roles
from coordination.fast import send_policy as f_send
from coordination.fast import situational as f_sit
from coordination.fast import team_ball as f_ball
from coordination.fast import teammates as f_mates
from coordination.messages import Decoder, encode

SCENARIOS = sorted((Path(__file__).resolve().parents[3] / "scenarios").glob("*.yaml"))
SECONDS = 30.0
PER_FUNCTION = 400  # calls checked per function and scenario, spread over the match
# The functions PlaybookBrain calls by the names it imported them under.
RECORDED = (
    "chase_time", "is_lined_up", "decide_defender", "incumbent_claim", "assign_min_distance",
    "fuse", "field_player_may_chase", "goalie_should_chase", "fail_safe_should_chase",
    "outside_circle", "push_out_of_rect", "comm_breakdown", "update_kickoff_hold",
    "takeover_held", "resumes_claim", "budget_pace_s", "keep_alive_s", "dead_period_s",
    "reported_ball", "predicted_pose", "backup_position",
)  # fmt: skip


def _record(monkeypatch, calls):
    def wrap(name, fn):
        @functools.wraps(fn)
        def recorded(*args, **kwargs):
            out = fn(*args, **kwargs)
            calls[name].append((args, kwargs, out))
            return out

        return recorded

    for name in RECORDED:
        monkeypatch.setattr(playbook_brain, name, wrap(name, getattr(playbook_brain, name)))

    def decider(name, **settings):
        return wrap(("decider", name, tuple(sorted(settings.items()))),
                    playbook_brain.configured_decider.__wrapped__(name, **settings))  # fmt: skip

    decider.__wrapped__ = playbook_brain.configured_decider
    monkeypatch.setattr(playbook_brain, "configured_decider", decider)
    monkeypatch.setattr(playbook_brain, "get_send_policy",
                        lambda name: wrap(("policy", name), _policy(name)))  # fmt: skip
    predicted = mates.Heard.predicted
    monkeypatch.setattr(mates.Heard, "predicted", wrap("predicted", predicted))
    message = playbook_brain.PlaybookBrain.message
    monkeypatch.setattr(playbook_brain.PlaybookBrain, "message", wrap("message", message))


def _policy(name):
    from coordination.send_policy import get_send_policy

    return get_send_policy(name)


def _play(path, monkeypatch):
    from coordination.sim.match import Match
    from coordination.sim.reference import reference_path
    from coordination.sim.scenario import load

    calls: dict = defaultdict(list)
    # The reference brain plays (the match's default is the compiled one), so that its every
    # call of a mirrored function is recorded.
    with monkeypatch.context() as m, reference_path():
        _record(m, calls)
        match = Match(load(path).with_minutes(SECONDS / 60.0).with_seed(8))
        match.reset()
        while not match.step():
            pass
    return calls


@functools.cache
def _field(field):
    return f_sit.pack_field(field)


_ROLES: dict[str, int] = {}


def _role(name: str) -> int:
    return _ROLES.setdefault(name, len(_ROLES))


def _ball(ball):
    return (False, 0.0, 0.0) if ball is None else (True, *ball)


def _fast_call(name, args, kw):
    """The compiled copy's answer to the reference call ``name(*args, **kw)``, in the
    reference's terms."""
    if isinstance(name, tuple) and name[0] == "decider":
        me, mates_ = args
        return f_dec.decide(f_dec.pack_decider(name[1], **dict(name[2])), f_dec.pack_candidate(me),
                            f_dec.pack_candidates(mates_), kw["was_chasing"],
                            f_roles.pack_thresholds(kw["thresholds"]))  # fmt: skip
    if isinstance(name, tuple) and name[0] == "policy":
        i, p = args
        empty = np.zeros(f_send.N_SAID)
        send, _ = f_send.send(
            codes.POLICY_CODES[name[1]], i.now, np.array(i.sent_at, dtype=np.float64),
            i.last is not None, f_send.pack_said(i.last, _role) if i.last else empty,
            f_send.pack_said(i.current, _role), i.conflict, float(i.budget_left),
            float(i.seconds_left), i.senders, i.min_interval_s, f_send.pack_send_params(p),
        )  # fmt: skip
        return ("verdict", send)
    return _FAST[name](*args, **kw)


def _assign(robots, slots, *, stay, stay_bonus_m):
    numbers = np.array(list(robots), dtype=np.int64)
    out = f_assign.assign_min_distance(
        numbers, np.array([robots[n] for n in numbers], dtype=np.float64).reshape(-1, 2),
        np.array(slots, dtype=np.float64).reshape(-1, 2),
        np.array([stay.get(int(n), -1) for n in numbers], dtype=np.int64), stay_bonus_m,
    )  # fmt: skip
    return {int(n): int(c) for n, c in zip(numbers, out, strict=True) if c >= 0}


def _fuse(sightings, params):
    found, x, y, age, sigma, kept = f_ball.fuse(
        f_ball.pack_sightings(sightings), f_ball.pack_team_ball_params(params)
    )
    numbers = tuple(sorted(s.player_number for s, k in zip(sightings, kept, strict=True) if k))
    return ((x, y), age, sigma, numbers) if found else None


def _predicted(heard, now, ball, **kw):
    known, bx, by = _ball(ball)
    r = f_chase.pack_robot_config(kw["robot"])
    q = f_mates.pack_prediction_params(kw["params"])
    x, y, ct, dist, sigma, bonus, age, d_goal = f_mates.heard_predicted(
        f_msg.pack_message(heard.msg), heard.at, heard.called_at, now, known, bx, by,
        *kw["opponent_goal"], *kw["own_goal"], r, q, kw["lined_up_bonus_s"],
    )  # fmt: skip
    bx_, by_, ct0, dist0, age0, goal0, x0, y0 = f_mates.heard(
        f_msg.pack_message(heard.msg), heard.at, heard.called_at
    )
    return ((x, y), (ct, dist, sigma, bonus, age), d_goal,
            ((bx_, by_), (ct0, dist0, age0), goal0, (x0, y0)))  # fmt: skip


def _as_reference(name, out, args):
    """The reference's answer in the compiled copy's terms."""
    if name == "fuse":
        return None if out is None else (out.position, out.age_s, out.sigma_m, out.contributors)
    if name == "update_kickoff_hold":
        return (out.holding, codes.HOLD_ENDED_CODES[out.ended_by])
    if name == "reported_ball":
        return _ball(out)
    if name == "predicted":
        h = args[0]
        c, hc = out.chaser, h.chaser
        return (out.position, (c.chase_time, c.ball_distance, c.chase_sigma, c.lined_up_bonus,
                               c.claim_age), out.defender.distance_to_own_goal,
                (h.ball, (hc.chase_time, hc.ball_distance, hc.claim_age),
                 h.defender.distance_to_own_goal, h.position))  # fmt: skip
    if isinstance(name, tuple) and name[0] == "policy":
        return ("verdict", out.send)
    return out


_FAST = {
    "chase_time": lambda pose, ball, goal, *, fallen, ball_frames_seen, config, params: (
        f_chase.chase_time(*pose, *ball, *goal, fallen, ball_frames_seen,
                           f_chase.pack_robot_config(config), f_chase.pack_chase_params(params))
    ),
    "is_lined_up": lambda xy, ball, goal, tol: f_chase.is_lined_up(*xy, *ball, *goal, tol),
    "decide_defender": lambda me, pool, *, was_defending, thresholds: f_roles.decide_defender(
        me.player_number, me.distance_to_own_goal,
        f_roles.pack_claims((d.player_number, d.distance_to_own_goal, d.claims_defender)
                            for d in pool),
        was_defending, f_roles.pack_thresholds(thresholds)),
    "incumbent_claim": lambda n, v, others, *, holding, thresholds: f_roles.incumbent_claim(
        n, v, f_roles.pack_claims(others), holding, f_roles.pack_thresholds(thresholds)),
    "assign_min_distance": _assign,
    "fuse": _fuse,
    "field_player_may_chase": lambda ball, field: f_sit.field_player_may_chase(
        *ball, _field(field)),
    "goalie_should_chase": lambda ball, field, *, field_player_claims_chaser: (
        f_sit.goalie_should_chase(*ball, _field(field), field_player_claims_chaser)),
    "fail_safe_should_chase": lambda kind, n, ball, players, field, *, chasing, goalie: (
        f_sit.fail_safe_should_chase(codes.FAIL_SAFE_CODES[kind], n, *ball,
                                     np.array(players, dtype=np.int64), _field(field),
                                     chasing, goalie)),
    "backup_position": lambda n, field: f_sit.backup_position(n, _field(field)),
    "outside_circle": f_sit.outside_circle,
    "push_out_of_rect": runtime.push_out_of_rect,
    "comm_breakdown": f_sit.comm_breakdown,
    "update_kickoff_hold": lambda s, now, *, unexpected_event: f_sit.update_kickoff_hold(
        s.start_s, s.hold_time_s, s.holding, codes.HOLD_ENDED_CODES[s.ended_by], now,
        unexpected_event),
    "takeover_held": lambda since, now, *, claims, called, hold_s: f_dec.takeover_held(
        since, now, claims, called, hold_s),
    "resumes_claim": lambda **kw: f_dec.resumes_claim(
        kw["was_claim"], kw["known"], kw["chase_plan"], kw["now"], kw["live_at"],
        kw["resume_s"]),
    "budget_pace_s": lambda b, s, n: f_send.budget_pace_s(float(b), float(s), n),
    "keep_alive_s": lambda pace, p: f_send.keep_alive_s(pace, f_send.pack_send_params(p)),
    "dead_period_s": f_mates.dead_period_s,
    "reported_ball": lambda m: f_mates.reported_ball(f_msg.pack_message(m)),
    "predicted_pose": lambda m, age: f_mates.predicted_pose(f_msg.pack_message(m), age),
    "predicted": _predicted,
}  # fmt: skip


def _check_round_trip(msg):
    status, heard = f_msg.round_trip(f_msg.pack_message(msg))
    decoded = Decoder().decode(encode(msg), team=msg.team)
    assert status == f_msg.WIRE_OK and decoded is not None
    assert same(tuple(heard), tuple(f_msg.pack_message(decoded))), msg


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_recorded_calls_of_every_shipped_scenario(path, monkeypatch):
    calls = _play(path, monkeypatch)
    assert calls["chase_time"] and calls["predicted"] and calls["message"]
    for name, recorded in calls.items():
        step = max(1, len(recorded) // PER_FUNCTION)
        for args, kw, out in recorded[::step]:
            if name == "message":
                _check_round_trip(out)
                continue
            got = _fast_call(name, args, kw)
            want = _as_reference(name, out, args)
            assert same(got, want), (path.stem, name, args, kw, want, got)
