"""Sync (issue 15): two laptops and a "server", three SQLite files; the PostgreSQL backend
plugs into the same tests."""

from __future__ import annotations

import datetime as dt
import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path
from uuid import uuid4

import pytest

from awsapp.cli import main
from awsapp.records import aws_file, schema
from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from awsapp.records.storage import open_storage
from awsapp.records.store import Change, DatabaseError, PatientDeletedError, StaleRevisionError
from awsapp.records.sync import (
    NoConflictError,
    conflicts,
    merge,
    resolve_conflict,
    server_key,
    sync,
)

ROOT = Path(__file__).resolve().parent.parent
KEY = "test-server"


@pytest.fixture(params=["sqlite", "postgresql"])
def dbs(request, tmp_path):
    """Laptops a and b and the server s: a SQLite file standing in for it, and the clinic's
    PostgreSQL server (as the therapist alice): the same sync tests against both."""
    target = (tmp_path / "s.sqlite3" if request.param == "sqlite"
              else request.getfixturevalue("pg_url"))
    opened = [Database(tmp_path / f"{name}.sqlite3") for name in ("a", "b")]
    opened.append(open_storage(target))
    yield opened
    for db in opened:
        db.close()


def _sync(laptop, server, key=KEY, **kwargs):
    summary = sync(laptop, server, server_key=key, **kwargs)
    assert summary.error is None, summary.error
    return summary


def _counts(summary) -> tuple[int, int, int, int]:
    return summary.pushed, summary.pulled, summary.conflicts, summary.merged


def _new(db, name: str, visits: int = 2, tag: str = "") -> Patient:
    p = Patient(name=name, height_cm=175.0, side="right",
                visits=[Visit(date=dt.date(2024, 1, 1 + i), flexion=90 + i, abduction=80,
                              notes=f"{tag or name} v{i}") for i in range(visits)])
    db.save_patient(p)
    return p


def _get(db, uuid: str) -> Patient:
    return db.load_patient(db.id_of_uuid(uuid))


def _edit(db, uuid: str, change) -> Patient:
    p = _get(db, uuid)
    change(p)
    db.save_patient(p)
    return p


def _state(db) -> dict:
    """uuid -> (content, in the trash) of every patient, the trash too, conflict copies
    left out (they are the laptop's own, also settled in its trash; a server holds none)."""
    copies = {row[0] for row in db._conn.execute(
        "SELECT id FROM patients WHERE conflict_of IS NOT NULL OR settled_of IS NOT NULL")} \
        if isinstance(db, Database) else set()
    deleted = {s.id for s in db.list_deleted()}
    out = {}
    for change in db.changes_since(-1)[0]:
        pid = db.id_of_uuid(change.uuid)
        if pid not in copies:
            out[change.uuid] = (aws_file.patient_dict(db.load_patient(pid)), pid in deleted)
    return out


def _settled(*dbs) -> None:
    states = [_state(db) for db in dbs]
    assert all(state == states[0] for state in states[1:])


def _shared(a, b, s, *names, key=KEY) -> list[str]:
    patients = [_new(a, name) for name in names]
    _sync(a, s, key)
    _sync(b, s, key)
    return [p.uuid for p in patients]


# ---------------------------------------------------------------- the storage interface


def test_changes_since_names_every_save_update_delete_and_restore(db):
    one, two = _new(db, "One"), _new(db, "Two")
    changes, seq = db.changes_since(-1)
    assert changes == [Change(one.uuid, 1, False), Change(two.uuid, 1, False)]
    assert db.changes_since(seq) == ([], seq)
    _edit(db, one.uuid, lambda p: setattr(p, "name", "One again"))
    db.delete_patient(two.id)
    changes, top = db.changes_since(seq)
    assert changes == [Change(one.uuid, 2, False), Change(two.uuid, 1, True)] and top > seq
    db.restore_patient(two.id)
    db.update_from(Patient(name="Two from a file"), two.id)
    assert db.changes_since(top)[0] == [Change(two.uuid, 2, False)]


def test_id_of_uuid_sees_the_trash_and_keep_uuid_never_copies(db):
    p = _new(db, "Kept")
    db.delete_patient(p.id)
    assert db.id_of_uuid(p.uuid) == p.id and db.id_of_uuid(str(uuid4())) is None
    twin = Patient(name="Same uuid", uuid=p.uuid)
    with pytest.raises(StaleRevisionError):
        db.save_patient(twin, keep_uuid=True)
    assert twin.id is None and len(db.changes_since(-1)[0]) == 1
    db.save_patient(twin)  # without keep_uuid: a copy under a new uuid, as before
    assert twin.uuid != p.uuid


def test_a_transaction_stores_all_of_its_changes_or_none(db):
    kept = _new(db, "Kept")
    with pytest.raises(PatientDeletedError), db.transaction():
        _edit(db, kept.uuid, lambda p: setattr(p, "name", "Renamed"))
        db.delete_patient(kept.id)
        _edit(db, kept.uuid, lambda p: None)  # refused: in the trash
    assert _get(db, kept.uuid).name == "Kept" and not db.list_deleted()


def test_patients_older_than_schema_6_are_pushed_too(tmp_path, dbs):
    _, _, s = dbs
    old = tmp_path / "old.sqlite3"
    conn = sqlite3.connect(old)
    conn.executescript(schema.V1_SCHEMA)
    conn.execute("INSERT INTO patients (uuid, name, side, created_at, updated_at) VALUES "
                 "('1b4e28ba-2fa1-41d2-883f-0016d3cca427', 'From 2020', 'left', '2020', '2020')")
    conn.execute("PRAGMA user_version = 1")
    conn.commit()
    conn.close()
    with Database(old) as laptop:
        # numbered in id order by the migration, so a first sync sees them
        assert laptop.changes_since(0) == (
            [Change("1b4e28ba-2fa1-41d2-883f-0016d3cca427", 1, False)], 1)
        assert _counts(_sync(laptop, s)) == (1, 0, 0, 0)
        _settled(laptop, s)


# ---------------------------------------------------------------- syncing


def test_edits_of_different_patients_merge(dbs):
    a, b, s = dbs
    one, two = _shared(a, b, s, "One", "Two")
    _edit(a, one, lambda p: setattr(p, "name", "One edited on a"))
    _edit(b, two, lambda p: setattr(p, "diagnosis", "cuff tear (b)"))
    _new(b, "Three")
    assert _counts(_sync(a, s)) == (1, 0, 0, 0)
    assert _counts(_sync(b, s)) == (2, 1, 0, 0)
    assert _counts(_sync(a, s)) == (0, 2, 0, 0)
    _settled(a, b, s)
    assert _get(s, one).name == "One edited on a" and _get(s, two).diagnosis == "cuff tear (b)"
    assert len(s.list_patients()) == 3
    assert [_counts(_sync(db, s)) for db in (a, b)] == [(0, 0, 0, 0)] * 2  # idempotent


def test_the_same_patient_edited_on_both_is_a_conflict_until_resolved(dbs):
    a, b, s = dbs
    (uuid,) = _shared(a, b, s, "Same")
    _edit(a, uuid, lambda p: setattr(p, "name", "Name from a"))
    _edit(b, uuid, lambda p: setattr(p, "name", "Name from b"))
    assert _counts(_sync(a, s)) == (1, 0, 0, 0)
    assert _counts(_sync(b, s)) == (0, 0, 1, 0)
    ((mine, theirs),) = conflicts(b)
    assert b.load_patient(mine).name == "Name from b"  # the laptop's stays as it was
    assert b.load_patient(theirs).name == "Name from a"  # the server's kept beside it
    assert _get(s, uuid).name == "Name from a" and len(s.list_patients()) == 1
    assert _counts(_sync(b, s)) == (0, 0, 0, 0)  # still in conflict: nothing pushed
    assert len(s.list_patients()) == 1

    chosen = b.load_patient(theirs)
    chosen.name, chosen.revision = "Name from a and b", b.load_patient(mine).revision
    assert resolve_conflict(b, uuid, chosen) == mine
    assert conflicts(b) == [] and len(b.list_patients()) == 1
    with pytest.raises(NoConflictError):
        resolve_conflict(b, uuid, chosen)
    assert _counts(_sync(b, s)) == (1, 0, 0, 0)
    assert _counts(_sync(a, s)) == (0, 1, 0, 0)
    _settled(a, b, s)
    assert _get(a, uuid).name == "Name from a and b"


def _in_conflict(laptop, uuid: str) -> tuple[int, int]:
    """A conflict between two laptops' edits of `uuid`: (the laptop's id, the copy's id)."""
    ((mine, theirs),) = conflicts(laptop)
    assert laptop.load_patient(mine).uuid == uuid
    return mine, theirs


def _keep_theirs(laptop, uuid: str) -> None:
    """Settle the conflict of `uuid` with the server's version, as the dialog does."""
    mine, theirs = _in_conflict(laptop, uuid)
    chosen = laptop.load_patient(theirs)
    chosen.revision = laptop.load_patient(mine).revision
    resolve_conflict(laptop, uuid, chosen)


def test_a_server_change_while_in_conflict_replaces_the_servers_copy(dbs):
    a, b, s = dbs
    (uuid,) = _shared(a, b, s, "Twice")
    _edit(a, uuid, lambda p: setattr(p, "name", "a's first"))
    _edit(b, uuid, lambda p: setattr(p, "name", "b's"))
    _sync(a, s)
    assert _counts(_sync(b, s)) == (0, 0, 1, 0)
    _edit(a, uuid, lambda p: setattr(p, "name", "a's second"))
    _sync(a, s)
    assert _counts(_sync(b, s)) == (0, 0, 1, 0)  # the copy is the server's newest now
    mine, theirs = _in_conflict(b, uuid)
    assert b.load_patient(theirs).name == "a's second" and b.load_patient(mine).name == "b's"
    _keep_theirs(b, uuid)
    _sync(b, s)
    _sync(a, s)
    _settled(a, b, s)
    assert _get(s, uuid).name == "a's second"
    assert _counts(_sync(b, s)) == (0, 0, 0, 0)


def test_a_push_of_no_new_content_still_meets_the_servers_revision(dbs):
    a, b, s = dbs
    first, uuid = _shared(a, b, s, "First", "Twice")
    _edit(a, uuid, lambda p: setattr(p, "name", "a's first"))
    _edit(b, uuid, lambda p: setattr(p, "name", "b's"))
    _sync(a, s)
    _sync(b, s)
    _keep_theirs(b, uuid)  # b holds the server's content: its push writes none
    _edit(a, first, lambda p: setattr(p, "notes", "pulled by b first"))
    _sync(a, s)

    def meanwhile(_fraction):  # after b read the changes, before it pushes `uuid`
        if _get(a, uuid).name == "a's first":
            _edit(a, uuid, lambda p: setattr(p, "name", "a's second"))
            _sync(a, s)

    _sync(b, s, progress=meanwhile)
    assert _get(b, uuid).name == "a's second" == _get(s, uuid).name
    _settled(a, b, s)


def test_settling_never_overwrites_a_save_made_meanwhile(dbs):
    a, b, s = dbs
    (uuid,) = _shared(a, b, s, "Twice")
    _edit(a, uuid, lambda p: setattr(p, "name", "a's"))
    _edit(b, uuid, lambda p: setattr(p, "name", "b's"))
    _sync(a, s)
    _sync(b, s)
    mine, theirs = _in_conflict(b, uuid)
    chosen = b.load_patient(theirs)
    chosen.revision = b.load_patient(mine).revision  # the dialog opens on this one
    _edit(b, uuid, lambda p: setattr(p, "notes", "saved by another window"))
    with pytest.raises(StaleRevisionError):
        resolve_conflict(b, uuid, chosen)
    assert _in_conflict(b, uuid) == (mine, theirs)
    assert b.load_patient(mine).notes == "saved by another window"


def test_the_conflicts_are_read_while_another_program_writes(tmp_path):
    laptop = Database(tmp_path / "laptop.sqlite3", busy_timeout_ms=50)
    other = sqlite3.connect(tmp_path / "laptop.sqlite3", isolation_level=None)
    try:
        other.execute("BEGIN IMMEDIATE")  # another window in the middle of a save
        assert conflicts(laptop) == []
    finally:
        other.execute("ROLLBACK")
        other.close()
        laptop.close()


def test_emptying_the_servers_copy_from_the_trash_keeps_the_laptops_version(dbs):
    a, b, s = dbs
    (uuid,) = _shared(a, b, s, "Twice")
    _edit(a, uuid, lambda p: setattr(p, "notes", "a's notes"))
    _edit(b, uuid, lambda p: setattr(p, "notes", "b's notes"))
    _sync(a, s)
    _sync(b, s)
    ((_, theirs),) = conflicts(b)
    b.delete_patient(theirs)
    assert conflicts(b) == [(b.id_of_uuid(uuid), theirs)]  # in the trash it still counts
    assert b.purge_deleted(older_than_days=0) == 1
    assert _counts(_sync(b, s)) == (1, 0, 0, 0)
    _sync(a, s)
    _settled(a, b, s)
    assert _get(a, uuid).notes == "b's notes"


def test_visits_added_on_both_sides_merge_without_a_conflict(dbs):
    a, b, s = dbs
    (uuid,) = _shared(a, b, s, "Visits")
    _edit(a, uuid, lambda p: p.visits.append(Visit(flexion=120, notes="added on a")))
    _edit(b, uuid, lambda p: p.visits.append(Visit(flexion=130, notes="added on b")))
    _edit(b, uuid, lambda p: setattr(p, "diagnosis", "header changed on b only"))
    assert _counts(_sync(a, s)) == (1, 0, 0, 0)
    assert _counts(_sync(b, s)) == (0, 0, 0, 1)
    assert _counts(_sync(a, s)) == (0, 1, 0, 0)
    _settled(a, b, s)
    merged = _get(s, uuid)
    assert [v.notes for v in merged.visits] == ["Visits v0", "Visits v1", "added on b",
                                                "added on a"]
    assert merged.diagnosis == "header changed on b only"


def test_measured_reach_travels_with_its_visit(dbs):
    """A visit's measured reach (records.measured_data) goes to the server and on to the
    other laptop: imported into a visit there, and with a new visit that merges with a visit
    the other laptop added (a visit changed on one side while the other changed the patient
    is a conflict, as for any other change of a visit)."""
    from tests.records_samples import MEASURED

    a, b, s = dbs
    (uuid,) = _shared(a, b, s, "Measured")
    _edit(a, uuid, lambda p: setattr(p.visits[0], "measured", MEASURED))
    assert _counts(_sync(a, s)) == (1, 0, 0, 0)
    assert _counts(_sync(b, s)) == (0, 1, 0, 0)
    assert _get(b, uuid).visits[0].measured == MEASURED
    _edit(a, uuid, lambda p: p.visits.append(Visit(flexion=120, notes="added on a",
                                                   measured=MEASURED)))
    _edit(b, uuid, lambda p: p.visits.append(Visit(flexion=125, notes="added on b")))
    assert _counts(_sync(a, s)) == (1, 0, 0, 0)
    assert _counts(_sync(b, s)) == (0, 0, 0, 1)
    assert _counts(_sync(a, s)) == (0, 1, 0, 0)
    _settled(a, b, s)
    for db in (a, b, s):
        visits = _get(db, uuid).visits
        assert [v.notes for v in visits[2:]] == ["added on b", "added on a"]
        assert visits[0].measured == visits[3].measured == MEASURED
        assert visits[2].measured is None


def test_merge_refuses_what_needs_the_therapist():
    base = {"name": "x", "visits": [{"n": 1}]}
    assert merge(base, {"name": "y", "visits": [{"n": 1}]},
                 {"name": "z", "visits": [{"n": 1}]}) is None  # one field, both changed
    assert merge(base, {"name": "x", "visits": [{"n": 2}]},
                 {"name": "x", "visits": [{"n": 1}, {"n": 3}]}) is None  # a base visit changed
    assert merge(base, {"name": "x", "visits": []},
                 {"name": "x", "visits": [{"n": 1}]}) is None  # removed on one side
    assert merge(base, {"name": "x", "visits": [{"n": 1}, {"n": 4}]},
                 {"name": "x", "visits": [{"n": 1}, {"n": 4}]}) == \
        {"name": "x", "visits": [{"n": 1}, {"n": 4}]}  # added identically on both: once


def test_a_deletion_syncs_and_a_deletion_against_an_edit_is_a_conflict(dbs):
    a, b, s = dbs
    gone, edited = _shared(a, b, s, "Gone", "Edited")
    a.delete_patient(a.id_of_uuid(gone))
    assert _counts(_sync(a, s)) == (1, 0, 0, 0)
    assert _counts(_sync(b, s)) == (0, 1, 0, 0)
    assert [p.name for p in b.list_deleted()] == ["Gone"]
    b.restore_patient(b.id_of_uuid(gone))
    _sync(b, s)
    _sync(a, s)
    assert not a.list_deleted() and not s.list_deleted()

    a.delete_patient(a.id_of_uuid(edited))
    _edit(b, edited, lambda p: setattr(p, "notes", "seen again on b"))
    _sync(a, s)
    assert _counts(_sync(b, s)) == (0, 0, 1, 0)
    ((mine, theirs),) = conflicts(b)
    assert b.load_patient(mine).notes == "seen again on b"
    resolve_conflict(b, edited, b.load_patient(mine))  # keep b's: it comes back everywhere
    _sync(b, s)
    _sync(a, s)
    _settled(a, b, s)
    assert not s.list_deleted() and _get(s, edited).notes == "seen again on b"


def test_a_new_patient_in_the_servers_trash_is_pulled_into_the_trash(dbs):
    a, b, s = dbs
    p = _new(a, "Deleted before b ever saw it")
    a.delete_patient(p.id)
    _sync(a, s)
    assert _counts(_sync(b, s)) == (0, 1, 0, 0)
    assert [x.name for x in b.list_deleted()] == [p.name]
    _settled(a, b, s)


def test_cancel_and_progress_leave_a_sync_the_next_run_completes(dbs):
    a, b, s = dbs
    for i in range(6):
        _new(a, f"P{i}")
    seen = []
    asked = iter(range(10))
    summary = _sync(a, s, progress=seen.append, cancel=lambda: next(asked) == 3)  # 4th asks
    assert summary.cancelled and summary.pushed == 3 and len(s.list_patients()) == 3
    assert seen == pytest.approx([1 / 6, 2 / 6, 3 / 6])
    seen.clear()
    assert _counts(_sync(a, s, progress=seen.append)) == (3, 0, 0, 0)
    assert seen[-1] == 1.0
    _settled(a, s)


class _GoesAway:
    """A server whose every call after the first `calls` raises DatabaseError, as a
    PostgreSQL server does when the network goes (closing it still works)."""

    def __init__(self, server, calls: int):
        self.server, self.left = server, calls

    def __getattr__(self, name):
        method = getattr(self.server, name)
        if name == "close":
            return method

        def call(*args, **kwargs):
            if self.left <= 0:
                raise DatabaseError("The clinic's server could not be reached: the "
                                    "connection was lost.")
            self.left -= 1
            return method(*args, **kwargs)

        return call


def test_a_server_that_goes_away_mid_sync_leaves_the_laptop_consistent(dbs, tmp_path):
    a, b, s = dbs
    uuids = _shared(a, b, s, "Shared 1", "Shared 2")
    for i in range(4):
        _new(a, f"New on a {i}")
        _new(b, f"New on b {i}")
    _edit(b, uuids[0], lambda p: p.visits.append(Visit(notes="b's visit")))
    _edit(a, uuids[0], lambda p: p.visits.append(Visit(notes="a's visit")))
    _edit(b, uuids[1], lambda p: setattr(p, "name", "Shared 2 renamed on b"))
    _sync(b, s)
    before = _state(a)
    errors = []
    for calls in range(0, 60, 3):
        summary = sync(a, _GoesAway(s, calls), server_key=KEY)
        if summary.error is None:
            break
        errors.append(summary.error)
        assert a.integrity_check() == "ok" and conflicts(a) == []
        now = _state(a)
        assert set(before) <= set(now)  # nothing of a's lost, only the server's pulled
        for uuid, (content, _) in before.items():
            assert [v for v in content["visits"] if v not in now[uuid][0]["visits"]] == []
    assert len(errors) > 3 and set(errors) == {"The clinic's server could not be reached: "
                                               "the connection was lost."}
    assert _counts(_sync(a, s)) == (0, 0, 0, 0)  # the last run above did the rest
    _sync(b, s)
    _settled(a, b, s)
    assert len(s.list_patients()) == 10
    notes = Counter(v.notes for v in _get(s, uuids[0]).visits)
    assert notes["a's visit"] == notes["b's visit"] == 1


class _LostAfterCommit:
    """A server whose connection drops right after it committed a save: the laptop never
    hears that its push went through."""

    def __init__(self, server):
        self.server = server

    def __getattr__(self, name):
        return getattr(self.server, name)

    def save_patient(self, *args, **kwargs):
        self.server.save_patient(*args, **kwargs)
        raise DatabaseError("The clinic's server could not be reached: the connection was "
                            "lost.")


def test_an_unrecorded_push_then_more_edits_is_no_conflict(dbs):
    a, b, s = dbs
    renamed, visited = _shared(a, b, s, "Renamed", "Visited")
    _edit(a, renamed, lambda p: setattr(p, "name", "first name"))
    _edit(b, visited, lambda p: p.visits.append(Visit(notes="b's visit")))
    _sync(b, s)
    _edit(a, visited, lambda p: p.visits.append(Visit(notes="a's visit")))
    for _ in range(2):  # the push of renamed, then the merge of visited, go unrecorded
        assert sync(a, _LostAfterCommit(s), server_key=KEY).error
    assert _get(s, renamed).name == "first name"
    assert Counter(v.notes for v in _get(s, visited).visits)["a's visit"] == 1
    _edit(a, renamed, lambda p: setattr(p, "name", "second name"))  # the same field again
    _edit(a, visited, lambda p: setattr(p, "diagnosis", "edited after the merge"))
    assert _counts(_sync(a, s)) == (1, 0, 0, 1)
    _sync(b, s)
    _settled(a, b, s)
    assert _get(s, renamed).name == "second name"
    merged = _get(s, visited)
    assert merged.diagnosis == "edited after the merge"
    assert Counter(v.notes for v in merged.visits) == Counter(
        ["Visited v0", "Visited v1", "b's visit", "a's visit"])


def _cli(*argv) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "awsapp", "sync", *argv], env=env,
                          capture_output=True, text=True, timeout=300)


def _server_seq(target, watcher=None) -> int:
    """The server's last change number: through `watcher`, a connection kept open to the
    PostgreSQL server (a new one each millisecond would be most of the work), or, for a
    SQLite stand-in, read without opening it as a Database (which would wait for the
    sync's write lock)."""
    if watcher is not None:
        return watcher.changes_since(-1)[1]
    conn = sqlite3.connect(target, timeout=10)
    try:
        return conn.execute("SELECT COALESCE(MAX(change_seq), 0) FROM patients").fetchone()[0]
    finally:
        conn.close()


def _uuids(target) -> set[str]:
    with open_storage(target) as db:
        return {c.uuid for c in db.changes_since(-1)[0]}


@pytest.mark.slow(cpu_s=45)
@pytest.mark.parametrize("server", ["sqlite", "postgresql"])
def test_a_sync_killed_at_random_moments_converges(tmp_path, request, server):
    """Twenty CLI syncs killed with SIGKILL at seeded random moments, each after a few
    offline changes (new patients, visits on a patient both laptops share); then a clean
    run of each: every patient and visit on the server once, both laptops equal to it."""
    paths = {name: tmp_path / f"{name}.sqlite3" for name in ("a", "b", "s")}
    if server == "postgresql":
        paths["s"] = request.getfixturevalue("pg_url")
    with Database(paths["a"]) as a, Database(paths["b"]) as b, open_storage(paths["s"]) as s:
        (shared,) = _shared(a, b, s, "Shared", key=server_key(str(paths["s"])))  # as the CLI
        made = {shared}
        visits = Counter(v.notes for v in _get(a, shared).visits)
    Database(tmp_path / "empty.sqlite3").close()
    start = time.monotonic()  # clock: not asserted (a sync's start-up, measured here,
    # scales the kill moments below; a loaded machine makes both longer alike)
    assert _cli("--server", str(tmp_path / "empty.sqlite3"), "--db", str(tmp_path / "e.sqlite3")
                ).returncode == 0
    startup = time.monotonic() - start  # clock: not asserted (a sync with nothing to do)
    rng = random.Random(15)
    killed, cut, run = 0, 0, 0
    watcher = None if isinstance(paths["s"], Path) else open_storage(paths["s"])
    # until twenty syncs were killed (a run that ended first adds its changes all the same),
    # some of them in the middle of their pushes; on a loaded machine a kill can come late
    while killed < 20 or cut < 3:
        assert run < 80, (killed, cut)
        name = "ab"[run % 2]
        with Database(paths[name]) as laptop:
            for i in range(6):
                p = _new(laptop, f"{name}{run}.{i}", visits=4, tag=f"{name}{run}.{i}")
                made.add(p.uuid)
                visits.update(v.notes for v in p.visits)
            note = f"{name}{run}"
            _edit(laptop, shared, lambda p, note=note: p.visits.append(Visit(notes=note)))
            visits[note] += 1
            mine = {c.uuid for c in laptop.changes_since(-1)[0]}
        before = len(mine - _uuids(paths["s"]))  # still to push
        proc = subprocess.Popen([sys.executable, "-m", "awsapp", "sync", "--server",
                                 str(paths["s"]), "--db", str(paths[name])],
                                env={**os.environ, "PYTHONPATH": str(ROOT)},
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if rng.random() < 0.5:  # any moment, from just before the sync starts
            time.sleep(rng.uniform(0.8 * startup, startup + 0.25))
        else:  # a moment once some of its changes reached the server
            target = _server_seq(paths["s"], watcher) + rng.randint(1, max(1, before - 1))
            deadline = time.monotonic() + 20  # clock: not asserted (stops waiting for a
            # push to land; the kill comes either way, and the loop counts kills, not time)
            while _server_seq(paths["s"], watcher) < target and proc.poll() is None \
                    and time.monotonic() < deadline:  # clock: not asserted
                time.sleep(0.001)
            time.sleep(rng.uniform(0, 0.005))
        proc.send_signal(signal.SIGKILL)
        killed += proc.wait() == -signal.SIGKILL
        after = len(mine - _uuids(paths["s"]))
        cut += 0 < after < before  # killed in the middle of its pushes
        run += 1
    if watcher is not None:
        watcher.close()
    for name in "aba":
        done = _cli("--server", str(paths["s"]), "--db", str(paths[name]))
        assert done.returncode == 0, done.stderr
        assert "conflicts 0" in done.stdout
    with Database(paths["a"]) as a, Database(paths["b"]) as b, open_storage(paths["s"]) as s:
        assert conflicts(a) == conflicts(b) == []
        _settled(a, b, s)
        on_server = _state(s)
        assert set(on_server) == made and len(s.list_patients()) == len(made)
        assert Counter(v["notes"] for content, _ in on_server.values()
                       for v in content["visits"]) == visits


def test_json_prints_one_object_with_the_counts(tmp_path, capsys):
    with Database(tmp_path / "a.sqlite3") as a:
        _new(a, "Json")
    Database(tmp_path / "s.sqlite3").close()
    argv = ["sync", "--server", str(tmp_path / "s.sqlite3"), "--db", str(tmp_path / "a.sqlite3")]
    assert main([*argv, "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"pushed": 1, "pulled": 0, "conflicts": 0,
                                                   "merged": 0, "skipped": [], "error": None}
    assert main(argv) == 0
    assert capsys.readouterr().out == "pushed 0, pulled 0, conflicts 0, merged 0\n"


@pytest.mark.parametrize("target, message", [
    ("missing.sqlite3", "missing.sqlite3: no such server database file"),
    ("garbage.sqlite3", "garbage.sqlite3: not a usable AWS database"),
    ("postgresql://therapist:secret@clinic.example/aws", None),
])
def test_a_server_that_cannot_be_opened_exits_2_with_one_line(tmp_path, target, message):
    (tmp_path / "garbage.sqlite3").write_text("not a database\n")
    done = subprocess.run([sys.executable, "-m", "awsapp", "sync", "--server", target, "--db",
                           "a.sqlite3"], cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(ROOT)},
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and "secret" not in done.stderr
    assert message is None or done.stderr.startswith(f"awsapp sync: {message}")


def test_a_server_refusing_mid_sync_exits_1_with_the_summary_so_far(tmp_path, capsys,
                                                                     monkeypatch):
    import awsapp.cli.sync as cli_sync

    with Database(tmp_path / "a.sqlite3") as a:
        for i in range(3):
            _new(a, f"P{i}")
    server = Database(tmp_path / "s.sqlite3")
    # server_identity, changes_since, then id_of_uuid and save_patient per patient: the
    # third one fails
    monkeypatch.setattr(cli_sync, "_open_server", lambda target: _GoesAway(server, 6))
    assert main(["sync", "--server", "s", "--db", str(tmp_path / "a.sqlite3")]) == 1
    out, err = capsys.readouterr()
    assert out == "pushed 2, pulled 0, conflicts 0, merged 0\n"
    assert err == ("awsapp sync: The clinic's server could not be reached: the connection "
                   "was lost.\n")
    server.close()


def test_the_server_key_never_holds_the_password(tmp_path):
    assert server_key("postgresql://ana:secret@db.clinic:5433/aws?sslmode=require") == \
        "postgresql://ana@db.clinic:5433/aws?sslmode=require"
    assert server_key("service=clinic") == "service=clinic"
    assert server_key(str(tmp_path / "s.sqlite3")) == str((tmp_path / "s.sqlite3").resolve())


def test_a_base_stored_before_measured_reach_existed_reads_as_the_same_content():
    """A sync base written by the version before `.aws` 5 has no "measured" in its visits;
    read back it must equal the same patient now, or every patient edited on both sides
    after the upgrade would look changed in every visit and need the therapist."""
    import json

    from awsapp.records import sync, sync_merge, sync_state
    from awsapp.records.demo import demo_patient

    patient = demo_patient()
    old = json.loads(sync.content_json(patient))
    for visit in old["visits"] + [old["healthy"]]:
        del visit["measured"]
    assert sync_merge._stripped(json.dumps(old)) == sync_state.content_without_uuid(patient)
