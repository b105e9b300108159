"""Crashes and concurrent writers: the database stays whole and loses no row."""

from __future__ import annotations

import datetime as dt
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time
import uuid as _uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from tests.records_worker import consistent_patient

WORKER = Path(__file__).with_name("records_worker.py")


def _env() -> dict:
    root = str(Path(__file__).resolve().parent.parent)
    return {**os.environ, "PYTHONPATH": root + os.pathsep + os.environ.get("PYTHONPATH", "")}


def _assert_whole(path: Path) -> list:
    """The database opens, passes integrity_check, and every patient is complete."""
    with Database(path) as db:
        assert db.integrity_check() == "ok"
        patients = [db.load_patient(s.id) for s in db.list_patients()]
    for p in patients:
        i = int(p.notes.split()[-1])
        tag = p.name.split()[0]
        assert p == _with_id(consistent_patient(tag, i), p.id, p.uuid), p.name
    return patients


def _with_id(patient, pid, uuid):
    patient.id, patient.uuid = pid, uuid
    return patient


def test_kill_minus_9_mid_write_leaves_a_whole_database(tmp_path):
    path = tmp_path / "aws.sqlite3"
    rng = random.Random(6)
    iterations = []
    for _ in range(6):
        proc = subprocess.Popen([sys.executable, str(WORKER), "loop", str(path)], env=_env(),
                                stdout=subprocess.PIPE, text=True)
        try:
            assert proc.stdout.readline().strip() == "ready"
            time.sleep(rng.uniform(0.05, 0.4))
        finally:
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            proc.stdout.close()
        assert proc.returncode == -signal.SIGKILL
        patients = _assert_whole(path)
        newest = max((p for p in patients if p.name.startswith("crash")), key=lambda p: p.id)
        iterations.append(int(newest.notes.split()[-1]))  # this run's patient
    assert len(iterations) == 6 and all(i > 0 for i in iterations)  # each run was writing
    assert len(patients) >= 6  # one patient per run, plus the extras


def test_two_writers_at_once_lose_no_row(tmp_path):
    path = tmp_path / "aws.sqlite3"
    Database(path).close()  # created before the writers race to migrate
    go = tmp_path / "go"
    count = 40
    procs = [subprocess.Popen([sys.executable, str(WORKER), "insert", str(path), tag,
                               str(count), str(go)], env=_env()) for tag in ("alpha", "beta")]
    time.sleep(1.5)  # both started and waiting
    go.touch()
    assert [p.wait(timeout=120) for p in procs] == [0, 0]
    patients = _assert_whole(path)
    names = sorted(p.name for p in patients)
    assert names == sorted(f"{tag} Čebašek {i}" for tag in ("alpha", "beta")
                           for i in range(count))
    assert sum(len(p.visits) for p in patients) == 2 * sum(i % 7 + 1 for i in range(count))


def test_two_connections_in_threads_lose_no_row(tmp_path):
    import threading

    path = tmp_path / "aws.sqlite3"
    Database(path).close()
    errors = []

    def write(tag):
        try:
            with Database(path) as db:
                for i in range(25):
                    db.save_patient(consistent_patient(tag, i))
        except Exception as exc:  # surfaced below
            errors.append(exc)

    threads = [threading.Thread(target=write, args=(t,)) for t in ("one", "two")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert len(_assert_whole(path)) == 50


def test_two_programs_saving_one_patient_exactly_one_wins(tmp_path):
    path = tmp_path / "aws.sqlite3"
    with Database(path) as db:
        pid = db.save_patient(consistent_patient("original", 1))
    go = tmp_path / "go"
    procs = {tag: subprocess.Popen([sys.executable, str(WORKER), "edit", str(path), str(pid),
                                    tag, str(go)], env=_env(), stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True)
             for tag in ("alpha", "beta")}
    for proc in procs.values():  # both hold revision 1 before either saves
        assert proc.stdout.readline() == "loaded\n"
    go.touch()
    results = {tag: (p.wait(timeout=300), p.stdout.read(), p.stderr.read())
               for tag, p in procs.items()}
    for proc in procs.values():
        proc.stdout.close()
        proc.stderr.close()
    winners = [tag for tag, (code, _, _) in results.items() if code == 0]
    assert len(winners) == 1, results
    loser = next(tag for tag in results if tag not in winners)
    code, out, err = results[loser]
    assert (code, out) == (3, "")
    assert err == ("not saved: this patient was changed meanwhile in another window or on "
                   "another computer (revision 2, this form has 1)\n")
    assert results[winners[0]][1] == "saved\n"
    with Database(path) as db:
        stored = db.load_patient(pid)
        assert len(db.list_patients()) == 1 and stored.revision == 2
    assert stored == _with_id(consistent_patient(winners[0], 3), pid, stored.uuid)
    _assert_whole(path)


def _import_patient(k: int, rng: random.Random) -> Patient:
    """A patient of a .aws file for the crash test: a few visits, every value its own."""
    return Patient(
        name=f"import Čebašek {k}", register_number=f"R-{k}", side=rng.choice(["left", "right"]),
        height_cm=150.0 + k % 40, notes=f"file {k}",
        visits=[Visit(date=dt.date(2024, 1, 1) + dt.timedelta(days=7 * v),
                      flexion=float(rng.randint(20, 170)), abduction=float(rng.randint(20, 170)),
                      notes=f"file {k} visit {v}") for v in range(rng.randint(2, 6))],
        healthy=Visit(flexion=170.0), uuid=str(_uuid.UUID(int=rng.getrandbits(128), version=4)))


def _content(patient: Patient) -> dict:
    """What a file holds of a patient, but its uuid (an import may store a copy)."""
    data = aws_file.patient_dict(patient)
    data.pop("uuid")
    return data


def test_imports_killed_at_random_moments_lose_nothing_printed(tmp_path):
    """At least 100 `awsapp import` processes, 4 at a time, each killed with SIGKILL after a
    seeded random delay spread over an import's lifetime; every id printed must be in the
    database with all its visits, and the database must pass integrity_check.

    An import's lifetime is measured first, and the machine's load may change it later
    (in one CI run the warm-up's 1.7 s let 96 of 100 imports be killed before printing). So
    the imports go in rounds of 25, and while the kills fall on one side only the delays
    follow: longer while few printed, shorter while few were killed before printing."""
    rng = random.Random(14)
    files = []
    for k in range(70):
        files.append(tmp_path / f"p{k}.aws")
        aws_file.save_patient(_import_patient(k, rng), files[-1])
    imports = files + [rng.choice(files) for _ in range(30)]  # some files twice
    rng.shuffle(imports)
    db_path = tmp_path / "crash" / "aws.sqlite3"

    def run(path, db, delay):
        proc = subprocess.Popen([sys.executable, "-m", "awsapp", "import", str(path), "--db",
                                 str(db)], env=_env(), stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        start = time.monotonic()  # clock: not asserted (an import's lifetime, measured here,
        # scales the random kill moments; a loaded machine makes both longer alike)
        try:
            proc.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGKILL)
        out, err = proc.communicate()
        return path, out, err, proc.returncode, time.monotonic() - start  # clock: not asserted

    started = time.monotonic()  # clock: not asserted (printed only)
    results = []
    with ThreadPoolExecutor(max_workers=4) as pool:  # an import's lifetime, 4 at a time
        lifetimes = [r[4] for r in pool.map(run, files[:4], [tmp_path / "warm.sqlite3"] * 4,
                                            [60] * 4)]
        lifetime = max(lifetimes)
        for first in range(0, 12 * 25, 25):
            both_sides = (sum(1 for r in results if r[1]) >= 10 and
                          sum(1 for r in results if not r[1]) >= 10)
            if first >= len(imports) and both_sides:
                break
            chunk = [imports[i % len(imports)] for i in range(first, first + 25)]
            delays = [rng.uniform(0, 1.2 * lifetime) for _ in chunk]
            round_ = list(pool.map(run, chunk, [db_path] * len(chunk), delays))
            results += round_
            share = sum(1 for r in round_ if r[1]) / len(round_)
            if share < 0.3 and sum(1 for r in results if r[1]) < 10:
                lifetime *= 1.6
            elif share > 0.7 and sum(1 for r in results if not r[1]) < 10:
                lifetime /= 1.6
    elapsed = time.monotonic() - started  # clock: not asserted

    printed = [(path, int(out)) for path, out, _, _, _ in results if out]
    finished = sum(1 for r in results if r[3] == 0)
    killed_before = sum(1 for r in results if not r[1])
    assert all(r[3] in (0, -signal.SIGKILL) for r in results), [r[2] for r in results]
    assert all(r[1] == "" or r[1].strip().isdigit() for r in results)

    conn = sqlite3.connect(db_path)
    try:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    finally:
        conn.close()
    contents = {path: _content(aws_file.load_patient(path)) for path in files}
    with Database(db_path) as db:
        for path, pid in printed:
            stored = db.load_patient(pid)
            assert _content(stored) == contents[path], path.name
            assert len(stored.visits) == len(contents[path]["visits"]) >= 2
        every = [_content(db.load_patient(s.id)) for s in db.list_patients()]
    assert all(c in contents.values() for c in every)  # nothing stored half
    print(f"\ncrash test: {len(results)} imports killed at random ({lifetime:.2f} s an "
          f"import): {len(printed)} printed their id ({finished} had finished), "
          f"{killed_before} were killed before printing; {len(every)} patients stored; "
          f"{elapsed:.1f} s")
    assert len(printed) >= 10 and killed_before >= 10  # the kills did fall on both sides
