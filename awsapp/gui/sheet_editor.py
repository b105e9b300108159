"""Every edit in the sheet becomes a command on the patient document, through a QUndoStack.

The widgets hold what is typed; the document (records.document) holds the patient. Each
change of a cell's text or of a choice is turned by the document into a `Change`, pushed as
an `EditCommand` (keystrokes in one cell merge into one step until the cell is left), and
applied. Undo and redo apply the stored opposite and redraw the widgets of that row or of
the header from the document; the window then validates, computes and saves as after an
edit (`replayed`). Nothing here reads the widgets to save: a save writes the document.
"""

from __future__ import annotations

from PySide6.QtCore import QObject, QSignalBlocker, Signal
from PySide6.QtGui import QUndoCommand, QUndoStack

from awsapp.records.document import PATIENT, ROW_CELLS, Change, DocumentError, PatientDocument
from awsapp.records.patient import Patient, Visit


class EditCommand(QUndoCommand):
    """One step of Edit ▸ Undo: a change of the document and the change that undoes it."""

    def __init__(self, editor: SheetEditor, change: Change, merge: tuple | None):
        super().__init__(f"{change.target} {', '.join(k for k, _ in change.fields)}")
        self.editor, self.change, self.merge = editor, change, merge
        self.inverse: Change | None = None
        self.closed = False  # the cell was left: the next edit is a step of its own
        self._done_once = False

    def id(self) -> int:  # noqa: A003 (Qt's name)
        return 25 if self.merge is not None else -1

    def mergeWith(self, other) -> bool:  # noqa: N802 (Qt's name)
        if self.closed or not isinstance(other, EditCommand) or other.merge != self.merge:
            return False
        self.change = self.change.merged(other.change)
        self.inverse = other.inverse.merged(self.inverse)  # the older state wins
        return True

    def redo(self) -> None:
        self.inverse = self.editor.document.apply(self.change)
        if self._done_once:
            self.editor.show(self.change.target)
        self._done_once = True

    def undo(self) -> None:
        self.editor.document.apply(self.inverse)
        self.editor.show(self.change.target)


class SheetEditor(QObject):
    """The document, its undo stack and the sheet's widgets that show it."""

    edited = Signal(str)  # a command changed the document (the target: PATIENT or a key)
    replayed = Signal(str)  # an undo or redo changed it; the target's widgets show it now
    refused = Signal(str)  # an edit the document cannot hold, in one line

    def __init__(self, parent=None):
        super().__init__(parent)
        self.undo = QUndoStack(self)
        self.document = PatientDocument(Patient())
        self._replaying = False
        self.read_only: str | None = None  # why the document takes no edit (load), or None
        self.header = self.arm = self.table = None

    def load(self, patient: Patient, read_only: str | None = None) -> None:
        """Another patient: a new document, and nothing to undo. With `read_only` (why, in
        one line: a conflict copy) no change reaches the document."""
        self.document = PatientDocument(patient)
        self.read_only = read_only
        self.undo.clear()

    def attach(self, header, arm, table) -> None:
        """The sheet's widgets (built again by a language switch) report their edits here."""
        self.header, self.arm, self.table = header, arm, table
        header.cell_edited.connect(lambda texts: self.cells(PATIENT, texts))
        header.field_done.connect(self.close_step)
        arm.cell_edited.connect(lambda texts: self.cells(PATIENT, texts))
        arm.choice_edited.connect(lambda name, value: self.choose(PATIENT, name, value))
        arm.field_done.connect(self.close_step)
        table.cell_edited.connect(lambda row, texts: self.cells(row.key, texts))
        table.choice_edited.connect(lambda row, name, value: self.choose(row.key, name, value))
        table.row_done.connect(lambda _row: self.close_step())
        table.clear_asked.connect(lambda row: self.clear_row(row.key))

    # --- commands ---------------------------------------------------------------------
    def cells(self, target: str, texts: dict[str, str]) -> None:
        try:
            change = self.document.cell_texts(target, texts)
        except DocumentError as exc:
            self.refused.emit(str(exc))
            return
        self.push(change, (target, next(iter(texts))))  # the cell typed in

    def choose(self, target: str, name: str, value) -> None:
        self.push(self.document.choice(target, name, value))

    def clear_row(self, key: str) -> None:
        """Empty every cell of a row and set its mode back, as one step (undo brings the
        row back whole, its measured reach too): a visit typed by mistake, or a row to type
        again. The cells then show the empty row and the window saves, as after an undo."""
        change = self.document.cell_texts(key, dict.fromkeys(ROW_CELLS, "")).merged(
            self.document.choice(key, "mode", Visit().mode))
        if self.push(change):
            self.show(key)

    def push(self, change: Change, merge: tuple | None = None, quiet: bool = False) -> bool:
        """Apply a change as one step of the undo stack (nothing if it changes nothing, or
        if it is the widgets' echo of an undo being shown). A read-only document refuses
        it, in one line unless `quiet` (the view's choice of rows: looking is allowed).
        True if it was applied."""
        if self._replaying or not self.document.changes(change):
            return False
        if self.read_only is not None:
            if not quiet:
                self.refused.emit(self.read_only)
            return False
        self.undo.push(EditCommand(self, change, merge))  # merged into the last, or its own
        self.edited.emit(change.target)
        return True

    def close_step(self) -> None:
        """A cell was left: the next keystrokes are a step of their own."""
        index = self.undo.index()
        last = self.undo.command(index - 1) if index > 0 else None
        if isinstance(last, EditCommand):
            last.closed = True

    # --- the widgets show the document ------------------------------------------------
    def show(self, target: str) -> None:
        """Redraw the target's cells where they do not say what the document holds (a
        cell that means the stored state keeps its text), then report `replayed`."""
        self._replaying = True
        try:
            if target == PATIENT:
                self._show_patient()
            else:
                self._show_row(target)
        finally:
            self._replaying = False
        self.close_step()
        self.replayed.emit(target)

    def _show_cells(self, target: str, cells: dict) -> None:
        for cell, edit in cells.items():
            if not self.document.shows(target, cell, edit.text()):
                with QSignalBlocker(edit):
                    edit.setText(self.document.cell_text(target, cell))
                    if hasattr(edit, "check"):
                        edit.check()

    def _show_patient(self) -> None:
        patient = self.document.patient
        self._show_cells(PATIENT, {**self.header.cells(), "height_cm": self.arm.height})
        for name in ("side", "model", "reference"):
            combo = getattr(self.arm, name)
            with QSignalBlocker(combo):
                combo.setCurrentIndex(max(0, combo.findData(getattr(patient, name))))

    def _show_row(self, key: str) -> None:
        row = self.table.row(key)
        visit = self.document.row(key)
        self._show_cells(key, {cell: row.cell(cell) for cell in ("date", *row.edits, "notes")})
        with QSignalBlocker(row.mode):
            row.mode.setCurrentIndex(max(0, row.mode.findData(visit.mode)))
        row.measured = visit.measured if self.document.is_present(key) else None
