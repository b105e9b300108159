"""The clinic server (issue 15), against the real PostgreSQL of tests/pg_cluster.py: server-init,
the roles, the audit, connection settings, and the command line on a server. What both
backends share is in test_records_storage.py."""

from __future__ import annotations

import os

import psycopg
import pytest

from awsapp.cli import main
from awsapp.records import server, server_schema
from awsapp.records.aws_file import load_patient
from awsapp.records.demo import demo_patient
from awsapp.records.server import ServerDatabase, conninfo
from awsapp.records.store import Change, DatabaseError
from tests.pg_cluster import PASSWORD
from tests.records_samples import tricky_patient


def _admin(cluster, database="aws"):
    return psycopg.connect(cluster.url(database=database), autocommit=True)


@pytest.fixture
def fresh_db(pg_cluster):
    """An empty database of the test's own (no AWS schema yet); its admin URL."""
    name = f"fresh_{os.getpid()}_{id(object())}"
    with _admin(pg_cluster, "postgres") as conn:
        conn.execute(f"CREATE DATABASE {name}")
    yield pg_cluster.url(database=name)
    with _admin(pg_cluster, "postgres") as conn:
        conn.execute(f"DROP DATABASE {name} WITH (FORCE)")


def _one_line(capsys) -> str:
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1, (out, err)
    return err


def test_server_init_creates_then_is_safe_to_run_again(fresh_db, capsys):
    with pytest.raises(DatabaseError, match=r"has no AWS schema: run `python -m awsapp "
                                            r"server-init"):
        ServerDatabase(fresh_db)
    assert main(["server-init", "--server", fresh_db]) == 0
    assert capsys.readouterr().out == (f"server schema version {server_schema.LATEST} "
                                       "(created); roles aws_therapist and aws_readonly "
                                       "ready\n")
    with ServerDatabase(fresh_db) as db:
        pid = db.save_patient(tricky_patient())
    assert main(["server-init", "--server", fresh_db]) == 0
    assert "(already up to date)" in capsys.readouterr().out
    with ServerDatabase(fresh_db) as db:
        back = db.load_patient(pid)  # kept by the second run
        assert back.id == pid and back.name == tricky_patient().name
    with psycopg.connect(fresh_db, autocommit=True) as conn:
        assert conn.execute("SELECT version FROM aws_schema ORDER BY version").fetchall() \
            == [(v,) for v in server_schema.STEPS]
        conn.execute("INSERT INTO aws_schema (version) VALUES (%s)",
                     (server_schema.LATEST + 1,))
    with pytest.raises(DatabaseError, match="set up by a newer AWS"):
        ServerDatabase(fresh_db)
    assert main(["server-init", "--server", fresh_db]) == 1
    assert "newer than this AWS knows" in _one_line(capsys)


def test_a_read_only_role_can_list_and_load_but_not_change(pg_cluster, pg_url, tmp_path,
                                                           capsys):
    with ServerDatabase(pg_url) as alice:
        pid = alice.save_patient(tricky_patient())
    reader_url = pg_cluster.url("reader")
    with ServerDatabase(reader_url) as reader:
        assert [s.id for s in reader.list_patients("cebasek")] == [pid]
        patient = reader.load_patient(pid)
        assert patient.name == tricky_patient().name and patient.revision == 1
        patient.notes = "a researcher's edit"
        with pytest.raises(DatabaseError, match=r"^The patient could not be saved: the server "
                                                r"does not allow your role this \(permission "
                                                r"denied for table patients\)\.$"):
            reader.save_patient(patient)
        with pytest.raises(DatabaseError, match="could not be moved to the trash"):
            reader.delete_patient(pid)
        assert reader.load_patient(pid).notes == tricky_patient().notes  # nothing changed
    assert main(["patients", "--db", reader_url]) == 0
    assert capsys.readouterr().out.startswith(f"{pid}\t2025-12-31\t")
    assert main(["export", str(pid), "--out", str(tmp_path / "p.aws"), "--db", reader_url]) == 0
    assert main(["import", str(tmp_path / "p.aws"), "--update", "--db", reader_url]) == 0
    capsys.readouterr()  # unchanged: "same", nothing to write
    demo = tmp_path / "demo.aws"
    assert main(["demo", "--out", str(demo)]) == 0
    capsys.readouterr()
    assert main(["import", str(demo), "--db", reader_url]) == 1  # the server refuses
    assert "could not be imported: the server does not allow your role" in _one_line(capsys)
    assert main(["delete", str(pid), "--db", reader_url]) == 1
    assert "could not be moved to the trash" in _one_line(capsys)


_DIRECT_WRITES = ("DELETE FROM visits WHERE position = 0",
                  "UPDATE visits SET notes = 'edited behind its back'",
                  "INSERT INTO visits (patient_id, position, mode) SELECT id, 99, 'active' "
                  "FROM patients", "DELETE FROM healthy",
                  "INSERT INTO healthy (patient_id, mode, notes) SELECT id, 'passive', "
                  "'by hand' FROM patients")


def _numbered_writes(conn) -> None:
    """Each direct write of a visit or healthy row (its own transaction) moves its
    patient's revision by one and its change number, as a save does."""
    for statement in _DIRECT_WRITES:
        before = conn.execute("SELECT revision, change_seq FROM patients").fetchone()
        conn.execute(statement)
        after = conn.execute("SELECT revision, change_seq FROM patients").fetchone()
        assert after[0] == before[0] + 1 and after[1] > before[1], statement


def test_a_direct_change_of_visits_or_healthy_rows_moves_the_patient(pg_cluster, pg_url):
    with ServerDatabase(pg_url) as alice:
        patient = tricky_patient()
        pid = alice.save_patient(patient)
        assert alice.load_patient(pid).visits and alice.load_patient(pid).healthy is not None
        with psycopg.connect(pg_url, autocommit=True) as conn:
            _numbered_writes(conn)
        moved = alice.load_patient(pid)
        assert moved.revision == 1 + len(_DIRECT_WRITES)
        assert moved.healthy.notes == "by hand" and moved.healthy.mode == "passive"
        assert [v.notes for v in moved.visits] == ["edited behind its back"] * \
            (len(patient.visits) - 1) + [""]
        moved.visits = moved.visits[:1]  # saves through ServerDatabase still work
        alice.save_patient(moved)
        assert alice.load_patient(pid).revision == moved.revision == 2 + len(_DIRECT_WRITES)
        alice.delete_patient(pid)
        assert alice.purge_deleted(older_than_days=0) == 1  # the rows go with their patient
    actions = [a[4] for a in _audit(pg_cluster)]
    assert actions == ["insert"] + ["update"] * (len(_DIRECT_WRITES) + 1) + ["delete", "purge"]


def test_server_init_upgrades_a_server_of_schema_1(fresh_db, capsys):
    with psycopg.connect(fresh_db, autocommit=True) as conn, conn.transaction():
        conn.execute("CREATE TABLE aws_schema (version integer PRIMARY KEY, "
                     "applied_at timestamptz NOT NULL DEFAULT now())")
        for statement in server_schema.V1_STEP:
            conn.execute(statement)
        conn.execute("INSERT INTO aws_schema (version) VALUES (1)")
    assert main(["server-init", "--server", fresh_db]) == 0
    assert "(upgraded from version 1)" in capsys.readouterr().out
    with ServerDatabase(fresh_db) as db:
        db.save_patient(tricky_patient())
    with psycopg.connect(fresh_db, autocommit=True) as conn:
        _numbered_writes(conn)


def _audit(cluster) -> list[tuple]:
    with _admin(cluster) as conn:
        return conn.execute("SELECT who, patient_uuid, old_revision, new_revision, action "
                            "FROM aws_audit ORDER BY id").fetchall()


def test_every_change_of_a_therapist_is_in_the_audit(pg_cluster, pg_url):
    uuid = tricky_patient().uuid
    with ServerDatabase(pg_url) as alice:
        patient = tricky_patient()
        pid = alice.save_patient(patient)
        patient.notes = "second visit's notes"
        alice.save_patient(patient)
        alice.delete_patient(pid)
        alice.restore_patient(pid)
        alice.update_from(tricky_patient(), pid)
        alice.delete_patient(pid)
        alice.purge_deleted(older_than_days=0)
    with _admin(pg_cluster) as conn:
        stamps = conn.execute("SELECT bool_and(at > now() - interval '1 minute') "
                              "FROM aws_audit").fetchone()[0]
    assert stamps is True
    assert _audit(pg_cluster) == [
        ("alice", uuid, None, 1, "insert"), ("alice", uuid, 1, 2, "update"),
        ("alice", uuid, 2, 2, "delete"), ("alice", uuid, 2, 2, "restore"),
        ("alice", uuid, 2, 3, "update"), ("alice", uuid, 3, 3, "delete"),
        ("alice", uuid, 3, None, "purge")]


@pytest.mark.parametrize("role", ["alice", "reader"])
def test_no_role_can_alter_the_audit(pg_cluster, pg_url, role):
    with ServerDatabase(pg_url) as alice:
        alice.save_patient(demo_patient())
    before = _audit(pg_cluster)
    with psycopg.connect(pg_cluster.url(role), autocommit=True) as conn:
        assert conn.execute("SELECT count(*) FROM aws_audit").fetchone()[0] == 1  # may read
        for statement in ("INSERT INTO aws_audit (who, patient_uuid, action) VALUES "
                          "('someone else', 'x', 'insert')",
                          "UPDATE aws_audit SET who = 'someone else'",
                          "DELETE FROM aws_audit", "TRUNCATE aws_audit",
                          "DROP TABLE aws_audit", "DROP TRIGGER patients_audit ON patients",
                          "ALTER TABLE patients DISABLE TRIGGER patients_audit"):
            with pytest.raises(psycopg.errors.InsufficientPrivilege):
                conn.execute(statement)
    assert _audit(pg_cluster) == before


def test_a_temporary_table_of_a_therapist_cannot_stand_in_for_the_audit(pg_cluster, pg_url):
    """Temporary objects come first in a search_path that does not name pg_temp: the
    audit's and the change numbers' functions name it last."""
    patient = demo_patient()
    with ServerDatabase(pg_url) as alice:
        own = alice._connection()  # the session the saves run in
        own.execute("CREATE TEMPORARY TABLE aws_audit (who text, patient_uuid text, "
                    "old_revision int, new_revision int, action text)")
        own.execute("CREATE TEMPORARY SEQUENCE aws_change_seq START 1000000")
        own.commit()
        alice.save_patient(patient)
        changes, last = alice.changes_since(0)
        assert own.execute("SELECT count(*) FROM pg_temp.aws_audit").fetchone()[0] == 0
    assert _audit(pg_cluster) == [("alice", patient.uuid, None, 1, "insert")]
    assert last < 1000000 and [c.uuid for c in changes] == [patient.uuid]


def test_a_wrong_or_missing_password_is_one_line_and_status_2(pg_cluster, pg_url, tmp_path,
                                                              monkeypatch, capsys):
    url = pg_cluster.url("pwtest")
    passfile = tmp_path / "pgpass"
    monkeypatch.setenv("PGPASSFILE", str(passfile))
    passfile.write_text(f"*:*:*:pwtest:{PASSWORD}\n")
    passfile.chmod(0o600)  # libpq ignores a password file others can read
    assert main(["patients", "--db", url]) == 0  # the right password, from the file
    passfile.write_text("*:*:*:pwtest:wrong\n")
    assert main(["patients", "--db", url]) == 2
    line = _one_line(capsys)
    assert line.startswith("awsapp patients: Cannot connect to the clinic server (")
    assert line.endswith(": the password was refused (see ~/.pgpass or PGPASSFILE).\n")
    passfile.write_text("")
    assert main(["patients", "--db", url]) == 2
    assert "asks for a password and ~/.pgpass (or PGPASSFILE) has none" in _one_line(capsys)
    with_password = url.replace("postgresql:///", "postgresql://pwtest:secret@/")
    assert main(["patients", "--db", with_password]) == 2
    assert "holds a password: put it in ~/.pgpass" in _one_line(capsys)


def test_no_server_or_a_bad_address_is_one_line_and_status_2(tmp_path, capsys):
    nobody = f"postgresql:///aws?host={tmp_path}&port=5999&user=alice"
    for argv in (["patients", "--db", nobody], ["export", "1", "--out", "x.aws", "--db", nobody],
                 ["server-init", "--server", nobody]):
        assert main(argv) == 2
        assert "no server is answering there (is it running" in _one_line(capsys)
    assert main(["patients", "--db", "postgresql://a b/aws"]) == 2
    assert _one_line(capsys).endswith("use percent-encoded spaces (%20) instead.\n")
    assert main(["patients", "--db", "service=no_such_service_here"]) == 2
    assert 'definition of service "no_such_service_here" not found' in _one_line(capsys)


def test_tls_is_required_unless_the_address_says_otherwise(tmp_path, monkeypatch):
    monkeypatch.delenv("PGSSLMODE", raising=False)
    monkeypatch.delenv("PGCONNECT_TIMEOUT", raising=False)
    monkeypatch.setenv("PGSERVICEFILE", str(tmp_path / "services"))
    params = psycopg.conninfo.conninfo_to_dict
    assert params(conninfo("postgresql://clinic.example/aws"))["sslmode"] == "require"
    assert params(conninfo("postgresql://clinic.example/aws?sslmode=verify-full"))[
        "sslmode"] == "verify-full"
    (tmp_path / "services").write_text("[clinic]\nhost=clinic.example\nsslmode=disable\n"
                                       "[other]\nhost=other.example\n")
    assert "sslmode" not in params(conninfo("service=clinic"))  # the service file says
    assert params(conninfo("service=other"))["sslmode"] == "require"
    monkeypatch.setenv("PGSSLMODE", "verify-ca")
    assert "sslmode" not in params(conninfo("postgresql://clinic.example/aws"))


def test_a_dead_network_or_a_stuck_query_ends_in_an_error(tmp_path, monkeypatch):
    for env in ("PGSSLMODE", "PGCONNECT_TIMEOUT", "PGOPTIONS"):
        monkeypatch.delenv(env, raising=False)
    monkeypatch.setenv("PGSERVICEFILE", str(tmp_path / "services"))
    params = psycopg.conninfo.conninfo_to_dict
    assert params(conninfo("postgresql://clinic.example/aws")) == {
        "host": "clinic.example", "dbname": "aws", "sslmode": "require",
        "connect_timeout": "5", "keepalives": "1", "keepalives_idle": "10",
        "keepalives_interval": "5", "keepalives_count": "3", "tcp_user_timeout": "30000",
        "options": "-c statement_timeout=60000"}
    own = params(conninfo("postgresql://clinic.example/aws?keepalives_idle=60"
                          "&options=-c%20statement_timeout%3D5000"))
    assert own["keepalives_idle"] == "60" and own["options"] == "-c statement_timeout=5000"
    (tmp_path / "services").write_text("[clinic]\nhost=clinic.example\ntcp_user_timeout=0\n")
    assert "tcp_user_timeout" not in params(conninfo("service=clinic"))
    monkeypatch.setenv("PGOPTIONS", "-c statement_timeout=0")
    assert "options" not in params(conninfo("postgresql://clinic.example/aws"))


def test_the_server_applies_the_statement_timeout(pg_url):
    with ServerDatabase(pg_url) as db:
        timeout = db._conn.execute("SHOW statement_timeout").fetchone()[0]
    assert timeout == "1min"


@pytest.mark.parametrize("secret", ["password=secret", "sslpassword=secret"])
def test_an_address_holding_a_password_is_refused(secret):
    with pytest.raises(DatabaseError, match=r"^The server address holds a password: put it "
                                            r"in ~/\.pgpass"):
        conninfo(f"postgresql://alice@clinic.example/aws?{secret}")


def test_a_unix_socket_ignores_the_required_tls(pg_url):
    """libpq does not ask for TLS over a Unix socket, so the default sslmode=require still
    connects to a local server that has no certificate."""
    with ServerDatabase(pg_url) as db:
        assert db._conn.info.get_parameters()["sslmode"] == "require"
        assert not db._conn.pgconn.ssl_in_use
        assert db.list_patients() == []


def test_a_lost_connection_is_a_sentence_and_the_next_call_reconnects(pg_cluster, pg_url):
    with ServerDatabase(pg_url) as db:
        pid = db.save_patient(demo_patient())
        with _admin(pg_cluster) as admin:
            admin.execute("SELECT pg_terminate_backend(%s)", (db._conn.info.backend_pid,))
        with pytest.raises(DatabaseError, match=r"^The patient list could not be read: the "
                                                r"connection to the server was lost \("):
            db.list_patients()
        assert [s.id for s in db.list_patients()] == [pid]  # connected again


def test_the_record_commands_on_the_server(pg_url, tmp_path, capsys):
    demo = tmp_path / "demo.aws"
    assert main(["demo", "--out", str(demo)]) == 0
    assert main(["import", str(demo), "--db", pg_url]) == 0
    pid = int(capsys.readouterr().out)
    assert main(["import", str(demo), "--db", pg_url]) == 0
    assert int(capsys.readouterr().out) == pid  # the same file: the same patient
    assert main(["patients", "demo-2004", "--db", pg_url]) == 0
    assert capsys.readouterr().out.split("\t")[0] == str(pid)
    assert main(["export", str(pid), "--out", str(tmp_path / "back.aws"), "--db", pg_url]) == 0
    assert load_patient(tmp_path / "back.aws") == load_patient(demo)  # saved_at aside
    assert main(["delete", str(pid), "--db", pg_url]) == 0
    assert main(["patients", "--deleted", "--db", pg_url]) == 0
    assert capsys.readouterr().out.splitlines()[-1].startswith(f"{pid}\t")
    assert main(["restore", str(pid), "--db", pg_url]) == 0
    assert f"restored patient {pid}" in capsys.readouterr().out
    assert main(["export", "999", "--out", str(tmp_path / "x.aws"), "--db", pg_url]) == 2
    assert "no patient with id 999" in _one_line(capsys)


def test_a_server_error_is_a_sentence(pg_url, monkeypatch):
    """A psycopg error of any kind leaves as a DatabaseError with the server's words."""
    with ServerDatabase(pg_url) as db:
        def fail(*args, **kwargs):
            raise psycopg.errors.DiskFull("could not extend file")

        monkeypatch.setattr(server.ServerDatabase, "_insert", staticmethod(fail))
        with pytest.raises(DatabaseError, match=r"^The patient could not be saved: the "
                                                r"server's disk is full\.$") as caught:
            db.save_patient(demo_patient())
        assert caught.value.reason == "the server's disk is full"
        assert db.list_patients() == []


def test_an_unknown_role_or_database_is_status_2_and_a_therapist_cannot_init(pg_cluster,
                                                                             capsys):
    assert main(["patients", "--db", pg_cluster.url("nosuchrole")]) == 2
    assert _one_line(capsys).endswith(': role "nosuchrole" does not exist.\n')
    assert main(["patients", "--db", pg_cluster.url(database="nosuchdb")]) == 2
    assert _one_line(capsys).endswith(': database "nosuchdb" does not exist.\n')
    assert main(["server-init", "--server", pg_cluster.url("alice")]) == 1  # the server refused
    line = _one_line(capsys)
    assert "the server does not allow your role this (permission denied" in line
    assert line.endswith("run server-init as the database's owner with CREATEROLE, or as a "
                         "superuser.\n")


def test_concurrent_saves_on_the_server_one_wins_and_no_uuid_is_stored_twice(pg_url):
    """Eight programs at once: from one revision exactly one save wins (the row lock), and of
    eight syncs bringing the same new patient (keep_uuid) exactly one stores it."""
    import threading

    from awsapp.records.store import StaleRevisionError

    with ServerDatabase(pg_url) as db:
        pid = db.save_patient(demo_patient())
    start = threading.Barrier(8)
    outcomes: list[str] = []

    def edit(n: int) -> None:
        with ServerDatabase(pg_url) as mine:
            form = mine.load_patient(pid)
            form.notes = f"window {n}"
            pulled = tricky_patient()
            start.wait()
            for save in (lambda: mine.save_patient(form),
                         lambda: mine.save_patient(pulled, keep_uuid=True)):
                try:
                    save()
                    outcomes.append("saved")
                except StaleRevisionError:
                    outcomes.append("stale")

    threads = [threading.Thread(target=edit, args=(n,)) for n in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(outcomes) == ["saved"] * 2 + ["stale"] * 14
    with ServerDatabase(pg_url) as db:
        assert db.load_patient(pid).revision == 2
        assert len(db.list_patients()) == 2  # the demo patient and one tricky patient
        changes, _ = db.changes_since(0)
        assert set(changes) == {Change(demo_patient().uuid, 2, False),
                                Change(tricky_patient().uuid, 1, False)}


def test_a_sync_following_changes_since_misses_no_concurrent_save(pg_url):
    """Change numbers are committed in order (server_schema: the advisory lock), so a reader
    that asks changes_since(last seen) while four programs save sees every patient."""
    import threading

    from awsapp.records.patient import Patient

    def write(n: int) -> None:
        with ServerDatabase(pg_url) as mine:
            for i in range(15):
                mine.save_patient(Patient(name=f"writer {n} patient {i}"))

    threads = [threading.Thread(target=write, args=(n,)) for n in range(4)]
    seen: set[str] = set()
    with ServerDatabase(pg_url) as follower:
        seq = 0
        for t in threads:
            t.start()
        while any(t.is_alive() for t in threads):
            changes, seq = follower.changes_since(seq)
            seen.update(c.uuid for c in changes)
        for t in threads:
            t.join()
        changes, seq = follower.changes_since(seq)
        seen.update(c.uuid for c in changes)
        stored = {follower.load_patient(s.id).uuid for s in follower.list_patients()}
    assert len(stored) == 60 and seen == stored


def test_without_postgresql_the_cluster_says_what_to_install(monkeypatch):
    from tests import pg_cluster

    monkeypatch.setattr(pg_cluster.shutil, "which", lambda name: None)
    monkeypatch.setattr(pg_cluster.glob, "glob", lambda pattern: [])
    with pytest.raises(pg_cluster.PostgresMissing, match="install the Debian package "
                                                         "postgresql"):
        pg_cluster.Cluster()


def test_server_targets_and_paths(tmp_path):
    from awsapp.records.database import Database
    from awsapp.records.storage import is_server_target, open_storage

    for target in ("postgresql://clinic/aws", "postgres://clinic/aws", "service=clinic",
                   " service = clinic", "dbname=aws service=clinic", "POSTGRESQL://c/a"):
        assert is_server_target(target), target
    for target in ("aws.sqlite3", "/home/x/postgresql/aws.sqlite3", "service.sqlite3",
                   tmp_path / "service=x", None, ""):
        assert not is_server_target(target), target
    with open_storage(tmp_path / "laptop.sqlite3") as db:
        assert isinstance(db, Database) and db.path == tmp_path / "laptop.sqlite3"
