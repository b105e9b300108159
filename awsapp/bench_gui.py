"""`python -m awsapp bench --gui`: how long the window's GUI thread is away, measured.

The window opens on the demo patient with a database of its own in a temporary folder and
nothing cached; once everything is shown, three things happen as a therapist does them,
each measured from its first event to the moment everything it causes is on the screen
(`awsapp.gui.latency.settled`): a new visit typed key by key into row 4 (about eight keys a
second, Tab between the cells), the language switched through its menu action, and a stored
patient opened. For each: the median and the worst gap between two ticks of a 10 ms timer
on the GUI thread, and how long it took. Then the feedback of a wrong value (Tab pressed to
the window free again, the worst of four cells) and the print preview with the window's
results at hand. The figures go into docs/speed.md ("Typing without hitches").

These are the window's speed goals (GOALS). They are measured here and not in the tests:
CI shares its machine with other work, so the tests check what the window does (one
drawing per typed row, nothing built on the GUI thread, the feedback inside the key's own
handler, the preview computing nothing again) and this command checks how fast (issue 31).

Then the shoulder complex (issue 30): the model switched to it (`sc_switch_first_figure_s`,
until every visit shows a figure, marked "≈" or converged; `sc_switch_converged_s`), and a
new visit typed into row 5: from its last key to its "≈" figure (`sc_row_first_figure_s`,
the papers' procedure) and to the converged volume (`sc_row_converged_s`).

Then the cohort window on 10 000 visits (`cohort_rows`): `cohort_sort_10k_s`, a click on the
volume heading until the table is repainted, `cohort_filter_10k_s`, a diagnosis filter until
the table is repainted (goal 0.1 s each, issue 28), and `cohort_plot_10k_s`, the plot redrawn
once the typing pauses; the medians of COHORT_REPEATS, each with the GUI thread's CPU time
beside (`*_cpu_s`).
"""

from __future__ import annotations

import json
import os
import tempfile
import time
import uuid
from pathlib import Path

from awsapp import paths

NEW_VISIT = {"flexion": "131", "retroflexion": "41", "abduction": "97", "adduction": "11",
             "external_rotation": "43", "internal_rotation": "52"}
"""A visit no earlier run left in a cache (the cache folder is new anyway)."""
SC_VISIT = {"flexion": "118", "retroflexion": "37", "abduction": "103", "adduction": "14",
            "external_rotation": "39", "internal_rotation": "57"}
"""The shoulder-complex visit typed into row 5."""
SETTLE_S = 600
GOALS = {"typing_worst_gap_s": 0.1, "invalid_cell_feedback_s": 0.1, "preview_warm_s": 5.0,
         "sc_row_first_figure_s": 0.5, "cohort_sort_10k_s": 0.1, "cohort_filter_10k_s": 0.1}
"""Seconds: the longest the GUI thread may be away while a visit is typed; from Tab on a
wrong value to the window free again (red, the reason, the focus on); from Print to the
preview when the rows' results are at hand; from the last key of a shoulder-complex row to
its first ("≈") figure (300 ms of it is the pause the window waits for); sorting and
filtering the cohort window's 10 000 visits until the table is repainted."""
WRONG_VALUES = (("flexion", "190"), ("abduction", "abc"), ("adduction", "-5"),
                ("internal_rotation", "200"))
COHORT_ROWS = 10_000
COHORT_REPEATS = 5
DIAGNOSES = ("frozen shoulder", "rotator cuff repair", "stroke", "proximal humerus fracture",
             "healthy volunteer")


def has_display() -> bool:
    """Qt's xcb platform aborts the process without a display: ask before starting it (a
    platform chosen in QT_QPA_PLATFORM needs none)."""
    return bool(os.environ.get("QT_QPA_PLATFORM")) or paths.has_display()


def _wait(app, done, seconds: float = SETTLE_S) -> None:
    end = time.monotonic() + seconds
    while not done():
        if time.monotonic() > end:
            raise RuntimeError("the window did not settle within "
                               f"{seconds:.0f} s")
        app.processEvents()
        time.sleep(0.002)


def _measured(app, window, action, begun=lambda: True) -> dict:
    """Figures of `action` from its start until `begun()` (what it set going has happened)
    and everything is shown."""
    from awsapp.gui.latency import GapMeter, settled

    meter = GapMeter()
    start = time.perf_counter()
    meter.start()
    action()
    _wait(app, lambda: begun() and settled(window))
    meter.stop()
    return {"median_gap_ms": meter.median(), "worst_gap_ms": meter.worst(),
            "seconds": time.perf_counter() - start, "late_in": meter.causes()}


def run_gui_bench() -> dict:
    """Open the window, do the three things, return their figures."""
    with tempfile.TemporaryDirectory(prefix="aws-bench-gui-") as tmp:
        saved = {k: os.environ.get(k) for k in ("AWS_CACHE_DIR", "AWS_DATA_DIR")}
        os.environ["AWS_CACHE_DIR"] = str(Path(tmp) / "cache")
        os.environ["AWS_DATA_DIR"] = str(Path(tmp) / "data")
        try:
            return _run_in(Path(tmp))
        finally:
            for key, value in saved.items():
                if value is None:
                    os.environ.pop(key, None)
                else:
                    os.environ[key] = value


def _run_in(folder: Path) -> dict:
    os.environ.setdefault("QT_API", "pyside6")
    from PySide6.QtWidgets import QApplication

    from awsapp.gui import i18n
    from awsapp.gui.latency import settled, type_row
    from awsapp.gui.main_window import MainWindow
    from awsapp.records.database import Database
    from awsapp.records.demo import demo_patient

    app = QApplication.instance() or QApplication([])
    i18n.install("en")
    db = Database(folder / "data" / "aws.sqlite3")
    other = demo_patient()
    other.uuid, other.name = str(uuid.uuid4()), "Second Patient"
    for visit, shift in zip(other.visits, (7, 9, 11), strict=False):
        visit.flexion += shift
    other_id = db.save_patient(other)
    window = MainWindow(demo_patient(), db=db)
    window.resize(1400, 900)
    window.show()
    report = {}
    try:
        start = time.perf_counter()
        _wait(app, lambda: settled(window) and window.training.reach_text() != "")
        report["open_demo_first_s"] = time.perf_counter() - start
        row = window.table.visits[3]
        report["typing"] = _measured(app, window, lambda: type_row(row, NEW_VISIT))
        report["language_switch"] = _measured(
            app, window, lambda: next(a for a in window.language_actions.actions()
                                      if a.objectName() == "language_sl").trigger(),
            begun=lambda: i18n.current() == "sl")
        report["patient_open"] = _measured(
            app, window, lambda: window.load_patient(db.load_patient(other_id)))
        _wait(app, lambda: settled(window) and window.training.reach_text() != "")
        report["invalid_cell_feedback_s"] = _wrong_value_feedback(app, window)
        report["preview_warm_s"] = _preview_warm(app, window)
        report.update(_shoulder_complex_figures(app, window))
        report["typing_worst_gap_s"] = report["typing"]["worst_gap_ms"] / 1000
        report.update(cohort_figures(app))
    finally:
        window.session.discard()
        window.close()
        db.close()
        i18n.install("en")
    return report


def _until_free(app) -> float:
    """Seconds until the event loop runs a timer posted now: what the window still had to
    do (repaints, redraws) before it could show anything new."""
    from PySide6.QtCore import QTimer

    start, fired = time.perf_counter(), []
    QTimer.singleShot(0, lambda: fired.append(time.perf_counter()))
    _wait(app, lambda: bool(fired))
    return fired[0] - start


def _wrong_value_feedback(app, window) -> float:
    """The worst of four wrong values typed into the first visit: from the Tab key that
    leaves the cell until the window is free again; each cell gets its own text back."""
    from PySide6.QtCore import Qt
    from PySide6.QtTest import QTest

    from awsapp.gui.latency import settled

    row, worst = window.table.visits[0], 0.0
    for cell, wrong in WRONG_VALUES:
        edit = row.edits[cell]
        before = edit.text()
        for text in (wrong, before):
            edit.setFocus()
            edit.selectAll()
            QTest.keyClicks(edit, text)
            start = time.perf_counter()
            QTest.keyClick(edit, Qt.Key.Key_Tab)
            taken = time.perf_counter() - start + _until_free(app)
            if text == wrong:
                if not edit.error:
                    raise RuntimeError(f"{wrong!r} in {cell} was not refused")
                worst = max(worst, taken)
        _wait(app, lambda: settled(window))
    return worst


def _shoulder_complex_figures(app, window) -> dict:
    """Seconds from the model switch to a figure in every visit and to every one converged;
    then from the last key of a new visit in row 5 to its "≈" figure and to its converged
    one (the result cell's state, polled every 2 ms)."""
    from PySide6.QtCore import Qt
    from PySide6.QtTest import QTest

    from awsapp.gui.fields import ResultLabel
    from awsapp.gui.latency import settled, type_keys, type_row

    figures, visits = {}, [r for r in window.table.visits if not r.is_blank()]
    combo = window.arm.model
    start = time.perf_counter()
    combo.setCurrentIndex(combo.findData("shoulder-complex"))
    shown = (ResultLabel.ESTIMATE, ResultLabel.CURRENT)
    _wait(app, lambda: all(r.result.state in shown for r in visits))
    figures["sc_switch_first_figure_s"] = time.perf_counter() - start
    _wait(app, lambda: all(window.results.is_current(r.key) for r in visits))
    figures["sc_switch_converged_s"] = time.perf_counter() - start
    _wait(app, lambda: settled(window))
    row, last = window.table.visits[4], list(SC_VISIT)[-1]
    type_row(row, {k: v for k, v in SC_VISIT.items() if k != last})  # not complete yet
    _wait(app, lambda: settled(window))
    edit = row.edits[last]
    QTest.mouseClick(edit, Qt.MouseButton.LeftButton)
    type_keys(edit, SC_VISIT[last][:-1])  # the next key follows before the pause
    start = time.perf_counter()
    type_keys(edit, SC_VISIT[last][-1], key_ms=0)
    _wait(app, lambda: row.result.state in shown)
    figures["sc_row_first_figure_s"] = time.perf_counter() - start
    _wait(app, lambda: window.results.is_current(row.key))
    figures["sc_row_converged_s"] = time.perf_counter() - start
    _wait(app, lambda: settled(window))
    return figures


def _preview_warm(app, window) -> float:
    """From Print until the preview is ready, the rows' results at hand."""
    made = []
    window.report_ready.connect(made.append)
    start = time.perf_counter()
    window.print_report()
    _wait(app, lambda: bool(made))
    taken = time.perf_counter() - start
    preview = getattr(window, "_preview", None)
    if preview is not None:
        preview.close()
    return taken


def cohort_rows(n: int = COHORT_ROWS, seed: int = 7) -> list:
    """n visits of n/5 patients, five each over a year, volumes of plausible size (a few
    still computing, a few refused), the same every time for one seed."""
    import datetime as dt
    import random

    from awsapp.cohort.series import Measurement

    rng = random.Random(seed)
    rows = []
    for p in range(n // 5):
        height, side = rng.uniform(150, 195), ("left", "right")[p % 2]
        first = dt.date(2024, 1, 1) + dt.timedelta(days=rng.randrange(365))
        for v in range(5):
            volume = None if rng.random() < 0.02 else rng.uniform(150, 750)
            rows.append(Measurement(
                patient=f"R-{p:05d}", name=f"Patient {p}", diagnosis=DIAGNOSES[p % 5],
                side=side, date=first + dt.timedelta(days=30 * v), height_cm=round(height),
                volume_dm3=volume, error_dm3=None if volume is None else volume * 0.01,
                normal_dm3=600.0 * (height / 170) ** 3,
                error="" if volume is not None or v % 2 else "flexion: Fl. is empty",
                model=("simplified", "shoulder-complex")[p % 3 == 0]))
    return rows


def cohort_figures(app) -> dict:
    """Seconds to sort and to filter the cohort window's 10 000 rows, until repainted."""
    from PySide6.QtCore import Qt

    from awsapp.cohort.series import TABLE_COLUMNS
    from awsapp.gui.cohort import CohortWindow

    window = CohortWindow(None)
    window.resize(1100, 720)
    window.show()
    window.set_rows(cohort_rows(), "bench")
    _wait(app, lambda: window.isVisible())
    app.processEvents()

    def timed(action, *shown) -> tuple[float, float]:
        """From the action to its widgets repainted (a sort leaves the plot as it was): the
        seconds, and the GUI thread's CPU seconds (what it costs on a machine shared with
        other work, where the first is longer)."""
        start, cpu = time.perf_counter(), time.thread_time()
        action()
        for widget in shown:
            widget.repaint()
        return time.perf_counter() - start, time.thread_time() - cpu

    volume = TABLE_COLUMNS.index("volume_dm3")
    header = window.table.horizontalHeader()
    sort_s, filter_s, plot_s = [], [], []
    try:
        for i in range(COHORT_REPEATS):
            order = (Qt.SortOrder.AscendingOrder, Qt.SortOrder.DescendingOrder)[i % 2]
            sort_s.append(timed(lambda o=order: header.setSortIndicator(volume, o),  # a click
                                window.table.viewport()))
            for text in ("stroke", ""):  # 2 000 of the rows, then all again
                filter_s.append(timed(lambda t=text: window.diagnosis.setText(t),
                                      window.table.viewport()))
                plot_s.append(timed(window._redraw, window.plot))  # once typing pauses
    finally:
        window.close()
        window.deleteLater()
    def median(values) -> float:
        values = sorted(values)
        return values[len(values) // 2]

    return {"cohort_sort_10k_s": median(s for s, _ in sort_s),
            "cohort_sort_10k_cpu_s": median(c for _, c in sort_s),
            "cohort_filter_10k_s": median(s for s, _ in filter_s),
            "cohort_filter_10k_cpu_s": median(c for _, c in filter_s),
            "cohort_plot_10k_s": median(s for s, _ in plot_s),
            "cohort_plot_10k_cpu_s": median(c for _, c in plot_s),
            "cohort_rows": COHORT_ROWS}


def print_report(report: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(report))
        return
    names = {"typing": "typing a visit (row 4) until all is shown",
             "language_switch": "switching the language to Slovenian",
             "patient_open": "opening a stored patient (3 visits + healthy)"}
    for key, label in names.items():
        part = report[key]
        print(f"{label:52s} median {part['median_gap_ms']:5.0f} ms, worst "
              f"{part['worst_gap_ms']:5.0f} ms, {part['seconds']:5.1f} s")
        for cause in part["late_in"]:
            print(f"    late ticks: {cause}")
    for key, goal in GOALS.items():
        met = "met" if report[key] <= goal else "NOT met"
        print(f"{key:28s} {report[key]:7.3f} s   goal <= {goal:g} s: {met}")
    for key in ("sc_switch_first_figure_s", "sc_switch_converged_s", "sc_row_converged_s"):
        print(f"{key:28s} {report[key]:7.3f} s")
    for key in ("cohort_sort_10k_s", "cohort_filter_10k_s", "cohort_plot_10k_s"):
        print(f"{key:28s} {report[key]:7.3f} s   of which the GUI thread's CPU "
              f"{report[key[:-2] + '_cpu_s']:.3f} s")
