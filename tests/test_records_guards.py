"""What guards the register on the laptop (issue 26): conflict copies read-only and kept in
the trash once settled, one file = one patient also in the trash, files with patient data
0600, spreadsheet cells that cannot run, and no report folder outliving its process."""

from __future__ import annotations

import csv
import datetime as dt
import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

from awsapp import private_files
from awsapp.cli import main
from awsapp.cohort import series
from awsapp.records import aws_file
from awsapp.records.conflict_fields import field_lines
from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from awsapp.records.store import ConflictCopyError, PatientInTrashError
from awsapp.records.sync import conflicts, resolve_conflict, sync
from tests.records_samples import MEASURED, tricky_patient

ROOT = Path(__file__).resolve().parent.parent


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def _in_conflict(tmp_path):
    """Laptop a holding a patient in conflict with the stand-in server s (b's change)."""
    a, b, s = (Database(tmp_path / f"{n}.sqlite3") for n in "abs")
    p = Patient(name="Twice", visits=[Visit(flexion=90, notes="v0")],
                healthy=Visit(flexion=170, notes="healthy"))
    a.save_patient(p)
    sync(a, s)
    sync(b, s)
    mine = a.load_patient(p.id)
    mine.notes = "a's notes"
    a.save_patient(mine)
    theirs = b.load_patient(b.id_of_uuid(p.uuid))
    theirs.notes, theirs.healthy.notes = "b's notes", "b's healthy notes"
    b.save_patient(theirs)
    sync(b, s)
    assert sync(a, s).conflicts == 1
    return a, b, s, p.uuid


def test_a_conflict_copy_is_read_only_and_stays_in_the_trash_once_settled(tmp_path):
    a, b, s, uuid = _in_conflict(tmp_path)
    ((mine_id, copy_id),) = conflicts(a)
    copy = a.load_patient(copy_id)
    copy.notes = "edited in the copy"
    with pytest.raises(ConflictCopyError, match="read-only until the conflict is settled"):
        a.save_patient(copy)
    with pytest.raises(ConflictCopyError):
        a.update_from(copy, copy_id)
    assert a.load_patient(copy_id).notes == "b's notes"
    mine = a.load_patient(mine_id)
    resolve_conflict(a, uuid, mine)  # this laptop's version
    assert conflicts(a) == []
    [(trashed)] = a.list_deleted()
    assert trashed.id == copy_id and a.load_patient(copy_id).notes == "b's notes"
    assert sync(a, s).pushed == 1 and sync(b, s).pulled == 1
    assert [x.name for x in s.list_deleted()] == []  # the copy never leaves the laptop
    a.restore_patient(copy_id)  # back, it is a patient of its own: editable, synced
    copy = a.load_patient(copy_id)
    copy.name = "Twice, the clinic's version"
    a.save_patient(copy)
    assert sync(a, s).pushed == 1
    assert sorted(x.name for x in s.list_patients()) == ["Twice", "Twice, the clinic's version"]
    for db in (a, b, s):
        db.close()


def test_every_field_of_both_versions_has_a_line_and_the_differences_are_marked():
    mine, theirs = tricky_patient(), tricky_patient()
    theirs.healthy.notes = "the clinic's healthy notes"
    theirs.visits[0].measured = {**MEASURED, "sha256": "f" * 64}
    theirs.visits.append(Visit(flexion=100, notes="only at the clinic"))
    theirs.typed = {"birth_date": "31.2.1950"}
    theirs.birth_date = None
    lines = field_lines(mine, theirs)
    keys = set(aws_file.patient_dict(mine)) - {"uuid", "visits", "healthy"}
    assert len([x for x in lines if x.where == "Patient"]) == len(keys)
    visit_keys = len(aws_file._visit_dict(mine.visits[0], "v"))
    assert len(lines) == len(keys) + (len(theirs.visits) + 1) * visit_keys
    assert [(x.where, x.label, x.mine, x.theirs) for x in lines if x.differs] == [
        ("Patient", "Birth date", "1900-02-28", ""),
        ("Patient", "Typed texts", "", '{"birth_date": "31.2.1950"}'),
        ("Visit 1", "Measured reach", "Reach trial 3 ščž.c3d: 3 points, sha256 0123456789ab",
         "Reach trial 3 ščž.c3d: 3 points, sha256 ffffffffffff"),
        *[("Visit 4", label, "(no row)", value) for label, value in
          [("Date", ""), ("Mode", "active"), ("Fl.", "100"), ("R.Fl.", ""), ("Abd.", ""),
           ("Add.", ""), ("Ext.r.", ""), ("Int.r.", ""), ("Elb.fl.", ""), ("Elb.ext.", ""),
           ("Notes", "only at the clinic"), ("Typed texts", ""), ("Measured reach", "")]],
        ("Healthy row", "Notes", "zdrava roka ščž", "the clinic's healthy notes")]


def test_values_that_differ_in_a_late_digit_never_look_alike_in_the_settle_dialog():
    """A stored value to its last digit (issue 25): 65.1234567 and 65.12346 read apart."""
    mine, theirs = tricky_patient(), tricky_patient()
    mine.visits[0].flexion, theirs.visits[0].flexion = 65.1234567, 65.12346
    (line,) = [x for x in field_lines(mine, theirs) if x.differs]
    assert (line.label, line.mine, line.theirs) == ("Fl.", "65.1234567", "65.12346")


def test_a_trashed_patients_file_says_so_and_restore_brings_it_back(tmp_path, capsys):
    db_path, file = tmp_path / "aws.sqlite3", tmp_path / "p.aws"
    with Database(db_path) as db:
        p = Patient(name="In the trash", visits=[Visit(flexion=90)])
        pid = db.save_patient(p)
        db.export_file(pid, file)
        db.delete_patient(pid)
    edited = aws_file.load_patient(file)
    edited.notes = "edited in the file"
    aws_file.save_patient(edited, file)
    with Database(db_path) as db, pytest.raises(PatientInTrashError):
        db.import_file(file)
    assert main(["import", str(file), "--db", str(db_path)]) == 1
    out, err = capsys.readouterr()
    assert out == "" and err == (
        f"awsapp import: This file's patient is in the trash here (id {pid}): restore it "
        f"from the trash (`awsapp restore {pid}`, or the window's Trash), or import the file "
        "with `awsapp import FILE --restore` to bring it back with the file's content.\n")
    assert main(["import", str(file), "--restore", "--db", str(db_path)]) == 0
    assert capsys.readouterr().out == f"{pid}\n"
    with Database(db_path) as db:
        back = db.load_patient(pid)
        assert (back.uuid, back.notes, db.list_deleted()) == (p.uuid, "edited in the file", [])
        assert len(db.list_patients()) == 1  # one file, one patient


def test_a_spreadsheet_cell_that_would_run_is_text_and_a_number_stays_a_number():
    cell = private_files.spreadsheet_cell
    for text in ("=HYPERLINK(\"http://x\",\"y\")", "+1+2", "-2+3", "@SUM(A1)", "\tx", "\rx"):
        assert cell(text) == "'" + text
    for value in ("-12.5", "+3", "Ana", "", "'=already", 7, None, -1.5):
        assert cell(value) == value


def test_the_cohort_table_and_the_batch_output_are_private_and_cannot_run(tmp_path):
    from awsapp.cohort import batch

    rows = [series.Measurement(patient="=HYPERLINK(\"http://evil\",\"P1\")", name="@name",
                               diagnosis="+diag", side="left", date=dt.date(2024, 1, 2),
                               height_cm=180.0, volume_dm3=-0.0)]
    old = os.umask(0o022)
    try:
        series.write_table(rows, tmp_path / "table.csv")
        # the batch's one writer of its output (the computation itself: test_cohort_batch)
        batch._write_all(tmp_path / "out.csv", ["patient_id", "diagnosis", "elbow_extension"],
                         [{"patient_id": "=HYPERLINK(1)", "diagnosis": "-frozen",
                           "elbow_extension": "-10"}])
    finally:
        os.umask(old)
    for name in ("table.csv", "out.csv"):
        assert _mode(tmp_path / name) == 0o600, name
    with open(tmp_path / "table.csv", newline="") as fh:
        [row] = list(csv.DictReader(fh))
    assert (row["patient"], row["name"], row["diagnosis"], row["volume_dm3"]) == \
        ("'=HYPERLINK(\"http://evil\",\"P1\")", "'@name", "'+diag", "-0.0")
    with open(tmp_path / "out.csv", newline="") as fh:
        assert list(csv.DictReader(fh)) == [
            {"patient_id": "'=HYPERLINK(1)", "diagnosis": "'-frozen", "elbow_extension": "-10"}]
    assert not (tmp_path / "out.csv.tmp").exists()


def test_open_private_makes_an_existing_file_private_too(tmp_path):
    path = tmp_path / "shared.csv"
    path.write_text("old")
    path.chmod(0o644)
    with private_files.open_private(path, "w", encoding="utf-8") as fh:
        fh.write("new")
    assert (_mode(path), path.read_text()) == (0o600, "new")


def test_a_report_folder_of_a_killed_process_goes_at_the_next_start(tmp_path):
    code = ("import sys, time; from awsapp.private_files import owned_folder\n"
            "with owned_folder('aws-report-') as f:\n"
            "    (f / 'patient.png').write_text('data'); print(f, flush=True); time.sleep(60)\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(tmp_path)}
    child = subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE,
                             text=True)
    folder = Path(child.stdout.readline().strip())
    assert folder.parent == tmp_path and (folder / "patient.png").exists()
    assert private_files.remove_stale_folders(tmp_path) == 0  # its process still runs
    os.kill(child.pid, signal.SIGKILL)
    child.wait(10)
    child.stdout.close()
    assert folder.exists()  # a kill leaves it behind ...
    live = tmp_path / "aws-report-live"  # ... one of a running process stays
    live.mkdir()
    (live / private_files.OWNER_FILE).write_text(str(os.getpid()))
    assert private_files.remove_stale_folders(tmp_path) == 1
    assert not folder.exists() and live.exists()
    old = tmp_path / "aws-print-old"  # no owner file, a day old: left over too
    old.mkdir()
    os.utime(old, (time.time() - 2 * 86400,) * 2)  # clock: not asserted (a file's age)
    assert private_files.remove_stale_folders(tmp_path) == 1 and not old.exists()


def test_a_laptop_of_schema_8_keeps_its_sync_state_under_the_servers_identity(tmp_path):
    """The upgrade to laptop schema 9: sync_state rebuilt with (server, uuid) as its key,
    every row kept; the first sync then moves them from the address to the identity, so
    nothing is pushed or pulled again."""
    import sqlite3

    from awsapp.records import schema
    from awsapp.records.sync import server_key

    a_path, s_path = tmp_path / "a.sqlite3", tmp_path / "s.sqlite3"
    with Database(a_path) as a, Database(s_path) as s:
        for i in range(3):
            a.save_patient(Patient(name=f"Synced {i}", visits=[Visit(flexion=90 + i)]))
        assert sync(a, s).pushed == 3
    old_key = server_key(str(s_path))
    conn = sqlite3.connect(a_path)  # back to what schema 8 held, keyed by the address
    with conn:
        rows = conn.execute("SELECT * FROM sync_state ORDER BY uuid").fetchall()
        conn.execute("DROP TABLE sync_state")
        conn.execute("DROP TABLE sync_skipped")
        conn.execute("DROP TABLE identity")
        conn.execute("ALTER TABLE patients DROP COLUMN settled_of")
        for statement in schema.V7_STEP[:1]:  # sync_state as schema 7 made it
            conn.execute(statement)
        conn.executemany(f"INSERT INTO sync_state VALUES ({', '.join('?' * 10)})",
                         [(r[0], old_key, *r[2:]) for r in rows])
        conn.execute("UPDATE sync_server SET server = ?", (old_key,))
        conn.execute("PRAGMA user_version = 8")
    conn.close()
    with Database(a_path) as a, Database(s_path) as s:
        kept = a._conn.execute("SELECT * FROM sync_state ORDER BY uuid").fetchall()
        assert [r[2:] for r in kept] == [r[2:] for r in rows] and len(kept) == 3
        summary = sync(a, s, server_key=old_key)
        assert (summary.error, summary.pushed, summary.pulled, summary.conflicts) == \
            (None, 0, 0, 0)
        assert {r[0] for r in a._conn.execute("SELECT server FROM sync_state")} == \
            {s.server_identity()}
