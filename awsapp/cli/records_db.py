"""The database the record commands use: --db PATH or a clinic server (postgresql://... or
service=NAME), else AWS_DATA_DIR/aws.sqlite3, else the user's data folder."""

from __future__ import annotations

import sys
from contextlib import contextmanager

from awsapp.cli import CommandError, UsageError


def add_db_option(parser) -> None:
    parser.add_argument("--db", metavar="PATH|URL",
                        help="database file, or the clinic server as a postgresql:// URL or "
                             "service=NAME (default: aws.sqlite3 in AWS_DATA_DIR or the "
                             "user's data folder)")


def open_db(args):
    """The database or server of --db; one that cannot be opened or reached (a bad address,
    no server, a refused password) is the user's to fix: status 2."""
    from awsapp.records.storage import open_storage
    from awsapp.records.store import DatabaseError

    try:
        return open_storage(args.db)
    except DatabaseError as exc:
        raise UsageError(str(exc)) from None


@contextmanager
def database(args):
    """The command's database, closed at the end. A database that refuses the work (disk
    full, read-only, held by another program, a server role that may only read) ends the
    command with its sentence (status 1), and a failed daily backup is said on stderr,
    since the command itself succeeded."""
    from awsapp.records.store import DatabaseError

    db = open_db(args)
    try:
        yield db
    except DatabaseError as exc:
        raise CommandError(str(exc)) from None
    finally:
        problem = db.backup_problem
        db.close()
        if problem:
            print(f"awsapp {args.command}: {problem}", file=sys.stderr)


def patient_id(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise UsageError(f"patient id must be a whole number, not '{text[:20]}'") from None
    if value < 1:
        raise UsageError(f"patient id must be 1 or more, not {value}")
    return value
