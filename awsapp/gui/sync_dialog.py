"""File ▸ Synchronise with clinic…: push this laptop's changes to the clinic's server and
pull everyone else's (`awsapp.records.sync`), with progress and Cancel; then settle the
patients changed on both sides (`awsapp.records.sync_conflicts`), choosing or merging
their visits, with every field of both versions side by side
(awsapp.records.conflict_fields). The patients a sync had to skip are listed with one
line why (the sync log), until a sync takes them.

The sync runs in the window's "sync" lane (a worker thread): the window stays usable, and
a patient pulled while it is open meets the form's next save as a save made elsewhere.
The server target is kept in the preferences; its password never is (libpq reads
~/.pgpass or PGPASSFILE).
"""

from __future__ import annotations

import threading

from PySide6.QtCore import QCoreApplication, Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView,
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QPushButton,
    QRadioButton,
    QScrollArea,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from awsapp import preferences
from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.dates import show
from awsapp.records.patient import SHEET_LABELS, Patient, Visit
from awsapp.records.store import DatabaseError

from . import i18n
from .i18n import number
from .tasks import Lane, Refused

SERVER_KEY = "clinic_server"


def _address_problem(target: str) -> str:
    """Why a server address must not be used (it holds a password), or ""."""
    from awsapp.records.storage import is_server_target

    if not is_server_target(target):
        return ""
    from awsapp.records.server import conninfo

    try:
        conninfo(target)
    except DatabaseError as exc:
        return str(exc)
    return ""


def synchronise(state, laptop: Database, target: str, stop: threading.Event):
    """Task: one sync of the laptop with the server `target` (its SyncSummary, with the one
    line that stopped it early, if any); a server that cannot be reached is the one line the
    therapist reads (Refused). `stop` ends it between two patients with its summary (the
    lane's own cancel drops the answer, for a dialog that closed)."""
    from awsapp.records.sync import open_server, server_key, sync

    try:
        server = open_server(target)
    except DatabaseError as exc:
        raise Refused(str(exc)) from None
    try:
        return sync(laptop, server, server_key=server_key(target),
                    progress=state.set_progress,
                    cancel=lambda: stop.is_set() or state.is_interruption_requested())
    finally:
        server.close()


class SyncDialog(QDialog):
    """The server, Start and Cancel, how far it is, what it did; conflicts to settle."""

    synced = Signal(object)  # the SyncSummary of a finished sync

    def __init__(self, laptop: Database, lane: Lane, parent=None):
        super().__init__(parent)
        self.laptop, self.lane = laptop, lane
        self._cancel_event = threading.Event()
        self._conflict_count = 0
        self.setWindowTitle(self.tr("Synchronise with clinic"))
        self.resize(560, 240)
        lay = QVBoxLayout(self)
        row = QHBoxLayout()
        row.addWidget(QLabel(self.tr("Clinic server:")))
        self.server = QLineEdit(objectName="sync_server")
        self.server.setPlaceholderText("postgresql://server.clinic/aws  or  service=aws")
        self.server.setToolTip(self.tr("A PostgreSQL URL or service name; the password comes "
                                       "from ~/.pgpass, never from here"))
        self.server.setText(str(preferences.get(SERVER_KEY, "") or ""))
        row.addWidget(self.server, 1)
        lay.addLayout(row)
        self.status = QLabel(objectName="sync_status")
        self.status.setWordWrap(True)
        lay.addWidget(self.status, 1)
        self.skipped = QLabel(objectName="sync_skipped")
        self.skipped.setWordWrap(True)
        self.skipped.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        lay.addWidget(self.skipped)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        self.start_button = QPushButton(self.tr("Synchronise"), objectName="sync_start")
        self.start_button.setDefault(True)
        self.cancel_button = QPushButton(self.tr("Cancel"), objectName="sync_cancel")
        self.conflicts_button = QPushButton(self.tr("Settle conflicts…"),
                                            objectName="sync_conflicts")
        for button in (self.start_button, self.cancel_button, self.conflicts_button):
            buttons.addButton(button, QDialogButtonBox.ButtonRole.ActionRole)
        lay.addWidget(buttons)
        buttons.rejected.connect(self.reject)
        self.start_button.clicked.connect(self.start)
        self.cancel_button.clicked.connect(self._cancel)
        self.conflicts_button.clicked.connect(self.settle_conflicts)
        lane.progress.connect(self._on_progress)
        lane.finished.connect(self._on_finished)
        lane.refused.connect(self._on_refused)
        lane.failed.connect(self._on_refused)
        lane.cancelled.connect(self._on_cancelled)
        self._show_running(False)
        self._show_conflicts()
        self._show_skipped()

    def start(self) -> None:
        target = self.server.text().strip()
        if not target:
            self.status.setText(self.tr("Type the clinic server first."))
            return
        problem = _address_problem(target)
        if problem:  # a password in the address: never kept, never sent
            self._on_refused("sync", problem)
            return
        try:
            preferences.put(SERVER_KEY, target)
        except OSError:
            pass  # not kept for next time; the sync itself does not need it
        self.status.setText(self.tr("Synchronising…"))
        self._show_running(True)
        self._cancel_event = threading.Event()
        self.lane.start("sync", synchronise, self.laptop, target, self._cancel_event)

    def _cancel(self) -> None:
        """Ask the sync to stop between two patients; its summary says how far it came."""
        self._cancel_event.set()
        self.status.setText(self.tr("Stopping after this patient…"))

    def _show_running(self, running: bool) -> None:
        self.start_button.setEnabled(not running)
        self.server.setEnabled(not running)
        self.cancel_button.setVisible(running)
        self.conflicts_button.setEnabled(not running and self._conflict_count > 0)

    def _on_progress(self, _key, share: float) -> None:
        self.status.setText(self.tr("Synchronising… {0} %").format(number(100 * share, ".0f")))

    def _on_finished(self, _key, summary) -> None:
        self._show_running(False)
        done = self.tr("{pushed} sent, {pulled} received, {merged} merged, {conflicts} "
                       "changed on both sides.").format(
            pushed=summary.pushed, pulled=summary.pulled, merged=summary.merged,
            conflicts=summary.conflicts)
        if summary.skipped:
            done += " " + self.tr("{0} skipped (listed below).").format(len(summary.skipped))
        if summary.error:
            text = self.tr("Stopped early: {0} So far: {1} The next synchronisation goes on "
                           "from there; this laptop keeps working.").format(summary.error, done)
        elif summary.cancelled:
            text = self.tr("Cancelled. So far: {0} The next synchronisation goes on from "
                           "there.").format(done)
        else:
            text = self.tr("Done: {0}").format(done)
        self.status.setText(text)
        self._show_conflicts()
        self._show_skipped()
        self.synced.emit(summary)

    def _on_refused(self, _key, message: str) -> None:
        self._show_running(False)
        self.status.setText(self.tr("Not synchronised: {0} This laptop keeps working; "
                                    "nothing was lost.").format(message))

    def _on_cancelled(self, _key) -> None:
        """The dialog closed or Cancel came before the task began."""
        self._show_running(False)
        self.status.setText(self.tr("Cancelled."))

    def _show_conflicts(self) -> None:
        from awsapp.records.sync_conflicts import conflicts

        try:
            count = len(conflicts(self.laptop))
        except DatabaseError:
            count = 0
        self._conflict_count = count
        self.conflicts_button.setEnabled(count > 0 and not self.lane.is_running("sync"))
        self.conflicts_button.setText(self.tr("Settle conflicts… ({0})").format(count)
                                      if count else self.tr("Settle conflicts…"))

    def _show_skipped(self) -> None:
        """The sync log: each patient a sync could not take, with why; the next sync tries
        them again."""
        from awsapp.records.sync import skipped

        try:
            lines = skipped(self.laptop)
        except DatabaseError:
            lines = []
        if not lines:
            self.skipped.setText("")
            return
        self.skipped.setText(self.tr("Skipped, tried again by each synchronisation:") + "\n" +
                             "\n".join(f"{name}: {reason}" for name, reason, _at in lines))

    def settle_conflicts(self) -> None:
        """One dialog per patient changed on both sides, until they are settled or the
        therapist stops."""
        from awsapp.records.sync_conflicts import conflicts, resolve_conflict

        for original_id, other_id in conflicts(self.laptop):
            try:
                mine = self.laptop.load_patient(original_id)
                theirs = self.laptop.load_patient(other_id)
            except (DatabaseError, LookupError) as exc:
                QMessageBox.warning(self, self.windowTitle(), i18n.error_text(exc))
                return
            dialog = ConflictDialog(mine, theirs, self)
            if dialog.exec() != QDialog.DialogCode.Accepted:
                break
            try:
                resolve_conflict(self.laptop, mine.uuid, dialog.chosen())
            except DatabaseError as exc:
                QMessageBox.warning(self, self.windowTitle(), i18n.error_text(exc))
                return
        self._show_conflicts()

    def done(self, result: int) -> None:  # noqa: D401 (Qt's name)
        """Closing the dialog while a sync runs cancels it (it stops between patients)."""
        self.lane.cancel("sync")
        super().done(result)


def _visit_text(visit: Visit) -> str:
    day = show(visit.date) if visit.date else "—"
    values = ", ".join(f"{SHEET_LABELS[k]} {number(v, 'g')}"
                       for k, v in visit.rom_values().items() if v is not None)
    typed = ", ".join(f"{SHEET_LABELS.get(k, k)} »{t}«" for k, t in visit.typed.items())
    return "  ".join(p for p in (day, values, typed) if p)


def _same_visit(a: Visit, b: Visit) -> bool:
    return aws_file._visit_dict(a, "a") == aws_file._visit_dict(b, "b")


class ConflictDialog(QDialog):
    """One patient changed on this laptop and on the server: every field of both versions
    side by side with the differences marked, then whose header, settings and healthy row
    to keep, and which visits (every visit of either version, each once, ticked)."""

    def __init__(self, mine: Patient, theirs: Patient, parent=None):
        super().__init__(parent)
        self.mine, self.theirs = mine, theirs
        self.setWindowTitle(self.tr("Changed on both sides: {0}").format(
            mine.name or self.tr("(no name)")))
        lay = QVBoxLayout(self)
        lay.addWidget(QLabel(self.tr("This patient was changed on this laptop and at the "
                                     "clinic since the last synchronisation. Choose what to "
                                     "keep; the clinic's version then stays in the trash.")))
        lay.addWidget(self._field_table(), 1)
        header = QGroupBox(self.tr("Patient's header, settings and healthy row"))
        grid = QGridLayout(header)
        self.keep_mine = QRadioButton(self.tr("This laptop's"), objectName="keep_mine")
        self.keep_theirs = QRadioButton(self.tr("The clinic's"), objectName="keep_theirs")
        self.keep_mine.setChecked(True)
        grid.addWidget(self.keep_mine, 0, 0)
        grid.addWidget(QLabel(self._header_text(mine)), 0, 1)
        grid.addWidget(self.keep_theirs, 1, 0)
        grid.addWidget(QLabel(self._header_text(theirs)), 1, 1)
        lay.addWidget(header)
        visits = QGroupBox(self.tr("Visits to keep"))
        column = QVBoxLayout(visits)
        self.visit_boxes: list[tuple[QCheckBox, Visit]] = []
        for visit, where in self._all_visits():
            box = QCheckBox(f"{_visit_text(visit)}   ({where})", checked=True)
            self.visit_boxes.append((box, visit))
            column.addWidget(box)
        scroll = QScrollArea(widgetResizable=True)
        scroll.setWidget(visits)
        lay.addWidget(scroll)
        self.resize(820, 640)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok |
                                   QDialogButtonBox.StandardButton.Cancel)
        buttons.button(QDialogButtonBox.StandardButton.Ok).setText(self.tr("Keep this"))
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)

    def _field_table(self) -> QWidget:
        """Every field of both versions (conflict_fields), one line each; a line whose
        values differ is marked ≠, bold, on a tinted background."""
        from awsapp.records.conflict_fields import CONTEXT, field_lines

        def tr(text: str) -> str:
            return QCoreApplication.translate(CONTEXT, text)

        lines = field_lines(self.mine, self.theirs)
        table = QTableWidget(len(lines), 4, objectName="conflict_fields")
        table.setHorizontalHeaderLabels(["", self.tr("Field"), self.tr("This laptop"),
                                         self.tr("The clinic")])
        table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        table.verticalHeader().setVisible(False)
        tint = QBrush(QColor(255, 236, 179))
        for row, line in enumerate(lines):
            where = tr(line.section).format(line.row)
            cells = ["≠" if line.differs else "", f"{where}: {tr(line.label)}",
                     line.mine, line.theirs]
            for col, text in enumerate(cells):
                item = QTableWidgetItem(text)
                item.setToolTip(text)
                if line.differs:
                    font = item.font()
                    font.setBold(True)
                    item.setFont(font)
                    item.setBackground(tint)
                table.setItem(row, col, item)
        table.resizeColumnsToContents()
        table.horizontalHeader().setStretchLastSection(True)
        self.field_table = table
        return table

    def _header_text(self, p: Patient) -> str:
        born = show(p.birth_date) if p.birth_date else "—"
        height = number(p.height_cm, "g") if p.height_cm is not None else "—"
        return self.tr("{name}, born {born}, {number}, {diagnosis}; H = {height} cm").format(
            name=p.name, born=born, number=p.register_number or "—",
            diagnosis=p.diagnosis or "—", height=height)

    def _all_visits(self) -> list[tuple[Visit, str]]:
        """Every visit of both versions once, by date, saying where it is."""
        out: list[tuple[Visit, str]] = []
        for visit in self.mine.visits:
            both = any(_same_visit(visit, v) for v in self.theirs.visits)
            out.append((visit, self.tr("both") if both else self.tr("this laptop")))
        for visit in self.theirs.visits:
            if not any(_same_visit(visit, v) for v in self.mine.visits):
                out.append((visit, self.tr("the clinic")))
        return sorted(out, key=lambda item: (item[0].date is None, item[0].date or 0))

    def chosen(self) -> Patient:
        """The version to keep: the ticked header's patient with the ticked visits."""
        base = self.mine if self.keep_mine.isChecked() else self.theirs
        kept = aws_file.from_document({"format": aws_file.FORMAT, "version": aws_file.VERSION,
                                       "patient": aws_file.patient_dict(base)})
        kept.visits = [v for box, v in self.visit_boxes if box.isChecked()]
        kept.id, kept.revision = self.mine.id, self.mine.revision
        kept.uuid = self.mine.uuid
        return kept

