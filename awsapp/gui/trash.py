"""File ▸ Deleted patients…: the trash, where a deleted patient waits to be restored.

A patient deleted in File ▸ Open (or with `awsapp delete ID`) is only marked deleted
(`Database.delete_patient`); here it comes back with everything it held. A conflict copy
not yet settled (moved there before Delete and `awsapp delete` refused one) is marked as
in the patient list; a settled one (the server's version a sync kept when its conflict was
settled) says what restoring it does.
"""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QMessageBox,
    QPushButton,
    QVBoxLayout,
)

from awsapp.records.database import Database
from awsapp.records.store import DatabaseError

from . import i18n
from .patients import conflict_mark


class DeletedPatientsDialog(QDialog):
    """The trash; `restored` lists the ids brought back while it was open."""

    def __init__(self, db: Database, parent=None):
        super().__init__(parent)
        self.db = db
        self.restored: list[int] = []
        self.setWindowTitle(self.tr("Deleted patients"))
        self.resize(520, 420)
        lay = QVBoxLayout(self)
        lay.addWidget(QLabel(self.tr("Deleted patients stay here until they are restored.")))
        self.list = QListWidget(objectName="deleted_list")
        lay.addWidget(self.list, 1)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        self.restore_button = QPushButton(self.tr("Restore"), objectName="restore")
        buttons.addButton(self.restore_button, QDialogButtonBox.ButtonRole.ActionRole)
        lay.addWidget(buttons)
        buttons.rejected.connect(self.reject)
        self.restore_button.clicked.connect(self._restore)
        self.list.itemActivated.connect(lambda *_: self._restore())
        self._fill()

    def _fill(self) -> None:
        self.list.clear()
        try:
            deleted = self.db.list_deleted()
        except DatabaseError as exc:
            QMessageBox.warning(self, self.windowTitle(), i18n.error_text(exc))
            deleted = []
        for s in deleted:
            when = s.deleted_at.astimezone().strftime("%d.%m.%Y %H:%M") if s.deleted_at else ""
            item = QListWidgetItem(self.tr("{name}   {number}   — deleted {when}").format(
                name=s.name or self.tr("(no name)"), number=s.register_number, when=when)
                + ("   " + conflict_mark() if s.conflict_copy else "")
                + ("   " + self.tr("(the clinic's version, kept when the conflict was settled; "
                                   "restored, it becomes a patient of its own)")
                   if s.settled_copy else ""))
            item.setData(Qt.ItemDataRole.UserRole, s.id)
            self.list.addItem(item)
        if self.list.count():
            self.list.setCurrentRow(0)
        self.restore_button.setEnabled(self.list.count() > 0)

    def _restore(self) -> None:
        item = self.list.currentItem()
        if item is None:
            return
        patient_id = int(item.data(Qt.ItemDataRole.UserRole))
        try:
            self.db.restore_patient(patient_id)
        except (DatabaseError, LookupError) as exc:
            QMessageBox.warning(self, self.windowTitle(), i18n.error_text(exc))
        else:
            self.restored.append(patient_id)
        self._fill()
