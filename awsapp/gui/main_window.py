"""The main window: the Institute's sheet (Informatica 2004, Fig. 6) as a live form.

Top to bottom as on the paper: the patient header, the block "Range of motion
measurements" with each row's result to its right, then the blocks "Graphics" (with the
3-D view, large) and "Comparison", with "Which motion to train" (issue 9) as a tab beside
the comparison, for the row compared there. Menu and toolbar carry New, Open, Save, Print, Help and
Exit; the status bar shows messages, the progress of the workers and a Cancel button.

The patient is a document (`awsapp.records.document`, no Qt) that the window only shows
and edits: every edit is a command through `sheet_editor.SheetEditor` and its undo stack,
and a save writes the document (issue 25). What the window keeps apart (issue 14): whether
the database has every edit (`awsapp.records.session.PatientSession`), the print job
(`report_job.ReportJob`), the work in threads (one `tasks.TaskRunner` with a lane per kind
of work), and the questions asked before anything typed could be lost (`questions`).

This module is the shell: the sheet's form and its wiring. Each other concern is a module
of its own, mixed into the window (docs/architecture.md): the actions, menus and status bar
(`window_actions`), which rows are drawn and compared (`row_follower`), the guard over
unsaved edits (`unsaved_guard`), opening patients (`patient_opening`), the tabs and the 3-D
view's layers (`row_panels`), the language switch (`window_language`) and the read-only
sheet of a conflict copy (`read_only`).
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QFrame,
    QGroupBox,
    QHBoxLayout,
    QLineEdit,
    QMainWindow,
    QPushButton,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from awsapp.engine.settings import PRECISE_SETTINGS, Settings
from awsapp.records.database import Database
from awsapp.records.document import PATIENT
from awsapp.records.patient import Patient
from awsapp.records.session import PatientSession
from awsapp.records.store import DatabaseError

from . import i18n
from .comparison import ComparisonBox
from .fields import EnterMovesOn
from .graphics import GraphicsControls, ViewPanel
from .header import ArmLine, HeaderForm, side_text
from .jobs import RowOutcome
from .measured import MeasuredBox
from .patient_opening import PatientOpening
from .read_only import ReadOnlyCopy
from .report_job import ReportJob
from .results import RowResults
from .rom_table import RomTable
from .row_follower import RowFollower
from .row_panels import RowPanels
from .sheet_editor import SheetEditor
from .surface import SurfaceBox
from .tasks import TaskRunner
from .training import TrainingBox
from .unsaved_guard import SAVE_RETRY_MS, UnsavedGuard
from .window_actions import WindowActions
from .window_language import LanguageSwitch

TYPING_PAUSE_MS = 700
BLOCKS_W = 330  # the Graphics block and the tabs below it, at least
"""The 3-D view draws only once the keys have paused this long: a render takes the GUI
thread (the only one that may touch VTK) for 0.1-1 s on a loaded laptop, and a key pressed
meanwhile would wait for it."""


def open_database() -> tuple[Database | None, str]:
    """The patient database in the user's data folder, or None and why it cannot be used."""
    try:
        return Database(), ""
    except (DatabaseError, OSError) as exc:
        return None, QCoreApplication.translate("MainWindow",
                                                "Patients cannot be saved: {0}").format(
            i18n.error_text(exc))


class MainWindow(WindowActions, RowFollower, UnsavedGuard, PatientOpening, RowPanels,
                 LanguageSwitch, ReadOnlyCopy, QMainWindow):
    report_ready = Signal(str)  # path of a freshly made PDF report

    def __init__(self, patient: Patient | None = None, db: Database | None = None,
                 parent=None, no_database: str = ""):
        super().__init__(parent)
        self.db = db
        self.session = PatientSession(db, no_database or self.tr(
            "the patient database could not be opened"))
        self.report = ReportJob(self)
        self.report.progress.connect(self._report_progress)
        self.report.failed.connect(self._report_failed)
        self.report.succeeded.connect(self._report_done)
        self._preview = None
        self._asking = False  # a question about unsaved edits is on screen
        self._retry = QTimer(self, interval=SAVE_RETRY_MS)
        self._retry.timeout.connect(self._retry_save)
        self._recheck = QTimer(self, interval=SAVE_RETRY_MS)  # is it a conflict copy?
        self._recheck.timeout.connect(self._check_copy_again)
        self._demo_hint_dismissed = False
        self.editor = SheetEditor(self)  # the patient document and its undo stack
        self.editor.edited.connect(lambda _target: self.session.edited())
        self.editor.replayed.connect(self._replayed)
        self.editor.refused.connect(lambda m: self.statusBar().showMessage(m, 10000))
        self._build()
        self.view.idle_changed.connect(self._hold_for_drawing)  # once: the view is kept
        self.load_patient(patient or Patient())

    @property
    def patient(self) -> Patient:
        return self.session.patient

    def _build(self, view: ViewPanel | None = None) -> None:
        """Every widget, action and worker of the window, in the current language (the 3-D
        view kept from before a language switch, if given)."""
        self.tasks = TaskRunner(self)
        self.runner = self.tasks.lane("rows")
        self._surfaces: dict[str, tuple[RowOutcome, dict]] = {}  # key -> (outcome, its RSA)
        # key -> (outcome, the row's measured record, its agreement figures)
        self._measured: dict[str, tuple[RowOutcome, dict, dict]] = {}
        self._measured_drawn: dict[str, tuple] = {}  # key -> (record, mirrored, points)
        self._training_for = None  # the RowOutcome whose training gains are shown or coming
        self._build_form(view)
        self.results = RowResults(self.table, self._context, self.runner,
                                  self.tasks.lane("normal"), self.tasks.lane("estimate"),
                                  Settings(), self)
        self._build_actions()
        self._build_status()
        self._connect()
        self._refresh_row_keys()
        self._chain_tabs()
        self._enter_moves_on = EnterMovesOn(self)
        for edit in self.centralWidget().findChildren(QLineEdit):
            edit.installEventFilter(self._enter_moves_on)

    def _chain_tabs(self) -> None:
        """Tab walks the window as the sheet is read: the header; side, H and the model
        beside it (issue 30: it was skipped after H), which every row is computed with;
        every row's cells; what % is of, Precise and Add row (rarely changed, so not
        between H and the first visit); then the Graphics block, the tabs below it and the
        view. Enter in a cell does the same (EnterMovesOn)."""
        line = self.arm.focus_chain()
        chain = self.header.focus_chain() + line[:3] + self.table.focus_chain() + line[3:] \
            + [self.add_row_button] + self.controls.focus_chain() + [self.compare_tabs]
        for a, b in zip(chain, chain[1:], strict=False):
            QWidget.setTabOrder(a, b)
        if hasattr(self, "_enter_moves_on"):  # a row added later
            for edit in self.table.findChildren(QLineEdit):
                edit.installEventFilter(self._enter_moves_on)

    def _birth_date_done(self) -> None:
        """No visit may be before the birth date: each visit date is checked against it
        (the birth date has read its own text when it was left or picked)."""
        self.table.set_birth(self.header.birth_date.value())

    def _show_title(self) -> None:
        """The window is named after the patient, as the name is typed; while the database
        lacks some of its edits the title says so."""
        name = self.header.name.text().strip()
        title = self.tr("{name} — {title}").format(name=name or self.tr("New patient"),
                                                   title=self._app_title())
        if self.session.problem is not None and self.session.dirty:
            title = self.tr("NOT SAVED — {0}").format(title)
        self.setWindowTitle(title)

    def _app_title(self) -> str:
        return self.tr("AWS — arm-reachable workspace")

    def _build_form(self, view: ViewPanel | None = None) -> None:
        self.header = HeaderForm()
        self.arm = ArmLine()
        self.table = RomTable()
        self.controls = GraphicsControls()
        self.view = view or ViewPanel()
        self.comparison = ComparisonBox()
        self.training = TrainingBox()
        self.surface = SurfaceBox()
        self.measured = MeasuredBox()
        self.editor.attach(self.header, self.arm, self.table)

        header_box = QGroupBox(self.tr("Patient"))
        QVBoxLayout(header_box).addWidget(self.header)

        rom_box = QGroupBox(self.tr("Range of motion measurements"))
        rom = QVBoxLayout(rom_box)
        rom.setSpacing(4)
        top = QHBoxLayout()
        top.addWidget(self.arm, 1)
        self.add_row_button = QPushButton(self.tr("Add row"), objectName="add_row")
        self.add_row_button.setToolTip(self.tr("Add a dated row below the last one (the form "
                                               "scrolls)"))
        top.addWidget(self.add_row_button)
        rom.addLayout(top)
        rom.addWidget(self.table)

        graphics_box = QGroupBox(self.tr("Graphics"))
        QVBoxLayout(graphics_box).addWidget(self.controls)
        self.graphics_box = graphics_box
        # tabs, not a third block: below Graphics there is room for one block at 1400x900
        self.compare_tabs = QTabWidget(objectName="compare_tabs")
        self.compare_tabs.addTab(self.comparison, self.tr("Comparison"))
        self.compare_tabs.addTab(self.training, self.tr("Which motion to train"))
        self.compare_tabs.setTabToolTip(1, self.tr("For the row picked first under Comparison: "
                                                   "the workspace 10° more of each limit would "
                                                   "add"))
        self.compare_tabs.addTab(self.surface, self.tr("RSA"))
        self.compare_tabs.setTabToolTip(2, self.tr(
            "Relative surface area per quadrant (Kurillo et al.), for comparison with "
            "camera-based studies"))
        self.compare_tabs.addTab(self.measured, self.tr("Measured"))
        self.compare_tabs.setTabToolTip(3, self.tr(
            "Measured reach of a row against its calculated workspace (File, Import measured "
            "reach)"))
        blocks = QWidget()
        column = QVBoxLayout(blocks)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(graphics_box)
        column.addWidget(self.compare_tabs)
        column.addStretch(1)
        # every tab's name whole and in sight, in either language (issue 30: "Measured" was
        # scrolled out of the bar, so the tab looked hidden until a file was imported)
        self.compare_tabs.setUsesScrollButtons(False)
        self.compare_tabs.tabBar().setElideMode(Qt.TextElideMode.ElideNone)
        blocks.setFixedWidth(max(BLOCKS_W, self.compare_tabs.tabBar().sizeHint().width() + 4))

        view_frame = QFrame()
        view_frame.setFrameShape(QFrame.Shape.StyledPanel)
        frame_lay = QVBoxLayout(view_frame)
        frame_lay.setContentsMargins(1, 1, 1, 1)
        frame_lay.addWidget(self.view)

        lower = QHBoxLayout()
        lower.addWidget(blocks)
        lower.addWidget(view_frame, 1)

        central = QWidget()
        lay = QVBoxLayout(central)
        lay.setContentsMargins(6, 6, 6, 6)
        lay.addWidget(header_box)
        lay.addWidget(rom_box)
        lay.addLayout(lower, 1)
        self.setCentralWidget(central)  # a rebuild's new form replaces (and deletes) the old
        self.setWindowTitle(self._app_title())

    def _context(self) -> dict:
        """What every row shares: height and side as typed, the patient's measured segment
        lengths (kept from the file; the form has no cells for them)."""
        return {**self.arm.context(), **self.patient.segments_cm}

    def _connect(self) -> None:
        self.add_row_button.clicked.connect(self._add_row)
        self.arm.changed.connect(self._arm_changed)
        self.arm.reference_changed.connect(self._reference_changed)
        self.results.normal_text.connect(self.arm.show_normal)
        self.results.context_errors.connect(self.arm.show_errors)
        self.results.message.connect(lambda m: self.statusBar().showMessage(m, 8000))
        self.results.changed.connect(self._row_changed)
        self.runner.busy_changed.connect(self._show_busy)
        self.runner.busy_changed.connect(self.view.hold)
        self.runner.progress.connect(self._on_progress)
        self.runner.started.connect(lambda key: self._on_progress(key, 0.0))
        self.cancel_button.clicked.connect(self.results.cancel_all)
        self.controls.changed.connect(self._redraw)
        self.controls.view_requested.connect(self.view.set_view)
        self.comparison.picked.connect(self._update_comparison)
        self.comparison.user_picked.connect(self._user_picked)
        self.controls.rows_picked.connect(self._user_picked)
        self.controls.follow_toggled.connect(self._follow_toggled)
        self.table.row_edited.connect(self._follow_sheet)
        self.tasks.lane("compare").finished.connect(self._on_shape_deficit)
        self.comparison.picked.connect(self._update_training)
        self.comparison.picked.connect(self._redraw)  # the target markers follow its row
        train = self.tasks.lane("train")
        train.finished.connect(self._on_training)
        train.partial.connect(self._on_training_partial)
        train.failed.connect(lambda _key, message: self.training.show_failed(message))
        train.progress.connect(lambda _key, f: self.training.show_progress(f))
        self.tasks.lane("rsa").finished.connect(self._on_surface)
        self._hold_for_drawing(self.view.is_idle())  # a kept view may be drawing
        measured = self.tasks.lane("measured")
        measured.finished.connect(self._on_measured)
        measured.refused.connect(lambda _key, message: self._measured_failed(message))
        measured.failed.connect(lambda _key, message: self._measured_failed(message))
        self.table.rows_changed.connect(self._refresh_row_keys)
        self.table.focus_chain_changed.connect(self._chain_tabs)
        self.header.birth_date.editingFinished.connect(self._birth_date_done)
        self.header.birth_date.picked.connect(self._birth_date_done)
        self.header.name.textEdited.connect(lambda *_: self._show_title())
        for typed in (self.table.row_edited, self.header.edited, self.arm.changed):
            typed.connect(lambda *_: self.view.postpone(TYPING_PAUSE_MS))
        for done in (self.table.row_done, self.header.field_done, self.arm.field_done):
            done.connect(self.autosave)

    def load_patient(self, patient: Patient) -> None:
        """Show a patient on the sheet and compute every valid row at once (what the form
        held before must have been saved or let go: see `_may_replace`)."""
        self.results.reset()
        self.tasks.lane("rsa").cancel_all()
        self._surfaces.clear()
        self.tasks.lane("measured").cancel_all()
        self._measured.clear()
        self._measured_drawn.clear()
        self.session.load(patient)
        self.editor.load(patient, self._read_only_reason(patient))
        self._show_save_state()
        self._show_demo_hint()
        self.header.load(patient)
        self.arm.load(patient)
        self.table.set_birth(patient.birth_date)
        self.arm.precise.blockSignals(True)
        self.arm.precise.setChecked(False)
        self.arm.precise.blockSignals(False)
        self.results.settings = self._sheet_settings()
        self.table.set_row_count(len(patient.visits))
        for i, row in enumerate(self.table.visits):
            row.load(patient.visits[i] if i < len(patient.visits) else None)
        self.table.healthy.load(patient.healthy)
        self.results.reference = patient.reference
        self.table.set_reference(self.results.reference_key())
        self._refresh_row_keys()
        self._show_view_choice()
        self._show_read_only()
        self._start_rows()

    def _start_rows(self) -> None:
        """The sheet has been filled: validate and compute every row, show the results."""
        self.table.set_healthy_side(side_text(self.arm.side_value()).lower())
        for row in self.table.rows():
            self.results.row_edited(row)
            self.results.compute_now(row)
        self.results.refresh_normal()
        self._show_title()
        self._results_changed()

    def current_patient(self) -> Patient:
        """The patient document's patient: every edit is in it already (SheetEditor), and
        every field the sheet does not show is as it was loaded."""
        return self.editor.document.patient

    def _replayed(self, target: str) -> None:
        """An undo or redo changed the document and redrew its cells: validate, compute,
        draw and save as after the therapist's own edit."""
        if target == PATIENT:
            self._birth_date_done()
            self.results.reference = self.arm.reference_value()
            self.table.set_reference(self.results.reference_key())
            self._arm_changed()
            self._show_view_choice()
        else:
            row = self.table.row(target)
            self.results.row_edited(row)
            self._update_measured(target)
            self._follow_sheet()
        self._show_title()
        self.session.edited()
        self.autosave()

    def clear_focused_row(self) -> None:
        """Edit ▸ Clear row: the row the cursor is in (its number's menu does the same)."""
        row = self.table.row_with_focus()
        if row is None:
            self.statusBar().showMessage(self.tr("Put the cursor in the row to clear first"),
                                         5000)
            return
        self.editor.clear_row(row.key)

    def _add_row(self) -> None:
        row = self.table.add_row()
        self.table.scroll_to_end()
        row.focus_chain()[0].setFocus()

    def _sheet_settings(self) -> Settings:
        """The settings every row is computed with: the patient's model, and ν = 1 % when
        "Precise" is ticked (the paper's 10 % otherwise)."""
        settings = PRECISE_SETTINGS if self.arm.precise.isChecked() else Settings()
        return settings.with_changes(model=self.arm.model_value())

    def _arm_changed(self) -> None:
        self.results.settings = self._sheet_settings()
        self.table.set_healthy_side(side_text(self.arm.side_value()).lower())
        self.results.refresh_all()

    def closeEvent(self, event) -> None:  # noqa: N802 (Qt's name)
        """Closing never drops unsaved edits: they are saved, or the therapist chooses."""
        if not self._may_replace():
            event.ignore()
            return
        self._retry.stop()
        self._recheck.stop()
        self.report.stop()
        self._stop_work()
        super().closeEvent(event)
