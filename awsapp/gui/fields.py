"""Form cells that keep what the therapist typed and show the engine's message when wrong.

Nothing is parsed here: the engine's `parse_sheet` is the single judge of a value, and a
wrong value stays in its cell, red, with the message as tooltip, until it is corrected.
"""

from __future__ import annotations

import datetime as dt

from PySide6.QtCore import QDate, QEvent, QLocale, QObject, Qt, Signal
from PySide6.QtGui import QFont, QIcon, QKeySequence, QPainter
from PySide6.QtWidgets import QCalendarWidget, QLabel, QLineEdit

from awsapp.engine.numbers import number_text
from awsapp.paths import resource
from awsapp.records.aws_file import MAX_TYPED
from awsapp.records.dates import BIRTH, DateError, parse_date, show

from .i18n import translate_message

INVALID_STYLE = "QLineEdit { background: #fde4e4; border: 1px solid #c62828; }"


class FieldEdit(QLineEdit):
    """One typed value of the sheet (an angle, the height)."""

    def __init__(self, name: str, width: int, placeholder: str = "", parent=None):
        super().__init__(parent)
        self.name = name
        self.error: str | None = None
        self._hint = ""
        self.setObjectName(name)
        self.setFixedWidth(width)
        self.setPlaceholderText(placeholder)
        self.setMaxLength(MAX_TYPED)  # what a stored cell's typed text may hold (.aws file)

    def set_hint(self, hint: str) -> None:
        """The tooltip shown while the value is fine (what to type here)."""
        self._hint = hint
        if self.error is None:
            self.setToolTip(hint)

    def set_error(self, message: str | None) -> None:
        if message == self.error:
            return
        self.error = message
        self.setStyleSheet(INVALID_STYLE if message else "")
        self.setToolTip(message or self._hint)

    def set_value(self, value) -> None:
        """Show a stored number the way a therapist writes it (65, not 65.0), to its last
        digit: the text read again is the value stored (engine.numbers.number_text)."""
        self.setText("" if value is None else number_text(value))

    def show_stored(self, value, text: str | None) -> None:
        """A stored cell: its typed text where it holds no value (patient.TYPED_*), else
        the value."""
        if text is None:
            self.set_value(value)
        else:
            self.setText(text)


class DateEdit(FieldEdit):
    """A date typed as text, read by `awsapp.records.dates` when the field is left, with a
    calendar button inside the field.

    Qt's section-based QDateEdit moved the focus on '.', so a date typed as written
    (12.3.1968) spilled into the next field; here every key stays in the field. A date
    that cannot be taken keeps its text, red, with the reason; an understood one is shown
    as 12.3.1968 with the full date in the tooltip, so 3/12 read as 3 December is visible.
    """

    picked = Signal()  # a day was chosen in the calendar (the field is then done)

    def __init__(self, name: str, width: int, kind: str, parent=None):
        super().__init__(name, width, "", parent)
        self.kind = kind
        self.birth: dt.date | None = None  # a visit's lower bound: the patient's birth date
        self.setPlaceholderText(self.tr("d.m.yyyy"))
        icon = QIcon(str(resource("icons", "calendar.svg")))
        self.calendar_action = self.addAction(icon, QLineEdit.ActionPosition.TrailingPosition)
        self.calendar_action.setToolTip(self.tr("Pick the date in a calendar"))
        self.calendar_action.triggered.connect(self.open_calendar)
        self.editingFinished.connect(self.check)

    def parsed(self) -> dt.date | None:
        """The date the text names (None when blank); raises DateError when it cannot."""
        return parse_date(self.text(), self.kind, birth=self.birth)

    def value(self) -> dt.date | None:
        """The date if the text is a valid one, else None (the text stays as typed)."""
        try:
            return self.parsed()
        except DateError:
            return None

    def set_value(self, value: dt.date | None) -> None:
        self.setText("" if value is None else show(value))
        self.check()

    def show_stored(self, value: dt.date | None, text: str | None) -> None:
        """The stored date, or the text kept where it was not a valid one, red with its
        reason."""
        if text is None:
            self.set_value(value)
        else:
            self.setText(text)
            self.check()

    def check(self) -> bool:
        """Read the text: show the date as the form writes it, or the reason in red."""
        try:
            day = self.parsed()
        except DateError as exc:
            self.set_error(translate_message(exc.template, exc.params, "DateError"))
            return False
        self.set_error(None)
        if day is not None and self.text() != show(day):
            self.setText(show(day))
        self.set_hint(QLocale().toString(QDate(day.year, day.month, day.day),
                                         QLocale.FormatType.LongFormat) if day else "")
        return True

    def open_calendar(self) -> None:
        """A month calendar below the field, at the field's date or a sensible month."""
        popup = QCalendarWidget(self, windowFlags=Qt.WindowType.Popup)
        popup.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        popup.setObjectName(f"{self.objectName()}_calendar")
        popup.setGridVisible(True)
        today = dt.date.today()
        popup.setMaximumDate(QDate(today.year, today.month, today.day))
        start = self.value() or (today.replace(year=today.year - BIRTH_CALENDAR_YEARS,
                                               day=min(today.day, 28))
                                 if self.kind == BIRTH else today)
        popup.setSelectedDate(QDate(start.year, start.month, start.day))
        popup.clicked.connect(lambda day: self._take(popup, day))
        popup.activated.connect(lambda day: self._take(popup, day))
        popup.move(self.mapToGlobal(self.rect().bottomLeft()))
        popup.show()
        popup.setFocus()

    def _take(self, popup: QCalendarWidget, day: QDate) -> None:
        popup.close()
        self.setText(show(dt.date(day.year(), day.month(), day.day())))
        self.textEdited.emit(self.text())
        self.check()
        self.setFocus()
        self.picked.emit()


BIRTH_CALENDAR_YEARS = 40
"""An empty birth date's calendar opens this many years back: most patients are adults."""


class EnterMovesOn(QObject):
    """Enter in a cell moves to the next one, like Tab, as on a paper sheet's next box.

    Ctrl+Z and Ctrl+Shift+Z in a cell are the window's Edit ▸ Undo/Redo, not the cell's own
    undo: one history of every edit (the document's, gui.sheet_editor), so an undo in a cell
    is saved like any edit."""

    def eventFilter(self, watched, event) -> bool:  # noqa: N802 (Qt's name)
        if event.type() == QEvent.Type.ShortcutOverride and isinstance(watched, QLineEdit) \
                and (event.matches(QKeySequence.StandardKey.Undo)
                     or event.matches(QKeySequence.StandardKey.Redo)):
            return True  # not accepted: the window's shortcut takes the key
        if event.type() == QEvent.Type.KeyPress and \
                event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter) and \
                isinstance(watched, QLineEdit):
            watched.focusNextChild()
            return True
        return False


class ElidedLabel(QLabel):
    """A one-line label that ends in '…' where its text is wider than the label, instead of
    being cut by the next column; the whole text stays its text() (and the callers put it
    in the tooltip and the status bar)."""

    def paintEvent(self, event) -> None:  # noqa: N802 (Qt's name)
        rect = self.contentsRect()
        metrics = self.fontMetrics()
        if metrics.horizontalAdvance(self.text()) <= rect.width():
            super().paintEvent(event)
            return
        painter = QPainter(self)
        elided = metrics.elidedText(self.text(), Qt.TextElideMode.ElideRight, rect.width())
        self.style().drawItemText(painter, rect, int(self.alignment()), self.palette(),
                                  self.isEnabled(), elided, self.foregroundRole())


class ResultLabel(ElidedLabel):
    """A result cell: current, a first estimate ("≈", italic), out of date (grey, struck
    through), an error, or empty.

    A number is shown as current only while it belongs to exactly what the row holds; any
    edit turns it stale at once, so an old volume is never read as the new one.
    """

    EMPTY, CURRENT, ESTIMATE, STALE, ERROR, NOTE = ("empty", "current", "estimate", "stale",
                                                    "error", "note")
    _COLOURS = {"current": "#111111", "estimate": "#333333", "stale": "#9a9a9a",
                "error": "#c62828", "note": "#666666", "empty": "#666666"}

    def __init__(self, parent=None):
        super().__init__(parent)
        self.state = self.EMPTY
        self.value_text = ""  # the last result text, kept while stale
        self._apply()

    def show_current(self, text: str, tooltip: str = "") -> None:
        self.value_text = text
        self._set(self.CURRENT, text, tooltip)

    def show_estimate(self, text: str, tooltip: str) -> None:
        """The row's volume by the papers' procedure, until the converged one replaces it."""
        self.value_text = text
        self._set(self.ESTIMATE, text, tooltip)

    def mark_stale(self, why: str | None = None) -> None:
        if self.value_text:
            self._set(self.STALE, self.value_text, why or self.tr(
                "Out of date: the row changed; a new result follows when it is complete and "
                "valid."))

    def show_error(self, message: str) -> None:
        self._set(self.ERROR, message, message)

    def show_note(self, text: str, tooltip: str = "") -> None:
        """Something that is not a result (incomplete row, computing)."""
        self._set(self.NOTE, text, tooltip)

    def clear_result(self) -> None:
        self.value_text = ""
        self._set(self.EMPTY, "", "")

    def _set(self, state: str, text: str, tooltip: str) -> None:
        self.state = state
        self.setText(text)
        self.setToolTip(tooltip)
        self._apply()

    def _apply(self) -> None:
        font = QFont(self.font())
        font.setStrikeOut(self.state == self.STALE)
        font.setItalic(self.state in (self.NOTE, self.STALE, self.ESTIMATE))
        self.setFont(font)
        self.setStyleSheet(f"QLabel {{ color: {self._COLOURS[self.state]}; }}")
