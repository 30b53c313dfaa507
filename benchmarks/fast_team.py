"""The compiled team-play kernels of ``coordination.fast`` (issue #16): their cold compile
time (every kernel compiled once, into an empty numba cache), the time to load them from the
cache, and per kernel the cost of one call from Python against its reference.

    python benchmarks/fast_team.py [--calls N]

Prints the cold and cached warm-up wall times (each in a fresh interpreter), then per kernel
microseconds per call, compiled and reference. A call from Python costs what numba's
dispatch costs; the kernels are meant to be called from other kernels (the compiled brain),
where that cost is gone.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if sys.path and os.path.abspath(sys.path[0]) == os.path.dirname(os.path.abspath(__file__)):
    sys.path.pop(0)
sys.path.insert(0, REPO)


def cases():
    """(name, compiled call, reference call): one typical call of every kernel."""
    import numpy as np

    from coordination import (
        assignment,
        chase_time,
        deciders,
        roles,
        send_policy,
        situational,
        team_ball,
        teammates,
    )
    from coordination.brain.mates import Heard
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
    from coordination.messages import Decoder, TeamMessage, encode
    from playbook.field import FIELDS
    from playbook.runtime import push_out_of_rect

    field = FIELDS["spl"]
    fp = f_sit.pack_field(field)
    rc, cp = chase_time.RobotConfig(), chase_time.ChaseTimeParams()
    r, c = f_chase.pack_robot_config(rc), f_chase.pack_chase_params(cp)
    th = roles.DEFAULT_CHASER_THRESHOLDS
    t = f_roles.pack_thresholds(th)
    me = roles.Candidate(3, 2.0, True, 1.0, 0.2, 0.0, 4.0)
    mates = [roles.Candidate(n, 1.0 + n, n % 2 == 0, 2.0, 0.3, 1.0, 3.0) for n in (2, 4, 5)]
    m, ms = f_dec.pack_candidate(me), f_dec.pack_candidates(mates)
    claims = [(2, 1.0, False), (4, 2.0, True)]
    ca = f_roles.pack_claims(claims)
    robots = {n: (0.5 * n - 2.0, 0.3 * n) for n in (2, 3, 4, 5)}
    slots = [(-3.0, 0.0), (-1.0, 1.5), (1.0, -1.5), (2.0, 0.0)]
    nums = np.array(list(robots), dtype=np.int64)
    pos, sl = np.array(list(robots.values())), np.array(slots)
    stay = np.array([0, 1, -1, 3], dtype=np.int64)
    msg = TeamMessage(4, 1, (1.0, 0.5, 0.3), (0.8, -0.2), 0.4, True, 3.0, 5.0, "DEFENDER",
                      True, False, 9, (1.5, 0.0), 0.3, True, 1)  # fmt: skip
    mp = f_msg.pack_message(msg)
    pp = teammates.PredictionParams()
    q = f_mates.pack_prediction_params(pp)
    h = Heard(msg, 10.0, 9.0)
    kw = dict(opponent_goal=(4.5, 0.0), own_goal=(-4.5, 0.0), robot=rc, params=pp,
              lined_up_bonus_s=1.0)  # fmt: skip
    sights = [team_ball.Sighting(n, (1.0 + 0.1 * n, 0.0), 0.2 * n, 2.0) for n in (2, 3, 4)]
    bp = team_ball.TeamBallParams()
    sa, bpp = f_ball.pack_sightings(sights), f_ball.pack_team_ball_params(bp)
    said = send_policy.Said("CHASER", True, 0, (1.0, 0.0), (0.0, 0.0))
    inputs = send_policy.SendInputs(20.0, (15.0, 18.0), said, said, False, 800.0, 400.0, 5,
                                    1 / 6)  # fmt: skip
    sp = send_policy.SendParams()
    spp, sd = f_send.pack_send_params(sp), f_send.pack_said(said, lambda s: 1)
    sent = np.array(inputs.sent_at)
    players = np.array([2, 3, 4], dtype=np.int64)
    box = field.region("own_goal_box")
    yield (
        "chase_time",
        lambda: f_chase.chase_time(0.0, 0.0, 0.1, 1.0, 0.5, 4.5, 0.0, False, 5, r, c),
        lambda: chase_time.chase_time(
            (0.0, 0.0, 0.1),
            (1.0, 0.5),
            (4.5, 0.0),
            fallen=False,
            ball_frames_seen=5,
            config=rc,
            params=cp,
        ),
    )
    yield (
        "is_lined_up",
        lambda: f_chase.is_lined_up(0.0, 0.0, 1.0, 0.5, 4.5, 0.0, 0.3),
        lambda: chase_time.is_lined_up((0.0, 0.0), (1.0, 0.5), (4.5, 0.0), 0.3),
    )
    for name in deciders.DECIDERS:
        dp, ref = f_dec.pack_decider(name), deciders.configured_decider(name)
        yield (
            f"decide[{name}]",
            lambda dp=dp: f_dec.decide(dp, m, ms, True, t),
            lambda ref=ref: ref(me, mates, was_chasing=True, thresholds=th),
        )
    yield (
        "takeover_held",
        lambda: f_dec.takeover_held(math.inf, 3.0, True, True, 1.0),
        lambda: deciders.takeover_held(math.inf, 3.0, claims=True, called=True, hold_s=1.0),
    )
    yield (
        "resumes_claim",
        lambda: f_dec.resumes_claim(True, True, False, 3.0, 2.0, 1.0),
        lambda: deciders.resumes_claim(
            was_claim=True, known=True, chase_plan=False, now=3.0, live_at=2.0, resume_s=1.0
        ),
    )
    yield (
        "decide_defender",
        lambda: f_roles.decide_defender(3, 2.0, ca, False, t),
        lambda: roles.decide_defender(
            roles.DefenderCandidate(3, 2.0, False),
            [roles.DefenderCandidate(*x) for x in claims],
            was_defending=False,
            thresholds=th,
        ),
    )
    yield (
        "incumbent_claim",
        lambda: f_roles.incumbent_claim(3, 2.0, ca, False, t),
        lambda: roles.incumbent_claim(3, 2.0, claims, holding=False, thresholds=th),
    )
    yield (
        "goalie_should_chase",
        lambda: f_sit.goalie_should_chase(-4.0, 0.2, fp, False, 0.5),
        lambda: situational.goalie_should_chase(
            (-4.0, 0.2), field, field_player_claims_chaser=False
        ),
    )
    yield (
        "field_player_may_chase",
        lambda: f_sit.field_player_may_chase(-4.0, 0.2, fp),
        lambda: situational.field_player_may_chase((-4.0, 0.2), field),
    )
    for kind in situational.FAIL_SAFES:
        code = codes.FAIL_SAFE_CODES[kind]
        yield (
            f"fail_safe_should_chase[{kind}]",
            lambda code=code: f_sit.fail_safe_should_chase(
                code, 3, -2.0, 1.0, players, fp, False, True
            ),
            lambda kind=kind: situational.fail_safe_should_chase(
                kind, 3, (-2.0, 1.0), [2, 3, 4], field, chasing=False, goalie=True
            ),
        )
    yield (
        "backup_position",
        lambda: f_sit.backup_position(3, fp),
        lambda: situational.backup_position(3, field),
    )
    yield (
        "outside_circle",
        lambda: f_sit.outside_circle(0.1, 0.2, 0.85),
        lambda: situational.outside_circle(0.1, 0.2, 0.85),
    )
    yield (
        "comm_breakdown",
        lambda: f_sit.comm_breakdown(2.0, 5.0),
        lambda: situational.comm_breakdown(2.0, 5.0),
    )
    hold = situational.KickoffHold(0.0, 10.0)
    yield (
        "update_kickoff_hold",
        lambda: f_sit.update_kickoff_hold(0.0, 10.0, True, 0, 3.0, False),
        lambda: situational.update_kickoff_hold(hold, 3.0, unexpected_event=False),
    )
    yield (
        "push_out_of_rect",
        lambda: runtime.push_out_of_rect(
            -4.3, 0.1, box.x_min, box.y_min, box.x_max, box.y_max, 0.05
        ),
        lambda: push_out_of_rect(-4.3, 0.1, box.x_min, box.y_min, box.x_max, box.y_max, 0.05),
    )
    yield (
        "assign_min_distance",
        lambda: f_assign.assign_min_distance(nums, pos, sl, stay, 0.3),
        lambda: assignment.assign_min_distance(
            robots, slots, stay={2: 0, 3: 1, 5: 3}, stay_bonus_m=0.3
        ),
    )
    yield ("heard", lambda: f_mates.heard(mp, 10.0, 9.0), lambda: Heard(msg, 10.0, 9.0))
    yield (
        "heard_predicted",
        lambda: f_mates.heard_predicted(
            mp, 10.0, 9.0, 11.0, True, 1.0, 0.0, 4.5, 0.0, -4.5, 0.0, r, q, 1.0
        ),
        lambda: (lambda p: (p.position, p.chaser, p.defender))(h.predicted(11.0, (1.0, 0.0), **kw)),
    )
    yield (
        "predict",
        lambda: f_mates.predict(mp, 10.0, 11.0, True, 1.0, 0.0, 4.5, 0.0, r, q),
        lambda: teammates.predict(
            msg, 10.0, 11.0, ball=(1.0, 0.0), opponent_goal=(4.5, 0.0), robot=rc, params=pp
        ),
    )
    yield ("reported_ball", lambda: f_mates.reported_ball(mp), lambda: teammates.reported_ball(msg))
    yield (
        "dead_period_s",
        lambda: f_mates.dead_period_s(4.5, 3.0),
        lambda: teammates.dead_period_s(4.5, 3.0),
    )
    yield ("fuse", lambda: f_ball.fuse(sa, bpp), lambda: team_ball.fuse(sights, bp))
    for name in send_policy.SEND_POLICIES:
        code, pol = codes.POLICY_CODES[name], send_policy.get_send_policy(name)
        yield (
            f"send[{name}]",
            lambda code=code: f_send.send(
                code, 20.0, sent, True, sd, sd, False, 800.0, 400.0, 5, 1 / 6, spp
            ),
            lambda pol=pol: pol(inputs, sp).send,
        )
    yield (
        "budget_pace_s",
        lambda: f_send.budget_pace_s(800.0, 400.0, 5),
        lambda: send_policy.budget_pace_s(800.0, 400.0, 5),
    )
    yield (
        "keep_alive_s",
        lambda: f_send.keep_alive_s(2.5, spp),
        lambda: send_policy.keep_alive_s(2.5, sp),
    )
    yield ("round_trip", lambda: f_msg.round_trip(mp),
           lambda: Decoder().decode(encode(msg), team=1))  # fmt: skip


def warm_up() -> None:
    """Call every kernel once (compiling it, or loading it from the cache)."""
    for _, fast, _ in cases():
        fast()


def _timed_child(cache_dir: str) -> float:
    """The warm-up's wall time in a fresh interpreter whose numba cache is ``cache_dir``."""
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, os.path.abspath(__file__), "--warm-up-only"],
                         env=env, check=True, capture_output=True, text=True)  # fmt: skip
    return float(out.stdout.strip().splitlines()[-1])


def _per_call_us(fn, calls: int) -> float:
    t = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - t) / calls * 1e6


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=2000, help="calls per kernel for the timings")
    ap.add_argument("--warm-up-only", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.warm_up_only:
        t = time.perf_counter()
        warm_up()
        print(time.perf_counter() - t)
        return 0
    with tempfile.TemporaryDirectory() as cache:
        cold = _timed_child(cache)
        warm = _timed_child(cache)
    print(f"warm-up of every kernel: cold compile {cold:.2f} s, from the cache {warm:.2f} s")
    warm_up()
    print(f"{'kernel':32s} {'compiled us':>12s} {'reference us':>13s}")
    for name, fast, ref in cases():
        print(f"{name:32s} {_per_call_us(fast, args.calls):12.2f} "
              f"{_per_call_us(ref, args.calls):13.2f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
