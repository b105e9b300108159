"""Help ▸ About: which AWS this is, what it computes with, and where the patients are.

What a therapist (or whoever supports the clinic) needs on the telephone: the version and the
build id (the same id the report's footer prints, awsapp.build_info), the two kinematic
models and the papers they come from, the data folder with a button that opens it in the
file manager, and where the automatic backups go. The licences of everything AWS ships are
one button away (awsapp.licences).
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import Qt, QUrl
from PySide6.QtGui import QDesktopServices
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QPlainTextEdit,
    QPushButton,
    QSplitter,
    QVBoxLayout,
)

from awsapp import __version__, build_info, licences, paths

PAPER_2004 = ("N. Klopčar, J. Lenarčič, A system for evaluation of human upper extremity, "
              "Informatica 28 (2004)")
PAPER_2007 = ("N. Klopčar, M. Tomšič, J. Lenarčič, A kinematic model of the shoulder complex "
              "to evaluate the arm-reachable workspace, J. Biomech. 40 (2007) 86–91")
"""The two papers the models come from (in /work/shared/papers), cited as published."""


class AboutDialog(QDialog):
    def __init__(self, parent=None, data_folder: Path | None = None,
                 backups: Path | None = None):
        """`backups`: the local database's backup folder, None when the patients are on
        the clinic server (which keeps its own)."""
        super().__init__(parent)
        self.setWindowTitle(self.tr("About AWS"))
        self.data_folder = data_folder or paths.data_dir()
        info = build_info.current()
        lay = QVBoxLayout(self)
        title = QLabel(f"<b>AWS {__version__}</b>", objectName="title")
        lay.addWidget(title)
        lay.addWidget(QLabel(self.tr("The arm-reachable workspace from the shoulder's ranges "
                                     "of motion.")))
        form = QFormLayout()
        self.build = self._value(info.build_id, "build")
        form.addRow(self.tr("Build:"), self.build)
        self.models = self._value(
            self.tr("Simplified model: {0}").format(PAPER_2004) + "\n" +
            self.tr("Shoulder-complex model: {0}").format(PAPER_2007), "models")
        form.addRow(self.tr("Models:"), self.models)
        folder_row = QHBoxLayout()
        self.folder = self._value(str(self.data_folder), "data_folder")
        self.open_folder = QPushButton(self.tr("Open"), objectName="open_folder")
        self.open_folder.clicked.connect(self._open_folder)
        folder_row.addWidget(self.folder, 1)
        folder_row.addWidget(self.open_folder)
        form.addRow(self.tr("Data folder:"), folder_row)
        self.backups = self._value(str(backups) if backups else self.tr(
            "on the clinic server, which makes its own backups"), "backups")
        form.addRow(self.tr("Backups:"), self.backups)
        lay.addLayout(form)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        self.licences_button = buttons.addButton(self.tr("Licences…"),
                                                 QDialogButtonBox.ButtonRole.ActionRole)
        self.licences_button.setObjectName("licences")
        self.licences_button.clicked.connect(self.show_licences)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        self.licence_dialog: LicencesDialog | None = None
        self.setMinimumWidth(640)

    @staticmethod
    def _value(text: str, name: str) -> QLabel:
        label = QLabel(text, objectName=name, wordWrap=True)
        label.setTextFormat(Qt.TextFormat.PlainText)  # a folder's name is not markup
        label.setTextInteractionFlags(label.textInteractionFlags().TextSelectableByMouse)
        return label

    def _open_folder(self) -> None:
        QDesktopServices.openUrl(QUrl.fromLocalFile(str(self.data_folder)))

    def show_licences(self) -> None:
        self.licence_dialog = LicencesDialog(self)
        self.licence_dialog.open()


class LicencesDialog(QDialog):
    """Every licence AWS ships: pick a title on the left, read its text on the right."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Licences of the libraries AWS uses"))
        self.resize(860, 620)
        self.texts = licences.texts()
        splitter = QSplitter(self)
        self.list = QListWidget(objectName="titles")
        self.list.addItems(list(self.texts))
        self.text = QPlainTextEdit(objectName="text", readOnly=True)
        splitter.addWidget(self.list)
        splitter.addWidget(self.text)
        splitter.setSizes([260, 600])
        self.list.currentTextChanged.connect(
            lambda title: self.text.setPlainText(self.texts.get(title, "")))
        lay = QVBoxLayout(self)
        lay.addWidget(splitter)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        self.list.setCurrentRow(0)
