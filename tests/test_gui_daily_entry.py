"""Daily entry at a therapist's typing speed (issue 19): dates typed as written, the paper's
focus order, the sheet leading the view and the comparison, feedback that no load can delay.

Everything is typed with key presses (qtbot.keyClicks / keyClick), never set."""

from __future__ import annotations

import datetime as dt

import pytest
from PySide6.QtCore import QPoint, Qt
from PySide6.QtWidgets import QAbstractButton, QApplication, QLineEdit, QWidget

from awsapp.gui.fields import INVALID_STYLE
from awsapp.records.demo import demo_patient
from awsapp.records.patient import Patient
from tests.gui_support import WAIT_MS, close_window, fresh_row, make_window, type_row

TODAY = dt.date.today()
BIRTH = [  # typed -> understood
    ("12.3.1968", dt.date(1968, 3, 12)),
    ("12. 3. 1968", dt.date(1968, 3, 12)),
    ("12.3.68", dt.date(1968, 3, 12)),
    ("12.03.1968.", dt.date(1968, 3, 12)),
    ("12031968", dt.date(1968, 3, 12)),
    ("1231968", dt.date(1968, 3, 12)),
    ("1968-03-12", dt.date(1968, 3, 12)),
    ("12/3/1968", dt.date(1968, 3, 12)),
    ("12. marec 1968", dt.date(1968, 3, 12)),
    ("12. marca 1968", dt.date(1968, 3, 12)),
    ("12 March 1968", dt.date(1968, 3, 12)),
    ("March 12, 1968", dt.date(1968, 3, 12)),
]
VISIT = [
    ("3.11.2026", dt.date(2026, 11, 3)),
    ("4.7.02", dt.date(2002, 7, 4)),
    ("03112026", dt.date(2026, 11, 3)),
    ("2026-11-03", dt.date(2026, 11, 3)),
    ("3. nov. 2026", dt.date(2026, 11, 3)),
]


def line_texts(window) -> dict[str, str]:
    """Every typed field of the form by name (to see that nothing else changed)."""
    return {e.objectName(): e.text() for e in window.centralWidget().findChildren(QLineEdit)
            if e.objectName() and not e.objectName().startswith("qt_")}


def type_into(qtbot, edit, text: str) -> None:
    """Click into the field, select what it holds, type `text`, press Tab."""
    edit.setFocus()
    qtbot.waitUntil(edit.hasFocus)
    edit.selectAll()
    qtbot.keyClicks(edit, text)
    qtbot.keyClick(edit, Qt.Key.Key_Tab)


@pytest.mark.parametrize(("field", "typed", "expected"),
                         [("birth_date", t, d) for t, d in BIRTH] +
                         [("V1_date", t, d) for t, d in VISIT])
def test_a_date_typed_as_written_stays_in_its_field(qtbot, window, field, typed, expected):
    edit = window.findChild(QLineEdit, field)
    before = line_texts(window)
    type_into(qtbot, edit, typed)
    assert edit.error is None, edit.error
    assert edit.value() == expected
    assert edit.text() == f"{expected.day}.{expected.month}.{expected.year}"
    after = line_texts(window)
    assert {k: v for k, v in after.items() if k != field} == \
        {k: v for k, v in before.items() if k != field}, "a date leaked into another field"
    assert QApplication.focusWidget() is not edit  # Tab left the field, '.' did not


REFUSED = [
    ("birth_date", "31.2.1968", "There is no 31.2.1968: that month has 29 days"),
    ("birth_date", "1.1.2099", "1.1.2099 is in the future"),
    ("birth_date", "30.2.68", "There is no 30.2.1968: that month has 29 days"),
    ("birth_date", "abc", "'abc' is not a date (write it like 12.3.1968)"),
    ("birth_date", "1111968", "'1111968' can be read as 11.1.1968, 1.11.1968: write it with "
                              "dots, e.g. 11.1.1968"),
    ("birth_date", "12.13.1968", "There is no month 13"),
    ("birth_date", "1.1.1850", "1.1.1850 is more than 130 years ago"),
    ("V1_date", "32.1.2026", "There is no 32.1.2026: that month has 31 days"),
    ("V1_date", "1.1.2099", "The visit date 1.1.2099 is in the future"),
    ("V1_date", "12. smarec 2026", "'smarec' is not a month"),
]


@pytest.mark.parametrize(("field", "typed", "message"), REFUSED)
def test_an_impossible_date_is_red_with_its_reason_and_kept(qtbot, window, field, typed,
                                                           message):
    edit = window.findChild(QLineEdit, field)
    type_into(qtbot, edit, typed)
    assert edit.text() == " ".join(typed.split())  # nothing typed is lost
    assert edit.error == message and edit.toolTip() == message
    assert edit.styleSheet() == INVALID_STYLE
    assert edit.value() is None


def test_a_visit_before_the_birth_date_is_refused_and_rechecked(qtbot, window):
    birth, visit = window.header.birth_date, window.table.visits[0].date
    type_into(qtbot, visit, "1.2.1960")
    assert visit.error is None
    type_into(qtbot, birth, "12.3.1968")
    assert visit.error == "The visit 1.2.1960 is before the birth date 12.3.1968"
    assert visit.text() == "1.2.1960"
    type_into(qtbot, birth, "12.3.1958")  # the birth date corrected: the visit is fine
    assert visit.error is None and visit.value() == dt.date(1960, 2, 1)


def test_a_visit_date_becomes_today_with_the_rows_first_value(qtbot, window):
    row = window.table.visits[1]
    assert row.date.text() == ""
    type_into(qtbot, row.edits["flexion"], "100")
    assert row.date.value() == TODAY
    type_into(qtbot, row.date, "4.12.2026")  # still editable
    assert row.date.value() == dt.date(2026, 12, 4)
    type_into(qtbot, row.edits["retroflexion"], "40")
    assert row.date.value() == dt.date(2026, 12, 4)  # a date once there is kept


def test_the_birth_calendar_opens_forty_years_back_and_a_click_takes_the_day(qtbot, window):
    from PySide6.QtWidgets import QCalendarWidget

    birth = window.header.birth_date
    birth.calendar_action.trigger()
    calendar = window.findChild(QCalendarWidget, "birth_date_calendar")
    qtbot.waitUntil(calendar.isVisible)
    assert calendar.yearShown() == TODAY.year - 40
    day = calendar.selectedDate().addDays(3)
    calendar.clicked.emit(day)
    assert birth.value() == dt.date(day.year(), day.month(), day.day())
    assert birth.error is None and not calendar.isVisible()


PAPER_ORDER = ["name", "birth_date", "register_number", "diagnosis", "patient_notes", "side",
               "height_cm", "model"] + [
    f"{key}_{cell}" for key in ("V1", "V2", "V3", "V4", "V5", "V6", "Vh") for cell in (
        "date", "flexion", "retroflexion", "abduction", "adduction", "external_rotation",
        "internal_rotation", "elbow_flexion", "elbow_extension", "mode", "notes")] + [
    "reference", "precise", "add_row"] + [
    f"figure_{key}" for key in ("V1", "V2", "V3", "V4", "V5", "V6", "Vh", "Vn")] + [
    "follow_sheet", "smoothed", "show_body", "show_points", "show_targets", "show_shoulder",
    "view_anterior", "view_posterior", "view_lateral", "view_top", "view_reset"]
"""The sheet's cells as a therapist reads them; each row ends in its notes (issue 25: the
notes, and the healthy row's date, were kept but had no cell); the model beside H (issue
30: it was skipped), then the Graphics block as it is read (the pose waits, disabled, until
the shoulder complex is ticked; of Smoothed / Raw cubes Tab stops at the one chosen, as Qt
does for radio buttons)."""


def test_tab_walks_the_sheet_in_paper_order(qtbot, window):
    window.header.name.setFocus()
    qtbot.waitUntil(window.header.name.hasFocus)
    walked = ["name"]
    for _ in PAPER_ORDER[1:]:
        qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_Tab)
        walked.append(QApplication.focusWidget().objectName())
    assert walked == PAPER_ORDER
    for name in reversed(PAPER_ORDER[:-1]):  # Shift+Tab walks back the same way
        qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_Backtab)
        assert QApplication.focusWidget().objectName() == name
    walked = [QApplication.focusWidget()]  # on round to the name: every field is reached
    for _ in range(400):
        qtbot.keyClick(walked[-1], Qt.Key.Key_Tab)
        if QApplication.focusWidget() is walked[0]:
            break
        walked.append(QApplication.focusWidget())
    skipped_radio = {b for b in window.findChildren(QAbstractButton)
                     if b.autoExclusive() and not b.isChecked()}
    fields = [w for w in window.findChildren(QWidget)
              if w.isVisible() and w.isEnabled() and w not in skipped_radio
              and w.focusProxy() is None  # a tab widget gives its focus to its tab bar
              and w.focusPolicy() & Qt.FocusPolicy.TabFocus == Qt.FocusPolicy.TabFocus]
    assert [w.objectName() or type(w).__name__ for w in fields if w not in walked] == []
    assert len(set(map(id, walked))) == len(walked)  # each once


def test_enter_moves_on_like_tab(qtbot, window):
    for start, following in (("name", "birth_date"), ("birth_date", "register_number"),
                             ("V1_flexion", "V1_retroflexion"), ("height_cm", "model")):
        edit = window.findChild(QLineEdit, start)
        edit.setFocus()
        qtbot.waitUntil(edit.hasFocus)
        qtbot.keyClick(edit, Qt.Key.Key_Return)
        assert QApplication.focusWidget().objectName() == following


def test_the_title_follows_the_name_as_it_is_typed(qtbot, window):
    edit = window.header.name
    edit.setFocus()
    qtbot.keyClicks(edit, "Novak Ana")
    assert window.windowTitle().startswith("Novak Ana — ")


def test_ctrl_n_starts_a_patient_in_the_name_and_ctrl_q_quits_after_saving(qtbot, db):
    w = make_window(qtbot, Patient(height_cm=170.0, side="right"), db=db)
    try:
        type_into(qtbot, w.header.name, "Kranjc Eva")
        qtbot.keyClick(w, Qt.Key.Key_N, Qt.KeyboardModifier.ControlModifier)
        assert [p.name for p in db.list_patients()] == ["Kranjc Eva"]
        assert w.header.name.text() == "" and w.header.name.hasFocus()
        qtbot.keyClicks(w.header.name, "Zupan Luka")
        qtbot.keyClick(w, Qt.Key.Key_Q, Qt.KeyboardModifier.ControlModifier)
        qtbot.waitUntil(lambda: not w.isVisible())
        assert sorted(p.name for p in db.list_patients()) == ["Kranjc Eva", "Zupan Luka"]
    finally:
        close_window(w)


# --- the sheet leads the view ------------------------------------------------------------
def shown(window) -> set[str]:
    return set(window.controls.selected())


def test_a_new_patients_view_follows_the_visits_as_they_are_typed(qtbot, window):
    assert window.comparison.keys() == ("V1", "Vh") and shown(window) == {"Vh"}
    with qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS):
        type_row(qtbot, window.table.visits[0], fresh_row())
    assert window.comparison.keys() == ("V1", "Vh") and shown(window) == {"V1", "Vh"}
    with qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS):
        type_row(qtbot, window.table.visits[1], fresh_row())
    assert window.comparison.keys() == ("V2", "Vh") and shown(window) == {"V1", "V2", "Vh"}
    qtbot.waitUntil(lambda: window.view.drawn_labels[:2] == [
        f"V1  {TODAY.day}.{TODAY.month}.{TODAY.year}",
        f"V2  {TODAY.day}.{TODAY.month}.{TODAY.year}"], timeout=WAIT_MS)


def test_the_demo_and_a_reopened_patient_show_first_newest_and_reference(qtbot, db):
    stored = demo_patient()
    db.save_patient(stored)
    for patient in (demo_patient(), db.load_patient(stored.id)):
        w = make_window(qtbot, patient, db=db)
        try:
            assert w.comparison.keys() == ("V3", "Vh")
            assert shown(w) == {"V1", "V3", "Vh"} and w.controls.follow.isChecked()
        finally:
            close_window(w)


def click_box(qtbot, box) -> None:
    """Click a check box on its square, where a therapist clicks it."""
    qtbot.mouseClick(box, Qt.MouseButton.LeftButton, pos=QPoint(8, box.height() // 2))


def test_the_therapists_pick_is_kept_with_the_patient(qtbot, db):
    stored = demo_patient()
    db.save_patient(stored)
    w = make_window(qtbot, db.load_patient(stored.id), db=db)
    try:
        click_box(qtbot, w.controls.row_boxes["V2"])
        assert shown(w) == {"V1", "V2", "V3", "Vh"} and not w.controls.follow.isChecked()
    finally:
        close_window(w)
    kept = db.load_patient(stored.id)
    assert kept.view_choice == {"rows": ["V1", "V2", "V3", "Vh"], "compare": ["V3", "Vh"]}
    w = make_window(qtbot, kept, db=db)
    try:
        assert shown(w) == {"V1", "V2", "V3", "Vh"} and not w.controls.follow.isChecked()
        click_box(qtbot, w.controls.follow)
        assert shown(w) == {"V1", "V3", "Vh"} and w.controls.follow.isChecked()
    finally:
        close_window(w)
    assert db.load_patient(stored.id).view_choice is None


# --- feedback and reuse, whatever the machine's load (issue 31) ------------------------
def window_settled(w) -> bool:
    """Every row computed and drawn, and the tabs' workers (training, RSA, shape) done."""
    return len(w.results.current_keys()) == 4 and w.view.is_idle() and not any(
        w.tasks.lane(name).is_busy() for name in ("train", "rsa", "compare"))


@pytest.mark.slow(cpu_s=38)
def test_a_wrong_value_is_red_and_the_focus_on_before_any_other_event_is_handled(qtbot):
    """The field's reason and the focus's move happen inside the Tab key's own handler:
    nothing waits in the event loop for them, so no other work (a worker's result, a
    redraw) can come first, however busy the machine. How long it takes is bench --gui's
    `invalid_cell_feedback_s` (goal 0.1 s)."""
    w = make_window(qtbot, demo_patient())
    try:
        qtbot.waitUntil(lambda: window_settled(w), timeout=4 * WAIT_MS)
        renders = []
        w.view.drawn.connect(lambda: renders.append(True))
        row = w.table.visits[0]
        for cell, wrong in (("flexion", "190"), ("abduction", "abc"), ("adduction", "-5"),
                            ("internal_rotation", "200")):
            edit = row.edits[cell]
            edit.setFocus()
            qtbot.waitUntil(edit.hasFocus)
            edit.selectAll()
            qtbot.keyClicks(edit, wrong)
            # QTest's key click sends the press and release directly, without running the
            # event loop: what is true right after it was done by the key's handler itself
            qtbot.keyClick(edit, Qt.Key.Key_Tab)
            assert edit.error and edit.styleSheet() == INVALID_STYLE, cell
            assert QApplication.focusWidget() is not edit, cell
            assert edit.text() == wrong  # kept as typed
            assert not w.runner.is_busy()  # an invalid row starts no computation
        assert renders == []  # and the figure was not redrawn for them on the way
    finally:
        close_window(w)


@pytest.mark.slow(cpu_s=53)
def test_the_print_preview_reuses_the_windows_results_and_computes_nothing_again(
        qtbot, monkeypatch, tmp_path):
    """The report process reads the rows' results from the result cache the window filled:
    after it, the cache holds exactly the entries it held before (an entry computed again
    would be stored anew). How long it takes is bench --gui's `preview_warm_s` (goal 5 s)."""
    from awsapp.engine.cache import DEFAULT_CACHE
    from awsapp.gui import report_preview

    opened = []
    monkeypatch.setattr(report_preview.ReportPreview, "open", lambda self: opened.append(self))
    # The report process reads the window's results from the disk cache. Each test has a
    # cache folder of its own, so results an earlier test left in this process's memory
    # would be on another test's disk: the window must compute (and store) its own.
    DEFAULT_CACHE.clear_memory()
    w = make_window(qtbot, demo_patient())
    try:
        qtbot.waitUntil(lambda: window_settled(w), timeout=4 * WAIT_MS)
        before = sorted(p.name for p in (tmp_path / "cache").rglob("*") if p.is_file())
        assert len(before) >= 4  # the visits, the healthy and the normal arm
        with qtbot.waitSignal(w.report_ready, timeout=240_000):
            w.print_report()
        after = sorted(p.name for p in (tmp_path / "cache").rglob("*") if p.is_file())
        assert len(opened) == 1
        assert after == before
        for page in opened:
            page.close()
    finally:
        close_window(w)


# --- the model of the sheet (issue 13) ----------------------------------------------------
@pytest.mark.slow(cpu_s=39)
def test_the_shoulder_complex_applies_to_every_row_and_is_kept(qtbot, db):
    from PySide6.QtWidgets import QComboBox

    from awsapp.engine.settings import Settings
    from awsapp.engine.workspace import compute

    stored = demo_patient()
    db.save_patient(stored)
    w = make_window(qtbot, db.load_patient(stored.id), db=db)
    try:
        qtbot.waitUntil(lambda: len(w.results.current_keys()) == 4, timeout=4 * WAIT_MS)
        combo = w.findChild(QComboBox, "model")
        combo.setFocus()
        qtbot.keyClick(combo, Qt.Key.Key_Down)  # Simplified, 2004 -> Shoulder complex, 2007
        assert w.arm.model_value() == "shoulder-complex"
        qtbot.waitUntil(lambda: len(w.results.current_keys()) == 4 and
                        all(w.results.outcome(k).settings.model == "shoulder-complex"
                            for k in ("V1", "V2", "V3", "Vh")), timeout=8 * WAIT_MS)
        expected = compute(stored.visit_inputs(stored.visits[0]),
                           Settings(model="shoulder-complex"), cache=None)
        row = w.table.visits[0]
        assert row.result.text() == expected.sheet_text("V1")
        assert "shoulder-complex model" in row.result.toolTip()
        assert "rotation R = RR RA RF" in row.result.toolTip()
        qtbot.waitUntil(lambda: w.results.outcome("Vn") is not None and
                        w.results.outcome("Vn").settings.model == "shoulder-complex",
                        timeout=8 * WAIT_MS)
        w.autosave()
    finally:
        close_window(w)
    assert db.load_patient(stored.id).model == "shoulder-complex"
    w = make_window(qtbot, db.load_patient(stored.id), db=db)
    try:
        assert w.arm.model_value() == "shoulder-complex"
        assert w.results.settings.model == "shoulder-complex"
    finally:
        close_window(w)


def test_file_new_starts_with_the_model_the_2007_paper_recommends(qtbot, window):
    from awsapp.records.patient import NEW_PATIENT_MODEL

    qtbot.keyClick(window, Qt.Key.Key_N, Qt.KeyboardModifier.ControlModifier)
    assert window.arm.model_value() == NEW_PATIENT_MODEL == "shoulder-complex"
    assert window.results.settings.model == "shoulder-complex"


def test_a_visit_being_corrected_keeps_its_place_in_the_figure(qtbot):
    w = make_window(qtbot, demo_patient())
    try:
        qtbot.waitUntil(lambda: len(w.results.current_keys()) == 4, timeout=4 * WAIT_MS)
        type_into(qtbot, w.table.visits[0].edits["flexion"], "19")  # on its way to 190
        assert shown(w) == {"V1", "V3", "Vh"} and w.comparison.keys() == ("V3", "Vh")
        for name in ("date", *w.table.visits[0].edits):
            edit = w.table.visits[0].date if name == "date" else w.table.visits[0].edits[name]
            edit.setFocus()
            edit.selectAll()
            qtbot.keyClick(edit, Qt.Key.Key_Delete)
        assert shown(w) == {"V2", "V3", "Vh"}  # a visit cleared away is no longer drawn
    finally:
        close_window(w)
