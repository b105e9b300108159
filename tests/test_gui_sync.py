"""File ▸ Synchronise with clinic…, driven as a therapist does: type the server, press
Synchronise, read the summary; a server out of reach says so in one line; a patient changed
on both sides is settled by choosing its header and visits; the sheet shows what came."""

from __future__ import annotations

import datetime as dt
import sqlite3

from PySide6.QtCore import QPoint, Qt
from PySide6.QtWidgets import QDialog, QLabel, QPushButton

from awsapp import preferences
from awsapp.gui import patients, sync_dialog
from awsapp.gui.patients import PatientListDialog
from awsapp.gui.sync_dialog import ConflictDialog, SyncDialog
from awsapp.gui.tasks import Lane
from awsapp.gui.trash import DeletedPatientsDialog
from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from awsapp.records.sqlite_driver import sqlite_reason
from awsapp.records.store import DatabaseError
from awsapp.records.sync import conflicts, resolve_conflict, server_key, sync
from tests.gui_support import close_window, focus, make_window


def _patient(name: str, *flexions: float) -> Patient:
    return Patient(name=name, height_cm=170.0, side="left",
                   visits=[Visit(date=dt.date(2026, 1, 5 + i), flexion=f, abduction=90.0)
                           for i, f in enumerate(flexions)])


def _dialog(qtbot, laptop) -> SyncDialog:
    lane = Lane(max_threads=1)
    dialog = SyncDialog(laptop, lane)
    qtbot.addWidget(dialog)
    dialog.show()
    qtbot.waitExposed(dialog)
    return dialog


def _press(qtbot, button) -> None:
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton, pos=QPoint(8, button.height() // 2))


def _changed_on_both_sides(a, b, server, key) -> None:
    """Ana Novak, synced to both laptops, then changed on each: flexion 105° on `a`, a new
    surname and 110° at the clinic (`b`, synced). `a`'s next sync finds the conflict."""
    a.save_patient(_patient("Ana Novak", 100.0))
    sync(a, server, server_key=key)
    sync(b, server, server_key=key)
    mine = a.load_patient(a.list_patients()[0].id)
    mine.visits[0].flexion = 105.0  # corrected on this laptop
    a.save_patient(mine)
    theirs = b.load_patient(b.list_patients()[0].id)
    theirs.name = "Ana Novak-Kos"  # at the clinic: a new surname and a corrected visit
    theirs.visits[0].flexion = 110.0
    b.save_patient(theirs)
    sync(b, server, server_key=key)


def test_typing_the_server_and_pressing_synchronise_sends_the_patients(qtbot, db, tmp_path):
    server_file = tmp_path / "clinic.sqlite3"
    Database(server_file).close()
    db.save_patient(_patient("Ana Novak", 100.0))
    dialog = _dialog(qtbot, db)
    dialog.server.clear()
    qtbot.keyClicks(dialog.server, str(server_file))
    with qtbot.waitSignal(dialog.synced, timeout=120_000) as blocker:
        _press(qtbot, dialog.start_button)
    assert blocker.args[0].pushed == 1
    assert dialog.status.text() == ("Done: 1 sent, 0 received, 0 merged, 0 changed on both "
                                    "sides.")
    with Database(server_file) as server:
        assert [s.name for s in server.list_patients()] == ["Ana Novak"]
    assert preferences.get(sync_dialog.SERVER_KEY) == str(server_file)
    assert _dialog(qtbot, db).server.text() == str(server_file)  # kept for next time


def test_a_server_out_of_reach_is_one_line_and_the_laptop_keeps_working(qtbot, db):
    db.save_patient(_patient("Ana Novak", 100.0))
    dialog = _dialog(qtbot, db)
    dialog.server.setText("postgresql://nobody@127.0.0.1:1/aws?sslmode=disable")
    with qtbot.waitSignal(dialog.lane.refused, timeout=120_000):
        _press(qtbot, dialog.start_button)
    text = dialog.status.text()
    assert text.startswith("Not synchronised: ") and "\n" not in text
    assert text.endswith("This laptop keeps working; nothing was lost.")
    assert dialog.start_button.isEnabled()
    assert [s.name for s in db.list_patients()] == ["Ana Novak"]


def test_a_conflict_is_settled_by_choosing_the_header_and_the_visits(qtbot, tmp_path,
                                                                    monkeypatch):
    server_file = tmp_path / "clinic.sqlite3"
    key = server_key(str(server_file))
    with Database(tmp_path / "a.sqlite3") as a, Database(tmp_path / "b.sqlite3") as b, \
            Database(server_file) as server:
        _changed_on_both_sides(a, b, server, key)
        dialog = _dialog(qtbot, a)
        dialog.server.setText(str(server_file))
        with qtbot.waitSignal(dialog.synced, timeout=120_000):
            _press(qtbot, dialog.start_button)
        assert dialog.conflicts_button.isEnabled()
        assert dialog.conflicts_button.text() == "Settle conflicts… (1)"

        def choose(conflict: ConflictDialog):
            assert [box.text().split("   ")[1] for box, _ in conflict.visit_boxes] == \
                ["(this laptop)", "(the clinic)"]
            conflict.keep_theirs.setChecked(True)  # the clinic's surname
            conflict.visit_boxes[1][0].setChecked(False)  # this laptop's 105° stays
            return QDialog.DialogCode.Accepted

        monkeypatch.setattr(ConflictDialog, "exec", choose)
        _press(qtbot, dialog.conflicts_button)
        assert conflicts(a) == [] and not dialog.conflicts_button.isEnabled()
        [kept] = [a.load_patient(s.id) for s in a.list_patients()]
        assert kept.name == "Ana Novak-Kos" and [v.flexion for v in kept.visits] == [105.0]
        assert sync(a, server, server_key=key).pushed == 1
        stored = server.load_patient(server.list_patients()[0].id)
        assert stored.name == "Ana Novak-Kos" and stored.visits[0].flexion == 105.0


def _in_conflict(tmp_path) -> tuple[Database, int, int]:
    """This laptop's database (open) after a sync that kept the clinic's version of Ana
    Novak beside its own: (the database, the copy's id, the laptop's patient's id)."""
    server_file = tmp_path / "clinic.sqlite3"
    key = server_key(str(server_file))
    a = Database(tmp_path / "a.sqlite3")
    with Database(tmp_path / "b.sqlite3") as b, Database(server_file) as server:
        _changed_on_both_sides(a, b, server, key)
        assert sync(a, server, server_key=key).conflicts == 1
    [copy] = [s.id for s in a.list_patients() if s.conflict_copy]
    [own] = [s.id for s in a.list_patients() if not s.conflict_copy]
    return a, copy, own


def test_a_conflict_copy_is_shown_read_only_and_its_line_opens_the_sync(qtbot, tmp_path,
                                                                        monkeypatch):
    """The server's version a sync kept beside the laptop's cannot be saved (records
    ConflictCopyError), so the window takes no keystroke, choice or Save for it, says why,
    and keeps doing so after a language switch; once settled, the sheet shows the laptop's
    patient as kept, editable."""
    a, copy, own = _in_conflict(tmp_path)  # this laptop's, open while its window is
    server_file = tmp_path / "clinic.sqlite3"
    key = server_key(str(server_file))
    assert a.conflict_copy_of(copy) == a.load_patient(own).uuid
    assert a.conflict_copy_of(own) is None
    listed = PatientListDialog(a)
    qtbot.addWidget(listed)
    texts = [listed.list.item(i).text() for i in range(listed.list.count())]
    assert sorted(t.endswith("(the clinic's version, in conflict)") for t in texts) == \
        [False, True]
    stored = a.load_patient(copy)
    w = make_window(qtbot, stored, db=a)
    try:
        assert w.read_only_hint_action.isVisible()
        cell, name = w.table.visits[0].edits["flexion"], w.header.name
        for edit, typed in ((cell, "5"), (name, "x")):
            focus(qtbot, edit)
            qtbot.keyClicks(edit, typed)
        assert cell.text() == "110" and name.text() == "Ana Novak-Kos"
        assert cell.isReadOnly() and not w.arm.model.isEnabled()
        assert not w.table.visits[0].date.calendar_action.isEnabled()
        assert not w.table.visits[0].mode.isEnabled()
        assert not w.add_row_button.isEnabled() and not w.act_import_measured.isEnabled()
        assert not w.act_clear_row.isEnabled()
        assert not w.table.visits[0].number.actions()[0].isEnabled()
        w.act_save.trigger()
        assert w.statusBar().currentMessage().startswith(
            "Read-only: this is the clinic server's version of the patient")
        assert not w.session.dirty and not w.save_warning.isVisible()
        assert a.load_patient(copy).revision == stored.revision

        w.set_language("sl")
        assert w.read_only_hint_action.isVisible()
        # the line in sight, its text shortened, not in the toolbar's overflow menu
        qtbot.waitUntil(w.read_only_hint.isVisible, timeout=5000)
        assert w.table.visits[0].edits["flexion"].isReadOnly() and not w.arm.model.isEnabled()
        w.act_save.trigger()  # the refusal in the new language too
        assert w.statusBar().currentMessage().startswith("Samo za branje: to je različica")
        w.set_language("en")

        with Database(tmp_path / "b.sqlite3") as b, Database(server_file) as server:
            again = b.load_patient(b.list_patients()[0].id)
            again.visits[0].flexion = 115.0  # the clinic changes it again before the settle
            b.save_patient(again)
            sync(b, server, server_key=key)
            sync(a, server, server_key=key)  # the copy is replaced by the newest version
        w._after_sync()  # as the sync dialog's closing does
        [newer] = [a.load_patient(s.id) for s in a.list_patients() if s.conflict_copy]
        assert newer.uuid != stored.uuid and w.patient.uuid == newer.uuid  # (the id may be
        # the old one's again: SQLite hands out the freed row id)
        assert w.table.visits[0].edits["flexion"].text() == "115"
        assert w.editor.read_only is not None and w.read_only_hint_action.isVisible()
        assert w.statusBar().currentMessage() == ("The clinic changed this patient again: its "
                                                  "newest version is shown")

        opened = []
        monkeypatch.setattr(SyncDialog, "exec", lambda dialog: opened.append(dialog) or 0)
        settle = w.read_only_hint.findChild(QPushButton, "read_only_settle")
        _press(qtbot, settle)
        assert len(opened) == 1 and w.editor.read_only is not None  # nothing settled yet

        chosen = a.load_patient(own)  # what the settle dialog gives: the clinic's surname
        chosen.name = "Ana Novak-Kos"
        resolve_conflict(a, chosen.uuid, chosen)
        w._after_sync()  # as the sync dialog's closing does
        assert w.patient.id == own and w.header.name.text() == "Ana Novak-Kos"
        assert w.statusBar().currentMessage() == ("The conflict is settled: this is the "
                                                  "patient as kept")
        assert not w.read_only_hint_action.isVisible()
        assert w.arm.model.isEnabled() and w.table.visits[0].date.calendar_action.isEnabled()
        _edit_first_flexion(qtbot, w)
    finally:
        close_window(w)
        a.close()


def _edit_first_flexion(qtbot, w):
    """The first visit's Fl. takes keys again and the document gets them."""
    cell = w.table.visits[0].edits["flexion"]
    assert not cell.isReadOnly() and w.add_row_button.isEnabled()
    focus(qtbot, cell)
    cell.selectAll()
    qtbot.keyClicks(cell, "107")
    assert w.editor.document.patient.visits[0].flexion == 107.0


def _locked(_patient_id):
    error = DatabaseError("The patient could not be looked up: the database is locked.")
    error.reason = "the database is locked"
    raise error


def _busy(_patient_id):
    """sqlite's own "database is locked", in the database's words (a Reason the window
    translates)."""
    error = DatabaseError("The patient could not be looked up.")
    error.reason = sqlite_reason(sqlite3.OperationalError("database is locked"), 2500)
    raise error


def test_a_patient_the_database_cannot_check_opens_read_only_until_it_can(qtbot, tmp_path,
                                                                         monkeypatch):
    """A database that cannot say whether the patient is a conflict copy leaves the sheet
    read-only, not editable: what is typed into a copy could never be saved. Its line says
    why; Check again, or the next try by itself, shows the patient as what it is."""
    a, copy, own = _in_conflict(tmp_path)
    monkeypatch.setattr(a, "conflict_copy_of", _locked)
    w = make_window(qtbot, a.load_patient(copy), db=a)
    try:
        assert w.unchecked_hint_action.isVisible() and not w.read_only_hint_action.isVisible()
        assert w.unchecked_hint.findChild(QLabel, "unchecked_hint_text").text() == (
            "Could not check whether this is the clinic's conflict copy (the database is "
            "locked): read-only until it can be checked; trying again.")
        cell = w.table.visits[0].edits["flexion"]
        focus(qtbot, cell)
        qtbot.keyClicks(cell, "5")
        assert cell.text() == "110" and cell.isReadOnly() and not w.add_row_button.isEnabled()
        w.act_save.trigger()
        assert w.statusBar().currentMessage().startswith(
            "Read-only for now: the program could not check whether this is the clinic "
            "server's conflict copy of a patient (the database is locked)")
        check = w.unchecked_hint.findChild(QPushButton, "unchecked_check")
        _press(qtbot, check)
        assert w.statusBar().currentMessage() == "Still not checked: the database is locked"
        monkeypatch.undo()
        _press(qtbot, check)  # it answers now: the clinic's copy, read-only until settled
        assert w.read_only_hint_action.isVisible() and not w.unchecked_hint_action.isVisible()
        assert w.table.visits[0].edits["flexion"].isReadOnly()

        monkeypatch.setattr(a, "conflict_copy_of", _busy)
        w.load_patient(a.load_patient(own))
        assert w.unchecked_hint_action.isVisible() and w.editor.read_only is not None
        w.set_language("sl")  # the line in the new language, asked again
        line = w.unchecked_hint.findChild(QLabel, "unchecked_hint_text").text()
        assert line.startswith("Ni bilo mogoče preveriti")
        assert "(bazo zaseda drug program (poskušano 2,5 s))" in line  # the reason too
        qtbot.waitUntil(w.unchecked_hint.isVisible, timeout=5000)
        w.set_language("en")
        monkeypatch.undo()
        w._recheck.setInterval(20)  # the next try by itself: the laptop's own, editable
        qtbot.waitUntil(lambda: w.editor.read_only is None, timeout=5000)
        assert not w.unchecked_hint_action.isVisible()
        assert w.statusBar().currentMessage() == ("Checked: this patient is not a conflict "
                                                  "copy and can be edited")
        _edit_first_flexion(qtbot, w)
    finally:
        close_window(w)
        a.close()


def test_a_conflict_copy_is_settled_not_deleted_and_the_trash_marks_one(qtbot, tmp_path,
                                                                        monkeypatch):
    a, copy, own = _in_conflict(tmp_path)
    try:
        listed = PatientListDialog(a, current_id=own)
        qtbot.addWidget(listed)
        listed.show()
        rows = [listed.list.item(i).text() for i in range(listed.list.count())]
        listed.list.setCurrentRow(next(i for i, t in enumerate(rows) if "in conflict" in t))
        asked, told = [], []
        monkeypatch.setattr(patients.QMessageBox, "question", lambda *args: asked.append(
            args) or patients.QMessageBox.StandardButton.Yes)
        monkeypatch.setattr(patients.QMessageBox, "warning",
                            lambda _parent, _title, text: told.append(text))
        qtbot.mouseClick(listed.delete_button, Qt.MouseButton.LeftButton, pos=QPoint(8, 8))
        assert a.list_deleted() == [] and asked == []
        assert told == ["Ana Novak-Kos is the clinic's version of a patient changed here and "
                        "at the clinic, kept until the conflict is settled: it is not "
                        "deleted. Open it and press Settle… (or File ▸ Synchronise with "
                        "clinic…, Settle conflicts…); the version you do not keep then goes "
                        "to the trash by itself."]

        a.delete_patient(copy)  # as a Delete or `awsapp delete` did before their refusals
        trash = DeletedPatientsDialog(a)
        qtbot.addWidget(trash)
        assert trash.list.item(0).text().endswith("   (the clinic's version, in conflict)")
        resolve_conflict(a, a.load_patient(own).uuid, a.load_patient(own))
        trash._fill()  # settled: an old version in the trash, no longer in conflict
        line = trash.list.item(0).text()
        assert "in conflict" not in line
        assert line.endswith("   (the clinic's version, kept when the conflict was settled; "
                             "restored, it becomes a patient of its own)")
        assert [s.settled_copy for s in a.list_deleted()] == [True]
    finally:
        a.close()


def test_the_sheet_shows_a_patient_the_sync_brought(qtbot, db, tmp_path):
    server_file = tmp_path / "clinic.sqlite3"
    key = server_key(str(server_file))
    patient_id = db.save_patient(_patient("Ana Novak", 100.0))
    with Database(server_file) as server, Database(tmp_path / "b.sqlite3") as colleague:
        sync(db, server, server_key=key)
        sync(colleague, server, server_key=key)
        other = colleague.load_patient(colleague.list_patients()[0].id)
        other.visits[0].flexion = 120.0
        colleague.save_patient(other)
        sync(colleague, server, server_key=key)
    w = make_window(qtbot, db.load_patient(patient_id), db=db)
    try:
        assert w.act_sync.isEnabled()
        assert w.table.visits[0].edits["flexion"].text() == "100"
        with Database(server_file) as server:
            sync(db, server, server_key=key)  # as the dialog's worker does
        w._after_sync()
        assert w.table.visits[0].edits["flexion"].text() == "120"
        assert w.statusBar().currentMessage() == "This patient was updated from the clinic"
    finally:
        close_window(w)


def test_an_address_with_a_password_is_refused_and_never_kept(qtbot, db):
    dialog = _dialog(qtbot, db)
    dialog.server.setText("postgresql://anna:secret@clinic.example/aws")
    _press(qtbot, dialog.start_button)
    assert dialog.status.text().startswith("Not synchronised: The server address holds a "
                                           "password")
    assert preferences.get(sync_dialog.SERVER_KEY) is None
    assert not dialog.lane.is_running("sync")


def test_the_settle_dialog_shows_every_field_of_both_sides_with_the_differences_marked(
        qtbot):
    from awsapp.records.conflict_fields import field_lines
    from tests.records_samples import MEASURED, tricky_patient

    mine, theirs = tricky_patient(), tricky_patient()
    theirs.healthy.notes = "the clinic's healthy notes"  # decided blind before
    theirs.visits[0].measured = {**MEASURED, "sha256": "e" * 64}
    conflict = ConflictDialog(mine, theirs)
    qtbot.addWidget(conflict)
    table = conflict.field_table
    lines = field_lines(mine, theirs)
    assert table.rowCount() == len(lines) and table.columnCount() == 4
    shown = [[table.item(r, c).text() for c in range(4)] for r in range(table.rowCount())]
    marked = [row[1:] for row in shown if row[0] == "≠"]
    assert marked == [
        ["Visit 1: Measured reach", "Reach trial 3 ščž.c3d: 3 points, sha256 0123456789ab",
         "Reach trial 3 ščž.c3d: 3 points, sha256 eeeeeeeeeeee"],
        ["Healthy row: Notes", "zdrava roka ščž", "the clinic's healthy notes"]]
    assert all(table.item(r, 2).font().bold() == (shown[r][0] == "≠")
               for r in range(table.rowCount()))
    assert ["Visit 3: Notes", "=SUM(A1:A9) looks like a formula",
            "=SUM(A1:A9) looks like a formula"] in [row[1:] for row in shown]
    conflict.keep_theirs.setChecked(True)  # the header choice carries the healthy row
    assert conflict.chosen().healthy.notes == "the clinic's healthy notes"


def test_the_sync_dialog_lists_a_skipped_patient_until_a_sync_takes_it(qtbot, db, tmp_path):
    server_file = tmp_path / "clinic.sqlite3"
    with Database(server_file) as server:
        ok, bad = _patient("Ana Novak", 100.0), _patient("Bad Row", 90.0)
        server.save_patient(ok)
        server.save_patient(bad)
        with server.transaction() as conn:  # a row no laptop would take, written by hand
            conn.execute("UPDATE patients SET typed = '{\"height_cm\": \"x\"}' WHERE uuid = ?",
                         (bad.uuid,))
    dialog = _dialog(qtbot, db)
    dialog.server.setText(str(server_file))
    with qtbot.waitSignal(dialog.synced, timeout=120_000):
        _press(qtbot, dialog.start_button)
    assert dialog.status.text() == ("Done: 0 sent, 1 received, 0 merged, 0 changed on both "
                                    "sides. 1 skipped (listed below).")
    assert dialog.skipped.text() == (
        f"Skipped, tried again by each synchronisation:\nBad Row ({bad.uuid[:8]}): "
        "patient.typed.height_cm: the cell holds a value; a typed text is kept only where "
        "it does not")
    with Database(server_file) as server, server.transaction() as conn:
        conn.execute("UPDATE patients SET typed = NULL WHERE uuid = ?", (bad.uuid,))
    with qtbot.waitSignal(dialog.synced, timeout=120_000):
        _press(qtbot, dialog.start_button)
    assert dialog.skipped.text() == "" and len(db.list_patients()) == 2
