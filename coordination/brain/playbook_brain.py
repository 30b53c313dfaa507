"""``PlaybookBrain``: one robot's team decisions, from its own world model and the messages
delivered to it, made with the same pure functions the simulator and a real robot call
(``coordination``) and the team's playbook.

Per decision frame a ``PlaybookBrain``:

1. takes the messages delivered to it through its ``Decoder`` (the trust boundary);
2. chooses the ball it believes in: its own estimate while it is fresh, else the freshest
   teammate report or (``team_ball``) the ball fused from the reports
   (``coordination.team_ball``); "ball lost" counts its own and reported sightings (seed
   4.2.2, Finder); it predicts every teammate that still counts forward from its last
   message (``coordination.teammates``);
3. asks the playbook for the formation and its slots (``PlaybookSource.plan``; from the
   library, ``playbook.evaluate.LazyPlan``: each slot's target worked out only when needed);
4. decides its slot: in a ``chase_time`` formation CHASER by the configured decider on chase
   times, then DEFENDER by distance to own goal (seed 4.2.5), the rest by least distance; in
   other formations every slot by least distance; the goalie by the Goalbox rule; during Kickoff
   Play the set-up roles are held; with no teammate heard for a while, the fail-safe backup
   position (seed 4.2.6), and with the 'zones' fail-safe the ball in its own zone;
5. turns the target into a walk target with the ``BallSkills`` it was given (approaching the
   ball from behind when it chases, or turning on the spot to look for a ball it has lost) and
   asks for a kick when they say it stands at the ball facing the opponent goal.

Whether to send its report is its send policy's answer (``should_send``).

Everything is in the robot's own team frame (+x toward the goal it attacks). A robot never
reads another robot's state: teammates exist for it only as the messages it received.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from coordination.assignment import assign_min_distance
from coordination.brain.config import BrainConfig
from coordination.brain.frame import Decision, GameInfo, Perceived, Point, Pose
from coordination.brain.mates import Heard, Teammates
from coordination.brain.plan import LibraryPlaybook, PlanAnswer, PlaybookSource
from coordination.brain.skills import BallSkills
from coordination.chase_time import chase_time, is_lined_up
from coordination.deciders import (
    INCUMBENT_DEFENDER,
    KEEPS_CLAIM,
    configured_decider,
    resumes_claim,
    takeover_held,
)
from coordination.messages import NO_SLOT, Decoder, TeamMessage
from coordination.roles import Candidate, DefenderCandidate, decide_defender, incumbent_claim
from coordination.send_policy import (
    Said,
    SendInputs,
    budget_pace_s,
    get_send_policy,
    keep_alive_s,
)
from coordination.situational import (
    GOALIE_NEAR_MARGIN_M,
    KickoffHold,
    backup_position,
    comm_breakdown,
    fail_safe_should_chase,
    field_player_may_chase,
    goalie_should_chase,
    outside_circle,
    update_kickoff_hold,
)
from coordination.team_ball import Sighting, fuse
from coordination.teammates import dead_period_s, predicted_pose, reported_ball
from playbook.field import FieldGeometry
from playbook.model import Playbook
from playbook.positions import GOAL_BOX_CLEARANCE
from playbook.runtime import push_out_of_rect
from playbook.situation import Situation

GOALIE = "GOALIE"
BACKUP = "BACKUP"  # the fail-safe role; the wire carries it as OTHER
# A robot that has not decided for this long (s) was off the field (penalised).
RESUME_AFTER_S = 1.0
# A target this close to the ball means "play the ball" (chase): the on-ball slot of a
# chase_time formation, a ball_offset sub-role with no offset.
ON_BALL_M = 0.05


class _Frame:
    """One decision frame's inputs, worked out once (a plain slotted record: one is made per
    robot per frame). ``known``: some sighting, own or reported, stands behind ``ball``."""

    __slots__ = ("p", "g", "plan", "ball", "lost_for", "frames", "mates", "known")

    def __init__(
        self, p: Perceived, g: GameInfo, plan: PlanAnswer, ball: Point, lost_for: float,
        frames: int, mates: dict[int, Heard],
    ) -> None:  # fmt: skip
        self.p = p
        self.g = g
        self.plan = plan
        self.ball = ball
        self.lost_for = lost_for
        self.frames = frames
        self.mates = mates
        self.known = math.isfinite(lost_for)


class PlaybookBrain:
    """A robot playing its team's playbook.

    ``playbook``: a library ``Playbook`` (wrapped in ``LibraryPlaybook``) or any
    ``PlaybookSource``: the brain asks its playbook for the field, the goalie's number and
    ``plan(situation, formation=None)``, nothing else, so a robot can feed it from the
    exported standalone module instead of the library. ``skills``: how its body plays the
    ball (``BallSkills``)."""

    def __init__(
        self,
        team: int,
        number: int,
        playbook: Playbook | PlaybookSource,
        config: BrainConfig | None = None,
        *,
        skills: BallSkills,
    ) -> None:
        self.team = team
        self.skills = skills
        self.number = number
        self.playbook: PlaybookSource = (
            LibraryPlaybook(playbook) if isinstance(playbook, Playbook) else playbook
        )
        self.field: FieldGeometry = self.playbook.field
        self.config = config if config is not None else BrainConfig()
        # The goalie's number, when the playbook plans a goalie.
        self._goalie = self.playbook.goalie_number
        self.is_goalie = number == self._goalie
        self._decider = configured_decider(
            self.config.decider, handover_margin_s=self.config.handover_margin_s,
            handover_ratio=self.config.handover_ratio, claim_hold_s=self.config.claim_hold_s,
            claim_order_s=self.config.claim_order_s,
        )  # fmt: skip
        self._incumbent_defender = self.config.decider in INCUMBENT_DEFENDER
        self._keeps_claim = self.config.decider in KEEPS_CLAIM
        self._claim = False  # it holds the on-ball slot of a chase_time formation
        self._was_claim = False  # it called the ball after its last decision
        self._claim_since = math.inf  # when its current call began
        self._takeover_since = math.inf  # since when the decider has said "take it over"
        self._claim_live_at = -math.inf  # when it last held the ball slot of a chase_time plan
        self._decided_at = math.inf  # when it last decided
        self._send_policy = get_send_policy(self.config.send_policy)
        self._sent: TeamMessage | None = None  # the last message sent, and when (below)
        self._sent_at: tuple[float, ...] = ()
        self._slot = NO_SLOT  # the plan slot index it holds, as reported
        self._debounce_plan: tuple[str, int] = ("", 0)
        self._debounce_to = NO_SLOT
        self._debounce_since = 0.0
        self._lined_up = False
        self.decoder = Decoder()
        self.mates = Teammates(number)
        self._sequence = 0
        self._chase_time = math.inf  # as last decided, and reported
        self._role = "NONE"
        self._chasing = False
        self._slot_key: tuple[str, int, int] = ("", 0, 0)
        self._slot_pool: tuple[int, ...] = ()
        self._slot_index = -1
        self._slot_since = -math.inf
        self._hold: KickoffHold | None = None
        self._hold_role = ""
        self._hold_rank = 0  # which of the set-up formation's slots of that role it had
        self._hold_formation = ""
        self._setup_rank = 0
        self._was_playing = False
        self._formation = ""  # the formation in play, after debouncing
        self._candidate = ""
        self._candidate_since = 0.0
        self._last_slot: tuple[str, int] = ("", -1)
        self._in_defender_slot = False
        self.last: Decision | None = None
        hl = self.field.half_length
        self._opp_goal = (hl, 0.0)
        self._own_goal = (-hl, 0.0)
        self._box = self.field.region("own_goal_box")
        self._active: frozenset[int] | None = None
        self._field_players = 1
        self._goalie_active = False

    # -- messages -------------------------------------------------------------------------------

    def hear(self, messages: Iterable[TeamMessage | None], now: float) -> None:
        """Take the messages delivered this frame, already decoded (None: a packet the decoder
        refused)."""
        self.mates.hear(messages, now)

    def hear_packets(self, packets: Iterable[bytes], now: float) -> None:
        """Decode raw packets with this robot's own decoder, then ``hear`` them."""
        self.hear((self.decoder.decode(p, team=self.team) for p in packets), now)

    def message(self, p: Perceived, now: float) -> TeamMessage:
        """This robot's report, as it stands after its last decision."""
        d = self.last
        x, y, th = p.pose
        seen = math.isfinite(p.ball_age)
        if seen:
            dx, dy = p.ball[0] - x, p.ball[1] - y
            c, s = math.cos(th), math.sin(th)
            rel = (c * dx + s * dy, -s * dx + c * dy)
        else:
            rel = (0.0, 0.0)
        self._sequence = (self._sequence + 1) % 0x10000
        return TeamMessage(
            player_number=self.number,
            team=self.team,
            pose_field=p.pose,
            ball_relative=rel,
            ball_age_s=p.ball_age,
            ball_seen=seen,
            chase_time_s=self._chase_time,
            distance_to_own_goal_m=math.dist((x, y), self._own_goal),
            role=d.role if d is not None else "NONE",
            calling=self._calls(d),
            fallen=p.fallen,
            sequence=self._sequence,
            target_field=d.target[:2] if d is not None else None,
            walk_speed_mps=self.config.robot.forward_speed_mps if d is not None else 0.0,
            lined_up=self._lined_up,
            slot=self._slot,
        )

    def _calls(self, d: Decision | None) -> bool:
        """Whether it calls the ball: it plays it, or (a team that keeps the claim) it holds
        the CHASER slot while the ball is where it may not play it."""
        if d is None:
            return False
        return d.chasing or (self._keeps_claim and self._claim)

    def sent(self, msg: TeamMessage, now: float) -> None:
        """``msg`` left this robot at ``now``: what teammates now believe of it."""
        self._sent = msg
        self._sent_at = (*self._sent_at[-(self.config.send.window - 1) :], now)

    def _dead_period(self, g: GameInfo) -> float:
        """The dead period at the budget's pace (``coordination.teammates.dead_period_s``):
        the base, or two keep-alive intervals of the event policy when those are longer."""
        pace = budget_pace_s(g.budget_left, g.seconds_left, len(g.active))
        return dead_period_s(self.config.mate_timeout_s, keep_alive_s(pace, self.config.send))

    def should_send(self, p: Perceived, g: GameInfo) -> bool:
        """The send policy's verdict: has this robot something to say now (or is its
        keep-alive due), within the team's budget as the game controller reports it?"""
        d = self.last
        if d is None:
            return False
        x, y, _ = p.pose
        ball = p.ball if math.isfinite(p.ball_age) else None
        current = Said(d.role, self._calls(d), self._slot, ball, (x, y))
        last = None
        if self._sent is not None:
            m = self._sent
            since = g.now - self._sent_at[-1]
            last = Said(m.role, m.calling, m.slot, reported_ball(m), predicted_pose(m, since)[:2])
        since_sent = self._sent_at[-1] if self._sent_at else -math.inf
        conflict = self._calls(d) and any(
            h.msg.calling and h.at > since_sent
            for h in self.mates.recent(g.now, g.active, self._dead_period(g)).values()
        )
        inputs = SendInputs(
            now=g.now, sent_at=self._sent_at, last=last, current=current, conflict=conflict,
            budget_left=g.budget_left, seconds_left=g.seconds_left,
            senders=max(1, len(g.active)), min_interval_s=1.0 / self.config.send_rate_hz,
        )  # fmt: skip
        return self._send_policy(inputs, self.config.send).send

    # -- the ball -------------------------------------------------------------------------------

    def _belief(self, p: Perceived, mates: dict[int, Heard], now: float) -> tuple[
        Point, float, int
    ]:  # fmt: skip
        """(ball, ball_lost_for, frames): the ball this robot plays by, seconds since anyone
        it knows of saw it, and the sighting frames behind it (0 for a reported ball)."""
        reported_age = math.inf
        reported: Point | None = None
        for h in mates.values():
            if not h.msg.ball_seen:
                continue
            age = (now - h.at) + h.msg.ball_age_s
            if age < reported_age:
                reported_age, reported = age, h.ball
        lost_for = min(p.ball_age, reported_age)
        if (
            reported is not None
            and p.ball_age > self.config.own_ball_trust_s
            and reported_age < p.ball_age
        ):
            if self.config.team_ball:
                sightings = [
                    Sighting(h.msg.player_number, h.ball, (now - h.at) + h.msg.ball_age_s,
                             math.hypot(*h.msg.ball_relative))
                    for h in mates.values()
                    if h.msg.ball_seen
                ]  # fmt: skip
                fused = fuse(sightings, self.config.ball_fusion)
                if fused is not None:
                    return fused.position, lost_for, 0
            return reported, lost_for, 0
        return p.ball, lost_for, p.ball_frames

    # -- deciding -------------------------------------------------------------------------------

    def decide(self, p: Perceived, g: GameInfo) -> Decision:
        cfg = self.config
        self._was_claim, self._claim = self._calls(self.last), False
        if g.now - self._decided_at > RESUME_AFTER_S:
            # Back from a penalty (or a pause): listen afresh, as at the start, rather than
            # take the silence while away for a breakdown, and claim nothing from before.
            self.mates.last_heard = max(self.mates.last_heard, g.now)
            self._was_claim = self._chasing = False
        self._decided_at = g.now
        if not self._was_claim:
            self._claim_since = math.inf
        elif math.isinf(self._claim_since):
            self._claim_since = g.now
        mates = self.mates.recent(g.now, g.active, self._dead_period(g))
        ball, lost_for, frames = self._belief(p, mates, g.now)
        known = math.isfinite(lost_for)
        if cfg.predict_mates:
            kw = dict(opponent_goal=self._opp_goal, own_goal=self._own_goal, robot=cfg.robot,
                      params=cfg.prediction, lined_up_bonus_s=cfg.chase.lined_up_bonus_s)  # fmt: skip
            target = ball if known else None
            mates = {n: h.predicted(g.now, target, **kw) for n, h in mates.items()}
        self._lined_up = known and is_lined_up(
            p.pose[:2], ball, self._opp_goal, cfg.chase.alignment_tolerance_rad
        )
        self._chase_time = (
            chase_time(
                p.pose, ball, self._opp_goal, fallen=p.fallen, ball_frames_seen=frames,
                config=self.config.robot, params=self.config.chase,
            )
            if math.isfinite(lost_for)
            else math.inf
        )  # fmt: skip
        playing = g.state == "PLAYING"
        active = g.active
        if active is not self._active:
            # Worked out again only when the game controller's list changes.
            self._active = active
            self._field_players = max(sum(1 for n in active if n != self._goalie), 1)
            self._goalie_active = self._goalie is not None and self._goalie in active
        # Positional, in field order: ball_x, ball_y, game_state, field_players,
        # goalie_active, since_kickoff, ball_lost_for, game_time.
        if playing:
            situation = Situation(ball[0], ball[1], g.state, self._field_players,
                                  self._goalie_active, g.since_kickoff, lost_for, g.now)  # fmt: skip
        else:
            situation = Situation(0.0, 0.0, g.state, self._field_players, self._goalie_active,
                                  g.since_kickoff, 0.0, g.now)  # fmt: skip
        plan = self.playbook.plan(situation)
        if playing:
            plan = self._debounced(plan, situation, g.now)
        f = _Frame(p, g, plan, ball, lost_for, frames, mates)
        if g.state == "READY":
            d = self._ready(f)
        elif playing:
            d = self._play(f)
        else:
            d = self._stand(f)
        self._was_playing = playing
        self._role = d.role
        self._chasing = d.chasing
        self.last = d
        return d

    def _debounced(self, plan: PlanAnswer, situation: Situation, now: float) -> PlanAnswer:
        """The formation in play changes once the playbook has answered the new one for
        ``formation_debounce_s``: a ball estimate jittering across a region's edge would
        otherwise flip the formation, and every role with it, frame after frame."""
        chosen = plan.chosen
        if not self._was_playing or not self._formation:
            self._formation, self._candidate = chosen, chosen
            return plan
        if chosen != self._candidate:
            self._candidate, self._candidate_since = chosen, now
        if chosen != self._formation and (
            now - self._candidate_since >= self.config.formation_debounce_s
        ):
            self._formation = chosen
        if self._formation == chosen:
            return plan
        return self.playbook.plan(situation, formation=self._formation)

    def _stand(self, f: _Frame) -> Decision:
        """INITIAL, SET and FINISHED: stand where it is, keeping the role it set up in."""
        sub = self.last.sub_role if self.last is not None else ""
        return Decision(f.p.pose, self._role, sub, f.plan.name, False, False, False,
                        f.ball, f.lost_for, self._chase_time)  # fmt: skip

    def _ready(self, f: _Frame) -> Decision:
        """Walk to the kick-off set-up: the formation's slots by least distance, kept legal
        (own half; outside the centre circle when the opponent kicks off)."""
        t = f.plan.goalie_target() if self.is_goalie else None
        if t is None:
            index = self._share_out(f, f.mates, first=0)
            t = f.plan.target(index)
            self._setup_rank = _rank(f.plan.roles, index)
            self._slot = index
        x, y = min(t.x, -0.3), t.y
        if not f.g.kickoff_ours:
            x, y = outside_circle(x, y, self.field.centre_circle_diameter / 2.0 + 0.2)
        return Decision((x, y, t.heading), t.role, t.sub_role, f.plan.name, False, False,
                        False, f.ball, f.lost_for, self._chase_time)  # fmt: skip

    def _play(self, f: _Frame) -> Decision:
        """PLAYING: choose what to do (goalie, fail-safe or a formation slot), then how to
        walk: onto the ball from behind when chasing, kept legal around the kick-off."""
        cfg, g, p, ball = self.config, f.g, f.p, f.ball
        form = f.plan
        if not self._was_playing:
            # Play starts: the roles just set up are held for the formation's hold time.
            self._hold = KickoffHold(g.now, form.hold) if form.hold > 0 else None
            self._hold_role = self._role
            self._hold_rank = self._setup_rank
            self._hold_formation = form.name
        if self._hold is not None:
            self._hold = update_kickoff_hold(self._hold, g.now, unexpected_event=g.unexpected)
        backup = False
        if self.is_goalie:
            target, role, sub, chasing = self._as_goalie(f)
        elif self._silent(g) and not self._alone(g):
            backup = True
            target, role, sub, chasing = self._as_backup(f)
        else:
            target, role, sub, chasing = self._in_slot(f)
            if chasing and self._goalie_calls(f):
                chasing = False  # the goalie calls off a field player in its own area
                target = self._outside_box(*p.pose)
        kick = False
        if chasing:
            target = self.skills.approach(p.pose, ball, self._opp_goal)
            kick = self.skills.ready_to_kick(p.pose, ball, self._opp_goal)
            if not self.is_goalie:
                target = self._outside_box(*target)
            if f.lost_for > cfg.search_after_s:
                target = self.skills.search_turn(p.pose)  # the ball is not where it was last seen
        if (
            not g.kickoff_ours
            and g.since_kickoff < cfg.kickoff_circle_s
            and math.hypot(ball[0], ball[1]) < 0.2
        ):
            radius = self.field.centre_circle_diameter / 2.0 + 0.1
            x, y = outside_circle(target[0], target[1], radius)
            target = (x, y, target[2])
            kick = False
        return Decision(target, role, sub, form.name, chasing, kick, backup, ball,
                        f.lost_for, self._chase_time)  # fmt: skip

    def _as_goalie(self, f: _Frame) -> tuple[Pose, str, str, bool]:
        """The goalie's slot target, and whether it chases by the Goalbox rule."""
        ball = f.ball
        others_call = any(h.msg.calling for h in f.mates.values())
        chasing = f.known and (
            goalie_should_chase(ball, self.field, field_player_claims_chaser=others_call)
            # Once on the ball the goalie sees it out of its area rather than dither at the
            # box's edge (field players defer to its call in that area).
            or (self._chasing and self._box.contains(ball[0], ball[1], GOALIE_NEAR_MARGIN_M))
        )
        t = f.plan.goalie_target()
        if t is None:  # the formation plans no goalie: guard the goal line
            return (-self.field.half_length + 0.3, 0.0, 0.0), GOALIE, "", chasing
        return (t.x, t.y, t.heading), GOALIE, t.sub_role, chasing

    def _as_backup(self, f: _Frame) -> tuple[Pose, str, str, bool]:
        """The fail-safe: this player number's backup position, clearing the back third
        ('seed') or its zone ('zones')."""
        self._last_slot = ("", -1)
        self._slot = NO_SLOT
        bx, by = backup_position(self.number, self.field)
        field_players = [n for n in f.g.active if n != self._goalie]
        # The owner of a ball it has lost looks for it on the spot (the chaser's search turn,
        # below), rather than walk back to its backup position facing away: with nobody to
        # hear from, nobody else goes (total-breakdown, 10 min, seeds 4-9: one chaser 0.80
        # -> 0.92 on the mean, 0.70 -> 0.91 on the worst seed).
        chasing = f.known and fail_safe_should_chase(
            self.config.fail_safe, self.number, f.ball, field_players, self.field,
            chasing=self._chasing, goalie=self._goalie_active,
        )  # fmt: skip
        return (bx, by, math.atan2(f.ball[1] - by, f.ball[0] - bx)), BACKUP, "", chasing

    def _in_slot(self, f: _Frame) -> tuple[Pose, str, str, bool]:
        """A formation slot's target; the robot chases when that target is the ball."""
        index = self._debounced_slot(f, self._field_slot(f))
        self._last_slot = (f.plan.assign, index)
        self._slot = index
        t = f.plan.target(index)
        on_ball = math.hypot(t.x - f.ball[0], t.y - f.ball[1]) < ON_BALL_M
        chasing = f.known and on_ball and field_player_may_chase(f.ball, self.field)
        # Slot 0 of a chase_time formation is the ball's, wherever the playbook puts its
        # target (out of the goal box, say).
        self._claim = f.known and index == 0 and f.plan.assign == "chase_time"
        if self._claim:
            self._claim_live_at = f.g.now
        if self._claim and not chasing:
            return self._outside_box(t.x, t.y, t.heading), t.role, t.sub_role, False
        self._claim = self._claim or self._dormant_claim(f)
        return (t.x, t.y, t.heading), t.role, t.sub_role, chasing

    def _persisting(self, f: _Frame, claims: bool, field_mates: list[Heard]) -> bool:
        """The decider's fresh claim, held back for a keeper team until it has lasted
        ``keeper_takeover_hold_s`` when a teammate calls the ball (``takeover_held``)."""
        if not self._keeps_claim:
            return claims
        called = any(h.msg.calling for h in field_mates)
        self._takeover_since, ok = takeover_held(
            self._takeover_since, f.g.now, claims=claims, called=called,
            hold_s=self.config.keeper_takeover_hold_s,
        )  # fmt: skip
        return ok

    def _dormant_claim(self, f: _Frame) -> bool:
        """A keeper team's chaser calls on through a formation without a ball slot
        (``resumes_claim``)."""
        return self._keeps_claim and resumes_claim(
            was_claim=self._was_claim, known=f.known, chase_plan=f.plan.assign == "chase_time",
            now=f.g.now, live_at=self._claim_live_at, resume_s=self.config.keeper_resume_s,
        )  # fmt: skip

    def _debounced_slot(self, f: _Frame, index: int) -> int:
        """Hysteresis in time on the slots off the ball: in a chase_time formation a robot
        moves from one such slot to another (DEFENDER, ATTACKER, SUPPORTER, ...) once the
        new answer has held for ``role_debounce_s``; the moment after a handover of the ball,
        when the claims are still on their way, would otherwise swap them back and forth.
        Taking or leaving the ball (slot 0) and a new formation are never delayed."""
        held = self._slot
        same_plan = (f.plan.name, len(f.plan.roles)) == self._debounce_plan
        self._debounce_plan = (f.plan.name, len(f.plan.roles))
        if (
            f.plan.assign != "chase_time" or not same_plan or index == 0 or held in (0, NO_SLOT)
            or held >= len(f.plan.roles) or index == held
        ):  # fmt: skip
            self._debounce_to = index
            return index
        if index != self._debounce_to:
            self._debounce_to, self._debounce_since = index, f.g.now
        # A keeper team shares every slot off the ball out among all its field players (six
        # of them in a 7-a-side team): the answer flickers more, so it must hold longer.
        hold = self.config.keeper_debounce_s if self._keeps_claim else self.config.role_debounce_s
        if f.g.now - self._debounce_since >= hold:
            return index
        return held

    def _goalie_calls(self, f: _Frame) -> bool:
        """The goalie's last message calls the ball, and the ball is where the goalie may play
        it (within ``GOALIE_NEAR_MARGIN_M`` of its goal box, by this robot's own estimate):
        the seed's "a goalie can call off a defender". The Goalbox rule's 10 cm band, in
        which both may chase, is for when the call is not heard; the wider zone allows for
        the goalie and this robot seeing the ball in slightly different places."""
        h = f.mates.get(self._goalie) if self._goalie is not None else None
        if h is None or not h.msg.calling:
            return False
        return self._box.contains(f.ball[0], f.ball[1], margin=GOALIE_NEAR_MARGIN_M)

    def _outside_box(self, x: float, y: float, heading: float) -> Pose:
        """A field player's walk target kept out of its own goal box (illegal defender)."""
        b = self._box
        x, y = push_out_of_rect(x, y, b.x_min, b.y_min, b.x_max, b.y_max, GOAL_BOX_CLEARANCE)
        return (x, y, heading)

    def _silent(self, g: GameInfo) -> bool:
        return comm_breakdown(max(0.0, g.now - self.mates.last_heard), self.config.comm_timeout_s)

    def _alone(self, g: GameInfo) -> bool:
        """No teammate on the field: silence is then expected, not a breakdown."""
        return all(n == self.number for n in g.active)

    def _field_slot(self, f: _Frame) -> int:
        """This field player's slot index in the plan."""
        held = self._held_slot(f)
        if held is not None:
            return held
        n_slots = len(f.plan.roles)
        if f.plan.assign != "chase_time":
            return self._share_out(f, f.mates, first=0)
        field_mates = [h for n, h in f.mates.items() if n != self._goalie]
        bonus = self.config.chase.lined_up_bonus_s if self._lined_up else 0.0
        was = self._was_claim if self._keeps_claim else self._chasing
        age = f.g.now - self._claim_since if was else math.inf
        me = Candidate(self.number, self._chase_time, was,
                       _dist(f.p.pose, f.ball) if f.known else math.inf, 0.0, bonus, age)  # fmt: skip
        if self._keeps_claim and self._goalie_calls(f):
            # The goalie plays the ball in its area: the field claim stands still meanwhile
            # (the chase times of a ball being cleared would hand it round for nothing).
            chasing = was and math.isfinite(self._chase_time)
            self._takeover_since = math.inf
        else:
            chasing = self._decider(
                me, [h.chaser for h in field_mates], was_chasing=was,
                thresholds=self.config.chaser_thresholds,
            )  # fmt: skip
            chasing = self._persisting(f, chasing and not was, field_mates) or (chasing and was)
        if (
            chasing
            and f.known
            and (self._keeps_claim or field_player_may_chase(f.ball, self.field))
        ):
            return 0
        if n_slots < 2:
            return 0
        if self._keeps_claim:
            # Every slot off the ball, DEFENDER's too, by least distance with the stay bonus,
            # among all but one caller: while a takeover is heard, the old chaser (the older
            # claim) is about to let go, and counting it out would leave a slot to fill now
            # and one too many a moment later.
            callers = [h for h in field_mates if h.msg.calling]
            keeper = min(callers, key=lambda h: h.chaser.claim_age, default=None)
            pool = {h.msg.player_number: h for h in field_mates if h is not keeper}
            return self._share_out(f, pool, first=1)
        # Only the second slot is the seed's DEFENDER, whatever the roles of the later ones.
        self._in_defender_slot = self._last_slot == ("chase_time", 1)
        me_d = DefenderCandidate(self.number, _dist(f.p.pose, self._own_goal),
                                 self._in_defender_slot)  # fmt: skip
        pool_d = [h.defender for h in field_mates if not h.msg.calling]
        if self._incumbent_defender:
            defending = incumbent_claim(
                me_d.player_number, me_d.distance_to_own_goal,
                [(d.player_number, d.distance_to_own_goal, d.claims_defender) for d in pool_d],
                holding=self._in_defender_slot, thresholds=self.config.defender_thresholds,
            )  # fmt: skip
        else:
            defending = decide_defender(
                me_d, pool_d, was_defending=self._in_defender_slot,
                thresholds=self.config.defender_thresholds,
            )  # fmt: skip
        if defending or n_slots < 3:
            return 1
        # The rest share out the slots after the defender's. The defender slot's holder is,
        # as far as this robot can tell, the DEFENDER-calling teammate nearest the own goal
        # (a formation may have more DEFENDER slots than the defender's, and the wire carries
        # only the role).
        pool = {h.msg.player_number: h for h in field_mates if not h.msg.calling}
        claimers = [
            (h.defender.distance_to_own_goal, n)
            for n, h in pool.items()
            if h.defender.claims_defender
        ]
        if claimers:
            del pool[min(claimers)[1]]
        return self._share_out(f, pool, first=2)

    def _held_slot(self, f: _Frame) -> int | None:
        """During Kickoff Play, the slot of the role this robot set up in: the same role and,
        when the formation has several slots of it, the same one of them (else the first)."""
        hold = self._hold
        if hold is None or not hold.holding or f.plan.name != self._hold_formation:
            return None
        same = [i for i, role in enumerate(f.plan.roles) if role == self._hold_role]
        if not same:
            return None
        return same[self._hold_rank] if self._hold_rank < len(same) else same[0]

    def _share_out(self, f: _Frame, mates: dict[int, Heard], first: int) -> int:
        """This robot's slot among the plan's field slots from ``first`` on, shared out by
        least total distance between it plus ``mates`` (their poses, as reported or predicted)
        and the slots, less the stay bonus for the slot each holds (as it last said).
        Recomputed only every ``reassign_period_s`` unless the formation or the robots change;
        a robot left over takes the last slot."""
        n_slots = len(f.plan.roles)
        pool = tuple(sorted({self.number, *(n for n in mates if n != self._goalie)}))
        key = (f.plan.name, first, n_slots)
        due = f.g.now - self._slot_since >= self.config.reassign_period_s
        if key == self._slot_key and pool == self._slot_pool and not due:
            return self._slot_index
        if n_slots <= first:
            index = n_slots - 1
        elif len(pool) == 1:
            index = first
        else:
            slots = [(t.x, t.y) for t in (f.plan.target(i) for i in range(first, n_slots))]
            robots = {n: mates[n].position for n in pool if n != self.number}
            robots[self.number] = f.p.pose[:2]
            stay = {n: mates[n].msg.slot - first for n in pool if n != self.number}
            stay[self.number] = self._slot - first
            c = self.config
            bonus = c.keeper_stay_bonus_m if self._keeps_claim else c.assign_stay_bonus_m
            mine = assign_min_distance(robots, slots, stay=stay, stay_bonus_m=bonus).get(
                self.number
            )
            index = first + mine if mine is not None else n_slots - 1
        self._slot_key, self._slot_pool = key, pool
        self._slot_index, self._slot_since = index, f.g.now
        return index


def _rank(roles: tuple[str, ...], index: int) -> int:
    """How many slots before ``index`` have the same role."""
    return sum(1 for r in roles[:index] if r == roles[index])


def _dist(pose: Pose, point: Point) -> float:
    return math.hypot(point[0] - pose[0], point[1] - pose[1])
