"""File ▸ Cohort…: the database's patients in a table, filtered, plotted and exported."""

import csv
import datetime as dt
import os
import stat
import xml.etree.ElementTree as ET

import pytest
from PySide6.QtCore import QDate
from PySide6.QtGui import QColor, QImage

from awsapp.engine.normative import normative_reference
from awsapp.engine.settings import Settings
from awsapp.engine.workspace import compute
from awsapp.gui.cohort import CohortWindow
from awsapp.gui.cohort_plot import PALETTE, nice_ticks
from awsapp.records.demo import demo_patient
from awsapp.records.patient import Patient, Visit
from tests.gui_support import WAIT_MS


def _cuff_patient() -> Patient:
    def visit(day, fl, abd):
        return Visit(date=day, flexion=fl, retroflexion=40, abduction=abd, adduction=10,
                     external_rotation=45, internal_rotation=50)

    return Patient(name="A. B.", register_number="R-7", diagnosis="Rotator cuff repair",
                   side="right", height_cm=160.0,
                   visits=[visit(dt.date(2024, 1, 10), 90, 80),
                           visit(dt.date(2024, 3, 10), 150, 140)])


def expected(patient):
    """Each visit's volume and the normal arm's, computed here (the window's workers then
    take them from the same result cache)."""
    normal = normative_reference(patient.height_cm, patient.side, Settings(),
                                 scaled=True).volume_dm3
    return {v.date: (compute(patient.visit_inputs(v), Settings()).volume_dm3, normal)
            for v in patient.visits}


def column(w, name):
    from awsapp.cohort.series import TABLE_COLUMNS

    j, model = TABLE_COLUMNS.index(name), w.table.model()
    return [model.index(i, j).data() for i in range(model.rowCount())]


def test_the_table_filters_plots_and_exports(qtbot, db, tmp_path):
    demo, cuff = demo_patient(), _cuff_patient()
    want = {"DEMO-2004": expected(demo), "R-7": expected(cuff)}
    db.save_patient(demo)
    db.save_patient(cuff)
    w = CohortWindow(db)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: all(r.volume_dm3 is not None for r in w.rows), timeout=WAIT_MS)
    assert w.table.model().rowCount() == 5
    for row in w.rows:
        volume, normal = want[row.patient][row.date]
        assert row.volume_dm3 == volume
        assert row.v_per_h3 == pytest.approx(volume / 1000 / (row.height_cm / 100) ** 3)
        assert row.pct_normal == pytest.approx(100 * volume / normal)

    qtbot.keyClicks(w.diagnosis, "CUFF")  # any case
    assert column(w, "patient") == ["R-7", "R-7"]
    w.diagnosis.clear()
    w.side.setCurrentIndex(w.side.findData("left"))
    assert set(column(w, "patient")) == {"DEMO-2004"}
    w.side.setCurrentIndex(w.side.findData(""))
    w.date_from.setDate(QDate(2002, 7, 10))
    w.date_to.setDate(QDate(2023, 12, 31))
    assert column(w, "date") == ["19.7.2002", "5.8.2002"]  # as the sheet writes dates
    w.date_from.setDate(w.date_from.minimumDate())
    w.date_to.setDate(QDate.currentDate())
    assert w.table.model().rowCount() == 5

    w.measure.setCurrentIndex(w.measure.findData("pct_normal"))
    lines = w.plot.lines
    assert list(lines) == ["DEMO-2004 (left)", "R-7 (right)"]
    assert [d for d, _ in lines["DEMO-2004 (left)"]] == [0, 15, 32]  # days since 4.7.2002
    assert [d for d, _ in lines["R-7 (right)"]] == [0, 60]
    late, normal = want["R-7"][dt.date(2024, 3, 10)]
    assert lines["R-7 (right)"][1][1] == pytest.approx(100 * late / normal)

    assert column(w, "model") == ["simplified"] * 5
    w.export_table(tmp_path / "cohort.csv")
    with open(tmp_path / "cohort.csv", newline="") as fh:
        exported = list(csv.DictReader(fh))
    assert [r["patient"] for r in exported] == column(w, "patient")
    assert stat.S_IMODE((tmp_path / "cohort.csv").stat().st_mode) == 0o600
    assert w.export_note.text() == f"5 rows written to {tmp_path / 'cohort.csv'}"
    assert {r["model"] for r in exported} == {"simplified"}
    cuff_row = next(r for r in exported if r["date"] == "2024-03-10")
    assert cuff_row["side"] == "right" and cuff_row["diagnosis"] == "Rotator cuff repair"
    assert float(cuff_row["volume_dm3"]) == pytest.approx(late, abs=0.05)
    assert float(cuff_row["pct_normal"]) == pytest.approx(lines["R-7 (right)"][1][1], abs=0.05)

    assert w.export_plot(tmp_path / "plot.png")
    assert w.export_note.text() == f"The plot was written to {tmp_path / 'plot.png'}"
    assert stat.S_IMODE(os.stat(tmp_path / "plot.png").st_mode) == 0o600
    assert stat.S_IMODE(os.stat(tmp_path / "cohort.csv").st_mode) == 0o600
    image = QImage(str(tmp_path / "plot.png"))
    assert (image.width(), image.height()) == (1200, 800)
    colours = {image.pixelColor(x, y).name() for x in range(0, 1200, 2)
               for y in range(0, 800, 2)}
    assert PALETTE[0] in colours and PALETTE[1] in colours  # both lines are drawn
    assert QColor("white").name() in colours

    assert w.export_plot(tmp_path / "plot.svg")
    assert stat.S_IMODE(os.stat(tmp_path / "plot.svg").st_mode) == 0o600
    svg = ET.parse(tmp_path / "plot.svg").getroot()
    text = " ".join("".join(e.itertext()) for e in svg.iter() if e.tag.endswith("text"))
    assert "DEMO-2004 (left)" in text and "R-7 (right)" in text
    assert "Days since the first visit" in text and "% of the normal arm" in text
    strokes = {e.get("stroke") for e in svg.iter() if e.get("stroke")}
    assert PALETTE[0] in strokes and PALETTE[1] in strokes
    w.tasks.shutdown()


def test_a_batch_output_opens_in_the_window(qtbot, tmp_path):
    path = tmp_path / "out.csv"
    path.write_text("patient_id,date,side,height_cm,diagnosis,volume_dm3,error_dm3,"
                    "normal_dm3,error\n"
                    "S1,1.2.2024,left,200,stroke,400,4,800,\n"
                    "S1,1.3.2024,left,200,stroke,600,6,800,\n"
                    "S2,5.2.2024,right,150,stroke,,,,flexion: Fl. is empty\n")
    w = CohortWindow(None)
    qtbot.addWidget(w)
    assert not w.database_button.isEnabled()
    assert w.load_batch(path)
    assert w.table.model().rowCount() == 3
    assert column(w, "v_per_h3") == ["0.0500", "0.0750", ""]  # 400 dm³ / (2 m)³
    assert column(w, "error") == ["", "", "flexion: Fl. is empty"]
    assert w.plot.lines == {"S1 (left)": [(0, 0.05), (29, 0.075)]}
    assert nice_ticks(0.075) == pytest.approx([0.0, 0.02, 0.04, 0.06, 0.08])


def test_file_menu_opens_the_cohort_window(db_window, qtbot):
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication

    file_menu = db_window.menuBar().actions()[0].menu()
    assert db_window.act_cohort in file_menu.actions()
    seen = []

    def look():
        dialog = QApplication.activeModalWidget()
        seen.append((type(dialog).__name__, dialog.windowTitle(), dialog.db is db_window.db,
                     dialog.table.model().rowCount()))
        dialog.reject()

    QTimer.singleShot(0, look)
    db_window.act_cohort.trigger()  # a modal window: `look` closes it
    assert seen == [("CohortWindow", "Cohort", True, 0)]


def test_10000_visits_sort_and_filter_without_rebuilding_a_widget(qtbot, monkeypatch):
    """Sorting and filtering change the model's order only: no widget is made, and only the
    cells on the screen are formatted (a widget table made 120 000 items each time)."""
    from PySide6.QtCore import Qt
    from PySide6.QtWidgets import QWidget

    from awsapp.bench_gui import cohort_rows
    from awsapp.cohort.series import TABLE_COLUMNS
    from awsapp.gui.cohort_model import CohortModel

    rows = cohort_rows(10_000)
    w = CohortWindow(None)
    qtbot.addWidget(w)
    w.resize(1100, 720)
    w.show()
    w.set_rows(rows, "synthetic")
    qtbot.waitExposed(w)
    qtbot.wait(50)  # laid out and painted once
    widgets = len(w.findChildren(QWidget))
    model = w.table.model()
    assert isinstance(model, CohortModel) and model.rowCount() == 10_000
    resets, layouts, formatted = [], [], []
    model.modelReset.connect(lambda: resets.append(1))
    model.layoutChanged.connect(lambda: layouts.append(1))
    real = CohortModel.text
    monkeypatch.setattr(CohortModel, "text", staticmethod(
        lambda row, name: formatted.append(name) or real(row, name)))
    screen = 2 * 60 * len(TABLE_COLUMNS)  # two paints of more rows than the window shows

    header = w.table.horizontalHeader()  # as a click on the heading does
    header.setSortIndicator(TABLE_COLUMNS.index("volume_dm3"), Qt.SortOrder.DescendingOrder)
    w.table.viewport().repaint()
    qtbot.wait(20)
    volumes = [r.volume_dm3 for r in w.shown]
    known = [v for v in volumes if v is not None]
    assert 9_000 < len(known) < 10_000  # some are still computing: they go last
    assert volumes == sorted(known, reverse=True) + [None] * (10_000 - len(known))
    assert 0 < len(formatted) <= screen
    assert (len(resets), len(layouts)) == (0, 1)
    first = model.index(0, TABLE_COLUMNS.index("volume_dm3")).data()
    assert first == f"{known[0]:.1f}"

    formatted.clear()
    qtbot.keyClicks(w.diagnosis, "STROKE")
    qtbot.wait(20)
    assert len(resets) == 6  # one new order per key, nothing else
    assert [r.diagnosis for r in w.shown] == ["stroke"] * 2_000
    volumes = [r.volume_dm3 for r in w.shown if r.volume_dm3 is not None]
    assert volumes == sorted(volumes, reverse=True)  # the sort holds through the filter
    assert len(formatted) <= 6 * screen
    assert len(w.findChildren(QWidget)) == widgets

    waiting = next(i for i, r in enumerate(w.rows) if r.volume_dm3 is None
                   and r.diagnosis == "stroke" and not r.error)
    changed = []
    model.dataChanged.connect(lambda a, b: changed.append((a.row(), b.row())))
    w._computed(waiting, (321.0, 3.2, 600.0))  # a worker finishes one row
    (row, last), = changed
    assert row == last and w.shown[row] is w.rows[waiting]
    assert model.index(row, TABLE_COLUMNS.index("volume_dm3")).data() == "321.0"
    assert len(resets) == 6  # repainted in place, not re-sorted


def test_slovenian_dates_and_numbers_as_the_sheet_shows_them(qtbot):
    from awsapp.cohort.series import TABLE_COLUMNS, Measurement
    from awsapp.gui import i18n

    row = Measurement(patient="R-1", name="", diagnosis="", side="left",
                      date=dt.date(2026, 3, 12), height_cm=170.0, volume_dm3=431.25,
                      error_dm3=4.3, normal_dm3=600.0, model="shoulder-complex")
    i18n.install("sl")
    try:
        w = CohortWindow(None)
        qtbot.addWidget(w)
        w.set_rows([row], "one")
        cells = {name: w.table.model().index(0, j).data()
                 for j, name in enumerate(TABLE_COLUMNS)}
        assert w.date_from.displayFormat() == "d. M. yyyy"
    finally:
        i18n.install("en")
    assert cells["date"] == "12. 3. 2026" and cells["side"] == "leva"
    assert cells["volume_dm3"] == "431,2" and cells["pct_normal"] == "71,9"
    assert cells["model"] != "shoulder-complex"  # the model's Slovenian name
