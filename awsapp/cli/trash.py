"""`awsapp delete ID` moves a patient to the trash; `awsapp restore ID` brings it back.

Both are one move of the same patient in one direction, so they share one run.
"""

from __future__ import annotations

from awsapp.cli import UsageError
from awsapp.cli.records_db import add_db_option, database, patient_id


def add_parser(sub) -> None:
    p = sub.add_parser("delete", help="move a patient to the trash",
                       description="Move the patient with that id to the trash. It stays "
                                   "there, recoverable with `awsapp restore ID`, until it is "
                                   "purged; `awsapp patients --deleted` lists the trash.")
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
            db.delete_patient(number)
        else:
            db.restore_patient(number)
    print(f"moved patient {number} ({name}) to the trash; `awsapp restore {number}` "
          "brings it back" if to_trash else f"restored patient {number} ({name}) from the "
          "trash")
    return 0
