"""The seed's "rudimentary simulator": put the ball anywhere and see where every robot goes.

``plan_for`` asks the playbook exactly what ``playbook show`` asks it (the same ``evaluate``
on the same ``Situation``), so the table under the field and the robots on it agree with the
command line to the digit. Player numbers are for the picture only: the goalie gets its
number, the field slots the others in order. Which robot really takes which slot is decided at
run time by ``coordination``.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, replace

import viser

from playbook.evaluate import Plan, Target, evaluate
from playbook.model import Playbook
from playbook.situation import GAME_STATES, Situation
from web.editor.drag import Dragger
from web.markers import TEAM, BallMarker, RobotLook, RobotPool, carpet_box
from web.markup import plain
from web.typed import Bound, PairBox

Point = tuple[float, float]
AUTO = "(as the playbook chooses)"
HIGHLIGHT = (255, 255, 0)


@dataclass(frozen=True)
class PreviewSettings:
    ball: Point = (0.0, 0.0)
    strategy: str | None = None  # None: as the playbook chooses
    formation: str | None = None
    players: int = 0  # active field players; 0: all of them
    game_state: str = "PLAYING"
    goalie_active: bool = True

    def fitted(self, pb: Playbook) -> PreviewSettings:
        """The settings with names that no longer exist dropped and the ball on the carpet."""
        c = pb.field.carpet
        return replace(
            self,
            strategy=self.strategy if self.strategy in pb.strategies else None,
            formation=self.formation if self.formation in pb.formations else None,
            players=min(max(self.players, 0), pb.max_field_players),
            ball=(
                min(max(self.ball[0], c.x_min), c.x_max),
                min(max(self.ball[1], c.y_min), c.y_max),
            ),
        )

    def situation(self) -> Situation:
        return Situation(
            self.ball[0],
            self.ball[1],
            game_state=self.game_state,
            field_players=self.players,
            goalie_active=self.goalie_active,
        )


def plan_for(pb: Playbook, settings: PreviewSettings) -> Plan:
    s = settings.fitted(pb)
    return evaluate(pb, s.situation(), strategy=s.strategy, formation=s.formation)


def player_numbers(pb: Playbook, plan: Plan, goalie_active: bool) -> list[int]:
    """A number for each target: the field slots take the non-goalie numbers in order, the
    goalie's target (``evaluate`` puts it last) the goalie's number."""
    form = pb.formations[plan.formation]
    goalie = goalie_active and (form.goalie or pb.goalie) is not None
    field_slots = len(plan.targets) - int(goalie)
    pool = range(1, pb.team_size + field_slots + 2)  # never short, whatever the goalie's number
    numbers = [n for n in pool if n != pb.goalie_number][:field_slots]
    return numbers + ([pb.goalie_number] if goalie else [])


def plan_markdown(plan: Plan, numbers: list[int], ball: Point) -> str:
    """The plan as ``playbook show`` prints it, as a table, under the ball it answers."""
    rows = [
        f"ball ({ball[0]:.3f}, {ball[1]:.3f}): strategy **{plain(plan.strategy)}**, "
        f"formation **{plain(plan.formation)}**",
        "",
        "| # | role | sub-role | x (m) | y (m) | heading |",
        "|---|---|---|---:|---:|---:|",
    ]
    for n, t in zip(numbers, plan.targets, strict=True):
        rows.append(
            f"| {n} | {plain(t.role)} | {plain(t.sub_role)} | {t.x:.3f} | {t.y:.3f} "
            f"| {t.heading:.3f} |"
        )
    return "\n".join(rows)


def robot_looks(
    pb: Playbook, plan: Plan, goalie_active: bool, highlight: str | None = None
) -> list[RobotLook]:
    """A robot per target; the one standing for the sub-role being edited is ringed."""
    numbers = player_numbers(pb, plan, goalie_active)
    return [
        RobotLook(
            t.x,
            t.y,
            t.heading,
            n,
            f"{t.role} · {t.sub_role}",
            TEAM,
            ring=HIGHLIGHT if t.sub_role == highlight else None,
        )  # fmt: skip
        for n, t in zip(numbers, plan.targets, strict=True)
    ]


class PreviewView:
    """The preview's controls, its table, the draggable ball and the robots. One per server,
    shared by every tab."""

    def __init__(
        self,
        server: viser.ViserServer,
        gui: viser.GuiApi,
        dragger: Dragger,
        playbook: Callable[[], Playbook],
    ) -> None:
        self._server = server
        self._playbook = playbook
        self._lock = threading.RLock()
        self.settings = PreviewSettings()
        self.listeners: list[Callable[[PreviewSettings], None]] = []
        self.plan: Plan | None = None
        self.highlight: str | None = None  # the sub-role being edited
        self.snap: Callable[[Point], Point] | None = None  # where a dragged ball lands

        pb = playbook()
        self.ball = BallMarker(server.scene, "/preview/ball", pb.field.ball_diameter)
        # Clicking a robot selects what it stands for (``on_pick`` is the app's).
        self.on_pick: Callable[[str, str, Target], None] | None = None
        self.robots = RobotPool(server.scene, "/preview/robots", self._clicked)
        dragger.attach(self.ball.handle, "ball", self._on_ball_drag)

        self.strategy = gui.add_dropdown("Strategy", (AUTO,), initial_value=AUTO)
        self.formation = gui.add_dropdown("Formation", (AUTO,), initial_value=AUTO)
        self.players = gui.add_slider(
            "Field players", min=1, max=max(pb.max_field_players, 1), step=1,
            initial_value=max(pb.max_field_players, 1),
        )  # fmt: skip
        self.state = gui.add_dropdown("Game state", GAME_STATES, initial_value="PLAYING")
        self.goalie = gui.add_checkbox("Goalie on the field", initial_value=True)
        self.ball_input = PairBox(gui, "Ball (m)", self._ball_bounds, self._from_ball_input)
        self.table = gui.add_markdown("")

        # Callbacks see client=None for the values this view sets itself; only a person's
        # changes are acted on.
        for handle in (self.strategy, self.formation, self.players, self.state, self.goalie):
            handle.on_update(lambda e: e.client is not None and self._from_controls())
        self.refresh()

    # --- settings --------------------------------------------------------------------------

    def update(self, **changes: object) -> None:
        with self._lock:
            self.settings = replace(self.settings, **changes).fitted(self._playbook())  # type: ignore[arg-type]
            self.refresh()
        for listener in list(self.listeners):
            listener(self.settings)

    def _from_controls(self) -> None:
        self.update(
            strategy=None if self.strategy.value == AUTO else self.strategy.value,
            formation=None if self.formation.value == AUTO else self.formation.value,
            players=int(self.players.value),
            game_state=self.state.value,
            goalie_active=bool(self.goalie.value),
        )

    def _ball_bounds(self) -> tuple[Bound, Bound]:
        """The carpet: the field and its border strip, where a dragged ball may go too."""
        c = self._playbook().field.carpet
        return Bound(c.x_min, c.x_max), Bound(c.y_min, c.y_max)

    def _from_ball_input(self, xy: Point) -> None:
        self.update(ball=xy)

    def _clicked(self, index: int) -> None:
        with self._lock:
            plan = self.plan
        if plan is None or index >= len(plan.targets) or self.on_pick is None:
            return
        self.on_pick(plan.strategy, plan.formation, plan.targets[index])

    def _on_ball_drag(self, phase: str, xy: Point) -> None:
        if self.snap is not None:
            xy = self.snap(xy)
        self.update(ball=(round(xy[0], 3), round(xy[1], 3)))

    # --- drawing ---------------------------------------------------------------------------

    def refresh(self) -> None:
        """Redraws from the current playbook and settings (after an edit, too)."""
        with self._lock:
            pb = self._playbook()
            s = self.settings = self.settings.fitted(pb)
            self.plan = plan_for(pb, s)
            with self._server.atomic():
                self._sync_controls(pb, s)
                self.ball.set(*s.ball)
                self.robots.area = carpet_box(pb.field)
                self.robots.show(robot_looks(pb, self.plan, s.goalie_active, self.highlight))
                self.table.content = plan_markdown(
                    self.plan, player_numbers(pb, self.plan, s.goalie_active), s.ball
                )

    def _sync_controls(self, pb: Playbook, s: PreviewSettings) -> None:
        strategies = (AUTO, *pb.strategies)
        if tuple(self.strategy.options) != strategies:
            self.strategy.options = strategies
        self.strategy.value = s.strategy or AUTO
        formations = (AUTO, *pb.formations)
        if tuple(self.formation.options) != formations:
            self.formation.options = formations
        self.formation.value = s.formation or AUTO
        top = max(pb.max_field_players, 1)
        if self.players.max != top:
            self.players.max = top
        self.players.value = s.players or top
        self.state.value = s.game_state
        self.goalie.value = s.goalie_active
        self.ball_input.show(s.ball)

    def hide(self) -> None:
        self.ball.hide()
        self.robots.hide()
