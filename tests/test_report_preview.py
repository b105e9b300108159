"""The report preview dialog: shows every page, prints them, saves a copy."""

from __future__ import annotations

import pytest
from pypdf import PdfReader
from PySide6.QtGui import QDesktopServices
from PySide6.QtPrintSupport import QPrintDialog, QPrinter
from PySide6.QtWidgets import QDialog, QFileDialog, QPushButton

from awsapp.gui.report_preview import ReportPreview

pytest_plugins = ("report_fixtures",)  # the session-wide demo_report fixture


@pytest.fixture
def preview(qtbot, demo_report):
    dialog = ReportPreview(demo_report["path"], suggested_name="V-D-report.pdf")
    qtbot.addWidget(dialog)
    dialog.show()
    return dialog


def test_shows_every_page(preview, demo_report):
    pages = len(PdfReader(str(demo_report["path"])).pages)
    assert preview.document.pageCount() == pages
    assert preview.view.document() is preview.document


def test_print_renders_every_page(preview, demo_report, tmp_path, monkeypatch):
    printer = QPrinter(QPrinter.PrinterMode.HighResolution)
    printer.setOutputFormat(QPrinter.OutputFormat.PdfFormat)
    printer.setOutputFileName(str(tmp_path / "printed.pdf"))
    printer.setResolution(100)
    monkeypatch.setattr(QPrintDialog, "exec", lambda self: QDialog.DialogCode.Accepted)
    assert preview.print_report(printer)
    printed = PdfReader(str(tmp_path / "printed.pdf"))
    assert len(printed.pages) == preview.document.pageCount()
    assert all(page.images for page in printed.pages)  # each page drawn as its image


def test_print_cancelled(preview, monkeypatch, tmp_path):
    printer = QPrinter()
    printer.setOutputFormat(QPrinter.OutputFormat.PdfFormat)
    printer.setOutputFileName(str(tmp_path / "never.pdf"))
    monkeypatch.setattr(QPrintDialog, "exec", lambda self: QDialog.DialogCode.Rejected)
    assert not preview.print_report(printer)
    assert not (tmp_path / "never.pdf").exists()


def test_save_as_pdf_copies_the_report(preview, demo_report, tmp_path, monkeypatch):
    chosen = tmp_path / "copy"  # the suffix is added
    monkeypatch.setattr(QFileDialog, "getSaveFileName",
                        lambda *a, **k: (str(chosen), "PDF (*.pdf)"))
    saved = preview.save_as()
    assert saved == tmp_path / "copy.pdf"
    assert saved.read_bytes() == demo_report["path"].read_bytes()
    # the copy is confirmed with its path and a way to its folder
    box = preview.saved_box
    assert box.isVisible() and str(saved) in box.text()
    assert box.findChild(QPushButton, "open_folder").text() == "Open folder"
    opened = []
    monkeypatch.setattr(QDesktopServices, "openUrl", lambda url: opened.append(url.toLocalFile()))
    box.findChild(QPushButton, "open_folder").click()
    assert opened == [str(tmp_path)]
    box.close()
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: ("", ""))
    assert preview.save_as() is None
