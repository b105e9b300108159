"""`awsapp export ID --out FILE`: a patient from the database as a .aws file, or as a CSV
table when FILE ends in .csv."""

from __future__ import annotations

from awsapp.cli import UsageError
from awsapp.cli.records_db import add_db_option, database, patient_id


def add_parser(sub) -> None:
    p = sub.add_parser("export", help="export a patient to a .aws file (or a .csv table)",
                       description="Write the patient with that id to a .aws patient file; "
                                   "a name ending in .csv writes the RoM table instead.")
    p.add_argument("id", metavar="ID", help="patient id (see `awsapp patients`)")
    p.add_argument("--out", required=True, metavar="FILE.aws")
    add_db_option(p)
    p.set_defaults(run=run)


def run(args) -> int:
    from awsapp.records.csv_export import export_csv
    from awsapp.records.store import UnknownPatientError

    number = patient_id(args.id)
    with database(args) as db:
        try:
            if args.out.lower().endswith(".csv"):
                export_csv(db.load_patient(number), args.out)
            else:
                db.export_file(number, args.out)
        except UnknownPatientError as exc:
            raise UsageError(str(exc)) from None
        except OSError as exc:
            raise UsageError(f"cannot write {args.out}: {exc.strerror or exc}") from None
    return 0
