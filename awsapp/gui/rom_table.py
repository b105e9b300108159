"""The sheet's block "Range of motion measurements": dated rows and the healthy row.

Each row is laid out as on the paper: number, date, Fl., R.Fl., Abd., Add., Ext.r., Int.r.
(plus the optional elbow flexion/extension and active/passive), then its result as the
sheet writes it and the percent of healthy. Columns have fixed widths so the visit rows,
which scroll after the sheet's six, line up with the header and the healthy row below.
"""

from __future__ import annotations

import datetime as dt

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QSignalBlocker, Qt, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QFrame,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QScrollArea,
    QVBoxLayout,
    QWidget,
)

from awsapp.engine.inputs import ANGLE_FIELDS, MODES
from awsapp.records.aws_file import MAX_NOTES
from awsapp.records.dates import VISIT
from awsapp.records.patient import ROM_FIELDS, Visit

from .fields import DateEdit, FieldEdit, ResultLabel
from .i18n import number, sheet_label

SHEET_ROWS = 6
NUMBER_W, DATE_W, ANGLE_W, MODE_W, RESULT_W, PCT_W, NOTES_W = 58, 100, 54, 78, 300, 96, 170
SPACING = 4
HINTS = {
    "flexion": QT_TRANSLATE_NOOP(
        "RomTable", "Flexion: how far the straight arm lifts forwards and up from hanging at "
        "the side. Degrees, {lo} to {hi}."),
    "retroflexion": QT_TRANSLATE_NOOP(
        "RomTable", "Extension (retroflexion): how far the straight arm swings backwards "
        "behind the body. Degrees, {lo} to {hi}."),
    "abduction": QT_TRANSLATE_NOOP(
        "RomTable", "Abduction: how far the straight arm lifts sideways and up. Degrees, "
        "{lo} to {hi}."),
    "adduction": QT_TRANSLATE_NOOP(
        "RomTable", "Adduction: how far the arm crosses in front of the body towards the "
        "other side. Degrees, {lo} to {hi}."),
    "external_rotation": QT_TRANSLATE_NOOP(
        "RomTable", "External rotation: how far the upper arm turns outwards about its own "
        "length (the bent forearm moves away from the belly). Degrees, {lo} to {hi}."),
    "internal_rotation": QT_TRANSLATE_NOOP(
        "RomTable", "Internal rotation: how far the upper arm turns inwards about its own "
        "length (the bent forearm moves towards the belly). Degrees, {lo} to {hi}."),
    "elbow_flexion": QT_TRANSLATE_NOOP(
        "RomTable", "Elbow flexion: how far the elbow bends. Degrees, {lo} to {hi}; may stay "
        "empty for a healthy elbow (150°)."),
    "elbow_extension": QT_TRANSLATE_NOOP(
        "RomTable", "Elbow extension: how straight the elbow gets; 0° is straight, below 0 "
        "when it cannot straighten (-20° is 20° short). Degrees, {lo} to {hi}; may stay "
        "empty (0°)."),
}
"""A cell's tooltip in a therapist's words: what is measured, the unit, and the range the
field takes (the engine's, `engine.inputs.ANGLE_FIELDS`: beyond it the field turns red)."""
PLACEHOLDERS = {"elbow_flexion": "150", "elbow_extension": "0"}
MODE_TEXT = {"active": QT_TRANSLATE_NOOP("RomTable", "active"),
             "passive": QT_TRANSLATE_NOOP("RomTable", "passive")}
"""How the engine's MODES read in the row's choice (the engine keeps the English ids)."""


CLEAR_HINT = QT_TRANSLATE_NOOP("RomTable", "Right-click: clear this row (Edit ▸ Undo brings it "
                                           "back)")
"""The tooltip of a row's number (the healthy row's says whose arm it is too)."""


def hint(name: str) -> str:
    """What to type into a cell, in the interface language."""
    _label, largest, smallest = ANGLE_FIELDS[name]
    return QCoreApplication.translate("RomTable", HINTS[name]).format(
        lo=f"{number(smallest, 'g')}°", hi=f"{number(largest, 'g')}°")


def mode_tip() -> str:
    return QCoreApplication.translate(
        "RomTable", "Active: the patient moved the arm alone; passive: you moved it for the "
        "patient")


class RomRow(QWidget):
    """One row of the sheet: its cells show a visit of the patient document.

    `cell_edited(row, {cell: text})` fires for every change of a cell's text (the window
    makes it a command on the document), `choice_edited(row, name, value)` for the mode;
    `edited` fires on every change (for the row's live result), `field_done` when a cell
    is left. A row being filled by `load` emits none of them.
    """

    edited = Signal(object)
    field_done = Signal(object)
    cell_edited = Signal(object, object)
    choice_edited = Signal(object, str, object)
    clear_asked = Signal(object)  # "Clear this row" on the row's number (a right click)

    def __init__(self, key: str, number_text: str, healthy: bool = False, parent=None):
        super().__init__(parent)
        self.key = key
        self.healthy = healthy
        # the row's measured reach (records.measured_data), as the document holds it
        self.measured: dict | None = None
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 1, 0, 1)
        lay.setSpacing(SPACING)
        self.number = QLabel(number_text, objectName=f"{key}_number")
        self.number.setFixedWidth(NUMBER_W)
        self.number.setToolTip(QCoreApplication.translate("RomTable", CLEAR_HINT))
        self.number.setContextMenuPolicy(Qt.ContextMenuPolicy.ActionsContextMenu)
        clear = QAction(self.tr("Clear this row"), self.number, objectName=f"{key}_clear")
        clear.triggered.connect(lambda: self.clear_asked.emit(self))
        self.number.addAction(clear)
        lay.addWidget(self.number)
        self.date = DateEdit(f"{key}_date", DATE_W, VISIT, self)
        self.date.set_hint(self.tr("Date of the measurement of the healthy arm") if healthy
                           else self.tr("Date of the measurement (today when the row's first "
                                        "value is typed)"))
        self.date.textChanged.connect(lambda text: self._typed({"date": text}))
        self.date.editingFinished.connect(lambda: self.field_done.emit(self))
        self.date.picked.connect(lambda: self.field_done.emit(self))
        lay.addWidget(self.date)
        self.edits: dict[str, FieldEdit] = {}
        for name in ROM_FIELDS:
            edit = FieldEdit(name, ANGLE_W, PLACEHOLDERS.get(name, ""), self)
            edit.setObjectName(f"{key}_{name}")
            edit.set_hint(hint(name))
            edit.setAlignment(Qt.AlignmentFlag.AlignRight)
            edit.textChanged.connect(lambda text, name=name: self._value_typed(name, text))
            edit.editingFinished.connect(lambda: self.field_done.emit(self))
            self.edits[name] = edit
            lay.addWidget(edit)
        self.mode = QComboBox(self)
        for mode in MODES:
            self.mode.addItem(QCoreApplication.translate("RomTable", MODE_TEXT[mode]), mode)
        self.mode.setFixedWidth(MODE_W)
        self.mode.setObjectName(f"{key}_mode")
        self.mode.setToolTip(mode_tip())
        self.mode.currentIndexChanged.connect(lambda *_: self._mode_chosen())
        self.mode.activated.connect(lambda *_: self.field_done.emit(self))
        lay.addWidget(self.mode)
        self.result = ResultLabel(self)
        self.result.setObjectName(f"{key}_result")
        self.result.setFixedWidth(RESULT_W)
        self.result.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        lay.addWidget(self.result)
        self.percent = ResultLabel(self)
        self.percent.setObjectName(f"{key}_percent")
        self.percent.setFixedWidth(PCT_W)
        self.percent.setAlignment(Qt.AlignmentFlag.AlignCenter)
        lay.addWidget(self.percent)
        self.notes = QLineEdit(self, objectName=f"{key}_notes")
        self.notes.setFixedWidth(NOTES_W)
        self.notes.setMaxLength(MAX_NOTES)
        self.notes.setPlaceholderText(self.tr("notes"))
        self.notes.textChanged.connect(lambda text: self._notes_typed(text))
        self.notes.editingFinished.connect(lambda: self.field_done.emit(self))
        self._show_notes_tip()
        lay.addWidget(self.notes)
        lay.addStretch(1)

    def _typed(self, texts: dict[str, str]) -> None:
        self.cell_edited.emit(self, texts)
        self.edited.emit(self)

    def _value_typed(self, name: str, text: str) -> None:
        """A visit's date becomes today when its first value is typed (still editable);
        one edit of the document with the value."""
        texts = {name: text}
        if not self.healthy and not self.date.text().strip() and text.strip():
            with QSignalBlocker(self.date):
                self.date.set_value(dt.date.today())
            texts["date"] = self.date.text()
        self._typed(texts)

    def _notes_typed(self, text: str) -> None:
        self._show_notes_tip()
        self._typed({"notes": text})

    def _show_notes_tip(self) -> None:
        """The whole note in the tooltip: the cell shows only its start."""
        note = self.notes.text()
        self.notes.setToolTip(self.tr("Notes of this row:") + "\n" + note if note.strip() else
                              self.tr("Notes of this row (why a visit has no values, how "
                                      "it was measured, …)"))

    def _mode_chosen(self) -> None:
        self.choice_edited.emit(self, "mode", self.mode.currentData())
        self.edited.emit(self)

    # --- the row's content -------------------------------------------------------------
    def focus_chain(self) -> list[QWidget]:
        """Widgets in the order a therapist reads the sheet row, for the tab order."""
        return [self.date] + [self.edits[n] for n in ROM_FIELDS] + [self.mode, self.notes]

    def cell(self, name: str) -> QLineEdit:
        """The cell of a document field (ROW_CELLS)."""
        if name == "date":
            return self.date
        if name == "notes":
            return self.notes
        return self.edits[name]

    def typed(self) -> dict[str, str]:
        """The row's values exactly as typed, for parse_sheet."""
        data: dict[str, str] = {name: edit.text() for name, edit in self.edits.items()}
        data["mode"] = self.mode.currentData()
        return data

    def shoulder_filled(self) -> list[bool]:
        return [bool(self.edits[n].text().strip()) for n in ROM_FIELDS[:6]]

    def is_blank(self) -> bool:
        return not any(e.text().strip() for e in self.edits.values())

    def is_complete(self) -> bool:
        return all(self.shoulder_filled())

    def show_errors(self, errors: dict[str, str]) -> None:
        for name, edit in self.edits.items():
            edit.set_error(errors.get(name))

    def load(self, visit: Visit | None) -> None:
        """Fill the row from a visit of the document (None clears it): each cell's value,
        or the text kept where it had none; emits no signal."""
        typed = visit.typed if visit else {}
        self.measured = visit.measured if visit else None
        self.blockSignals(True)
        try:
            for name, edit in self.edits.items():
                edit.show_stored(getattr(visit, name) if visit else None, typed.get(name))
                edit.set_error(None)
            self.mode.setCurrentIndex(max(0, self.mode.findData(visit.mode if visit
                                                                else MODES[0])))
            self.date.show_stored(visit.date if visit else None, typed.get("date"))
            self.notes.setText(visit.notes if visit else "")
            self.notes.setCursorPosition(0)
        finally:
            self.blockSignals(False)
        self._show_notes_tip()


def _header_label(text: str, width: int | None, tooltip: str = "") -> QLabel:
    label = QLabel(text)
    label.setToolTip(tooltip)
    if width:
        label.setFixedWidth(width)
    label.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignBottom)
    font = label.font()
    font.setBold(True)
    label.setFont(font)
    return label


class RomTable(QWidget):
    """Visit rows V1..Vn (six like the sheet, more on request, scrolling) and the healthy row."""

    row_edited = Signal(object)
    row_done = Signal(object)
    cell_edited = Signal(object, object)  # see RomRow
    choice_edited = Signal(object, str, object)
    clear_asked = Signal(object)
    rows_changed = Signal()
    focus_chain_changed = Signal()  # a row was added: the window chains the tab order again

    def __init__(self, parent=None):
        super().__init__(parent)
        outer = QVBoxLayout(self)
        outer.setContentsMargins(0, 0, 0, 0)
        outer.setSpacing(2)
        header = QHBoxLayout()
        header.setSpacing(SPACING)
        header.addWidget(_header_label("", NUMBER_W))
        header.addWidget(_header_label(self.tr("Date"), DATE_W))
        for name in ROM_FIELDS:
            header.addWidget(_header_label(sheet_label(name), ANGLE_W, hint(name)))
        header.addWidget(_header_label(self.tr("RoM"), MODE_W, mode_tip()))
        header.addWidget(_header_label(self.tr("Volume ± abs. error (rel. error %)"), RESULT_W))
        percent = self.percent_header = _header_label(self.tr("% of healthy"), PCT_W)
        percent.setAlignment(Qt.AlignmentFlag.AlignHCenter | Qt.AlignmentFlag.AlignBottom)
        header.addWidget(percent)
        header.addWidget(_header_label(self.tr("Notes"), NOTES_W))
        header.addStretch(1)
        outer.addLayout(header)

        self._visit_box = QWidget()
        self._visit_layout = QVBoxLayout(self._visit_box)
        self._visit_layout.setContentsMargins(0, 0, 0, 0)
        self._visit_layout.setSpacing(0)
        self._visit_layout.addStretch(1)
        self.scroll = QScrollArea()
        self.scroll.setWidget(self._visit_box)
        self.scroll.setWidgetResizable(True)
        self.scroll.setFrameShape(QFrame.Shape.NoFrame)
        self.scroll.setFocusPolicy(Qt.FocusPolicy.NoFocus)  # a cell scrolls into view itself
        self.scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        outer.addWidget(self.scroll)

        line = QFrame()
        line.setFrameShape(QFrame.Shape.HLine)
        line.setFrameShadow(QFrame.Shadow.Sunken)
        outer.addWidget(line)
        self.healthy = RomRow("Vh", self.tr("healthy"), healthy=True)
        self._wire(self.healthy)
        outer.addWidget(self.healthy)

        self.visits: list[RomRow] = []
        self.birth = None  # the patient's birth date: no visit may be before it
        for _ in range(SHEET_ROWS):
            self.add_row()

    def _wire(self, row: RomRow) -> None:
        row.edited.connect(self.row_edited)
        row.field_done.connect(self.row_done)
        row.cell_edited.connect(self.cell_edited)
        row.choice_edited.connect(self.choice_edited)
        row.clear_asked.connect(self.clear_asked)

    def add_row(self) -> RomRow:
        """Append a visit row below the last one (the sheet's 7th, 8th, ... row)."""
        n = len(self.visits) + 1
        row = RomRow(f"V{n}", f"{n}.")
        row.date.birth = self.birth
        self._wire(row)
        self._visit_layout.insertWidget(len(self.visits), row)
        self.visits.append(row)
        self._fit_scroll()
        self.rows_changed.emit()  # first: the Graphics block gets the row's box
        self.focus_chain_changed.emit()
        return row

    def scroll_to_end(self) -> None:
        """Show the last visit row once the scroll area has taken in the new row's height."""
        bar = self.scroll.verticalScrollBar()

        def to_end(_lo: int, hi: int) -> None:
            bar.rangeChanged.disconnect(to_end)
            bar.setValue(hi)

        bar.rangeChanged.connect(to_end)

    def _fit_scroll(self) -> None:
        """Show the sheet's six rows at once; beyond that the visit rows scroll."""
        row_h = self.visits[0].sizeHint().height()
        shown = min(len(self.visits), SHEET_ROWS)
        self.scroll.setFixedHeight(row_h * shown + 2)

    def focus_chain(self) -> list[QWidget]:
        """Every cell in sheet order: row 1 date .. RoM, row 2 .., the healthy row."""
        return [w for row in self.visits + [self.healthy] for w in row.focus_chain()]

    def rows(self) -> list[RomRow]:
        return self.visits + [self.healthy]

    def row_with_focus(self) -> RomRow | None:
        """The row whose cell has the keyboard focus, if any."""
        focused = QApplication.focusWidget()
        return next((row for row in self.rows() if focused is not None and
                     row.isAncestorOf(focused)), None)

    def row(self, key: str) -> RomRow:
        return next(r for r in self.rows() if r.key == key)

    def set_birth(self, birth) -> None:
        """Check every visit date against the patient's birth date (None: unknown)."""
        self.birth = birth
        for row in self.rows():
            row.date.birth = birth
            if row.date.text().strip() or row.date.error:
                row.date.check()

    def set_row_count(self, count: int) -> None:
        while len(self.visits) < max(count, SHEET_ROWS):
            self.add_row()

    def set_reference(self, ref_key: str) -> None:
        """Head the % column with what it is relative to (Vh healthy, Vn normal arm)."""
        if ref_key == "Vn":
            self.percent_header.setText(self.tr("% of normal"))
            self.percent_header.setToolTip(self.tr(
                "% of the normal arm (AAOS ranges at this height), Vn"))
        else:
            self.percent_header.setText(self.tr("% of healthy"))
            self.percent_header.setToolTip(self.tr("% of the healthy arm, Vh"))

    def set_healthy_side(self, side_text: str) -> None:
        self.healthy.number.setText(self.tr("healthy"))
        self.healthy.number.setToolTip(self.tr("The healthy arm ({0}), shown mirrored").format(
            side_text) + "\n" + QCoreApplication.translate("RomTable", CLEAR_HINT))
