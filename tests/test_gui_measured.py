"""Measured reach in the window: File ▸ Import measured reach… adds a recording to a row,
the Measured tab shows its figures, the 3-D view draws its points, the row keeps it through
a save, and a file that cannot be placed is refused with its reason."""

from __future__ import annotations

import numpy as np
import pytest

from awsapp.gui.measured import ImportDialog
from awsapp.measured.compare import compare_measured
from awsapp.measured.record import reach_of
from awsapp.records.demo import demo_patient
from tests.gui_support import WAIT_MS
from tests.test_measured import fk_points


def _answer(monkeypatch, key, path, wrist="", shoulder="", offset=""):
    monkeypatch.setattr(ImportDialog, "exec", lambda self: ImportDialog.DialogCode.Accepted)
    monkeypatch.setattr(ImportDialog, "choice",
                        lambda self: (key, str(path), wrist, shoulder, offset))


def test_import_shows_the_figures_and_the_row_keeps_them(qtbot, db_window, db, monkeypatch,
                                                         tmp_path):
    w = db_window
    patient = demo_patient()
    db.save_patient(patient)
    w.load_patient(db.load_patient(patient.id))
    qtbot.waitUntil(lambda: w.results.outcome("V1") is not None, timeout=WAIT_MS)
    outcome = w.results.outcome("V1")
    path = tmp_path / "reach.csv"
    pts = fk_points(outcome.inputs, outcome.settings, n=3000)
    np.savetxt(path, pts, delimiter=",", header="x_cm,y_cm,z_cm", comments="")
    _answer(monkeypatch, "V1", path)
    w.act_import_measured.trigger()
    qtbot.waitUntil(lambda: "V1" in w.measured.values(), timeout=WAIT_MS)
    record = w.table.row("V1").measured
    assert record["file"] == "reach.csv" and record["frames"] == len(pts)
    expected = compare_measured(reach_of(record), outcome.result)
    shown = w.measured.values()["V1"]
    assert shown[0] == f"{100 * expected['inside_share']:.0f} %" and shown[0] != "0 %"
    assert shown[3] == f"{expected['planes']['sagittal']['dice']:.2f}"
    assert w.compare_tabs.currentWidget() is w.measured
    assert "V1" in w.controls.selected()  # drawn: the measured points lie over its envelope
    qtbot.waitUntil(lambda: any(name.startswith("measured-") for name in w.view.plotter.actors),
                    timeout=WAIT_MS)
    qtbot.waitUntil(lambda: w.autosave(ask=False).ok, timeout=WAIT_MS)
    assert db.load_patient(patient.id).visits[0].measured == record  # saved with the row
    try:  # a language switch builds the form again: the row keeps its recording
        w.set_language("sl")
        assert w.table.row("V1").measured == record
        qtbot.waitUntil(lambda: w.measured.values().get("V1", [""])[0] == shown[0],
                        timeout=WAIT_MS)
    finally:
        w.set_language("en")
    assert w.current_patient().visits[0].measured == record


@pytest.mark.parametrize("text, reason", [
    ("x_in,y_in,z_in\n1,2,3\n", "unknown units 'in'"),
    ("x_cm,y_cm,z_cm\nnan,nan,nan\n", "every frame is NaN"),
])
def test_a_file_that_cannot_be_placed_is_refused(qtbot, window, monkeypatch, tmp_path, text,
                                                 reason):
    window.load_patient(demo_patient())
    qtbot.waitUntil(lambda: window.results.outcome("V2") is not None, timeout=WAIT_MS)
    path = tmp_path / "bad.csv"
    path.write_text(text)
    _answer(monkeypatch, "V2", path)
    window.act_import_measured.trigger()
    qtbot.waitUntil(lambda: reason in window.measured.note.text(), timeout=WAIT_MS)
    assert window.table.row("V2").measured is None and window.measured.values() == {}


def test_the_dialogs_vertical_axis_and_heading_reach_the_import(qtbot, window, monkeypatch,
                                                                tmp_path):
    """What the therapist types under Vertical axis and Subject faces is used: a heading
    that is not a number is refused by name (it used to be dropped, and the file placed by
    the frame found in it)."""
    window.load_patient(demo_patient())
    qtbot.waitUntil(lambda: window.results.outcome("V1") is not None, timeout=WAIT_MS)
    outcome = window.results.outcome("V1")
    path = tmp_path / "reach.csv"
    np.savetxt(path, fk_points(outcome.inputs, outcome.settings, n=300), delimiter=",",
               header="x_cm,y_cm,z_cm", comments="")

    def typed(dialog):
        dialog.row.setCurrentText("V1")
        dialog.path.setText(str(path))
        dialog.up.setText("+Z")
        dialog.heading.setText("north")
        return ImportDialog.DialogCode.Accepted

    monkeypatch.setattr(ImportDialog, "exec", typed)
    window.act_import_measured.trigger()
    qtbot.waitUntil(lambda: "heading: give degrees, not 'north'" in window.measured.note.text(),
                    timeout=WAIT_MS)
    assert window.table.row("V1").measured is None


def test_without_a_computed_row_it_asks_for_one_first(qtbot, window, monkeypatch):
    opened = []
    monkeypatch.setattr(ImportDialog, "exec", lambda self: opened.append(self) or 0)
    window.act_import_measured.trigger()
    assert not opened and "Compute a row first" in window.statusBar().currentMessage()

