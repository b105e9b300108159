"""Edit ▸ Undo/Redo over every edit of the sheet (issue 25): real keys, the saved patient."""

from __future__ import annotations

import datetime as dt

from PySide6.QtCore import Qt

from tests.gui_support import WAIT_MS, close_window, focus, make_window
from tests.records_samples import MEASURED
from tests.test_gui_document import noted_patient

CTRL = Qt.KeyboardModifier.ControlModifier
SHIFT = Qt.KeyboardModifier.ShiftModifier


def test_ctrl_z_in_a_cell_undoes_the_edit_and_the_undo_is_saved(qtbot, db):
    db.save_patient(noted_patient())
    [summary] = db.list_patients()
    w = make_window(qtbot, db.load_patient(summary.id), db=db)
    try:
        focus(qtbot, w.header.name)
        w.header.name.end(False)
        qtbot.keyClicks(w.header.name, "xy")
        qtbot.keyClick(w.header.name, Qt.Key.Key_Tab)  # autosave
        assert db.load_patient(summary.id).name == "Ana Novakxy"
        focus(qtbot, w.header.name)
        qtbot.keyClick(w.header.name, Qt.Key.Key_Z, CTRL)  # the two letters are one step
        assert w.header.name.text() == "Ana Novak"
        assert db.load_patient(summary.id).name == "Ana Novak"  # saved again at once
        qtbot.keyClick(w.header.name, Qt.Key.Key_Z, CTRL | SHIFT)
        assert w.header.name.text() == "Ana Novakxy"
        assert db.load_patient(summary.id).name == "Ana Novakxy"
    finally:
        close_window(w)


def test_a_value_and_the_date_it_brought_are_undone_together(qtbot, db_window, db):
    w = db_window
    row = w.table.visits[0]
    focus(qtbot, row.edits["flexion"])
    qtbot.keyClicks(row.edits["flexion"], "12")
    qtbot.keyClick(row.edits["flexion"], Qt.Key.Key_Tab)
    assert row.date.value() == dt.date.today()
    focus(qtbot, row.notes)
    qtbot.keyClicks(row.notes, "sore")
    assert [v.notes for v in w.current_patient().visits] == ["sore"]
    qtbot.keyClick(row.notes, Qt.Key.Key_Z, CTRL)
    assert row.notes.text() == "" and w.current_patient().visits[0].flexion == 12.0
    qtbot.keyClick(row.notes, Qt.Key.Key_Z, CTRL)
    assert row.edits["flexion"].text() == "" and row.date.text() == ""
    assert w.current_patient().visits == []
    assert w.act_undo.isEnabled() is False and w.act_redo.isEnabled()
    assert [a.text() for a in w.menuBar().actions()][1] == "&Edit"


def test_undo_of_the_model_computes_with_the_old_one_again(qtbot, db_window):
    w = db_window
    combo = w.arm.model
    before = combo.currentData()
    other = combo.findData("simplified" if before != "simplified" else "shoulder-complex")
    combo.setCurrentIndex(other)
    assert w.current_patient().model == combo.currentData() != before
    assert w.results.settings.model == combo.currentData()
    w.act_undo.trigger()
    assert combo.currentData() == before == w.current_patient().model
    assert w.results.settings.model == before


def test_clear_row_empties_a_visit_in_one_step_that_undo_brings_back_whole(qtbot, db):
    patient = noted_patient()
    patient.visits[0].mode = "passive"
    patient.visits[0].measured = MEASURED
    patient.visits[1].typed = {"flexion": "ca. 90"}  # kept as typed: not a number
    db.save_patient(patient)
    [summary] = db.list_patients()
    w = make_window(qtbot, db.load_patient(summary.id), db=db)
    try:
        row = w.table.visits[0]
        qtbot.waitUntil(lambda: row.percent.text().endswith(" %"), timeout=WAIT_MS)
        w.clear_focused_row()  # the cursor is in the header: nothing to clear
        assert w.statusBar().currentMessage() == "Put the cursor in the row to clear first"
        assert len(db.load_patient(summary.id).visits) == 2
        focus(qtbot, row.edits["abduction"])
        w.act_clear_row.trigger()  # Edit ▸ Clear row
        cells = [row.date, *row.edits.values(), row.notes]
        assert [c.text() for c in cells] == [""] * len(cells)
        assert row.mode.currentData() == "active" and row.result.text() == ""
        assert row.percent.text() == ""  # no old % struck through either
        assert w.editor.document.row("V1").measured is None
        stored = db.load_patient(summary.id)  # saved at once: the second visit is left
        assert [v.notes for v in stored.visits] == ["did not come: flu"]
        qtbot.keyClick(row.edits["abduction"], Qt.Key.Key_Z, CTRL)  # one step back, whole
        assert row.notes.text() == "after the operation; pain at 60°"
        assert row.mode.currentData() == "passive" and row.date.text() == "1.3.2024"
        stored = db.load_patient(summary.id)
        assert [(v.notes, v.mode) for v in stored.visits] == [
            ("after the operation; pain at 60°", "passive"), ("did not come: flu", "active")]
        assert stored.visits[0].flexion == patient.visits[0].flexion
        assert stored.visits[0].measured == MEASURED == w.table.visits[0].measured

        second = w.table.visits[1]
        assert second.edits["flexion"].text() == "ca. 90"
        second.number.actions()[0].trigger()  # "Clear this row" on its number
        assert second.date.text() == "" and second.edits["flexion"].text() == ""
        assert [v.notes for v in db.load_patient(summary.id).visits] == [
            "after the operation; pain at 60°"]
        focus(qtbot, second.notes)
        qtbot.keyClick(second.notes, Qt.Key.Key_Z, CTRL)
        assert second.edits["flexion"].text() == "ca. 90"
        assert db.load_patient(summary.id).visits[1].typed == {"flexion": "ca. 90"}
    finally:
        close_window(w)
