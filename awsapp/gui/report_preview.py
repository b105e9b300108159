"""Print preview of a report PDF: QtPdf's viewer, the system print dialog, Save as PDF.

The PDF itself comes from awsapp.report.build.build_report (no Qt there); this dialog only
shows it, prints its pages as images at the printer's resolution (capped, to bound memory),
and copies the file where the user wants it.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from PySide6.QtCore import QRect, QSize, Qt, QUrl
from PySide6.QtGui import QDesktopServices, QPainter
from PySide6.QtPdf import QPdfDocument
from PySide6.QtPdfWidgets import QPdfView
from PySide6.QtPrintSupport import QPrintDialog, QPrinter
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFileDialog,
    QMessageBox,
    QPushButton,
    QVBoxLayout,
)

MAX_PRINT_DPI = 300


class ReportPreview(QDialog):
    """Shows `pdf_path`; Print opens the system print dialog, Save as PDF copies the file."""

    def __init__(self, pdf_path, parent=None, suggested_name: str = "report.pdf"):
        super().__init__(parent)
        self.pdf_path = Path(pdf_path)
        self.suggested_name = suggested_name
        self.setWindowTitle(self.tr("Report preview"))
        self.resize(760, 900)

        self.document = QPdfDocument(self)
        self.document.load(str(self.pdf_path))
        self.view = QPdfView(self)
        self.view.setDocument(self.document)
        self.view.setPageMode(QPdfView.PageMode.MultiPage)
        self.view.setZoomMode(QPdfView.ZoomMode.FitToWidth)

        buttons = QDialogButtonBox(self)
        self.print_button = QPushButton(self.tr("&Print…"), self)
        self.save_button = QPushButton(self.tr("&Save as PDF…"), self)
        buttons.addButton(self.print_button, QDialogButtonBox.ButtonRole.ActionRole)
        buttons.addButton(self.save_button, QDialogButtonBox.ButtonRole.ActionRole)
        buttons.addButton(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        self.print_button.clicked.connect(lambda: self.print_report())
        self.save_button.clicked.connect(lambda: self.save_as())

        layout = QVBoxLayout(self)
        layout.addWidget(self.view)
        layout.addWidget(buttons)

    def print_report(self, printer: QPrinter | None = None) -> bool:
        """Ask the system print dialog, then print every page; False if cancelled."""
        printer = printer or QPrinter(QPrinter.PrinterMode.HighResolution)
        printer.setDocName(self.pdf_path.stem)
        dialog = QPrintDialog(printer, self)
        if dialog.exec() != QDialog.DialogCode.Accepted:
            return False
        return self.print_to(printer)

    def print_to(self, printer: QPrinter) -> bool:
        """Render each page at the printer's resolution (at most MAX_PRINT_DPI) and draw it
        centred on the printable area, keeping its proportions."""
        pages = self.document.pageCount()
        if pages <= 0:
            return False
        dpi = min(printer.resolution(), MAX_PRINT_DPI)
        painter = QPainter()
        if not painter.begin(printer):
            QMessageBox.warning(self, self.tr("Print"), self.tr("The printer could not be "
                                                                "started."))
            return False
        try:
            for index in range(pages):
                if index:
                    printer.newPage()
                points = self.document.pagePointSize(index)
                size = QSize(round(points.width() / 72 * dpi), round(points.height() / 72 * dpi))
                image = self.document.render(index, size)
                target = painter.viewport()
                scaled = size.scaled(target.size(), Qt.AspectRatioMode.KeepAspectRatio)
                x = target.x() + (target.width() - scaled.width()) // 2
                y = target.y() + (target.height() - scaled.height()) // 2
                painter.drawImage(QRect(x, y, scaled.width(), scaled.height()), image)
        finally:
            painter.end()
        return True

    def save_as(self) -> Path | None:
        """Copy the report where the user chooses; None if cancelled or it failed."""
        name, _ = QFileDialog.getSaveFileName(self, self.tr("Save report as PDF"),
                                              self.suggested_name, self.tr("PDF (*.pdf)"))
        if not name:
            return None
        target = Path(name)
        if target.suffix.lower() != ".pdf":
            target = target.with_name(target.name + ".pdf")
        try:
            shutil.copyfile(self.pdf_path, target)
        except OSError as exc:
            QMessageBox.warning(self, self.tr("Save as PDF"),
                                self.tr("The report could not be saved: {0}").format(
                                    exc.strerror or exc))
            return None
        self.confirm_saved(target)
        return target

    def confirm_saved(self, target: Path) -> None:
        """Say where the report went, with a button that opens its folder."""
        box = QMessageBox(QMessageBox.Icon.Information, self.tr("Save as PDF"),
                          self.tr("The report was saved as\n{0}").format(target),
                          QMessageBox.StandardButton.Ok, self)
        box.setObjectName("saved_box")
        folder = box.addButton(self.tr("Open folder"), QMessageBox.ButtonRole.ActionRole)
        folder.setObjectName("open_folder")
        folder.clicked.connect(lambda: QDesktopServices.openUrl(
            QUrl.fromLocalFile(str(target.parent))))
        self.saved_box = box
        box.open()
