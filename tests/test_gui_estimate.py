"""Issue 30: after the last key of a row the window shows the volume by the papers' own
procedure, marked "≈", and replaces it with the converged volume when that comes. Real key
events into the real window; the test checks the order of what the result cell showed and
each figure against the engine, never a clock."""

from __future__ import annotations

from awsapp.engine.inputs import parse_sheet
from awsapp.engine.training import estimate_settings
from awsapp.engine.workspace import compute
from awsapp.gui.fields import ResultLabel
from awsapp.gui.i18n import localized
from tests.gui_support import (
    WAIT_MS,
    close_window,
    fresh_row,
    make_window,
    sheet_fields,
    type_row,
)


def _recorded(cell: ResultLabel) -> list[tuple[str, str]]:
    """Every (state, text) the cell shows from now on, in order."""
    shown: list[tuple[str, str]] = []
    original = cell._set

    def record(state: str, text: str, tooltip: str) -> None:
        shown.append((state, text))
        original(state, text, tooltip)

    cell._set = record
    return shown


def test_the_estimate_is_shown_first_then_the_converged_volume_replaces_it(qtbot):
    window = make_window(qtbot)
    # the normal arm first: both methods' kernels are loaded, so neither figure waits on that
    qtbot.waitUntil(lambda: window.results.is_current("Vn"), timeout=WAIT_MS)
    row = window.table.visits[0]
    values = fresh_row((104, 38, 92, 12, 41, 47))
    shown = _recorded(row.result)
    type_row(qtbot, row, values)
    qtbot.waitUntil(lambda: window.results.is_current(row.key), timeout=WAIT_MS)
    states = [state for state, _ in shown]
    assert ResultLabel.ESTIMATE in states
    first, last = states.index(ResultLabel.ESTIMATE), len(states) - 1
    assert states[last] == ResultLabel.CURRENT and first < last
    assert ResultLabel.CURRENT not in states[:first]  # no converged figure before the ≈ one
    settings = window.results.settings
    inputs = window.results.outcome(row.key).inputs
    assert inputs == parse_sheet(sheet_fields(values))  # the row as typed
    rough = compute(inputs, estimate_settings(settings))
    assert shown[first][1] == "≈ " + localized(rough.sheet_text("V1"))
    assert shown[last][1] == localized(compute(inputs, settings).sheet_text("V1"))
    assert not shown[last][1].startswith("≈")
    close_window(window)
