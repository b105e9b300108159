"""The clinic server keeps its own rules (issue 26), on the real PostgreSQL of
tests/pg_cluster.py: a change by hand moves the revision, the ranges are checked on the
server with the program's own numbers, sync skips what it cannot take and never stalls,
the sync state follows the server's identity, and no address or password is ever echoed."""

from __future__ import annotations

import datetime as dt
import os
import sqlite3

import psycopg
import pytest

from awsapp.cli import main
from awsapp.records import aws_file, limits, server_schema
from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from awsapp.records.server import ServerDatabase
from awsapp.records.store import DatabaseError
from awsapp.records.sync import server_key, skipped, sync
from tests.records_samples import tricky_patient


def _admin(cluster, database="aws"):
    return psycopg.connect(cluster.url(database=database), autocommit=True)


def _patient(name: str, visits: int = 2) -> Patient:
    return Patient(name=name, height_cm=170.0, side="left",
                   visits=[Visit(date=dt.date(2025, 3, 1 + i), flexion=100 + i,
                                 notes=f"{name} v{i}") for i in range(visits)],
                   healthy=Visit(flexion=170, notes=f"{name} healthy"))


def _sync(laptop, server):
    summary = sync(laptop, server)
    assert summary.error is None, summary.error
    return summary


def test_the_two_statement_change_by_hand_reaches_every_laptop(pg_cluster, pg_url, tmp_path):
    """The issue's own example: a patient row "changed" to itself and a visit deleted, in
    one transaction, used to leave the revision where it was, so no laptop learnt it."""
    with ServerDatabase(pg_url) as s, Database(tmp_path / "a.sqlite3") as a, \
            Database(tmp_path / "b.sqlite3") as b:
        p = _patient("By hand", visits=3)
        a.save_patient(p)
        _sync(a, s)
        _sync(b, s)
        sid = s.id_of_uuid(p.uuid)
        before = s.load_patient(sid).revision
        with psycopg.connect(pg_url, autocommit=True) as rogue:
            rogue.execute("BEGIN")
            rogue.execute("UPDATE patients SET name = name WHERE id = %s", (sid,))
            rogue.execute("DELETE FROM visits WHERE patient_id = %s AND position = 1", (sid,))
            rogue.execute("COMMIT")
        assert s.load_patient(sid).revision == before + 1  # once, for the transaction
        for laptop in (a, b):
            assert (_sync(laptop, s).pulled, _sync(laptop, s).pulled) == (1, 0)
            notes = [v.notes for v in laptop.load_patient(laptop.id_of_uuid(p.uuid)).visits]
            assert notes == ["By hand v0", "By hand v2"]
        again = a.load_patient(a.id_of_uuid(p.uuid))  # a's next edit keeps it gone
        again.notes = "seen on a"
        a.save_patient(again)
        assert _sync(a, s).pushed == 1
        assert [v.notes for v in s.load_patient(sid).visits] == ["By hand v0", "By hand v2"]
    with _admin(pg_cluster) as conn:
        audit = conn.execute("SELECT who, old_revision, new_revision, action FROM aws_audit "
                             "ORDER BY id").fetchall()
    assert audit == [("alice", None, 1, "insert"), ("alice", 1, 2, "update"),
                     ("alice", 2, 3, "update")]


# (table, column, the last value allowed, the first refused) at both ends of every range
_EDGES = [("patients", "height_cm", *limits.HEIGHT_RANGE_CM),
          *[("patients", key, *limits.SEGMENT_RANGE_CM) for key in limits.SEGMENT_KEYS],
          *[(table, name, *limits.ANGLE_RANGE[name]) for table in ("visits", "healthy")
            for name in limits.ROM_FIELDS]]


def test_every_range_is_checked_on_the_server_where_the_file_reader_checks_it(pg_url):
    with ServerDatabase(pg_url) as s:
        pid = s.save_patient(tricky_patient())
    with psycopg.connect(pg_url, autocommit=True) as conn:
        for table, column, lo, hi in _EDGES:
            key = "id" if table == "patients" else "patient_id"
            for allowed, refused in ((lo, lo - 0.5), (hi, hi + 0.5)):
                conn.execute(f"UPDATE {table} SET {column} = %s WHERE {key} = %s",
                             (allowed, pid))
                with pytest.raises(psycopg.errors.CheckViolation,
                                   match=f'"{table}_{column}_range"'):
                    conn.execute(f"UPDATE {table} SET {column} = %s WHERE {key} = %s",
                                 (refused, pid))
                with pytest.raises(aws_file.PatientDataError, match="is outside"):
                    aws_file._number(refused, column, (lo, hi))  # the same numbers
                aws_file._number(allowed, column, (lo, hi))
        lo, hi = limits.YEAR_RANGE
        for table, column, key in (("patients", "birth_date", "id"),
                                   ("visits", "date", "patient_id"),
                                   ("healthy", "date", "patient_id")):
            conn.execute(f"UPDATE {table} SET {column} = %s WHERE {key} = %s",
                         (dt.date(lo, 1, 1), pid))
            conn.execute(f"UPDATE {table} SET {column} = %s WHERE {key} = %s",
                         (dt.date(hi, 12, 31), pid))
            for day in (dt.date(lo - 1, 12, 31), dt.date(hi + 1, 1, 1)):
                with pytest.raises(psycopg.errors.CheckViolation,
                                   match=f'"{table}_{column}_range"'):
                    conn.execute(f"UPDATE {table} SET {column} = %s WHERE {key} = %s",
                                 (day, pid))
        for statement, name in [
                ("UPDATE patients SET side = 'up'", "patients_side_word"),
                ("UPDATE patients SET model = 'other'", "patients_model_word"),
                ("UPDATE patients SET reference = 'x'", "patients_reference_word"),
                ("UPDATE visits SET mode = 'resting'", "visits_mode_word"),
                ("UPDATE healthy SET mode = 'resting'", "healthy_mode_word"),
                ("UPDATE patients SET uuid = upper(uuid)", "patients_uuid_form"),
                (f"UPDATE patients SET name = repeat('x', {limits.MAX_TEXT + 1})",
                 "patients_name_length"),
                (f"UPDATE visits SET notes = repeat('x', {limits.MAX_NOTES + 1})",
                 "visits_notes_length"),
                (f"UPDATE visits SET position = {limits.MAX_VISITS}", "visits_position_range"),
                ("UPDATE patients SET revision = 0, name = 'z'", None)]:
            if name is None:  # a revision never goes back: it moves on instead
                before = conn.execute("SELECT revision FROM patients").fetchone()[0]
                conn.execute(statement)
                assert conn.execute("SELECT revision FROM patients").fetchone()[0] == before + 1
                continue
            with pytest.raises(psycopg.errors.CheckViolation, match=f'"{name}"'):
                conn.execute(statement)


def test_the_servers_checks_are_exactly_those_of_the_limits_and_all_valid(pg_cluster, pg_url):
    with _admin(pg_cluster) as conn:
        found = dict(conn.execute(
            "SELECT conname, convalidated FROM pg_constraint WHERE contype = 'c' AND "
            "conname = ANY(%s)", (list(server_schema.range_checks()),)).fetchall())
    assert found == {name: True for name in server_schema.range_checks()}
    # patients: 8 of their own, a segment's and a text's length 3 each; visits and healthy:
    # mode, date, notes and every angle each; a visit's position
    assert len(found) == 8 + 3 + 3 + 2 * (3 + len(limits.ROM_FIELDS)) + 1
    assert server_schema.range_checks()["patients_height_cm_range"] == (
        "patients", "height_cm IS NULL OR height_cm BETWEEN 1.0 AND 300.0")


@pytest.fixture
def fresh_db(pg_cluster):
    name = f"rules_{os.getpid()}_{id(object())}"
    with _admin(pg_cluster, "postgres") as conn:
        conn.execute(f"CREATE DATABASE {name}")
    yield pg_cluster.url(database=name)
    with _admin(pg_cluster, "postgres") as conn:
        conn.execute(f"DROP DATABASE {name} WITH (FORCE)")


def test_an_upgrade_over_a_row_that_breaks_a_range_names_it_and_refuses_new_ones(
        fresh_db, capsys):
    with psycopg.connect(fresh_db, autocommit=True) as conn, conn.transaction():
        conn.execute("CREATE TABLE aws_schema (version integer PRIMARY KEY, "
                     "applied_at timestamptz NOT NULL DEFAULT now())")
        for version in range(1, 5):
            for statement in server_schema.STEPS[version]:
                conn.execute(statement)
            conn.execute("INSERT INTO aws_schema (version) VALUES (%s)", (version,))
        conn.execute("INSERT INTO patients (uuid, side, height_cm) VALUES "
                     "('1b4e28ba-2fa1-41d2-883f-0016d3cca427', 'left', 400)")
    assert main(["server-init", "--server", fresh_db]) == 0
    out = capsys.readouterr().out
    assert "(upgraded from version 4)" in out
    assert "rows stored before break the checks patients_height_cm_range:" in out
    with psycopg.connect(fresh_db, autocommit=True) as conn:
        with pytest.raises(psycopg.errors.CheckViolation, match="patients_height_cm_range"):
            conn.execute("UPDATE patients SET notes = 'touched'")  # the old row: fix it first
        conn.execute("UPDATE patients SET height_cm = 180")
    assert main(["server-init", "--server", fresh_db]) == 0
    assert "break the checks" not in capsys.readouterr().out  # now validated


def test_server_init_revokes_create_on_public_and_checks_the_version(fresh_db, pg_cluster,
                                                                     capsys, monkeypatch):
    with psycopg.connect(fresh_db, autocommit=True) as conn:
        conn.execute("GRANT CREATE ON SCHEMA public TO PUBLIC")  # PostgreSQL 14's default
        server = conn.info.server_version
    assert main(["server-init", "--server", fresh_db]) == 0
    capsys.readouterr()
    alice = fresh_db.replace("user=aws_admin", "user=alice")
    with psycopg.connect(alice, autocommit=True) as conn:
        with pytest.raises(psycopg.errors.InsufficientPrivilege, match="schema public"):
            conn.execute("CREATE TABLE public.mine (a int)")
    assert server >= server_schema.MIN_POSTGRESQL * 10000  # the version this suite runs

    class Old:
        class info:  # noqa: N801 (psycopg's name)
            server_version = 120011

    with pytest.raises(ValueError, match="runs PostgreSQL 12; AWS needs 13 or newer"):
        server_schema.init_server(Old())


def _rogue_typed(pg_url, uuid: str, typed: str | None) -> None:
    """A hand-made row the laptop's checks refuse: a typed text beside the value it
    replaces (the server has no rule for JSON inside text)."""
    with psycopg.connect(pg_url, autocommit=True) as conn:
        conn.execute("UPDATE patients SET typed = %s WHERE uuid = %s", (typed, uuid))


def test_a_patient_the_laptop_refuses_is_skipped_and_the_others_sync(pg_url, tmp_path,
                                                                     capsys):
    with ServerDatabase(pg_url) as s, Database(tmp_path / "a.sqlite3") as a:
        made = [_patient(f"P{i}") for i in range(3)]
        for p in made:
            s.save_patient(p)
        _rogue_typed(pg_url, made[1].uuid, '{"height_cm": "one seventy"}')
        first = _sync(a, s)
        assert (first.pulled, len(first.skipped)) == (2, 1)
        assert first.skipped == [f"P1 ({made[1].uuid[:8]}): patient.typed.height_cm: the cell "
                                 "holds a value; a typed text is kept only where it does not"]
        with sqlite3.connect(tmp_path / "a.sqlite3") as conn:
            seq = conn.execute("SELECT pulled_seq FROM sync_server").fetchone()[0]
        assert seq == s.changes_since(-1)[1]  # moved past it
        later = _patient("P3")
        s.save_patient(later)
        second = _sync(a, s)  # tried again, and the rest goes on
        assert (second.pulled, len(second.skipped)) == (1, 1)
        assert [name for name, _, _ in skipped(a)] == [f"P1 ({made[1].uuid[:8]})"]
        _rogue_typed(pg_url, made[1].uuid, None)  # fixed on the server
        third = _sync(a, s)
        assert (third.pulled, third.skipped, skipped(a)) == (1, [], [])
        assert {x.name for x in a.list_patients()} == {"P0", "P1", "P2", "P3"}
    _rogue_typed(pg_url, made[0].uuid, '{"height_cm": "again"}')
    assert main(["sync", "--server", pg_url, "--db", str(tmp_path / "a.sqlite3")]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "pushed 0, pulled 0, conflicts 0, merged 0, skipped 1"
    assert out[1].startswith(f"skipped P0 ({made[0].uuid[:8]}): patient.typed.height_cm")


def test_the_sync_state_follows_the_servers_identity_not_its_address(pg_cluster, pg_url,
                                                                     tmp_path, monkeypatch):
    host, port = str(pg_cluster.folder), pg_cluster.port
    keywords = f"host={host} port={port} dbname=aws user=alice"
    services = tmp_path / "pg_service.conf"
    services.write_text(f"[clinic]\nhost={host}\nport={port}\ndbname=aws\nuser=alice\n")
    monkeypatch.setenv("PGSERVICEFILE", str(services))
    with Database(tmp_path / "a.sqlite3") as a:
        for i in range(2):
            a.save_patient(_patient(f"Same server {i}"))
        counts = []
        for target in (pg_url, keywords, "service=clinic"):
            with ServerDatabase(target) as s:
                summary = _sync(a, s)
                counts.append((summary.pushed, summary.pulled, summary.conflicts))
                identity = s.server_identity()
        assert counts == [(2, 0, 0), (0, 0, 0), (0, 0, 0)]
        with sqlite3.connect(tmp_path / "a.sqlite3") as conn:
            keys = conn.execute("SELECT DISTINCT server FROM sync_state").fetchall()
            # an earlier AWS keyed the state by the address: adopted, not synced anew
            conn.execute("UPDATE sync_state SET server = ?", (server_key(pg_url),))
            conn.execute("UPDATE sync_server SET server = ?", (server_key(pg_url),))
        assert keys == [(identity,)] and identity.startswith("postgresql-")
        with ServerDatabase(keywords) as s:
            summary = sync(a, s, server_key=server_key(pg_url))
        assert (summary.error, summary.pushed, summary.pulled, summary.conflicts) == \
            (None, 0, 0, 0)
        with sqlite3.connect(tmp_path / "a.sqlite3") as conn:
            assert conn.execute("SELECT DISTINCT server FROM sync_state").fetchall() == \
                [(identity,)]


def _run(capsys, *argv) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_sync_refuses_a_server_address_as_its_laptop_database(tmp_path, capsys):
    Database(tmp_path / "s.sqlite3").close()
    assert _run(capsys, "sync", "--server", str(tmp_path / "s.sqlite3"), "--db",
                "postgresql://ana:secret@clinic.example/aws") == (
        2, "", "awsapp sync: --db is this laptop's database file; the clinic server goes in "
               "--server\n")


@pytest.mark.parametrize("target", [
    "host=db.clinic user=ana hunter2 dbname=aws",  # the password typed without its key
    "postgresql://ana@[fe80::hunter2/aws",
    "service=clinic hunter2",
])
def test_a_malformed_address_is_never_echoed(tmp_path, target, capsys):
    code, out, err = _run(capsys, "sync", "--server", target, "--db",
                          str(tmp_path / "a.sqlite3"))
    assert (code, out) == (2, "") and err.count("\n") == 1
    assert "hunter2" not in err and "ana" not in err
    assert err.startswith("awsapp sync: The server address is not one PostgreSQL reads:")


def test_no_password_of_the_pgpass_file_reaches_a_message_or_the_audit(pg_cluster, pg_url,
                                                                         tmp_path, capsys,
                                                                         monkeypatch):
    from tests.pg_cluster import PASSWORD

    pgpass = tmp_path / "pgpass"
    pgpass.write_text(f"*:*:*:pwtest:{PASSWORD}x\n")  # a wrong one
    pgpass.chmod(0o600)
    monkeypatch.setenv("PGPASSFILE", str(pgpass))
    url = pg_cluster.url("pwtest")
    code, _, err = _run(capsys, "patients", "--db", url)
    assert code == 2 and err.count("\n") == 1
    assert PASSWORD not in err and f"pwtest@{pg_cluster.folder}:{pg_cluster.port}/aws" in err
    assert "the password was refused" in err
    pgpass.write_text(f"*:*:*:pwtest:{PASSWORD}\n")
    demo = tmp_path / "p.aws"
    aws_file.save_patient(_patient("Audited"), demo)
    assert _run(capsys, "import", str(demo), "--db", url)[0] == 0
    with _admin(pg_cluster) as conn:
        rows = conn.execute("SELECT * FROM aws_audit").fetchall()
    assert rows and PASSWORD not in repr(rows) and all(r[2] == "pwtest" for r in rows)


def test_the_identity_of_a_stand_in_file_is_its_own_under_any_path(tmp_path):
    with Database(tmp_path / "s.sqlite3") as s:
        identity = s.server_identity()
    os.symlink(tmp_path / "s.sqlite3", tmp_path / "link.sqlite3")
    with Database(tmp_path / "link.sqlite3") as s:
        assert s.server_identity() == identity
    with Database(tmp_path / "other.sqlite3") as other:
        assert other.server_identity() != identity


def test_a_server_that_cannot_tell_its_identity_stops_the_sync_in_one_line(tmp_path):
    class Gone:
        def server_identity(self):
            raise DatabaseError("The clinic server could not be reached: the connection "
                                "was lost.")

    with Database(tmp_path / "a.sqlite3") as a:
        summary = sync(a, Gone())
    assert summary.error == "The clinic server could not be reached: the connection was lost."
