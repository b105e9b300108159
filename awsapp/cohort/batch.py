"""A whole cohort at once: a table of sheet rows in, the same rows with their results out.

A researcher's study spreadsheet or a clinic's year of audits has one row per measurement,
as a CSV or an .xlsx workbook in whatever form Excel wrote it (`cohort.sources` reads them
all); the output is a CSV, or a workbook when its name ends in .xlsx. Each row is checked
with the form's own rules (`engine.inputs.parse_sheet`, the visit date with
`records.dates.parse_date`), computed exactly as `awsapp compute --json` computes it
(`engine.workspace.compute` through the result cache, `rsa.relative_surface_area`,
`targets.reachable_targets` on the computed workspace) and written with everything needed to
compare people of different sizes: V / H³ (every length of the model, body included, is a
fraction of the height H, so the volume grows as H³) and the % of the AAOS normal arm at
the same height and side (`normative.normative_reference`).

Robust for long runs: a bad row gets its reason in the `error` column and the others go on;
every finished row is written and flushed at once, so Ctrl-C (or a crash) loses only the rows
in flight; a rerun with the same output file keeps the rows already done (matched by
`row_key`, a hash of the row's content, its occurrence among identical rows and the
settings) and computes only the rest; when all rows are done the file is rewritten in input
order, so the output does not depend on the number of processes. Identical rows are
computed once: the main process groups them before handing work to the processes (or to a
Dask cluster, `cohort.cluster`), and the disk cache serves them to later runs. Every file
written is 0600: it holds patient data.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import multiprocessing
import os
import signal
from collections.abc import Callable, Iterable
from contextlib import closing
from dataclasses import dataclass
from pathlib import Path

from awsapp.engine.cache import ENGINE_VERSION, result_key
from awsapp.engine.inputs import SHOULDER_FIELDS, ArmInputs, InputError, parse_sheet
from awsapp.engine.settings import Settings
from awsapp.private_files import spreadsheet_cell
from awsapp.records.dates import VISIT, DateError, parse_date

from .sources import (
    INPUT_COLUMNS,
    OPTIONAL_COLUMNS,
    TableError,
    is_xlsx,
    read_table,
    read_xlsx_records,
    write_xlsx,
)

PARTS = ("anterior", "posterior", "superior", "inferior", "medial", "lateral")
TARGET_NAMES = ("mouth", "top_of_head", "back_of_head", "opposite_shoulder", "small_of_back",
                "shelf", "table")
"""The keys of `engine.targets.TARGETS`, in its order (checked by the tests)."""
RESULT_COLUMNS = (
    "row", "volume_dm3", "error_dm3", "rel_error", "v_per_h3", "normal_dm3", "pct_normal",
    "compactness", *(f"{p}_pct" for p in PARTS),
    "rsa_total", "rsa_q1", "rsa_q2", "rsa_q3", "rsa_q4",
    "targets_reached", *(f"reach_{t}" for t in TARGET_NAMES),
    "model", "method", "nu", "converged", "settings", "engine_version", "row_key", "error")
"""What the output adds after the input's own columns.

row: the row's number in the input (1 = the first data row). v_per_h3: the volume divided
by the height cubed, both in metres (dimensionless). normal_dm3, pct_normal: the AAOS normal
arm at the row's height and side and the row's volume as a percentage of it. *_pct: the
workspace's share in front of / behind, above / below the shoulder and towards / away from
the body's midline. rsa_*: Kurillo's relative surface area, total and per quadrant.
reach_*: 1 when the wrist reaches that daily-living target. nu: the relative error the
computation stopped at (--rel-error). settings: every setting, as JSON."""

def default_jobs() -> int:
    """One process per core, each with one engine thread (see `_threads`)."""
    return max(1, os.cpu_count() or 1)


def _threads(jobs: int) -> int:
    """Engine threads per process: the cores shared out among the processes.

    Measured on the 2-core development machine (docs/cohorts.md): a second engine thread
    made one row 1.26x faster on a quiet machine (only the kernels use it; the refinement
    between them, RSA, indices and the cache run on one) and no faster when the cores were
    busy, while a second process computes a whole second row; so one thread per process."""
    return max(1, (os.cpu_count() or 1) // jobs)


class BatchInputError(ValueError):
    """The input or output file as a whole cannot be used: one line for the user."""


@dataclass
class BatchSummary:
    """What a run did: rows in the input, kept from an earlier run, computed now, failed."""

    rows: int = 0
    kept: int = 0
    computed: int = 0
    failed: int = 0
    dropped: int = 0  # rows of the old output that match no input row any more
    interrupted: bool = False

    def line(self, out: Path) -> str:
        done = "interrupted" if self.interrupted else "done"
        return (f"{done}: {self.rows} rows, {self.computed} computed, {self.kept} from an "
                f"earlier run, {self.failed} with an error"
                + (f", {self.dropped} old rows dropped" if self.dropped else "")
                + (f" -> {work_file(out)} (the same command finishes {out.name})"
                   if self.interrupted and work_file(out) != out else f" -> {out}"))


@dataclass
class _Row:
    number: int
    values: dict[str, str]
    key: str
    inputs: ArmInputs | None = None
    error: str = ""


def read_rows(path: Path, sheet: str | None = None, encoding: str | None = None
              ) -> tuple[list[str], list[dict[str, str]], str]:
    """The input's column names, rows and a note of how it was read (`sources.Table.note`);
    raises BatchInputError for a file that is not a table of measurements."""
    try:
        table = read_table(path, sheet, encoding)
    except TableError as exc:
        raise BatchInputError(str(exc)) from None
    columns = table.columns
    missing = [c for c in INPUT_COLUMNS if c not in columns]
    if missing:
        raise BatchInputError(f"{path}: missing column{'s' if len(missing) > 1 else ''} "
                              f"{', '.join(missing)}")
    clash = [c for c in columns if c in RESULT_COLUMNS]
    if clash:
        raise BatchInputError(f"{path}: the column {clash[0]} is one the batch writes; "
                              "rename it")
    return columns, table.rows, table.note()


def row_key(values: dict[str, str], columns: list[str], occurrence: int,
            settings: Settings) -> str:
    """The row's identity for resuming: its content, which identical copy it is, the settings."""
    blob = json.dumps({"row": [values.get(c, "") for c in columns], "n": occurrence,
                       "settings": settings.to_dict(), "engine": ENGINE_VERSION},
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def check_row(values: dict[str, str]) -> tuple[ArmInputs | None, str]:
    """The row's engine inputs, or None and every reason it cannot be computed (one line)."""
    problems = []
    if not values.get("patient_id"):
        problems.append("patient_id: empty")
    try:
        if parse_date(values.get("date", ""), VISIT) is None:
            problems.append("date: empty")
    except DateError as exc:
        problems.append(f"date: {exc.message()}")
    inputs = None
    try:
        inputs = parse_sheet({c: values.get(c) for c in (*INPUT_COLUMNS, *OPTIONAL_COLUMNS)
                              if c not in ("patient_id", "date")})
    except InputError as exc:
        problems.extend(f"{name.replace('_cm', '')}: {message}"
                        for name, message in exc.errors.items())
    return (None if problems else inputs), "; ".join(problems)


def measure(inputs: ArmInputs, settings: Settings, threads: int | None = None) -> dict:
    """The result columns of one valid row (all but row, row_key), or its error.

    The same calls as `awsapp compute --json --rsa --targets`, so each number equals that
    command's for the same row and settings.
    """
    from awsapp.engine.normative import normative_reference
    from awsapp.engine.rsa import relative_surface_area
    from awsapp.engine.targets import reachable_targets
    from awsapp.engine.volume import MemoryBudgetError
    from awsapp.engine.workspace import compute

    try:
        result = compute(inputs, settings, threads=threads)
        normal = normative_reference(inputs.height_cm, inputs.side, settings,
                                     segments_cm=inputs.segments_cm, scaled=True)
        rsa = relative_surface_area(inputs, settings)
        targets = reachable_targets(inputs, settings, compute_fn=lambda i, s: result)
    except MemoryBudgetError as exc:
        return {"error": str(exc)}
    except Exception as exc:  # noqa: BLE001 (one row's failure must not end the others)
        return {"error": f"not computed: {type(exc).__name__}: {' '.join(str(exc).split())}"}
    parts = result.indices["parts_pct"]
    out = {
        "volume_dm3": result.volume_dm3, "error_dm3": result.error_dm3,
        "rel_error": result.rel_error,
        "v_per_h3": result.volume_dm3 / 1000 / (inputs.height_cm / 100) ** 3,
        "normal_dm3": normal.volume_dm3,
        "pct_normal": _percent(result.volume_dm3, normal.volume_dm3),
        "compactness": result.indices["compactness"],
        **{f"{p}_pct": parts.get(p, "") for p in PARTS},
        "rsa_total": rsa["total"],
        **{f"rsa_q{i}": rsa["quadrants"][f"Q{i}"] for i in range(1, 5)},
        "targets_reached": sum(targets.values()),
        **{f"reach_{t}": int(targets[t]) for t in TARGET_NAMES},
        "model": settings.model, "method": result.method, "nu": settings.rel_error,
        "converged": result.converged,
        "settings": json.dumps(settings.to_dict(), sort_keys=True),
        "engine_version": ENGINE_VERSION, "error": "",
    }
    return out


def _cell(value) -> str:
    """A value as the CSV writes it: floats exactly (shortest repr that reads back equal)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    return str(value)


def _worker_init(threads: int) -> None:
    """Ctrl-C is the main process's to handle: it stops the pool and keeps the written rows.
    The kernels are loaded from numba's cache before the first row (the parent filled it),
    while the other workers start."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    global _WORKER_THREADS
    _WORKER_THREADS = threads
    from awsapp.engine.kernels import prepare

    prepare()


_WORKER_THREADS = 1


def _measure_task(task: tuple[str, ArmInputs, Settings]) -> tuple[str, dict]:
    key, inputs, settings = task
    return key, measure(inputs, settings, _WORKER_THREADS)


def work_file(out: Path) -> Path:
    """Where the rows are written as they finish: the output itself for a CSV; for an .xlsx
    (a zip that cannot be appended to) a CSV beside it, replaced by the workbook at the end."""
    return out.with_name(out.name + ".part.csv") if is_xlsx(out) else out


def _existing(out: Path, wanted: set[str]) -> tuple[dict[str, dict], int]:
    """Rows of an earlier run that are complete and still wanted, and how many were dropped
    (from the work file of an unfinished run, else from the finished output)."""
    work = work_file(out)
    source = work if work.exists() and work.stat().st_size else out
    if not source.exists() or source.stat().st_size == 0:
        return {}, 0
    try:
        if is_xlsx(source):
            fieldnames, old = read_xlsx_records(source)
        else:
            with open(source, newline="", encoding="utf-8") as fh:
                reader = csv.DictReader(fh)
                fieldnames = reader.fieldnames or []
                old = [r for r in reader if None not in r.values() and None not in r]
    except TableError as exc:
        raise BatchInputError(f"{out}: cannot read the earlier output ({exc})") from None
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise BatchInputError(f"{source}: cannot read the earlier output ({exc})") from None
    if "row_key" not in fieldnames:
        raise BatchInputError(f"{source}: exists and is not a batch output; choose "
                              "another --out")
    # a row that failed is tried again (its reason may be gone: another --rel-error, memory)
    kept = {r["row_key"]: r for r in old if r["row_key"] in wanted and not r.get("error")}
    return kept, len(old) - len(kept)


def _private(path: Path, mode: str):
    """`path` opened as text with mode 0600 when it is created (the rows are patient data)."""
    flags = os.O_WRONLY | os.O_CREAT | (os.O_APPEND if mode == "a" else os.O_TRUNC)
    return open(os.open(path, flags, 0o600), mode, newline="", encoding="utf-8")


NUMBERS = frozenset({"height_cm", *SHOULDER_FIELDS, "elbow_flexion", "elbow_extension", "row",
                     *(c for c in RESULT_COLUMNS
                       if c not in ("model", "method", "converged", "settings",
                                    "engine_version", "row_key", "error"))})
"""The columns an .xlsx output holds as numbers (where the cell is one): the angles, the
height and the computed results; every other column stays text as typed."""


def _write_all(out: Path, header: list[str], rows: Iterable[dict]) -> None:
    """Replace the output in one step, so it is never half old and half new; readable by
    the user only, a cell that begins like a formula written as text (private_files)."""
    if is_xlsx(out):
        write_xlsx(out, header, rows, text_columns=[c for c in header if c not in NUMBERS])
        return
    tmp = out.with_name(out.name + ".tmp")
    with _private(tmp, "w") as fh:
        writer = csv.DictWriter(fh, header, extrasaction="ignore")
        writer.writeheader()
        writer.writerows({k: spreadsheet_cell(v) for k, v in row.items()} for row in rows)
    os.chmod(tmp, 0o600)
    os.replace(tmp, out)


def run_batch(path, out, settings: Settings | None = None, jobs: int | None = None,
              progress: Callable[[int, int], None] | None = None,
              on_row: Callable[[dict], None] | None = None,
              threads: int | None = None, sheet: str | None = None,
              encoding: str | None = None, scheduler: str | None = None,
              notice: Callable[[str], None] | None = None) -> BatchSummary:
    """Compute every row of the table `path` (CSV or .xlsx) into `out` (CSV, or .xlsx by
    its suffix), resuming what an earlier run left.

    progress(done, total) after every row; on_row(record) with each row's output values
    (str) as it is written, the earlier run's rows first; notice(line) once with how the
    input was read (`sources.Table.note`). sheet, encoding: see `sources.read_table`.
    scheduler: None for this machine's processes, "local" or a Dask scheduler's address
    for Dask distributed (`cohort.cluster`). A KeyboardInterrupt (Ctrl-C, or raised by a
    callback) stops the work and returns with `interrupted` set, the rows already written
    kept. Raises BatchInputError when a file as a whole is unusable.
    """
    path, out = Path(path), Path(out)
    settings = settings or Settings()
    jobs = max(1, jobs or default_jobs())
    columns, raw_rows, note = read_rows(path, sheet, encoding)
    if notice:
        notice(note)
    header = columns + list(RESULT_COLUMNS)
    work = work_file(out)

    rows, seen = [], {}
    for number, values in enumerate(raw_rows, start=1):
        content = tuple(values.get(c, "") for c in columns)
        seen[content] = seen.get(content, 0) + 1
        rows.append(_Row(number, values, row_key(values, columns, seen[content], settings)))
    summary = BatchSummary(rows=len(rows))
    kept, summary.dropped = _existing(out, {r.key for r in rows})
    summary.kept = len(kept)
    by_key = {r.key: r for r in rows}
    done: dict[str, dict] = {}
    for key, record in kept.items():
        done[key] = {**record, "row": str(by_key[key].number)}
    todo = [r for r in rows if r.key not in done]
    groups: dict[str, list[_Row]] = {}
    for r in todo:
        r.inputs, r.error = check_row(r.values)
        if r.inputs is not None:
            groups.setdefault(result_key(r.inputs.to_dict(), settings.to_dict()), []).append(r)
    tasks = [(key, group[0].inputs, settings) for key, group in groups.items()]
    results = _results(tasks, jobs, threads or _threads(jobs), scheduler)  # may refuse

    with closing(results):
        _write_all(work, header, (done[r.key] for r in rows if r.key in done))
        for r in rows:
            if r.key in done and on_row:
                on_row(done[r.key])
        with _private(work, "a") as fh:
            writer = csv.DictWriter(fh, header, extrasaction="ignore")

            def emit(r: _Row, results: dict) -> None:
                record = {**dict.fromkeys(header, ""), **r.values,
                          **{k: _cell(v) for k, v in results.items()},
                          "row": str(r.number), "row_key": r.key}
                writer.writerow({k: spreadsheet_cell(v) for k, v in record.items()})
                fh.flush()
                done[r.key] = record
                summary.computed += 1
                summary.failed += bool(record["error"])
                if on_row:
                    on_row(record)
                if progress:
                    progress(len(done), len(rows))

            try:
                if progress:
                    progress(len(done), len(rows))
                for r in todo:
                    if r.inputs is None:
                        emit(r, {"error": r.error})
                for key, result in results:
                    for r in groups[key]:
                        emit(r, result)
            except KeyboardInterrupt:
                summary.interrupted = True
    if not summary.interrupted:
        _write_all(out, header, (done[r.key] for r in rows))
        if work != out:
            work.unlink()
    return summary


def _results(tasks: list, jobs: int, threads: int, scheduler: str | None = None):
    """(key, results) of every task as they finish: on Dask when a scheduler is named
    (connected now, so that a wrong address is refused before any row is written), else in
    this process for one job, else in a pool of `jobs` processes; each is stopped at once
    when the caller closes it (an interruption)."""
    if scheduler is not None:
        from .cluster import dask_results

        # a cluster's workers are its own: one row per worker thread, one engine thread each
        return dask_results(tasks, scheduler, jobs, threads if scheduler == "local" else 1)
    return _local_results(tasks, jobs, threads)


def _local_results(tasks: list, jobs: int, threads: int):
    if jobs == 1 or len(tasks) <= 1:
        for key, inputs, settings in tasks:
            yield key, measure(inputs, settings, threads)
        return
    from awsapp.engine.kernels import prepare

    prepare()  # compiled once here if the cache is cold, not by every worker at once
    context = multiprocessing.get_context("spawn")  # no fork of a process with engine threads
    pool = context.Pool(min(jobs, len(tasks)), initializer=_worker_init, initargs=(threads,))
    try:
        yield from pool.imap_unordered(_measure_task, tasks)
        pool.close()
    finally:
        pool.terminate()
        pool.join()


def _percent(volume_dm3: float, normal_dm3: float):
    """% of the normal arm as the window and the report write it (analysis.relative);
    empty where the normal arm has no volume."""
    from awsapp.analysis.relative import relative

    against = relative(volume_dm3, normal_dm3)
    return "" if against is None else against.percent
