"""The sheet as a form: validation at the field, tab order, rows, the demo patient, help."""

from __future__ import annotations

from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

from awsapp.engine.inputs import InputError, parse_sheet
from awsapp.engine.workspace import compute
from awsapp.gui.fields import INVALID_STYLE, ResultLabel
from awsapp.records.demo import demo_patient
from tests.gui_support import WAIT_MS, close_window, fresh_row, make_window, sheet_fields, type_row


def engine_message(values: dict, field: str, **context) -> str:
    with pytest.raises(InputError) as info:
        parse_sheet(sheet_fields(values, **context))
    return info.value.errors[field]


def test_a_non_number_turns_the_field_red_with_the_engines_message(qtbot, window):
    row = window.table.visits[0]
    values = dict(fresh_row(), flexion="6x5")
    with qtbot.assertNotEmitted(window.results.result_ready, wait=800):
        type_row(qtbot, row, values)
    message = engine_message(values, "flexion")
    edit = row.edits["flexion"]
    assert "not a number" in message
    assert edit.text() == "6x5"  # nothing typed is lost
    assert edit.error == message and edit.toolTip() == message
    assert edit.styleSheet() == INVALID_STYLE
    assert row.result.state == ResultLabel.ERROR and row.result.text() == message
    assert message in window.statusBar().currentMessage()
    assert window.results.outcome("V1") is None
    edit.setFocus()
    edit.selectAll()
    with qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS):
        qtbot.keyClicks(edit, "65")
    assert edit.error is None and edit.styleSheet() == ""
    assert row.result.state == ResultLabel.CURRENT


def test_elbow_minimum_above_maximum_is_refused(qtbot, window):
    row = window.table.visits[0]
    values = dict(fresh_row(), elbow_flexion="40", elbow_extension="-60")
    with qtbot.assertNotEmitted(window.results.result_ready, wait=800):
        type_row(qtbot, row, values)
    message = engine_message(values, "elbow_extension")
    assert row.edits["elbow_extension"].error == message
    assert row.result.text() == message
    assert row.edits["elbow_flexion"].text() == "40"


def test_a_partial_row_waits_without_flagging_the_empty_cells(qtbot, window):
    row = window.table.visits[0]
    type_row(qtbot, row, {"flexion": "120", "retroflexion": "40"})
    assert all(edit.error is None for edit in row.edits.values())
    assert row.result.state == ResultLabel.NOTE
    assert "Abd." in row.result.text() and "Int.r." in row.result.text()
    type_row(qtbot, row, {"abduction": "999"})
    assert "beyond what the joint can do" in row.edits["abduction"].error


def test_height_300_is_refused_at_the_height_field(qtbot, window):
    row = window.table.visits[0]
    with qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS):
        type_row(qtbot, row, fresh_row())
    window.arm.height.setFocus()
    window.arm.height.selectAll()
    qtbot.keyClicks(window.arm.height, "300")
    message = engine_message(fresh_row(), "height_cm", height="300")
    assert window.arm.height.error == message
    assert window.arm.height_error.text() == message
    assert window.arm.height.text() == "300"
    assert row.result.state == ResultLabel.ERROR and message in row.result.text()
    assert window.results.outcome("V1") is None


def test_tab_runs_along_the_row_then_to_the_next_row(qtbot, window):
    window.activateWindow()
    first, second = window.table.visits[:2]
    chain = first.focus_chain() + [second.date]
    assert len(chain) == 1 + 8 + 1 + 1 + 1  # date, angles, mode, notes, the next date
    chain[0].setFocus()
    qtbot.waitUntil(lambda: chain[0].hasFocus())
    for widget in chain[1:]:
        qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_Tab)
        assert widget.hasFocus(), f"Tab went to {QApplication.focusWidget().objectName()}"


def test_add_row_gives_a_seventh_row_that_scrolls_and_computes(qtbot, window):
    assert len(window.table.visits) == 6
    qtbot.mouseClick(window.add_row_button, Qt.MouseButton.LeftButton)
    assert len(window.table.visits) == 7
    row = window.table.visits[6]
    assert row.key == "V7" and row.number.text() == "7."
    bar = window.table.scroll.verticalScrollBar()
    qtbot.waitUntil(lambda: bar.maximum() > 0)  # six rows show, the seventh scrolls
    qtbot.waitUntil(lambda: bar.value() == bar.maximum())  # scrolled to the new row
    values = fresh_row()
    with qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS,
                          check_params_cb=lambda k, _o: k == "V7"):
        type_row(qtbot, row, values)
    assert row.result.text() == compute(parse_sheet(sheet_fields(values)),
                                       cache=None).sheet_text("V7")
    assert window.comparison.row_pick.findData("V7") >= 0
    assert "V7" in window.controls.row_boxes


def test_opens_on_the_demo_patient_with_its_results(qtbot):
    patient = demo_patient()
    w = make_window(qtbot, patient)
    try:
        qtbot.waitUntil(lambda: len(w.results.current_keys()) == 4, timeout=WAIT_MS)
        assert w.header.name.text() == patient.name
        assert w.arm.side_value() == "left" and w.arm.height.text() == "180"
        for i, visit in enumerate(patient.visits):
            row = w.table.visits[i]
            assert row.date.value() == visit.date
            assert row.result.text() == compute(patient.visit_inputs(visit),
                                                cache=None).sheet_text(f"V{i + 1}")
        vh = compute(patient.healthy_inputs(), cache=None)
        assert w.table.healthy.result.text() == vh.sheet_text("Vh")
        v3 = compute(patient.visit_inputs(patient.visits[2]), cache=None).volume_dm3
        assert w.comparison.keys() == ("V3", "Vh")  # the latest visit against the healthy arm
        assert w.comparison.difference.text() == f"Vh − V3 = {vh.volume_dm3 - v3:.1f} dm³"
        assert w.comparison.ratio.text() == f"V3 / Vh = {100 * v3 / vh.volume_dm3:.0f} %"
        assert w.current_patient().visits == patient.visits
    finally:
        close_window(w)


def test_user_guide_opens_inside_the_program(qtbot, window):
    from awsapp.gui.help import HelpDialog

    dialog = HelpDialog(window)
    qtbot.addWidget(dialog)
    text = dialog.browser.toPlainText()
    for topic in ("What to measure", "What the volume and the percentages mean",
                  "The model and its limits", "% of healthy"):
        assert topic in text
    assert len(text) > 2000


@pytest.mark.slow(cpu_s=44)
def test_print_makes_the_report_in_another_process(qtbot, monkeypatch):
    """Print runs `awsapp report` as a process (the window stays free) and opens a preview
    of a PDF that holds the patient's name and the row's volume."""
    from pypdf import PdfReader

    from awsapp.gui import report_preview
    from awsapp.records.patient import Patient

    window = make_window(qtbot, Patient(name="Ana Novak", height_cm=180.0, side="left"))
    values = fresh_row()
    with qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS,
                          check_params_cb=lambda k, _o: k == "V1"):
        type_row(qtbot, window.table.visits[0], values)
    expected = compute(parse_sheet(sheet_fields(values)), cache=None)
    opened = []
    monkeypatch.setattr(report_preview.ReportPreview, "open", lambda self: opened.append(self))
    with qtbot.waitSignal(window.report_ready, timeout=240_000) as blocker:
        window.print_report()
        assert not window.act_print.isEnabled()  # one report at a time
    text = "".join(page.extract_text() for page in PdfReader(blocker.args[0]).pages)
    assert "Ana Novak" in text
    assert f"{expected.volume_dm3:.1f}" in text
    assert window.act_print.isEnabled() and len(opened) == 1
    folder = Path(blocker.args[0]).parent  # the job's folder: the patient's data and the PDF
    assert folder.name.startswith("aws-print-") and (folder / "patient.aws").exists()
    opened[0].done(0)  # the preview closes
    assert not folder.exists()
    close_window(window)
