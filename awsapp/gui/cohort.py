"""File ▸ Cohort…: every patient at once, for clinic audits and research.

The table lists each dated visit of every patient in the database (volumes computed in
worker threads, `gui.tasks`, through the result cache) or the rows of a batch output
(`awsapp batch`, CSV or .xlsx, volumes already computed). It is a model/view table
(`cohort_model`): sorting and filtering 10 000 visits rebuild no widget, and a volume that a
worker finishes repaints its row while the plot follows at most every PLOT_DELAY_MS.
Filters narrow it by diagnosis, side and dates; the plot draws the volume over time since
each patient's first visit, normalised by V / H³ or by % of the normal arm so that people
of different heights compare; the table exports as CSV and the plot as PNG or SVG, and the
window says where each went.
"""

from __future__ import annotations

import datetime as dt
from pathlib import Path

from PySide6.QtCore import QDate, Qt, QTimer
from PySide6.QtWidgets import (
    QComboBox,
    QDateEdit,
    QDialog,
    QFileDialog,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QMessageBox,
    QPushButton,
    QSplitter,
    QTableView,
    QVBoxLayout,
)

from awsapp.cohort import series
from awsapp.cohort.series import Measurement
from awsapp.records.store import DatabaseError

from . import i18n
from .cohort_model import CohortModel, filter_order
from .cohort_plot import CohortPlot
from .tasks import TaskRunner

EARLIEST = QDate(1900, 1, 1)
PLOT_DELAY_MS = 250
"""Finished volumes, and the keys of a diagnosis being typed, are gathered for this long
before the plot and the count are redrawn (a database of 10 000 visits finishes them one by
one)."""


def _measure(state, inputs, settings) -> tuple[float, float, float]:
    """Worker task: the row's volume, its error and the normal arm's volume (dm³)."""
    from awsapp.engine.normative import normative_reference
    from awsapp.engine.workspace import compute

    result = compute(inputs, settings, progress=state.set_progress,
                     cancel=state.cancel_event)
    normal = normative_reference(inputs.height_cm, inputs.side, settings,
                                 segments_cm=inputs.segments_cm, cancel=state.cancel_event,
                                 scaled=True)  # as the batch: one normal arm per cohort
    return result.volume_dm3, result.error_dm3, normal.volume_dm3


class CohortWindow(QDialog):
    """The cohort table, its filters, the plot and the exports."""

    def __init__(self, db=None, parent=None):
        super().__init__(parent)
        self.setObjectName("cohort_window")
        self.setWindowTitle(self.tr("Cohort"))
        self.setWindowFlag(Qt.WindowType.WindowMaximizeButtonHint)
        self.resize(1100, 720)
        self.db = db
        self.rows: list[Measurement] = []
        self.tasks = TaskRunner(self, lanes={"cohort": 2})
        lane = self.tasks.lane("cohort")
        lane.finished.connect(self._computed)
        lane.failed.connect(self._failed)
        lane.refused.connect(self._failed)
        self._build()
        if db is not None:
            self.load_database()

    # --- layout ----------------------------------------------------------------------
    def _build(self) -> None:
        lay = QVBoxLayout(self)
        source = QHBoxLayout()
        self.database_button = QPushButton(self.tr("Patients in the database"),
                                           objectName="cohort_database")
        self.database_button.setEnabled(self.db is not None)
        self.database_button.clicked.connect(self.load_database)
        self.open_button = QPushButton(self.tr("Open a batch output…"), objectName="cohort_open")
        self.open_button.clicked.connect(self._choose_batch)
        self.source_label = QLabel(objectName="cohort_source")
        for w in (self.database_button, self.open_button):
            source.addWidget(w)
        source.addWidget(self.source_label, 1)
        lay.addLayout(source)

        filters = QHBoxLayout()
        self.diagnosis = QLineEdit(objectName="cohort_diagnosis")
        self.diagnosis.setPlaceholderText(self.tr("Diagnosis contains…"))
        self.side = QComboBox(objectName="cohort_side")
        for text, value in ((self.tr("Both sides"), ""), (self.tr("Left"), "left"),
                            (self.tr("Right"), "right")):
            self.side.addItem(text, value)
        self.date_from = QDateEdit(objectName="cohort_from", calendarPopup=True)
        self.date_from.setMinimumDate(EARLIEST)
        self.date_from.setDisplayFormat(self._date_format())  # as the sheet writes dates
        self.date_from.setSpecialValueText(self.tr("any date"))
        self.date_from.setDate(EARLIEST)
        self.date_to = QDateEdit(objectName="cohort_to", calendarPopup=True)
        self.date_to.setMinimumDate(EARLIEST)
        self.date_to.setDisplayFormat(self._date_format())
        self.date_to.setDate(QDate.currentDate())
        self.measure = QComboBox(objectName="cohort_measure")
        self.measure.addItem(self.tr("V / H³ (volume per height cubed)"), "v_per_h3")
        self.measure.addItem(self.tr("% of the normal arm (AAOS)"), "pct_normal")
        filters.addWidget(QLabel(self.tr("Diagnosis")))
        filters.addWidget(self.diagnosis, 2)
        filters.addWidget(self.side)
        filters.addWidget(QLabel(self.tr("from")))
        filters.addWidget(self.date_from)
        filters.addWidget(QLabel(self.tr("to")))
        filters.addWidget(self.date_to)
        filters.addWidget(QLabel(self.tr("Plot")))
        filters.addWidget(self.measure, 1)
        lay.addLayout(filters)
        # typing: the table follows each key, the plot the pause after the last one
        self.diagnosis.textChanged.connect(lambda: self.refresh(plot_later=True))
        self.side.currentIndexChanged.connect(self.refresh)
        self.date_from.dateChanged.connect(self.refresh)
        self.date_to.dateChanged.connect(self.refresh)
        self.measure.currentIndexChanged.connect(self._redraw)

        split = QSplitter(Qt.Orientation.Vertical)
        self.model = CohortModel(self._headings(), self)
        self.table = QTableView(objectName="cohort_table")
        self.table.setModel(self.model)
        self.table.setEditTriggers(QTableView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QTableView.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setVisible(False)
        # rows of one height: the view then never measures 10 000 of them
        self.table.verticalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        # the rows' own order (patient by patient, by date) until a heading is clicked
        self.table.horizontalHeader().setSortIndicator(-1, Qt.SortOrder.AscendingOrder)
        self.table.setSortingEnabled(True)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.plot = CohortPlot()
        split.addWidget(self.table)
        split.addWidget(self.plot)
        split.setSizes([330, 390])
        lay.addWidget(split, 1)

        self.plot_timer = QTimer(self, singleShot=True, interval=PLOT_DELAY_MS)
        self.plot_timer.timeout.connect(self._redraw)

        bottom = QHBoxLayout()
        self.status = QLabel(objectName="cohort_status")
        self.export_note = QLabel(objectName="cohort_export_note")
        self.export_note.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.export_table_button = QPushButton(self.tr("Export table…"),
                                               objectName="cohort_export_table")
        self.export_table_button.clicked.connect(self._choose_table_file)
        self.export_plot_button = QPushButton(self.tr("Export plot…"),
                                              objectName="cohort_export_plot")
        self.export_plot_button.clicked.connect(self._choose_plot_file)
        close = QPushButton(self.tr("Close"))
        close.clicked.connect(self.reject)
        bottom.addWidget(self.status, 1)
        bottom.addWidget(self.export_note, 1)
        for w in (self.export_table_button, self.export_plot_button, close):
            bottom.addWidget(w)
        lay.addLayout(bottom)

    def _headings(self) -> list[str]:
        return [self.tr("Patient"), self.tr("Name"), self.tr("Diagnosis"), self.tr("Side"),
                self.tr("Date"), self.tr("Height (cm)"), self.tr("Volume (dm³)"),
                self.tr("± (dm³)"), self.tr("V / H³"), self.tr("% of normal"),
                self.tr("Model"), self.tr("Problem")]

    def _date_format(self) -> str:
        """The date fields' format: the sheet's, as the table shows dates (cohort_model)."""
        return "d. M. yyyy" if i18n.current() == "sl" else "d.M.yyyy"

    # --- sources ---------------------------------------------------------------------
    def load_database(self) -> None:
        """Every dated visit in the database; the volumes follow as the workers finish."""
        try:
            rows = series.from_database(self.db)
        except DatabaseError as exc:
            QMessageBox.warning(self, self.windowTitle(), i18n.error_text(exc))
            return
        self.set_rows(rows, self.tr("Patients in the database"))
        lane = self.tasks.lane("cohort")
        for i, row in enumerate(self.rows):
            if row.inputs is not None:
                lane.start(i, _measure, row.inputs, row.settings)

    def load_batch(self, path) -> bool:
        """The rows of a batch output; False (and a message) when it is not one."""
        try:
            rows = series.from_batch_csv(path)
        except ValueError as exc:
            QMessageBox.warning(self, self.windowTitle(),
                                self.tr("{path} cannot be read: {reason}").format(
                                    path=path, reason=exc))
            return False
        self.set_rows(rows, str(path))
        return True

    def _choose_batch(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open a batch output"), "",
                                              self.tr("Batch outputs (*.csv *.xlsx)"))
        if path:
            self.load_batch(path)

    def set_rows(self, rows: list[Measurement], source: str) -> None:
        self.tasks.cancel_all()
        self.rows = rows
        self.source_label.setText(source)
        if rows:  # the date range starts with everything in it
            self.date_from.blockSignals(True)
            self.date_from.setDate(EARLIEST)
            self.date_from.blockSignals(False)
            self.date_to.blockSignals(True)
            self.date_to.setDate(QDate(max(QDate.currentDate().toPython(),
                                           max(r.date for r in rows))))
            self.date_to.blockSignals(False)
        self.refresh()

    def _computed(self, key, result) -> None:
        if 0 <= key < len(self.rows):
            self._replace(key, self.rows[key].with_volumes(*result))

    def _failed(self, key, message) -> None:
        if 0 <= key < len(self.rows):
            self._replace(key, self.rows[key].with_error(message.splitlines()[0]))

    def _replace(self, key: int, row: Measurement) -> None:
        self.rows[key] = row
        self.model.replace(key, row)
        if not self.plot_timer.isActive():
            self.plot_timer.start()

    # --- filters, table and plot -----------------------------------------------------
    def _date(self, edit: QDateEdit) -> dt.date | None:
        return None if edit.date() == EARLIEST else edit.date().toPython()

    @property
    def shown(self) -> list[Measurement]:
        """The rows the filters keep, in the table's order."""
        return self.model.shown()

    def refresh(self, plot_later: bool = False) -> None:
        """Apply the filters: the table's rows (no widget is made), then the plot and the
        count, at once or (while a filter is typed) PLOT_DELAY_MS after the last change:
        drawing 2 000 patients' lines costs more than filtering their 10 000 rows."""
        order = filter_order(self.rows, self.diagnosis.text(), self.side.currentData(),
                             self._date(self.date_from), self._date(self.date_to))
        self.model.set_rows(self.rows, order)
        if plot_later:
            self.plot_timer.start()
        else:
            self._redraw()

    def _redraw(self) -> None:
        """The plot and the count of what the table shows."""
        self.plot_timer.stop()
        shown = self.shown
        sides = {"left": self.tr("left"), "right": self.tr("right")}
        measure = self.measure.currentData()
        lines = {f"{patient} ({sides.get(side, side)})": points for (patient, side), points
                 in series.series(shown, measure).items()}
        self.plot.set_lines(lines, self.tr("Days since the first visit"),
                            self.measure.currentText(), self.tr("No volumes to plot yet"))
        waiting = sum(r.volume_dm3 is None and not r.error for r in shown)
        self.status.setText(
            self.tr("{shown} of {total} measurements, {patients} patients").format(
                shown=len(shown), total=len(self.rows), patients=len(lines))
            + (self.tr("; computing {n}…").format(n=waiting) if waiting else ""))

    # --- exports ---------------------------------------------------------------------
    def export_table(self, path) -> None:
        """The filtered table as CSV (the columns of `series.TABLE_COLUMNS`) in the order
        shown, file mode 0600; the window then says where it went."""
        rows = self.shown
        series.write_table(rows, path)
        self.export_note.setText(self.tr("{n} rows written to {path}").format(
            n=len(rows), path=Path(path).resolve()))

    def export_plot(self, path) -> bool:
        """The plot as PNG or SVG, by the file's suffix, readable by the user only (0600, as
        every file with patient data); the window then says where it went."""
        from awsapp.private_files import make_private

        if str(path).lower().endswith(".svg"):
            saved = self.plot.save_svg(path, self.windowTitle())
        else:
            saved = self.plot.save_png(path)
        if saved:
            make_private(path)
            self.export_note.setText(self.tr("The plot was written to {path}").format(
                path=Path(path).resolve()))
        return saved

    def _choose_table_file(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Export table"), "cohort.csv",
                                              self.tr("CSV files (*.csv)"))
        if path:
            try:
                self.export_table(path)
            except OSError as exc:
                QMessageBox.warning(self, self.windowTitle(), str(exc))

    def _choose_plot_file(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Export plot"), "cohort.png",
                                              self.tr("Images (*.png *.svg)"))
        if path and not self.export_plot(path):
            QMessageBox.warning(self, self.windowTitle(),
                                self.tr("The plot could not be saved to {path}").format(
                                    path=path))

    def done(self, result: int) -> None:  # closing: no worker may outlive the window
        self.tasks.shutdown()
        super().done(result)
