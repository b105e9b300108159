"""`awsapp report`: the PDF report of a patient file (.aws)."""

from __future__ import annotations

from pathlib import Path

from awsapp.cli import UsageError
from awsapp.report.strings import LANGUAGES


def add_parser(sub) -> None:
    p = sub.add_parser("report", help="write a patient's PDF report",
                       description="Write the PDF report of a patient file: header, RoM "
                                   "table, volumes, % of healthy, pictures and settings.")
    p.add_argument("file", metavar="FILE.aws", help="the patient file")
    p.add_argument("--out", required=True, metavar="REPORT.pdf", help="where to write the PDF")
    p.add_argument("--visits", metavar="1,3",
                   help="visits shown in the pictures, numbered from 1 (default all)")
    languages = ", ".join(f"{code} ({name})" for code, name in LANGUAGES.items())
    p.add_argument("--lang", default="en", metavar="LANG",
                   help=f"report language: {languages}; default en")
    p.add_argument("--page-size", default="A4", choices=("A4", "letter"))
    p.add_argument("--clinic", metavar="NAME", help="clinic name printed in the header")
    p.add_argument("--settings", metavar="SETTINGS.json",
                   help="model settings as `compute --json` prints them under 'settings'")
    p.add_argument("--progress", action="store_true",
                   help="print 'progress FRACTION STAGE' lines while the report is made")
    p.set_defaults(run=run)


def load_settings(path: str | None):
    """Settings from a JSON file (None: the defaults); a bad file is a usage error."""
    import json

    from awsapp.engine.settings import Settings

    if path is None:
        return None
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        if not isinstance(data, dict):
            raise ValueError("not a JSON object")
        return Settings.from_dict(data)
    except (OSError, ValueError, TypeError) as exc:
        raise UsageError(f"--settings: {path}: {exc}") from None


def parse_visits(text: str | None, count: int) -> list[int] | None:
    """'1,3' -> [0, 2] (indices into patient.visits); None -> None (all visits)."""
    if text is None:
        return None
    chosen = []
    for token in text.split(","):
        token = token.strip()
        if not token.isdigit():
            raise UsageError(f"--visits: '{token}' is not a visit number (e.g. --visits 1,3)")
        number = int(token)
        if not 1 <= number <= count:
            raise UsageError(f"--visits: no visit {number}; the patient has {count} visit(s)")
        if number - 1 not in chosen:
            chosen.append(number - 1)
    return chosen


def run(args) -> int:
    from awsapp.engine.volume import MemoryBudgetError
    from awsapp.private_files import remove_stale_folders
    from awsapp.records.aws_file import PatientFileError, load_patient
    from awsapp.report.build import build_report
    from awsapp.report.strings import UnknownLanguage, strings_for
    from awsapp.x_errors import keep_running_on_x_errors

    remove_stale_folders()  # those of a report killed before: they hold a patient's data
    keep_running_on_x_errors()  # the pictures draw through X where there is a display

    try:
        strings_for(args.lang)
    except UnknownLanguage as exc:
        raise UsageError(f"--lang: {exc}") from None
    try:
        patient = load_patient(Path(args.file))
    except PatientFileError as exc:
        raise UsageError(str(exc)) from None
    visits = parse_visits(args.visits, len(patient.visits))
    settings = load_settings(args.settings)
    def progress(fraction: float, stage: str) -> None:
        print(f"progress {fraction:.2f} {stage}", flush=True)

    try:
        path = build_report(patient, Path(args.out), visits=visits, settings=settings,
                            lang=args.lang, page_size=args.page_size, clinic_name=args.clinic,
                            progress=progress if args.progress else None)
    except OSError as exc:
        raise UsageError(f"cannot write {args.out}: {exc.strerror or exc}") from None
    except MemoryBudgetError as exc:
        raise UsageError(f"--settings: {exc}") from None
    print(path)
    return 0
