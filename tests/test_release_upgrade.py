"""Upgrades and downgrades keep every patient: install.sh over an earlier installation (on a
tiny fake bundle, so no real build is needed), --uninstall, and an older AWS meeting a
database from a newer one (the database, the command line and the window)."""

from __future__ import annotations

import hashlib
import json
import sqlite3
import subprocess
from pathlib import Path

from awsapp import paths
from awsapp.cli import main
from awsapp.records import schema
from awsapp.records.database import Database
from awsapp.records.demo import demo_patient
from awsapp.records.store import DatabaseError

ROOT = Path(__file__).resolve().parent.parent
INSTALL = ROOT / "installer" / "linux" / "install.sh"


def _fake_bundle(folder: Path, version: str) -> Path:
    """What install.sh needs of a bundle: an executable awsapp (here a script that answers
    --version and --selftest), _internal/, the desktop entry and the icon."""
    (folder / "_internal").mkdir(parents=True)
    (folder / "_internal" / "marker").write_text(version)
    program = folder / "awsapp"
    program.write_text(f'#!/bin/sh\ncase "$1" in --version) echo "awsapp {version}";;\n'
                       f'--selftest) echo "selftest ok {version}";; esac\n')
    program.chmod(0o755)
    for name in ("install.sh",):
        (folder / name).write_bytes(INSTALL.read_bytes())
        (folder / name).chmod(0o755)
    (folder / "awsapp.desktop").write_bytes(
        (ROOT / "installer" / "linux" / "awsapp.desktop").read_bytes())
    (folder / "awsapp.png").write_bytes((ROOT / "resources" / "icons" / "awsapp.png")
                                        .read_bytes())
    return folder


def _digests(folder: Path) -> dict[str, str]:
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def _install(bundle: Path, prefix: Path, home: Path, data: Path, *extra: str):
    env = {"HOME": str(home), "PATH": "/usr/bin:/bin", "AWS_DATA_DIR": str(data)}
    return subprocess.run(["bash", str(bundle / "install.sh"), "--prefix", str(prefix), *extra],
                          env=env, capture_output=True, text=True, timeout=300)


def test_install_over_an_installation_keeps_and_backs_up_the_data(tmp_path):
    home, prefix, data = tmp_path / "home", tmp_path / "prefix", tmp_path / "data"
    home.mkdir()
    first = _install(_fake_bundle(tmp_path / "old" / "awsapp", "0.0.9"), prefix, home, data)
    assert first.returncode == 0, first.stderr
    assert "upgrading" not in first.stdout and "selftest ok 0.0.9" in first.stdout

    data.mkdir()
    with Database(data / "aws.sqlite3") as db:  # the patients the old version saved
        db.save_patient(demo_patient())
        db.backup_daily()
    (data / "preferences.json").write_text(json.dumps({"language": "sl"}))
    before = _digests(data)

    second = _install(_fake_bundle(tmp_path / "new" / "awsapp", "0.1.0"), prefix, home, data)
    assert second.returncode == 0, second.stderr
    assert "upgrading the AWS in" in second.stdout and "awsapp 0.0.9" in second.stdout
    assert "selftest ok 0.1.0" in second.stdout
    assert (prefix / "lib" / "awsapp" / "_internal" / "marker").read_text() == "0.1.0"
    after = _digests(data)
    copies = [k for k in after if k.startswith("backups/before-install-")]
    assert {Path(k).name for k in copies} >= {"aws.sqlite3", "preferences.json"}
    assert {k: v for k, v in after.items() if k not in copies} == before  # nothing changed
    copy = data / [k for k in copies if k.endswith("aws.sqlite3")][0]
    with Database(copy) as db:  # the copy opens and holds the patient
        assert [p.name for p in db.list_patients()] == [demo_patient().name]

    gone = _install(prefix / "lib" / "awsapp", prefix, home, data, "--uninstall")
    assert gone.returncode == 0, gone.stderr
    assert not (prefix / "lib" / "awsapp").exists() and not (prefix / "bin" / "awsapp").exists()
    assert _digests(data) == after  # --uninstall keeps the patients


def _newer_database(path: Path) -> bytes:
    """A database as a newer AWS would leave it: one schema step beyond this one, in
    SQLite's default rollback-journal mode (so switching it to WAL would show in its
    header)."""
    with Database(path) as db:
        db.save_patient(demo_patient())
    conn = sqlite3.connect(path)
    conn.execute("PRAGMA journal_mode = DELETE")
    conn.execute(f"PRAGMA user_version = {schema.LATEST + 1}")
    conn.close()
    return path.read_bytes()


def test_a_newer_database_is_refused_and_left_byte_for_byte(tmp_path):
    path = tmp_path / "aws.sqlite3"
    original = _newer_database(path)
    files = sorted(tmp_path.rglob("*"))
    try:
        Database(path)
    except DatabaseError as exc:
        message = str(exc)
    else:
        raise AssertionError("a newer database was opened")
    assert f"made by a newer AWS (schema {schema.LATEST + 1})" in message
    assert "the file was not changed" in message and "\n" not in message
    assert path.read_bytes() == original
    assert sorted(tmp_path.rglob("*")) == files  # no copy, no write-ahead log


def test_the_command_line_refuses_a_newer_database_in_one_line(tmp_path, capsys):
    path = tmp_path / "aws.sqlite3"
    original = _newer_database(path)
    assert main(["patients", "--db", str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.count("\n") == 1 and "made by a newer AWS" in captured.err
    assert path.read_bytes() == original


def test_the_window_starts_without_touching_a_newer_database(qtbot):
    from awsapp.gui.main_window import MainWindow, open_database

    path = paths.data_dir() / "aws.sqlite3"
    original = _newer_database(path)
    files = sorted(path.parent.rglob("*"))
    db, problem = open_database()
    assert db is None
    assert problem.startswith("Patients cannot be saved: ") and "newer AWS" in problem
    window = MainWindow(demo_patient(), db=None, no_database=problem)
    qtbot.addWidget(window, before_close_func=lambda w: w.session.discard())
    window.statusBar().showMessage(problem)  # as awsapp.gui.app.run does
    assert "newer AWS" in window.statusBar().currentMessage()
    assert path.read_bytes() == original
    assert sorted(path.parent.rglob("*")) == files
