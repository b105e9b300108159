"""`awsapp bench [--only PART,... | --batch | --cold | --server URL | --gui] [--json]`: speed
and memory of the engine (awsapp.bench.PARTS; --only runs some of its parts), with --server
the clinic register's scale figures (awsapp.bench_server), with --gui the window's event-loop
gaps (awsapp.bench_gui)."""

from __future__ import annotations

from awsapp.cli import CommandError, UsageError


def add_parser(sub) -> None:
    p = sub.add_parser("bench", help="time the engine on the paper's cases, or the clinic "
                                     "server with --server")
    p.add_argument("--server", metavar="URL",
                   help="time search and sync on this clinic server instead (it is seeded "
                        "once with 10 000 BENCH- patients of 12 visits)")
    p.add_argument("--gui", action="store_true",
                   help="time the window instead: the event-loop gaps while a visit is "
                        "typed, the language switched and a patient opened (needs a display, "
                        "e.g. xvfb-run -a)")
    p.add_argument("--only", metavar="PART,...",
                   help="only these parts of the engine's bench, comma-separated: "
                        "paper, precise, sheet, plain, training, measured, cold, batch "
                        "(batch is not in the full bench: 1 100 mixed rows take a while)")
    p.add_argument("--batch", action="store_true", help="the same as --only batch: 100 and "
                                                         "1 000 mixed rows through `awsapp batch`")
    p.add_argument("--cold", action="store_true",
                   help="the same as --only cold: a fresh install's first result of each "
                        "model, a new process with empty kernel and result caches")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run)


def run(args) -> int:
    if args.gui:
        from awsapp.bench_gui import has_display, print_report, run_gui_bench

        if not has_display():
            raise UsageError("bench --gui needs a display: run it under xvfb-run -a")
        try:
            report = run_gui_bench()
        except RuntimeError as exc:
            raise CommandError(str(exc)) from None
        print_report(report, args.json)
        return 0
    if args.server is None:
        from awsapp.bench import FULL_BENCH, PARTS, run_benchmark

        parts = [name.strip() for name in (args.only or "").split(",") if name.strip()]
        parts += ["batch"] * args.batch + ["cold"] * args.cold
        unknown = [name for name in parts if name not in PARTS]
        if unknown:
            raise UsageError(f"no bench part {', '.join(unknown)}; the parts are "
                             f"{', '.join(PARTS)}")
        return run_benchmark(parts or FULL_BENCH, as_json=args.json)
    from awsapp.bench_server import print_report, run_server_bench
    from awsapp.records.storage import is_server_target
    from awsapp.records.store import DatabaseError

    if not is_server_target(args.server):
        raise UsageError(f"{args.server!r} is not a server address (postgresql://... or "
                         "service=NAME)")
    try:
        report = run_server_bench(args.server)
    except DatabaseError as exc:
        raise UsageError(" ".join(str(exc).split())) from None
    except RuntimeError as exc:  # a sync that stopped
        raise CommandError(str(exc)) from None
    print_report(report, args.json)
    return 0
