"""Whole-team samples in the editor (HELIOS fedit2's way of drawing a formation).

Put the ball where you want it, drag the robots of the formation the preview shows, and press
*Record team sample*: the ball and every robot go into the formation's ``samples:`` as one
sample (docs/playbook-format.md). The table under the buttons lists every sample, ball and
robots, one row each; pick a row to edit its numbers, move it up or down, delete it, or put
the preview ball on it. A formation without samples is started from what the preview shows:
*Start team samples* makes each robot's sub-role ``{type: team_samples}`` of the formation
and records the first sample where they stand.

The document edits (``start``, ``record``, ``set_value``, ``delete``, ``move``) change the
round-trip document like those of ``web.editor.document``; each is one undo step, and the
file is written by Save as every other edit is. The robots' dragged places are not an edit
until recorded, so a drag costs no rebuild.
"""

from __future__ import annotations

import threading
from collections.abc import MutableMapping
from dataclasses import dataclass, field

import viser
from ruamel.yaml.comments import CommentedMap, CommentedSeq

from playbook.evaluate import Plan
from playbook.positions import Samples
from web.editor import document as docs
from web.editor.drag import Dragger
from web.editor.handles import HandleSet
from web.editor.notes import Notes
from web.editor.preview import PreviewView
from web.editor.state import EditorState
from web.markup import plain
from web.typed import Bound, PairBox

Point = tuple[float, float]
ROBOT_HANDLE = (255, 0, 255)  # magenta: what a drag changes (docs/editor.md)
PLACE = "team"
BALL = "ball"  # the table's ball column in ``set_value``

# --- the document -------------------------------------------------------------------------


def _formation(doc: MutableMapping, formation: str) -> MutableMapping:
    f = docs.table(doc, "formation").get(formation)
    if not isinstance(f, MutableMapping):
        raise docs.EditError(f"unknown formation {formation!r}")
    return f


def _samples(doc: MutableMapping, formation: str) -> CommentedSeq:
    samples = _formation(doc, formation).get("samples")
    if not isinstance(samples, CommentedSeq) or not samples:
        raise docs.EditError(f"formation {formation} has no team samples yet: start them")
    return samples


def rows(doc: MutableMapping, formation: str) -> list[tuple[Point, dict[str, Point]]]:
    """The formation's samples as (ball, sub-role -> point), empty when it has none; entries
    a half-edited document has malformed are left out."""
    try:
        samples = _samples(doc, formation)
    except docs.EditError:
        return []
    out = []
    for s in samples:
        try:
            out.append(
                (docs.pair(s["ball"]), {str(k): docs.pair(v) for k, v in s["positions"].items()})
            )
        except (KeyError, TypeError, ValueError, IndexError, AttributeError):
            continue
    return out


def robots(doc: MutableMapping, formation: str) -> list[str]:
    """The sub-roles the formation's samples place, in the file's order."""
    table = rows(doc, formation)
    return list(table[0][1]) if table else []


def _sample(ball: Point, places: dict[str, Point]) -> CommentedMap:
    positions = docs.flow_map(**{n: docs.flow_pair(p) for n, p in places.items()})
    return docs.flow_map(ball=docs.flow_pair(ball), positions=positions)


def _check_ball(doc: MutableMapping, formation: str, ball: Point, skip: int | None) -> None:
    for i, (b, _) in enumerate(rows(doc, formation)):
        if (
            i != skip
            and docs.num(b[0]) == docs.num(ball[0])
            and docs.num(b[1]) == docs.num(ball[1])
        ):
            raise docs.EditError(
                f"sample {i} has the ball at ({b[0]:.3f}, {b[1]:.3f}) already: edit that row, "
                "or move the ball"
            )


def start(doc: MutableMapping, formation: str, ball: Point, places: dict[str, Point]) -> None:
    """Makes ``places``' sub-roles the formation's team-sampled robots, with one sample."""
    f = _formation(doc, formation)
    if f.get("samples"):
        raise docs.EditError(f"formation {formation} has team samples already")
    if not places:
        raise docs.EditError(f"formation {formation} shows no robots to sample")
    for name in places:
        pos = docs.position(doc, name)  # it must exist
        if pos.get("type") == "team_samples" and pos.get("formation") != formation:
            raise docs.EditError(
                f"{name} stands where formation {pos.get('formation')}'s team samples put it; "
                "a sub-role is in one formation's team samples"
            )
    for name in places:
        docs.table(doc, "sub_role")[name]["position"] = docs.flow_map(
            type="team_samples", formation=formation
        )
    seq = CommentedSeq([_sample(ball, places)])
    f["samples"] = seq


def record(doc: MutableMapping, formation: str, ball: Point, places: dict[str, Point]) -> int:
    """Appends a sample of the ball and every robot; returns its index."""
    samples = _samples(doc, formation)
    want = robots(doc, formation)
    if sorted(places) != sorted(want):
        raise docs.EditError(f"a team sample places every robot: {', '.join(want)}")
    _check_ball(doc, formation, ball, None)
    samples.append(_sample(ball, {n: places[n] for n in want}))
    return len(samples) - 1


def set_value(doc: MutableMapping, formation: str, index: int, column: str, p: Point) -> None:
    """One cell of the table: the ball (``BALL``) or a robot of sample ``index``."""
    samples = _samples(doc, formation)
    if not 0 <= index < len(samples):
        raise docs.EditError(f"no team sample {index}")
    if column == BALL:
        _check_ball(doc, formation, p, index)
        samples[index]["ball"] = docs.flow_pair(p)
    elif column in samples[index]["positions"]:
        samples[index]["positions"][column] = docs.flow_pair(p)
    else:
        raise docs.EditError(f"sample {index} places no {column}")


def delete(doc: MutableMapping, formation: str, index: int) -> None:
    samples = _samples(doc, formation)
    if not 0 <= index < len(samples):
        raise docs.EditError(f"no team sample {index}")
    if len(samples) == 1:
        raise docs.EditError(
            "the last team sample: its robots take their places from it (give them another "
            "position type first)"
        )
    del samples[index]


def move(doc: MutableMapping, formation: str, index: int, to: int) -> None:
    samples = _samples(doc, formation)
    if not (0 <= index < len(samples) and 0 <= to < len(samples)):
        raise docs.EditError(f"team sample {index} cannot move to {to}")
    item = samples.pop(index)
    samples.insert(to, item)


def table_markdown(formation: str, table: list[tuple[Point, dict[str, Point]]]) -> str:
    """The samples one a row: the ball, then each robot, as "x, y" in metres."""
    if not table:
        return ""
    names = list(table[0][1])
    lines = [
        f"Team samples of **{plain(formation)}** (x, y in m)",
        "",
        "| # | ball | " + " | ".join(plain(n) for n in names) + " |",
        "|---:|---:|" + "---:|" * len(names),
    ]
    for i, (ball, places) in enumerate(table):
        cells = [_xy(ball)] + [_xy(places[n]) if n in places else "" for n in names]
        lines.append(f"| {i} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _xy(p: Point) -> str:
    return f"{p[0]:.3f}, {p[1]:.3f}"


# --- the panel ------------------------------------------------------------------------------


@dataclass
class _Pending:
    """Robots dragged but not recorded, for one formation and ball."""

    formation: str = ""
    ball: Point = (0.0, 0.0)
    places: dict[str, Point] = field(default_factory=dict)


class TeamSamplesPanel:
    def __init__(
        self,
        server: viser.ViserServer,
        gui: viser.GuiApi,
        state: EditorState,
        preview: PreviewView,
        dragger: Dragger,
        notes: Notes | None = None,
    ) -> None:
        self._server = server
        self._gui = gui
        self.state = state
        self.preview = preview
        self._lock = threading.RLock()
        self.handles = HandleSet(server.scene, dragger, "/edit/team")
        self.pending = _Pending()
        self.shown = True
        self.summary = gui.add_markdown("")
        self.start_button = gui.add_button("Start team samples from the preview")
        self.start_button.on_click(lambda e: e.client is not None and self._start())
        self.record_button = gui.add_button("Record team sample")
        self.record_button.on_click(lambda e: e.client is not None and self._record())
        self.table = gui.add_markdown("")
        self.row = gui.add_dropdown("Table row", ("",), initial_value="")
        self.row.on_update(lambda e: e.client is not None and self._show_row())
        self.actions = gui.add_button_group("Row action", ("Go to", "Up", "Down", "Delete"))
        self.actions.on_click(lambda e: e.client is not None and self._row_action(e.target.value))
        self._cells_folder = gui.add_folder("Row values", expand_by_default=True)
        self.cells: dict[str, PairBox] = {}
        self._columns: tuple[str, ...] = ()
        if notes is not None:
            notes.add(gui, PLACE)
        self.refresh()

    # --- what the preview shows -------------------------------------------------------------

    @property
    def formation(self) -> str | None:
        plan = self.preview.plan
        return None if plan is None else plan.formation

    def _field_targets(self, plan: Plan) -> dict[str, Point]:
        """The preview's field robots by sub-role, but for the chaser of a chase_time
        formation, whose target is the ball whatever its position says, and the goalie
        (fedit2 samples the goalie too, but ours has its own sub-role in every formation)."""
        pb = self.state.playbook
        f = pb.formations[plan.formation]
        goalie = self.preview.settings.goalie_active and (f.goalie or pb.goalie) is not None
        targets = plan.targets[:-1] if goalie else plan.targets
        return {
            t.sub_role: (round(t.x, 3), round(t.y, 3))
            for i, t in enumerate(targets)
            if not f.on_ball(i)
        }

    def places(self) -> dict[str, Point]:
        """Where every team-sampled robot stands now: dragged, else where its samples put it
        for the preview ball (also when the preview's slots do not show it: fewer players,
        or its role choosing another sub-role for this ball)."""
        name = self.formation
        if name is None:
            return {}
        ball = self.preview.settings.ball
        with self._lock:
            p = self.pending
            moved = p.places if (p.formation, p.ball) == (name, ball) else {}
        return {
            n: moved.get(n) or self._modelled(n, ball) for n in robots(self.state.document, name)
        }

    def _modelled(self, sub_role: str, ball: Point) -> Point:
        sub = self.state.playbook.sub_roles.get(sub_role)
        if sub is None or not isinstance(sub.position, Samples):
            return ball  # a half-edited document: the robot waits on the ball
        x, y = sub.position.position(ball, None)  # type: ignore[arg-type]
        return (round(x, 3), round(y, 3))

    # --- actions ----------------------------------------------------------------------------

    def _edit(self, label: str, change) -> bool:
        return self.state.edit(label, change, place=PLACE)

    def _start(self) -> None:
        name, plan = self.formation, self.preview.plan
        if name is None or plan is None:
            return
        ball, places = self.preview.settings.ball, self._field_targets(plan)
        if self._edit(f"{name}: start team samples", lambda d: start(d, name, ball, places)):
            self._forget()

    def _record(self) -> None:
        name = self.formation
        if name is None:
            return
        ball, places = self.preview.settings.ball, self.places()
        if not places:
            self.state.say(f"formation {name} has no team samples yet: start them", PLACE)
            return
        if self._edit(f"{name}: record team sample", lambda d: record(d, name, ball, places)):
            self.row.options = self._row_options()
            self.row.value = self.row.options[-1]
            self._forget()

    def _forget(self) -> None:
        with self._lock:
            self.pending = _Pending()
        self.refresh()

    def _selected(self) -> int | None:
        text = self.row.value
        return int(text.split(":", 1)[0]) if text and text[0].isdigit() else None

    def _row_action(self, action: str) -> None:
        name, index = self.formation, self._selected()
        if name is None or index is None:
            self.state.say("pick a team sample row first", PLACE)
            return
        if action == "Go to":
            table = rows(self.state.document, name)
            if index < len(table):
                self.preview.update(ball=table[index][0])
            return
        if action == "Delete":
            ok = self._edit(f"{name}: delete team sample {index}", lambda d: delete(d, name, index))
            after = min(index, len(rows(self.state.document, name)) - 1)
        else:
            to = index - 1 if action == "Up" else index + 1
            ok = self._edit(f"{name}: move team sample {index}", lambda d: move(d, name, index, to))
            after = to
        if ok:
            options = self._row_options()
            self.row.value = options[after] if 0 <= after < len(options) else options[0]
            self.refresh()

    def _set_cell(self, column: str, p: Point) -> None:
        name, index = self.formation, self._selected()
        if name is None or index is None:
            raise ValueError("pick a team sample row first")
        what = "ball" if column == BALL else column
        if not self._edit(
            f"{name}: sample {index} {what}", lambda d: set_value(d, name, index, column, p)
        ):
            raise ValueError(self.state.message)

    def _robot_moved(self, sub_role: str):
        def on_move(phase: str, xy: Point) -> None:
            name, ball = self.formation, self.preview.settings.ball
            if name is None:
                return
            f = self.state.playbook.field.bounds
            xy = docs.clamp_to(f, (round(xy[0], 3), round(xy[1], 3)))
            with self._lock:
                if (self.pending.formation, self.pending.ball) != (name, ball):
                    self.pending = _Pending(name, ball)
                self.pending.places[sub_role] = xy
            self.refresh()

        return on_move

    # --- drawing ----------------------------------------------------------------------------

    def _row_options(self) -> tuple[str, ...]:
        name = self.formation
        table = rows(self.state.document, name) if name else []
        return tuple(f"{i}: ball ({b[0]:.3f}, {b[1]:.3f})" for i, (b, _) in enumerate(table)) or (
            "",
        )

    def _bounds(self) -> tuple[Bound, Bound]:
        b = self.state.playbook.field.bounds
        return Bound(b.x_min, b.x_max), Bound(b.y_min, b.y_max)

    def _sync_cells(self, columns: tuple[str, ...]) -> None:
        """One typed box per column of the table (the ball, then each robot), remade only
        when the formation's robots change."""
        if columns == self._columns:
            return
        for box in self.cells.values():
            for handle in (box.text, box.set, box.note):
                handle.remove()
        self.cells = {}
        with self._cells_folder:
            for column in columns:
                label = "Sample ball (m)" if column == BALL else f"{column} (m)"
                self.cells[column] = PairBox(
                    self._gui, label, self._bounds,
                    lambda p, c=column: self._set_cell(c, p),
                    hint="x, y in metres; press Set",
                )  # fmt: skip
        self._columns = columns

    def _show_row(self) -> None:
        name, index = self.formation, self._selected()
        table = rows(self.state.document, name) if name else []
        if index is None or index >= len(table):
            return
        ball, places = table[index]
        for column, box in self.cells.items():
            box.show(ball if column == BALL else places.get(column, (0.0, 0.0)))

    def refresh(self) -> None:
        with self.state.lock, self._lock, self._server.atomic():
            name = self.formation
            table = rows(self.state.document, name) if name else []
            self.summary.content = _summary(name, table)
            self.start_button.visible = name is not None and not table
            self.record_button.visible = self.row.visible = self.actions.visible = bool(table)
            self.table.content = table_markdown(name or "", table)
            options = self._row_options()
            if tuple(self.row.options) != options:
                keep = self.row.value if self.row.value in options else options[0]
                self.row.options = options
                self.row.value = keep
            columns = (BALL, *table[0][1]) if table else ()
            self._sync_cells(columns)
            self._cells_folder.visible = bool(table)
            self._show_row()
            self.handles.begin()
            if self.shown:
                for sub, xy in self.places().items():
                    self.handles.put(
                        f"robot/{sub}", xy, self._robot_moved(sub), colour=ROBOT_HANDLE, size=0.1
                    )
            self.handles.end()

    def clear(self) -> None:
        self.shown = False
        self.handles.clear()

    def show(self) -> None:
        self.shown = True
        self.refresh()


def _summary(formation: str | None, table: list) -> str:
    if formation is None:
        return ""
    if not table:
        return (
            f"Formation **{plain(formation)}** has no team samples. *Start* turns the robots "
            "the preview shows into team samples of it, recording where they stand now."
        )
    return (
        f"Formation **{plain(formation)}**: {len(table)} team "
        f"sample{'' if len(table) == 1 else 's'}. Drag the magenta robots "
        "and the ball, then *Record team sample*."
    )
