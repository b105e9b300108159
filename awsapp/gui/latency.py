"""How long the GUI thread is away while a therapist works: event-loop gaps.

A timer ticks every TICK_MS on the GUI thread; the time between two ticks is the longest a
key press could have waited. `GapMeter` records them from the first keystroke of an edit to
the moment everything the edit causes is on the screen (`settled`: every row's result, the
comparison, the training gains, the RSA and the drawn figure). The window test bounds the
worst gap and `python -m awsapp bench --gui` reports the median and the worst, also while
the language is switched and a patient opened (README, "Typing without hitches").
"""

from __future__ import annotations

import statistics

from PySide6.QtCore import QElapsedTimer, QObject, Qt, QTimer
from PySide6.QtTest import QTest

TICK_MS = 10
KEY_MS = 120
"""Between two keys of a quick typist (about eight a second)."""


class GapMeter(QObject):
    """Milliseconds between the ticks of a TICK_MS timer on the GUI thread."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.gaps: list[int] = []
        self._clock = QElapsedTimer()
        self._timer = QTimer(self, interval=TICK_MS)
        self._timer.setTimerType(Qt.TimerType.PreciseTimer)
        self._timer.timeout.connect(lambda: self.gaps.append(self._clock.restart()))

    def start(self) -> None:
        self.gaps = []
        self._clock.start()
        self._timer.start()

    def stop(self) -> None:
        self._timer.stop()
        self.gaps.append(self._clock.elapsed())  # the time since the last tick counts too

    def worst(self) -> int:
        return max(self.gaps)

    def median(self) -> float:
        return statistics.median(self.gaps)


def type_keys(edit, text: str, key_ms: int = KEY_MS) -> None:
    """Type `text` into a field as a person does: key by key, the event loop running
    between the keys (QTest.keyClick sends the real press and release events)."""
    for char in text:
        QTest.keyClick(edit, char)
        QTest.qWait(key_ms)


def type_row(row, values: dict[str, str], key_ms: int = KEY_MS) -> None:
    """Each cell clicked into and typed, then Tab, as on the sheet."""
    for name, text in values.items():
        edit = row.edits[name]
        QTest.mouseClick(edit, Qt.MouseButton.LeftButton)
        edit.selectAll()
        type_keys(edit, text, key_ms)
    QTest.keyClick(row.edits[list(values)[-1]], Qt.Key.Key_Tab)


def settled(window) -> bool:
    """Everything an edit causes is on the screen: no row waits for its result, no worker
    runs (rows, normal arm, comparison, training, RSA), the figure shows the latest wish,
    and the training box shows its converged answer."""
    return (not window.results.has_pending() and not window.tasks.is_busy()
            and window.view.is_idle() and not window.training.is_refining())
