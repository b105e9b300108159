"""A separate process that writes patients, for the crash and two-writer tests.

    python records_worker.py loop DB        save one patient over and over until killed
    python records_worker.py insert DB TAG N GO   wait for the file GO, then add N patients
    python records_worker.py edit DB ID TAG GO    load patient ID, print "loaded", wait for
        GO, save it as consistent_patient(TAG, ...); exit 0 "saved", or 3 with the refusal

Every save writes a patient whose notes and every visit carry the same iteration number and
whose visit count follows from it, so a half-written save would show.
"""

from __future__ import annotations

import datetime as dt
import os
import sys
import time

from awsapp.records.database import Database
from awsapp.records.patient import Patient, Visit
from awsapp.records.store import StaleRevisionError


def consistent_patient(tag: str, i: int) -> Patient:
    return Patient(
        name=f"{tag} Čebašek {i}", side="left", height_cm=170.0, notes=f"iteration {i}",
        visits=[Visit(date=dt.date(2024, 2, 29) + dt.timedelta(days=k), flexion=float(i % 180),
                      notes=f"iteration {i}") for k in range(i % 7 + 1)],
        healthy=Visit(flexion=170.0, notes=f"iteration {i}"))


def loop(path: str) -> None:
    db = Database(path)
    patient = consistent_patient("crash", 0)
    print("ready", flush=True)
    i = 0
    while True:
        i += 1
        fresh = consistent_patient("crash", i)
        # the same patient, edited from the revision last saved
        fresh.id, fresh.uuid, fresh.revision = patient.id, patient.uuid, patient.revision
        patient = fresh
        db.save_patient(patient)
        if i % 25 == 0:
            db.save_patient(consistent_patient("extra", i))


def insert(path: str, tag: str, count: int, go: str) -> None:
    db = Database(path)
    while not os.path.exists(go):
        time.sleep(0.005)
    for i in range(count):
        db.save_patient(consistent_patient(tag, i))
    db.close()


def edit(path: str, patient_id: int, tag: str, go: str) -> int:
    """A window on another computer editing the same patient: load, wait, save."""
    with Database(path) as db:
        held = db.load_patient(patient_id)
        print("loaded", flush=True)
        while not os.path.exists(go):
            time.sleep(0.005)
        typed = consistent_patient(tag, 3)
        typed.id, typed.uuid, typed.revision = held.id, held.uuid, held.revision
        try:
            db.save_patient(typed)
        except StaleRevisionError as exc:
            print(f"not saved: {exc}", file=sys.stderr)
            return 3
    print("saved", flush=True)
    return 0


if __name__ == "__main__":
    if sys.argv[1] == "loop":
        loop(sys.argv[2])
    elif sys.argv[1] == "edit":
        sys.exit(edit(sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]))
    else:
        insert(sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5])
