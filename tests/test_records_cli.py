"""The record commands: demo, import, export, patients; exit codes and what they print."""

from __future__ import annotations

import json
import os
import sqlite3
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from awsapp.cli import main
from awsapp.records import aws_file
from awsapp.records.aws_file import load_patient
from awsapp.records.database import Database
from awsapp.records.demo import demo_patient
from awsapp.records.patient import Patient, Visit
from awsapp.records.sync import conflicts, resolve_conflict, sync
from tests.records_samples import typed_patient


def test_demo_import_export_round_trip(tmp_path, capsys):
    demo = tmp_path / "demo.aws"
    assert main(["demo", "--out", str(demo)]) == 0
    assert capsys.readouterr().out == ""
    assert stat.S_IMODE(os.stat(demo).st_mode) == 0o600
    assert load_patient(demo) == demo_patient()

    assert main(["import", str(demo)]) == 0
    new_id = capsys.readouterr().out.strip()
    assert new_id == "1"
    assert main(["export", new_id, "--out", str(tmp_path / "back.aws")]) == 0
    assert load_patient(tmp_path / "back.aws") == demo_patient()
    assert main(["export", new_id, "--out", str(tmp_path / "back.csv")]) == 0
    assert "Healthy,,right" in (tmp_path / "back.csv").read_text(encoding="utf-8-sig")
    assert main(["patients", "v. d"]) == 0
    assert capsys.readouterr().out == "1\t2002-08-05\tDEMO-2004\tV. D.\n"


def test_aws_data_dir_selects_the_database(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    assert main(["import", str(tmp_path / "demo.aws")]) == 0
    with Database(tmp_path / "data" / "aws.sqlite3") as db:  # AWS_DATA_DIR from conftest
        assert [s.name for s in db.list_patients()] == ["V. D."]


def test_db_option_selects_the_database(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    other = tmp_path / "elsewhere" / "clinic.sqlite3"
    assert main(["import", str(tmp_path / "demo.aws"), "--db", str(other)]) == 0
    assert capsys.readouterr().out == "1\n"
    with Database(other) as db:
        assert len(db.list_patients()) == 1
    assert not (tmp_path / "data" / "aws.sqlite3").exists()
    assert main(["export", "1", "--db", str(other), "--out", str(tmp_path / "x.aws")]) == 0


@pytest.mark.parametrize(("argv", "message"), [
    (["import", "{tmp}/bad.aws"], "awsapp import: bad.aws: the file is cut off"),
    (["import", "{tmp}/missing.aws"], "awsapp import: missing.aws: cannot read it"),
    (["export", "42", "--out", "{tmp}/x.aws"], "awsapp export: no patient with id 42"),
    (["export", "abc", "--out", "{tmp}/x.aws"], "patient id must be a whole number"),
    (["import", "{tmp}/bad.aws", "--db", "{tmp}/junk.db"], "not a usable AWS database"),
    (["demo", "--out", "{tmp}/no/such/folder/d.aws"], "awsapp demo: cannot write"),
])
def test_user_errors_exit_2_with_one_line(tmp_path, capsys, argv, message):
    (tmp_path / "bad.aws").write_text('{"format": "aws-patient", "version": 1, "pat')
    (tmp_path / "junk.db").write_text("not a database " * 100)
    assert main([a.format(tmp=tmp_path) for a in argv]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert message in err and err.startswith("awsapp ") and err.count("\n") == 1


def test_bad_import_leaves_the_database_unchanged(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    main(["import", str(tmp_path / "demo.aws")])
    db_file = tmp_path / "data" / "aws.sqlite3"
    with Database(db_file) as db:
        before = db.load_patient(1)
    doc = json.loads((tmp_path / "demo.aws").read_text())
    doc["version"] = aws_file.VERSION + 1
    (tmp_path / "newer.aws").write_text(json.dumps(doc))
    assert main(["import", str(tmp_path / "newer.aws")]) == 2
    assert "newer AWS" in capsys.readouterr().err
    with Database(db_file) as db:
        assert [s.id for s in db.list_patients()] == [1] and db.load_patient(1) == before


def test_python_dash_m_subprocess(tmp_path):
    """The real entry point: status, stdout and stderr as a shell script sees them."""
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parent.parent)}
    run = [sys.executable, "-m", "awsapp"]
    ok = subprocess.run(run + ["demo", "--out", str(tmp_path / "d.aws")], env=env,
                        capture_output=True, text=True)
    assert (ok.returncode, ok.stdout, ok.stderr) == (0, "", "")
    imported = subprocess.run(run + ["import", str(tmp_path / "d.aws")], env=env,
                              capture_output=True, text=True)
    assert (imported.returncode, imported.stdout, imported.stderr) == (0, "1\n", "")
    (tmp_path / "e.aws").write_text("")
    bad = subprocess.run(run + ["import", str(tmp_path / "e.aws")], env=env,
                         capture_output=True, text=True)
    assert (bad.returncode, bad.stdout) == (2, "")
    assert bad.stderr == "awsapp import: e.aws: the file is empty\n"


def test_typed_texts_survive_export_and_import(tmp_path, capsys):
    with Database(tmp_path / "here.sqlite3") as db:
        number = db.save_patient(typed_patient())
    out = tmp_path / "typed.aws"
    assert main(["export", str(number), "--db", str(tmp_path / "here.sqlite3"),
                 "--out", str(out)]) == 0
    visit = json.loads(out.read_text(encoding="utf-8"))["patient"]["visits"][1]
    assert visit["typed"] == {"flexion": "190", "abduction": "45-50", "date": "31.2.2024"}
    assert visit["flexion"] is None and visit["abduction"] is None and visit["date"] is None
    assert main(["import", str(out), "--db", str(tmp_path / "there.sqlite3")]) == 0
    new_id = int(capsys.readouterr().out)
    with Database(tmp_path / "there.sqlite3") as db:
        back = db.load_patient(new_id)
    sent = typed_patient()
    assert back.typed == sent.typed and back.visits == sent.visits
    assert back.healthy == sent.healthy


def test_delete_and_restore_go_round_the_trash(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    main(["import", str(tmp_path / "demo.aws")])
    capsys.readouterr()
    assert main(["delete", "1"]) == 0
    assert capsys.readouterr() == (
        "moved patient 1 (V. D.) to the trash; `awsapp restore 1` brings it back\n", "")
    assert main(["patients"]) == 0 and capsys.readouterr().out == ""
    assert main(["patients", "--deleted"]) == 0
    assert capsys.readouterr().out == "1\t2002-08-05\tDEMO-2004\tV. D.\n"
    assert main(["restore", "1"]) == 0
    assert capsys.readouterr() == ("restored patient 1 (V. D.) from the trash\n", "")
    assert main(["patients"]) == 0
    assert capsys.readouterr().out == "1\t2002-08-05\tDEMO-2004\tV. D.\n"
    assert main(["patients", "--deleted"]) == 0 and capsys.readouterr().out == ""


@pytest.mark.parametrize(("argv", "message"), [
    (["delete", "7"], "awsapp delete: no patient with id 7\n"),
    (["restore", "7"], "awsapp restore: no patient with id 7\n"),
    (["restore", "1"], "awsapp restore: patient 1 is not in the trash\n"),
    (["delete", "x1"], "awsapp delete: patient id must be a whole number, not 'x1'\n"),
])
def test_delete_and_restore_of_a_wrong_id_exit_2(tmp_path, capsys, argv, message):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    main(["import", str(tmp_path / "demo.aws")])
    capsys.readouterr()
    assert main(argv) == 2
    assert capsys.readouterr() == ("", message)


def test_delete_twice_exits_2(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    main(["import", str(tmp_path / "demo.aws")])
    main(["delete", "1"])
    capsys.readouterr()
    assert main(["delete", "1"]) == 2
    assert capsys.readouterr() == ("", "awsapp delete: patient 1 is already in the trash\n")


def _in_conflict(tmp_path) -> tuple[Path, int, int]:
    """A laptop's database file after a sync that kept the clinic's version of a patient
    (changed here and at the clinic) beside its own: (the file, the copy's id, the
    laptop's patient's id)."""
    here, there = tmp_path / "a.sqlite3", tmp_path / "b.sqlite3"
    with Database(here) as a, Database(there) as b, Database(tmp_path / "s.sqlite3") as s:
        p = Patient(name="Ana Novak", visits=[Visit(flexion=100.0)])
        a.save_patient(p)
        sync(a, s)
        sync(b, s)
        mine = a.load_patient(p.id)
        mine.visits[0].flexion = 105.0  # corrected here; at the clinic, a new surname
        a.save_patient(mine)
        theirs = b.load_patient(b.id_of_uuid(p.uuid))
        theirs.name = "Ana Novak-Kos"
        b.save_patient(theirs)
        sync(b, s)
        assert sync(a, s).conflicts == 1
        ((own, copy),) = conflicts(a)
    return here, copy, own


def test_delete_refuses_an_unsettled_conflict_copy_exit_2(tmp_path, capsys):
    """As the window's Delete… does: the trash would settle nothing (the sync still holds
    the laptop's patient back, Settle conflicts still lists it), so the copy stays where
    it is and the line says to settle it with the sync."""
    db_file, copy, own = _in_conflict(tmp_path)
    capsys.readouterr()
    assert main(["delete", str(copy), "--db", str(db_file)]) == 2
    assert capsys.readouterr() == ("", (
        f"awsapp delete: patient {copy} (Ana Novak-Kos) is the clinic's version of a patient "
        "in conflict, not yet settled: it is not moved to the trash; settle it with the sync "
        "(in the window: File > Synchronise with clinic, Settle conflicts), which puts the "
        "version not kept in the trash\n"))
    with Database(db_file) as a:
        assert a.list_deleted() == [] and conflicts(a) == [(own, copy)]
        mine = a.load_patient(own)
        resolve_conflict(a, mine.uuid, mine)  # settled: the copy is in the trash by itself
        assert [s.id for s in a.list_deleted()] == [copy]
    assert main(["restore", str(copy), "--db", str(db_file)]) == 0  # a patient of its own
    capsys.readouterr()
    assert main(["delete", str(copy), "--db", str(db_file)]) == 0
    assert capsys.readouterr().out.startswith(f"moved patient {copy} (Ana Novak-Kos) to ")


def test_delete_of_the_laptops_version_in_conflict_is_not_refused(tmp_path, capsys):
    db_file, copy, own = _in_conflict(tmp_path)
    capsys.readouterr()
    assert main(["delete", str(own), "--db", str(db_file)]) == 0
    assert capsys.readouterr() == (
        f"moved patient {own} (Ana Novak) to the trash; `awsapp restore {own}` brings it "
        "back\n", "")


def test_delete_refuses_when_the_database_cannot_say_whether_it_is_a_copy(tmp_path, capsys,
                                                                       monkeypatch):
    """A check that fails moves nothing: a copy must not slip into the trash because the
    database could not answer. Status 1 with the reason, as a database refusing any work;
    no traceback."""
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    main(["import", str(tmp_path / "demo.aws")])
    capsys.readouterr()

    def locked(_db, _patient_id):
        raise sqlite3.OperationalError("database is locked")

    monkeypatch.setattr(Database, "_conflict_of", locked)
    assert main(["delete", "1"]) == 1
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith("awsapp delete: patient 1 (V. D.) was not moved to the trash: could "
                          "not check whether it is the clinic's conflict copy (another "
                          "program holds the database (tried for ")
    assert err.endswith(" s))\n") and err.count("\n") == 1
    monkeypatch.undo()
    with Database(tmp_path / "data" / "aws.sqlite3") as db:
        assert db.list_deleted() == []


def test_help_lists_the_trash_commands(capsys):
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    assert "move a patient to the trash" in out and "bring a patient back from the trash" in out
    assert main(["import", "--help"]) == 0
    assert "--update" in capsys.readouterr().out


def test_import_update_overwrites_instead_of_copying(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    main(["import", str(tmp_path / "demo.aws")])
    edited = demo_patient()
    edited.notes = "edited on the colleague's laptop"
    aws_file.save_patient(edited, tmp_path / "edited.aws")
    capsys.readouterr()
    assert main(["import", str(tmp_path / "edited.aws")]) == 0
    assert capsys.readouterr() == ("2\n", "")  # a copy beside the patient
    assert main(["import", str(tmp_path / "edited.aws"), "--update"]) == 0
    assert capsys.readouterr() == ("1\n", "")  # the patient itself, overwritten
    with Database(tmp_path / "data" / "aws.sqlite3") as db:
        assert db.load_patient(1).notes == "edited on the colleague's laptop"
        assert db.load_patient(1).revision == 2 and len(db.list_patients()) == 2


def test_a_database_that_refuses_exits_1_with_its_sentence(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    db_file = tmp_path / "data" / "aws.sqlite3"
    with Database(db_file) as db:  # a full disk, as sqlite reports it
        db._conn.execute("CREATE TRIGGER full BEFORE INSERT ON visits "
                         "BEGIN SELECT RAISE(ABORT, 'database or disk is full'); END")
    capsys.readouterr()
    assert main(["import", str(tmp_path / "demo.aws")]) == 1
    assert capsys.readouterr() == (
        "", "awsapp import: The file could not be imported: the disk is full.\n")
    with Database(db_file) as db:
        assert db.list_patients() == []


def test_a_failed_backup_is_said_and_the_import_stands(tmp_path, capsys):
    main(["demo", "--out", str(tmp_path / "demo.aws")])
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "backups").write_text("not a folder")
    capsys.readouterr()
    assert main(["import", str(tmp_path / "demo.aws")]) == 0
    out, err = capsys.readouterr()
    assert out == "1\n"
    assert err.startswith("awsapp import: Today's backup could not be made: ")
    assert err.count("\n") == 1
    with Database(tmp_path / "data" / "aws.sqlite3") as db:
        assert [s.name for s in db.list_patients()] == ["V. D."]
