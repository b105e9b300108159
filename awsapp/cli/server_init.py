"""`awsapp server-init --server URL`: create or upgrade the clinic server's schema and its
group roles (awsapp.records.server_schema); safe to run again. It refuses a PostgreSQL
older than server_schema.MIN_POSTGRESQL and a schema public every role may create in."""

from __future__ import annotations

from awsapp.cli import CommandError, UsageError


def add_parser(sub) -> None:
    p = sub.add_parser("server-init", help="set up or upgrade the clinic's PostgreSQL server",
                       description="Create or upgrade the patient tables on the clinic's "
                                   "PostgreSQL server, the group roles aws_therapist (read "
                                   "and write patients) and aws_readonly (read only), and "
                                   "the audit table no therapist can alter. Run it as the "
                                   "database's owner with CREATEROLE (or a superuser); it is "
                                   "safe to run again.")
    p.add_argument("--server", required=True, metavar="URL",
                   help="postgresql://... URL or service=NAME; the password comes from "
                        "~/.pgpass or PGPASSFILE")
    p.set_defaults(run=run)


def run(args) -> int:
    import psycopg

    from awsapp.records import server, server_schema
    from awsapp.records.storage import is_server_target
    from awsapp.records.store import DatabaseError

    if not is_server_target(args.server):
        raise UsageError(f"--server must be a postgresql:// URL or service=NAME, not "
                         f"'{args.server[:60]}'")
    try:
        conn = server.connect(args.server)
    except DatabaseError as exc:
        raise UsageError(str(exc)) from None
    try:
        before, after, broken = server_schema.init_server(conn)
    except ValueError as exc:
        raise CommandError(f"The server was not changed: {exc}.") from None
    except psycopg.errors.InsufficientPrivilege as exc:
        raise CommandError(f"The server could not be set up: {server._reason(exc)}; run "
                           "server-init as the database's owner with CREATEROLE, or as a "
                           "superuser.") from None
    except psycopg.Error as exc:
        raise CommandError(f"The server could not be set up: {server._reason(exc)}.") from None
    finally:
        conn.close()
    done = ("already up to date" if before == after else
            "created" if before == 0 else f"upgraded from version {before}")
    print(f"server schema version {after} ({done}); roles {server_schema.THERAPIST} and "
          f"{server_schema.READONLY} ready")
    if broken:
        print(f"rows stored before break the checks {', '.join(broken)}: they are refused "
              "on any new write; fix them by hand (each laptop's sync skips them meanwhile)")
    return 0
