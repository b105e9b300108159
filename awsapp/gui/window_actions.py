"""The window's menus, toolbar and status bar: every action with its shortcut and what it
does, the demo patient's hint, and the print job's and the dialogs' entry points.

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets and workers, built there."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QElapsedTimer, Qt, QTimer
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import (
    QFrame,
    QLabel,
    QMenuBar,
    QMessageBox,
    QPushButton,
    QSizePolicy,
    QStatusBar,
    QStyle,
    QWidget,
)

from awsapp import paths
from awsapp.records.database import Database
from awsapp.records.demo import DEMO_UUID

from . import i18n
from .help import HelpDialog
from .toolbar_line import toolbar_line


@dataclass(frozen=True)
class WindowAction:
    """One action of the window: `self.<attr>`, its menu text and tip (translated in the
    context "WindowActions"), the window's method it runs ("results.compute_all": of a
    part), its shortcut, its toolbar icon (a QStyle.StandardPixmap name; none: menu only)
    and whether it needs the patient database."""

    attr: str
    text: str
    handler: str
    shortcut: object = ""
    pixmap: str = ""
    tip: str = ""
    needs_database: bool = False


_KEY = QKeySequence.StandardKey
ACTIONS = (
    WindowAction("act_new", QT_TRANSLATE_NOOP("WindowActions", "&New"), "new_patient", _KEY.New,
                 "SP_FileIcon", QT_TRANSLATE_NOOP("WindowActions", "Start a new patient sheet")),
    WindowAction("act_open", QT_TRANSLATE_NOOP("WindowActions", "&Open…"), "open_patient",
                 _KEY.Open, "SP_DialogOpenButton",
                 QT_TRANSLATE_NOOP("WindowActions", "Open a patient"), True),
    WindowAction("act_save", QT_TRANSLATE_NOOP("WindowActions", "&Save"), "save_patient",
                 _KEY.Save, "SP_DialogSaveButton",
                 QT_TRANSLATE_NOOP("WindowActions", "Save the patient on this laptop (also "
                                                    "saved automatically)"), True),
    WindowAction("act_save_file", QT_TRANSLATE_NOOP("WindowActions", "Save as &file…"),
                 "save_patient_file", "Ctrl+Shift+S", "SP_DriveFDIcon",
                 QT_TRANSLATE_NOOP("WindowActions",
                                   "Save the patient as a .aws file for a colleague")),
    WindowAction("act_print", QT_TRANSLATE_NOOP("WindowActions", "&Print…"), "print_report",
                 _KEY.Print, "SP_FileDialogDetailedView",
                 QT_TRANSLATE_NOOP("WindowActions", "Print the patient's report")),
    WindowAction("act_compute", QT_TRANSLATE_NOOP("WindowActions", "&Compute all"),
                 "results.compute_all", "F5", "SP_BrowserReload",
                 QT_TRANSLATE_NOOP("WindowActions", "Compute every complete row now")),
    WindowAction("act_help", QT_TRANSLATE_NOOP("WindowActions", "&User guide"), "show_help",
                 _KEY.HelpContents, "SP_DialogHelpButton",
                 QT_TRANSLATE_NOOP("WindowActions", "The user guide")),
    WindowAction("act_about", QT_TRANSLATE_NOOP("WindowActions", "&About AWS"), "show_about",
                 "", "SP_MessageBoxInformation",
                 QT_TRANSLATE_NOOP("WindowActions",
                                   "Version, build, models, data folder and licences")),
    WindowAction("act_exit", QT_TRANSLATE_NOOP("WindowActions", "E&xit"), "close", "Ctrl+Q",
                 "SP_DialogCloseButton", QT_TRANSLATE_NOOP("WindowActions", "Close AWS")),
    WindowAction("act_trash", QT_TRANSLATE_NOOP("WindowActions", "&Deleted patients…"),
                 "show_deleted", tip=QT_TRANSLATE_NOOP(
                     "WindowActions", "Patients moved to the trash, to restore them"),
                 needs_database=True),
    WindowAction("act_sync", QT_TRANSLATE_NOOP("WindowActions", "S&ynchronise with clinic…"),
                 "show_sync", tip=QT_TRANSLATE_NOOP(
                     "WindowActions", "Send this laptop's changes to the clinic's server and "
                                      "receive everyone else's"), needs_database=True),
    WindowAction("act_cohort", QT_TRANSLATE_NOOP("WindowActions", "C&ohort…"), "show_cohort",
                 tip=QT_TRANSLATE_NOOP("WindowActions", "All patients at once: volumes over "
                                                        "time, filters, exports")),
    WindowAction("act_import_measured",
                 QT_TRANSLATE_NOOP("WindowActions", "Import &measured reach…"),
                 "import_measured_reach", tip=QT_TRANSLATE_NOOP(
                     "WindowActions", "Add a motion-capture recording or a traced outline "
                                      "(C3D, TRC, CSV) to a row")),
    WindowAction("act_clear_row", QT_TRANSLATE_NOOP("WindowActions", "C&lear row"),
                 "clear_focused_row", tip=QT_TRANSLATE_NOOP(
                     "WindowActions", "Empty every cell of the row the cursor is in (Undo "
                                      "brings it back)")),
    WindowAction("act_demo", QT_TRANSLATE_NOOP("WindowActions", "Open the &demo patient"),
                 "open_demo"),
)
"""The window's actions, the menus' and the toolbar's, in one table."""


def _handler(window, path: str):
    """The window's method named by a WindowAction (looked up when triggered: a language
    switch builds the parts again)."""
    def run(*_args) -> None:
        target = window
        for name in path.split("."):
            target = getattr(target, name)
        target()

    return run


class WindowActions:
    def _build_demo_hint(self) -> QFrame:
        """A line beside the toolbar's buttons while the demo patient is shown, until it is
        closed."""
        close = QPushButton("×", objectName="demo_hint_close")
        close.setFlat(True)
        close.setFixedWidth(24)
        close.setToolTip(self.tr("Hide this line"))
        close.clicked.connect(self._dismiss_demo_hint)
        self.demo_hint = toolbar_line("demo_hint", "#fff4ce", "#e0c060", self.tr(
            "This is the demo patient of the 2004 paper. File ▸ New starts a real one."), close)
        return self.demo_hint

    def _dismiss_demo_hint(self) -> None:
        self._demo_hint_dismissed = True
        self._show_demo_hint()

    def _show_demo_hint(self) -> None:
        self.demo_hint_action.setVisible(self.patient.uuid == DEMO_UUID and
                                         not self._demo_hint_dismissed)

    def _build_actions(self) -> None:
        """Every action of the ACTIONS table as `self.<attr>`, then undo/redo and the
        languages."""
        self._actions = []
        for spec in ACTIONS:
            act = self._action(spec)
            setattr(self, spec.attr, act)
            self._actions.append(act)
        self.act_undo = self.editor.undo.createUndoAction(self, self.tr("&Undo"))
        self.act_undo.setShortcut(QKeySequence.StandardKey.Undo)
        self.act_redo = self.editor.undo.createRedoAction(self, self.tr("&Redo"))
        self.act_redo.setShortcuts([QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")])
        self._actions += [self.act_undo, self.act_redo]
        if self.report.is_running():  # a rebuild while a report is being made
            self.act_print.setEnabled(False)
        self.language_actions = QActionGroup(self)
        for lang, name in i18n.LANGUAGES.items():
            act = QAction(name, self.language_actions, checkable=True,
                          checked=lang == i18n.current(), objectName=f"language_{lang}")
            # after the menu's own signal: the switch replaces the menu bar
            act.triggered.connect(lambda _=False, lang=lang: QTimer.singleShot(
                0, lambda: self.set_language(lang)))
        self._actions.append(self.language_actions)

        menu = QMenuBar(self)
        self.setMenuBar(menu)  # a rebuild's new menu bar replaces (and deletes) the old
        file_menu = menu.addMenu(self.tr("&File"))
        for act in (self.act_new, self.act_open, self.act_save, self.act_save_file,
                    self.act_print):
            file_menu.addAction(act)
        file_menu.addAction(self.act_import_measured)
        file_menu.addSeparator()
        file_menu.addAction(self.act_sync)
        file_menu.addAction(self.act_trash)
        file_menu.addAction(self.act_cohort)
        file_menu.addAction(self.act_demo)
        file_menu.addSeparator()
        file_menu.addAction(self.act_exit)
        edit_menu = menu.addMenu(self.tr("&Edit"))
        edit_menu.addAction(self.act_undo)
        edit_menu.addAction(self.act_redo)
        edit_menu.addSeparator()
        edit_menu.addAction(self.act_clear_row)
        menu.addMenu(self.tr("&Compute")).addAction(self.act_compute)
        language_menu = menu.addMenu(self.tr("&Language"))
        language_menu.addActions(self.language_actions.actions())
        help_menu = menu.addMenu(self.tr("&Help"))
        help_menu.addAction(self.act_help)
        help_menu.addAction(self.act_about)

        bar = self.addToolBar(self.tr("Main"))
        self._toolbar = bar
        bar.setObjectName("main_toolbar")
        bar.setMovable(False)
        bar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        for act in (self.act_new, self.act_open, self.act_save, self.act_print, self.act_help,
                    self.act_exit):
            bar.addAction(act)
        spacer = QWidget()
        spacer.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Preferred)
        bar.addWidget(spacer)
        # in the toolbar, it takes no room from the sheet; a toolbar shows or hides a widget
        # through its action
        self.demo_hint_action = bar.addWidget(self._build_demo_hint())
        self.read_only_hint_action = bar.addWidget(self._build_read_only_hint())
        self.unchecked_hint_action = bar.addWidget(self._build_unchecked_hint())

    def _action(self, spec: WindowAction) -> QAction:
        """One action of the table: its text, tip and shortcut in the interface language,
        disabled with the reason when it needs the database and there is none."""
        tip = QCoreApplication.translate("WindowActions", spec.tip)
        act = QAction(QCoreApplication.translate("WindowActions", spec.text), self)
        act.setStatusTip(tip)
        if spec.pixmap:
            act.setIcon(self.style().standardIcon(getattr(QStyle.StandardPixmap, spec.pixmap)))
            keys = QKeySequence(spec.shortcut).toString(QKeySequence.SequenceFormat.NativeText)
            act.setToolTip(f"{tip} ({keys})" if keys else tip)
        if spec.shortcut:
            act.setShortcut(spec.shortcut)
        act.triggered.connect(_handler(self, spec.handler))
        if spec.needs_database and self.db is None:
            act.setEnabled(False)
            act.setToolTip(self.tr("The patient database could not be opened (see the status "
                                   "bar)"))
        return act

    def _build_status(self) -> None:
        status = QStatusBar(self)
        self.setStatusBar(status)
        # A label rather than a QProgressBar: QProgressBar.setValue repaints synchronously,
        # and every repaint recomposes the whole window with its OpenGL 3-D view.
        self.progress = QLabel(objectName="progress")
        self.progress.setMinimumWidth(200)
        self.cancel_button = QPushButton(self.tr("Cancel"), objectName="cancel")
        self.cancel_button.setToolTip(self.tr("Stop the computations that are running (Esc)"))
        self.cancel_button.setShortcut(QKeySequence("Esc"))
        # a failed save stays in sight until a retry succeeds (a message would time out)
        self.save_warning = QLabel(objectName="save_warning")
        self.save_warning.setStyleSheet("QLabel { color: white; background: #b00020; "
                                        "padding: 1px 6px; border-radius: 3px; }")
        self.save_warning.setVisible(False)
        status.addPermanentWidget(self.save_warning)
        status.addPermanentWidget(self.progress)
        status.addPermanentWidget(self.cancel_button)
        self._show_busy(False)
        self._progress: dict[str, float] = {}
        self._progress_clock = QElapsedTimer()

    def print_report(self) -> None:
        """The single place where the PDF report is made (awsapp.report, issue 7), by a
        separate process (`report_job.ReportJob`)."""
        if self.report.is_running():
            return
        patient = self.current_patient()
        self._report_name = (patient.name or self.tr("patient")).replace(" ", "_") \
            .strip(".") + self.tr("-report") + ".pdf"
        if self.report.start(patient, self.results.settings, i18n.current()):
            self.act_print.setEnabled(False)
            self.statusBar().showMessage(self.tr("Making the report…"))

    def _report_progress(self, share: float) -> None:
        self.statusBar().showMessage(self.tr("Making the report… {0} %").format(
            i18n.number(100 * share, ".0f")))

    def _report_failed(self, reason: str) -> None:
        """No report: say why, and let Print be used again."""
        self.act_print.setEnabled(True)
        self.statusBar().clearMessage()
        QMessageBox.warning(self, self.tr("Print"), self.tr(
            "The report could not be made: {0}").format(reason))

    def _report_done(self, pdf: str) -> None:
        self.act_print.setEnabled(True)
        self.statusBar().showMessage(self.tr("Report ready"), 3000)
        self.report_ready.emit(pdf)
        from .report_preview import ReportPreview

        self._preview = ReportPreview(Path(pdf), self, suggested_name=self._report_name)
        self._preview.finished.connect(lambda _result: self.report.finish())
        self._preview.open()

    def show_help(self) -> None:
        HelpDialog(self).exec()

    def show_about(self) -> None:
        from .about import AboutDialog

        if isinstance(self.db, Database):
            backups = self.db.backup_dir
        else:  # the clinic server keeps its own backups; no database: where they would be
            backups = None if self.db is not None else paths.data_dir() / "backups"
        if getattr(self, "about", None) is not None:
            self.about.deleteLater()  # the one opened before
        self.about = AboutDialog(self, backups=backups)
        self.about.open()
