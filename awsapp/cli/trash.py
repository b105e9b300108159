"""`awsapp delete ID` moves a patient to the trash; `awsapp restore ID` brings it back.

Both are one move of the same patient in one direction, so they share one run. Delete
refuses an unsettled conflict copy, as the window's Delete… does (gui/patients.py
`_refuse_copy`): see `_refuse_conflict_copy`.
"""

from __future__ import annotations

from awsapp.cli import CommandError, UsageError
from awsapp.cli.records_db import add_db_option, database, patient_id


def add_parser(sub) -> None:
    p = sub.add_parser("delete", help="move a patient to the trash",
                       description="Move the patient with that id to the trash. It stays "
                                   "there, recoverable with `awsapp restore ID`, until it is "
                                   "purged; `awsapp patients --deleted` lists the trash. "
                                   "The clinic's version of a patient in conflict is "
                                   "refused until it is settled with the sync.")
    p.add_argument("id", metavar="ID", help="patient id (see `awsapp patients`)")
    add_db_option(p)
    p.set_defaults(run=lambda args: _move(args, to_trash=True))
    p = sub.add_parser("restore", help="bring a patient back from the trash",
                       description="Bring the patient with that id back from the trash "
                                   "(`awsapp patients --deleted` lists it).")
    p.add_argument("id", metavar="ID", help="patient id (see `awsapp patients --deleted`)")
    add_db_option(p)
    p.set_defaults(run=lambda args: _move(args, to_trash=False))


def _move(args, to_trash: bool) -> int:
    from awsapp.records.store import UnknownPatientError

    number = patient_id(args.id)
    with database(args) as db:
        try:
            name = db.load_patient(number).name
        except UnknownPatientError as exc:
            raise UsageError(str(exc)) from None
        in_trash = number in {s.id for s in db.list_deleted()}
        if in_trash == to_trash:
            raise UsageError(f"patient {number} is {'already' if in_trash else 'not'} in "
                             "the trash")
        if to_trash:
            _refuse_conflict_copy(db, number, name)
            db.delete_patient(number)
        else:
            db.restore_patient(number)
    print(f"moved patient {number} ({name}) to the trash; `awsapp restore {number}` "
          "brings it back" if to_trash else f"restored patient {number} ({name}) from the "
          "trash")
    return 0


def _refuse_conflict_copy(db, number: int, name: str) -> None:
    """Refuse to move the clinic's version of a patient in conflict, not yet settled, to
    the trash (UsageError, status 2): the trash would settle nothing (conflict_of stays,
    so the sync still holds the laptop's patient back and Settle conflicts still lists
    it), so "moved to the trash" would not be true of the conflict. Settling keeps what the
    therapist chooses, with both versions in sight, and puts the version not kept in the
    trash itself. A database that cannot say refuses too (CommandError, status 1, with its
    reason, as any database that refuses the work): a copy must not slip through a check
    that failed."""
    from awsapp.records.store import DatabaseError

    try:
        copy = db.conflict_copy_of(number) is not None
    except DatabaseError as exc:
        reason = exc.reason or str(exc).rstrip(".")
        raise CommandError(f"patient {number} ({name}) was not moved to the trash: could not "
                           f"check whether it is the clinic's conflict copy ({reason})"
                           ) from None
    if copy:  # ASCII ('>', not the menu's arrow): any console can print it
        raise UsageError(f"patient {number} ({name}) is the clinic's version of a patient "
                         "in conflict, not yet settled: it is not moved to the trash; settle "
                         "it with the sync (in the window: File > Synchronise with clinic, "
                         "Settle conflicts), which puts the version not kept in the trash")
