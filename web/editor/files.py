"""The file row of the panel: undo and redo, save and reload, export, upload, messages.

Save refuses an invalid playbook and a file that changed on disk since it was read (another
editor, a text editor), and says why; ``Save anyway`` overwrites such a change. Export sends
the module ``playbook export`` would print for the saved file. An upload is a YAML playbook
(it replaces the document, undoably) or a HELIOS formation (its players become ``samples``
sub-roles).
"""

from __future__ import annotations

from collections.abc import Callable, MutableMapping
from pathlib import PurePath

import viser
from ruamel.yaml.comments import CommentedMap, CommentedSeq

from playbook.io.helios import HeliosError, parse, to_sub_roles, to_team
from playbook.io.yamlsafe import MAX_NODES
from playbook.positions import Samples
from web.editor import document as docs
from web.editor.extras import imported_notice, select_imported
from web.editor.notes import Notes
from web.editor.state import EditorState
from web.markup import code, plain, shorten
from web.uploads import MAX_UPLOAD_BYTES, too_large

YAML_SUFFIXES = (".yaml", ".yml")
# A sample `{ball: [x, y], at: [x, y]}` is 9 values to the loader: the mapping, its 2 keys,
# 2 lists and 4 numbers.
VALUES_PER_SAMPLE = 9
IMPORT_AS = ("samples sub-roles", "whole-team samples")


def _samples_bytes(model: Samples) -> int:
    """About what the samples take in the saved file: one flow line per sample, floats as
    ``repr`` writes them."""
    line = len("        - {ball: [, ], at: [, ]}\n")
    return sum(line + sum(len(repr(v)) for v in (*s.ball, *s.target)) for s in model.samples)


def status_markdown(state: EditorState) -> str:
    name = plain(PurePath(state.path).name)
    if not state.valid:
        head = f"**{name}**: not valid, cannot be saved"
    elif state.dirty:
        head = f"**{name}**: unsaved changes"
    else:
        head = f"**{name}**: saved"
    lines = [head]
    if state.changed_on_disk:
        lines += ["", f"**{name} changed on disk** since it was read: *Reload from disk* "
                  "takes the file's version, *Save anyway* overwrites it"]  # fmt: skip
    if state.message and state.message_place == "file":
        lines += ["", *(f"> {plain(line)}" for line in state.message.splitlines())]
    if state.problems:
        lines += ["", "Problems:", ""]
        lines += [f"- {code(p)}" for p in state.problems[:30]]
        if len(state.problems) > 30:
            lines.append(f"- ... and {len(state.problems) - 30} more")
    return "\n".join(lines)


def samples_mapping(model: Samples) -> CommentedMap:
    pos = CommentedMap(type="samples")
    pos["samples"] = CommentedSeq(
        docs.flow_map(ball=docs.flow_pair(s.ball), at=docs.flow_pair(s.target))
        for s in model.samples
    )
    if model.mirror_y:
        pos["mirror_y"] = True
    return pos


def _parse(text: str, filename: str):
    if "\n" not in text:
        # helios.parse takes a string without a newline for a path; an upload is never one
        # (a JSON formation may well be written on one line).
        text += "\n"
    try:
        return parse(text, name=filename)
    except HeliosError as err:
        raise docs.EditError("\n".join(str(p) for p in err.problems)) from None


def _check_size(filename: str, models: list) -> None:
    """Refused at once when the samples alone pass the loader's limits: writing and checking
    such a playbook takes many seconds, and the loader then refuses it."""
    count = sum(len(m.samples) for m in models)
    size = sum(_samples_bytes(m) for m in models)
    if size > MAX_UPLOAD_BYTES or count * VALUES_PER_SAMPLE > MAX_NODES:
        raise docs.EditError(f"{filename}: {count} samples (about {size} bytes) make a playbook "
                             f"larger than a file may be ({MAX_UPLOAD_BYTES} bytes, "
                             f"{MAX_NODES} values)")  # fmt: skip


def import_helios(
    doc: MutableMapping, text: str, filename: str, players: list[int] | None
) -> list[str]:
    """Adds (or replaces) one samples sub-role per chosen HELIOS player (all but the goalie,
    player 1, when none are chosen). Returns the names."""
    formation = _parse(text, filename)
    chosen = players or list(range(2, formation.players + 1))
    try:
        subs = to_sub_roles(formation, docs.field_of(doc), chosen)
    except ValueError as err:
        raise docs.EditError(str(err)) from None
    _check_size(filename, [sub.position for sub in subs.values()])
    table = docs.table(doc, "sub_role")
    for name, sub in subs.items():
        assert isinstance(sub.position, Samples)
        table[name] = CommentedMap(position=samples_mapping(sub.position))
    return list(subs)


def import_helios_team(
    doc: MutableMapping, text: str, filename: str, players: list[int] | None
) -> tuple[str, list[str]]:
    """Adds the chosen HELIOS players as one new formation's whole-team samples (as
    ``playbook import-helios --team --into`` does): the formation (Helios, else Helios2, ...),
    one role and one ``team_samples`` sub-role per player. Returns (formation, sub-roles)."""
    from playbook.commands.import_helios import full_playbook
    from playbook.io.dump import document

    formation = _parse(text, filename)
    chosen = players or list(range(2, formation.players + 1))
    taken = set(docs.names(doc, "formation"))
    name = next(n for n in ("Helios", *(f"Helios{i}" for i in range(2, len(taken) + 3)))
                if n not in taken)  # fmt: skip
    field = docs.field_of(doc)
    try:
        subs, samples = to_team(formation, field, chosen, formation_name=name)
    except ValueError as err:
        raise docs.EditError(str(err)) from None
    _check_size(filename, [sub.position for sub in subs.values()])
    tables = document(full_playbook(subs, field, filename, samples, name))
    for key in ("roles", "sub_roles"):
        if clash := [n for n in tables[key] if n in (doc.get(key) or {})]:
            raise docs.EditError(f"{filename}: {key} already has {', '.join(clash)}; rename or "
                                 "delete them first, or import as samples sub-roles")  # fmt: skip
    kinds = {t: k for k, t in docs.TABLES.items()}
    for key in ("formations", "roles", "sub_roles"):
        target = docs.table(doc, kinds[key])
        for n, data in tables[key].items():
            target[n] = data
    return name, list(subs)


def team_notice(doc: MutableMapping, filename: str, formation: str, names: list[str]) -> str:
    """What a whole-team import brought, and that no strategy uses the formation yet."""
    samples = docs.table(doc, "formation").get(formation, {}).get("samples") or []
    return (
        f"imported from {filename} as whole-team samples: formation {formation} "
        f"({len(samples)} samples of {', '.join(names)}), one role per robot; no strategy "
        f"lists {formation} yet (add it to a strategy's formations to play it); Preview, "
        f"Formation {formation} shows it, and Team samples edits it"
    )


def _players(text: str) -> list[int] | None:
    text = text.strip()
    if not text or text == "all":
        return None
    try:
        return [int(p) for p in text.replace(" ", "").split(",")]
    except ValueError:
        raise docs.EditError(f"HELIOS players: expected numbers like 2,3,4, got {text!r}") from None


class FilesPanel:
    def __init__(self, gui: viser.GuiApi, state: EditorState, notes: Notes | None = None) -> None:
        self.state = state
        # Waits until the drags posted so far are in the document (the app's Dragger.idle):
        # the release of a drag is applied on the drag thread, a click on viser's pool, so a
        # Save right after a release could write before it and leave it unsaved.
        self.settle: Callable[[], object] = lambda: None
        self.status = gui.add_markdown("")
        history = gui.add_button_group("History", ("Undo", "Redo"))
        history.on_click(lambda e: state.undo() if e.target.value == "Undo" else state.redo())
        self.save = gui.add_button("Save", icon=viser.Icon.DEVICE_FLOPPY)
        self.save.on_click(lambda _e: (self.settle(), state.save()))
        self.save_anyway = gui.add_button(
            "Save anyway (overwrite the file)", color="red", visible=False
        )
        self.save_anyway.on_click(lambda _e: (self.settle(), state.save(force=True)))
        self.reload = gui.add_button("Reload from disk")
        self.reload.on_click(lambda _e: state.reload())
        self.export = gui.add_button("Export Python module", icon=viser.Icon.DOWNLOAD)
        self.export.on_click(self._export)
        with gui.add_folder("Generated code", expand_by_default=False):
            self.show_code = gui.add_button_group("Generated module", ("Show", "Hide"))
            self.code = gui.add_markdown("")
            self.show_code.on_click(lambda e: self._show_code(e.target.value == "Show"))
        with gui.add_folder("Upload", expand_by_default=False):
            self.helios_players = gui.add_text(
                "HELIOS players", initial_value="all", hint="e.g. 2,3,4,5"
            )
            self.helios_as = gui.add_dropdown(
                "HELIOS import as", IMPORT_AS, initial_value=IMPORT_AS[0],
                hint="one samples sub-role per player, or one new formation holding every "
                "player in each sample (fedit2's model, as import-helios --team)",
            )  # fmt: skip
            self.upload = gui.add_upload_button(
                "Upload YAML playbook or HELIOS .conf / .json", icon=viser.Icon.UPLOAD
            )
            self.upload.on_upload(lambda _e: self._uploaded())
            if notes is not None:
                notes.add(gui, "upload")
        self.refresh()

    def _export(self, event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        if not self.state.valid:
            self.state.say("export: the playbook has problems; the last valid one would differ")
            return
        source = self.state.export_source()
        name = PurePath(self.state.path).stem + ".py"
        event.client.send_file_download(name, source.encode("utf-8"), save_immediately=True)

    def _show_code(self, show: bool) -> None:
        # Hidden means empty: a module of several hundred lines slows the page down.
        self.code.content = "```python\n" + self.state.export_source() + "```" if show else ""

    def _uploaded(self) -> None:
        upload = self.upload.value
        name = shorten(upload.name)  # as long as its sender liked, and shown in every tab
        if len(upload.content) > MAX_UPLOAD_BYTES:  # web.uploads refuses it before; kept here
            self.state.say(f"{name}: {too_large(len(upload.content))}", "upload")
            return
        try:
            text = upload.content.decode("utf-8")
        except UnicodeDecodeError:
            self.state.say(f"{name}: not UTF-8 text", "upload")
            return
        if upload.name.lower().endswith(YAML_SUFFIXES):
            self.state.replace_text(text, name)
            return
        try:
            players = _players(self.helios_players.value)
        except docs.EditError as err:
            self.state.say(str(err), "upload")
            return
        if self.helios_as.value == IMPORT_AS[1]:
            self._import_team(text, name, players)
            return
        # Off the lock: a large formation takes seconds to convert and check.
        names: list[str] = []
        if self.state.edit_off_lock(
            f"import HELIOS {name}", lambda d: names.extend(import_helios(d, text, name, players))
        ):
            select_imported(self.state, names)
            self.state.say(imported_notice(self.state.document, name, names), "upload")

    def _import_team(self, text: str, name: str, players: list[int] | None) -> None:
        made: list[tuple[str, list[str]]] = []
        if self.state.edit_off_lock(
            f"import HELIOS {name} as whole-team samples",
            lambda d: made.append(import_helios_team(d, text, name, players)),
        ):
            formation, names = made[0]
            select_imported(self.state, names)
            self.state.say(team_notice(self.state.document, name, formation, names), "upload")

    def refresh(self) -> None:
        self.status.content = status_markdown(self.state)
        self.save.disabled = not self.state.valid
        self.save_anyway.visible = self.state.conflict or self.state.changed_on_disk
