"""The editor's state: one playbook document, what it means, what is selected, what is unsaved.

There is one ``EditorState`` per server and every browser tab views it, so two tabs on one
file see each other's edits as they happen instead of overwriting each other. The state knows
nothing of viser: views subscribe to it and redraw on each change, and tests drive it directly.

Every edit changes the round-trip document in place (``web.editor.document``) and rebuilds the
``Playbook`` from it through ``playbook.io``, so what is previewed is what would be saved. An
edit that leaves the document invalid is kept (the user may be half-way through a rename of
several things) and the problems are shown; the preview then keeps the last valid playbook and
Save refuses.
"""

from __future__ import annotations

import hashlib
import threading
from collections.abc import Callable, MutableMapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from playbook.evaluate import choose_formation, choose_strategy, choose_sub_role, resolve_situation
from playbook.model import Playbook
from playbook.situation import Situation
from web.editor import storage
from web.editor.document import EditError
from web.editor.history import History

Document = MutableMapping[str, Any]


@dataclass(frozen=True)
class Selection:
    """A path down the tree; any tail may be unset."""

    strategy: str | None = None
    formation: str | None = None
    role: str | None = None
    sub_role: str | None = None


@dataclass(frozen=True)
class Change:
    """What changed, for views deciding how much to redraw. ``model``: the document (and so
    the playbook); ``selection``: only the selection; ``file``: saved, reloaded or a conflict
    appeared; ``message``: only ``EditorState.message``."""

    version: int
    model: bool = False
    selection: bool = False
    file: bool = False
    message: bool = False


@dataclass(frozen=True)
class SaveResult:
    ok: bool
    problems: tuple[str, ...] = ()
    conflict: bool = False  # the file changed on disk since it was loaded or saved


Listener = Callable[[Change], None]


def _digest(path: Path) -> str | None:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return None


@dataclass
class _Model:
    document: Document
    playbook: Playbook | None
    problems: tuple[str, ...] = ()
    text: str | None = None  # the document as it was checked (None: not dumped yet)


class EditorState:
    """Thread-safe: viser runs callbacks on a pool of threads, so every method takes the lock,
    and listeners are called under it, in order, once per change."""

    def __init__(self, path: str | Path, document: Document, playbook: Playbook) -> None:
        self.path = Path(path)
        self.source_name = str(path)  # as given, which is what `playbook export` names
        self._lock = threading.RLock()
        self._model = _Model(document, playbook)
        self._last_valid: Playbook = playbook
        # Snapshots as YAML text: copy.deepcopy of a ruamel document misplaces its comments
        # (a second undo then dumped unparseable YAML), and text is a third of the memory.
        self._history: History[str] = History()
        self._gesture: str | None = None
        self._unchecked = False  # the playbook was patched during a drag, not yet re-checked
        self._listeners: list[Listener] = []
        self._disk = _digest(self.path)
        self._edits = 0  # counts changes of the document, for work prepared off the lock
        self.selection = Selection()
        self.dirty = False
        self.version = 0
        self.message = ""  # the last refusal or notice, shown in the panel
        self.message_place = "file"  # the part of the panel it belongs to (web.editor.notes)
        self.conflict = False  # the last save was refused: the file changed on disk
        self.changed_on_disk = False  # the file differs from what was read or last saved
        self.backups = storage.DEFAULT_BACKUPS  # earlier contents kept, FILE.bak and on
        self.select(default_selection(playbook))

    @classmethod
    def open(cls, path: str | Path) -> EditorState:
        """Raises ``playbook.io.PlaybookError`` for an invalid file and OSError."""
        document, playbook = storage.load_document(Path(path))
        return cls(path, document, playbook)

    # --- reading -----------------------------------------------------------------------------

    @property
    def lock(self) -> threading.RLock:
        """Held while the document changes; views hold it while they read the document."""
        return self._lock

    @property
    def document(self) -> Document:
        return self._model.document

    @property
    def problems(self) -> tuple[str, ...]:
        return self._model.problems

    @property
    def valid(self) -> bool:
        return self._model.playbook is not None

    @property
    def playbook(self) -> Playbook:
        """The playbook of the document, or the last valid one while the document is not."""
        return self._model.playbook or self._last_valid

    @property
    def needs_check(self) -> bool:
        """A drag has patched the playbook and the whole document is still to be checked."""
        return self._unchecked

    @property
    def undo_label(self) -> str | None:
        return self._history.undo_label

    @property
    def redo_label(self) -> str | None:
        return self._history.redo_label

    def yaml_text(self) -> str:
        with self._lock:
            return storage.dump(self.document)

    def export_source(self) -> str:
        """The generated module for the playbook being edited (the last valid one)."""
        with self._lock:
            return storage.export(self.playbook, self.source_name)

    def disk_changed(self) -> bool:
        return _digest(self.path) != self._disk

    def check_disk(self) -> bool:
        """Looks at the file again (``web.editor.watch`` calls this when it may have
        changed) and tells the views when that answer changes. Returns it."""
        with self._lock:
            changed = self.disk_changed()
            if changed != self.changed_on_disk:
                self.changed_on_disk = changed
                self._notify(file=True)
            return changed

    # --- listening ---------------------------------------------------------------------------

    def subscribe(self, listener: Listener) -> Callable[[], None]:
        with self._lock:
            self._listeners.append(listener)

        def unsubscribe() -> None:
            with self._lock:
                if listener in self._listeners:
                    self._listeners.remove(listener)

        return unsubscribe

    def _notify(self, **what: bool) -> None:
        self.version += 1
        change = Change(self.version, **what)
        for listener in list(self._listeners):
            listener(change)

    def say(self, text: str, place: str = "file") -> None:
        """Shows a notice (a refused action) without changing anything, in ``place`` of the
        panel (where the action was taken)."""
        with self._lock:
            self.message = text
            self.message_place = place
            self._notify(message=True)

    # --- editing -----------------------------------------------------------------------------

    def edit(
        self,
        label: str,
        change: Callable[[Document], Any],
        *,
        gesture: str | None = None,
        quick: Callable[[Playbook, Document], Playbook | None] | None = None,
        place: str = "file",
    ) -> bool:
        """Applies ``change`` to the document. Edits sharing a ``gesture`` id (the updates of
        one drag) make one undo step. Within a gesture, ``quick`` may patch the playbook
        directly (``web.editor.quick``) instead of re-checking the whole document, which then
        happens at ``end_gesture``. Returns False, with ``message`` set and the document
        untouched, when the edit is refused."""
        with self._lock:
            fresh = gesture is None or gesture != self._gesture
            if fresh:
                self._finish_check()
            before = self._text() if fresh else None
            try:
                change(self.document)
            except EditError as err:
                if before is not None:
                    self._model.document = self._reread(before)
                self.say(str(err), place)
                return False
            if before is not None:
                self._history.record(label, before)
            self._edits += 1
            self._gesture = gesture
            self.dirty = True
            self.message = ""
            patched = None
            if gesture is not None and quick is not None and self._model.playbook is not None:
                patched = quick(self._model.playbook, self.document)
            if patched is not None:
                self._model.playbook = patched
                self._last_valid = patched
                self._unchecked = True
            else:
                self._rebuild()
            self._repair_selection()
            self._notify(model=True, message=True)
            return True

    def end_gesture(self) -> None:
        """Ends a drag: the document is checked in full if the drag only patched it."""
        with self._lock:
            self._gesture = None
            if self._unchecked:
                self._finish_check()
                self._notify(model=True)

    def _finish_check(self) -> None:
        if self._unchecked:
            self._rebuild()
            self._unchecked = False

    def _checked(self, document: Document) -> _Model:
        """``document`` and what it means; reads nothing else of the state, so it may run
        off the lock."""
        text = storage.dump(document)
        try:
            return _Model(document, storage.check(text, self.path.name), text=text)
        except storage.PlaybookError as err:
            return _Model(document, None, tuple(str(p) for p in err.problems), text)

    def _install(self, model: _Model) -> None:
        self._model = model
        if model.playbook is not None:
            self._last_valid = model.playbook

    def _rebuild(self) -> None:
        self._install(self._checked(self.document))

    def _set_document(
        self, document: Document, *, dirty: bool, model: _Model | None = None
    ) -> None:
        self._edits += 1
        self._gesture = None
        self._unchecked = False
        self.dirty = dirty
        self._install(model if model is not None else self._checked(document))
        self._repair_selection()

    def _text(self) -> str:
        """The document's YAML: the text of its last full check when nothing changed since
        (a drag's first update then costs no dump), else dumped now."""
        if self._unchecked or self._model.text is None:
            return storage.dump(self.document)
        return self._model.text

    def _reread(self, text: str) -> Document:
        return storage.reread(text, self.path.name)

    def undo(self) -> bool:
        with self._lock:
            self._finish_check()
            previous = self._history.undo(self._text())
            if previous is None:
                self.say("nothing to undo")
                return False
            self._set_document(self._reread(previous), dirty=True)
            self.message = ""
            self._notify(model=True, message=True)
            return True

    def redo(self) -> bool:
        with self._lock:
            self._finish_check()
            following = self._history.redo(self._text())
            if following is None:
                self.say("nothing to redo")
                return False
            self._set_document(self._reread(following), dirty=True)
            self.message = ""
            self._notify(model=True, message=True)
            return True

    def replace_text(self, text: str, filename: str, place: str = "upload") -> bool:
        """Loads an uploaded YAML playbook in place of the document (undoable). Refused, with
        the problems as the message, when it does not parse as a playbook. Parsed off the
        lock: the editor answers while a large file is read."""
        try:
            document, playbook = storage.loads_document(text, filename)
        except storage.PlaybookError as err:
            self.say("\n".join(str(p) for p in err.problems), place)
            return False
        model = self._checked(document)
        with self._lock:
            self._history.record(f"upload {filename}", storage.dump(self.document))
            self._set_document(document, dirty=True, model=model)
            self._last_valid = playbook
            self.select(default_selection(playbook))
            self.message = f"loaded {filename}; Save writes it to {self.path.name}"
            self.message_place = place
            self._notify(model=True, message=True)
            return True

    def edit_off_lock(
        self, label: str, change: Callable[[Document], Any], place: str = "upload"
    ) -> bool:
        """``edit`` for slow changes (an import): ``change`` and the check of its result run
        on a copy of the document, off the lock, so the editor answers meanwhile (an Undo,
        another tab's edits). Refused if the document changed in the meantime."""
        with self._lock:
            self._finish_check()
            text = storage.dump(self.document)
            edits = self._edits
        try:
            document = storage.reread(text, self.path.name)
            change(document)
        except EditError as err:
            self.say(str(err), place)
            return False
        except storage.PlaybookError as err:
            self.say("\n".join(str(p) for p in err.problems), place)
            return False
        model = self._checked(document)
        with self._lock:
            if self._edits != edits:
                self.say(f"not done: {label}: the playbook changed meanwhile; try again", place)
                return False
            self._history.record(label, text)
            self._set_document(document, dirty=True, model=model)
            self.message = ""
            self._notify(model=True, message=True)
            return True

    # --- the file ----------------------------------------------------------------------------

    def save(self, *, force: bool = False) -> SaveResult:
        """Writes the document if it is valid and the file has not changed on disk since it
        was read or last saved (another editor, a text editor); ``force`` overwrites such a
        change. Never writes an invalid playbook."""
        with self._lock:
            self._finish_check()
            if not self.valid:
                self.say("not saved: the playbook has problems")
                return SaveResult(False, self.problems)
            if not force and self.disk_changed():
                self.conflict = True
                self.say(f"not saved: {self.path.name} changed on disk; reload it or save anyway")
                self._notify(file=True)
                return SaveResult(False, conflict=True)
            try:
                storage.save_document(self.path, self.document, self.backups)
            except storage.PlaybookError as err:
                problems = tuple(str(p) for p in err.problems)
                self.say("not saved: the playbook has problems")
                return SaveResult(False, problems)
            except OSError as err:
                self.say(f"not saved: {err.strerror or err}")
                return SaveResult(False, (f"{self.path}: {err.strerror or err}",))
            self._disk = _digest(self.path)
            self.dirty = False
            self.conflict = self.changed_on_disk = False
            self.message = f"saved {self.path.name}"
            self._notify(file=True, message=True)
            return SaveResult(True)

    def reload(self) -> bool:
        """Reads the file again, dropping unsaved edits (undoable)."""
        with self._lock:
            try:
                document, playbook = storage.load_document(self.path)
            except storage.PlaybookError as err:
                self.say("\n".join(str(p) for p in err.problems))
                return False
            except OSError as err:
                self.say(f"cannot read {self.path}: {err.strerror or err}")
                return False
            self._history.record("reload", storage.dump(self.document))
            self._set_document(document, dirty=False)
            self._last_valid = playbook
            self._disk = _digest(self.path)
            self.conflict = self.changed_on_disk = False
            self.message = f"reloaded {self.path.name}"
            self._notify(model=True, file=True, message=True)
            return True

    # --- selection ---------------------------------------------------------------------------

    def select(self, selection: Selection) -> None:
        """Selecting is an action of its own: the message of the one before is done with."""
        with self._lock:
            self.selection = selection
            self._repair_selection()
            cleared = bool(self.message)
            self.message = ""
            self._notify(selection=True, message=cleared)

    def _repair_selection(self) -> None:
        """Drops selected names that no longer exist (after a delete, rename or undo)."""
        doc = self.document
        s = self.selection
        tables = (
            ("strategy", "strategies"),
            ("formation", "formations"),
            ("role", "roles"),
            ("sub_role", "sub_roles"),
        )
        fixed = {}
        for attr, key in tables:
            name = getattr(s, attr)
            t = doc.get(key)
            if name is not None and not (isinstance(t, MutableMapping) and name in t):
                fixed[attr] = None
        if not fixed:
            return
        if "strategy" in fixed or "formation" in fixed:
            # The whole path above the role is gone (an upload undone, another playbook
            # loaded): a role left hanging there would select nothing the tree shows.
            try:
                self.selection = default_selection(self.playbook)
                return
            except (KeyError, IndexError):
                pass
        self.selection = replace(s, **fixed)


def default_selection(pb: Playbook) -> Selection:
    """What the playbook answers for the ball on the centre spot: its strategy and formation,
    the formation's first role and the sub-role that role takes there."""
    midfield = Situation(0.0, 0.0)
    strategy = choose_strategy(pb, resolve_situation(pb, midfield))
    formation = choose_formation(pb, strategy, resolve_situation(pb, midfield))
    if not formation.roles:
        return Selection(strategy.name, formation.name)
    slot = formation.roles[0]
    role = pb.roles[slot.role]
    sub = slot.sub_role or choose_sub_role(pb, role, midfield).name
    return Selection(strategy.name, formation.name, role.name, sub)


__all__ = ["Change", "EditError", "EditorState", "SaveResult", "Selection", "default_selection"]
