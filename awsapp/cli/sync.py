"""`awsapp sync --server TARGET [--db LAPTOP.sqlite3] [--json]`: push this laptop's changes
to the clinic's register and pull everyone else's (awsapp.records.sync)."""

from __future__ import annotations

import json

from awsapp.cli import CommandError, UsageError
from awsapp.cli.records_db import add_db_option, database


def add_parser(sub) -> None:
    p = sub.add_parser("sync", help="synchronise the database with the clinic's register",
                       description="Push this laptop's changes to the clinic's register and "
                                   "pull everyone else's, patient by patient, and print "
                                   "'pushed N, pulled N, conflicts N, merged N'. A patient "
                                   "changed on both sides is merged when only visits were "
                                   "added, else both versions are kept here as a conflict. "
                                   "A patient one side refuses is skipped with one line why "
                                   "and tried again by the next sync. Safe to run again, "
                                   "also after an interrupted run.")
    p.add_argument("--server", required=True, metavar="TARGET",
                   help="the register: a postgresql:// URL, service=NAME, or the path of a "
                        "database file standing in for it")
    add_db_option(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


def _open_server(target: str):
    """The server's storage (awsapp.records.sync.open_server); UsageError (exit 2, one
    line) if it cannot be opened."""
    from awsapp.records.store import DatabaseError
    from awsapp.records.sync import open_server

    try:
        return open_server(target)
    except DatabaseError as exc:
        raise UsageError(str(exc)) from None


def run(args) -> int:
    from awsapp.records.storage import is_server_target
    from awsapp.records.sync import server_key, sync

    if is_server_target(args.db):  # the address itself is never echoed
        raise UsageError("--db is this laptop's database file; the clinic server goes in "
                         "--server")
    server = _open_server(args.server)
    try:
        with database(args) as laptop:
            summary = sync(laptop, server, server_key=server_key(args.server))
    finally:
        server.close()
    if args.json:
        print(json.dumps({**summary.counts(), "skipped": summary.skipped,
                          "error": summary.error}))
    else:
        print(summary.line())
        for line in summary.skipped:
            print(f"skipped {line}")
    if summary.error:
        raise CommandError(summary.error)
    return 0
