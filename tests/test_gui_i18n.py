"""English and Slovenian: every visible string of the window and its dialogs, the
translation files, switching language without losing what is typed, translated messages."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from PySide6.QtCore import QAbstractListModel, QModelIndex, Qt
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractItemView,
    QComboBox,
    QGroupBox,
    QLabel,
    QLineEdit,
    QMainWindow,
    QMenu,
    QTabWidget,
    QToolBar,
    QWidget,
)

from awsapp import preferences
from awsapp.engine.inputs import InputError, parse_sheet
from awsapp.gui import i18n
from awsapp.paths import resource
from awsapp.records.demo import demo_patient
from tests.gui_support import (
    WAIT_MS,
    close_window,
    focus,
    make_window,
    sheet_fields,
    type_row,
)

ROOT = Path(__file__).resolve().parent.parent
TS = resource("i18n", "awsapp_sl.ts")
QM = resource("i18n", "awsapp_sl.qm")
TRAIN_MS = 240_000

SAME_IN_BOTH = {
    "AWS": "the program's name",
    "English": "each language is named in that language in the Language menu",
    "Slovenščina": "each language is named in that language in the Language menu",
    "H =": "the sheet's symbol for body height, used in Slovenian too",
    "cm": "unit",
    "Fl.": "sheet abbreviation of (ante)fleksija, the same in Slovenian",
    "Abd.": "sheet abbreviation of abdukcija, the same in Slovenian",
    "Add.": "sheet abbreviation of addukcija, the same in Slovenian",
    "{name} — {title}": "only arranges two translated parts",
    "RSA": "the literature's abbreviation of relative surface area (Kurillo et al.)",
    "Fr.": "the Measured tab's abbreviation of frontal (frontalna), the same in Slovenian",
    "Sag.": "the Measured tab's abbreviation of sagittal (sagitalna), the same in Slovenian",
    "Hor.": "the Measured tab's abbreviation of horizontal (horizontalna), the same in "
            "Slovenian",
    "V / H³": "the cohort table's formula of the volume normalised by height",
    "± (dm³)": "the cohort table's error column: the sheet's sign and unit",
}
"""Messages whose Slovenian text is the English one, each with the reason."""

SAME_PATTERNS = {
    r"V(\d+|h|n)": "row names V1, V2, ..., Vh, Vn, as on the sheet",
    r"Q[1-4]": "the quadrants' names in the literature (Kurillo et al.)",
    r"V(\d+|h) / V(\d+|h) = \d+ %": "the ratio of two rows: row names and a whole number",
    r"V(\d+|h)  \d{1,2}\.\d{1,2}\.\d{4}": "a row's legend in the 3-D view: name and date",
    r"V\. D\.|DEMO-2004": "patient data of the demo patient",
}
"""Shown strings that are the same in both languages although not messages of the .ts."""

DATE = re.compile(r"\b\d{1,2}\.\d{1,2}\.\d{2,4}\b")
LETTERS = re.compile(r"[^\W\d_]")
PLACEHOLDER = re.compile(r"\{[^}]*\}|%n")


def messages() -> list[tuple[str, str, ET.Element]]:
    """(context, source, translation element) of every message of the .ts."""
    root = ET.parse(TS).getroot()
    return [(ctx.findtext("name"), m.findtext("source"), m.find("translation"))
            for ctx in root.iter("context") for m in ctx.iter("message")]


def fragments(text: str) -> list[str]:
    """The literal pieces of a message between its placeholders that contain a word."""
    pieces = (p.replace("&", "").strip() for p in PLACEHOLDER.split(text))
    return [p for p in pieces if re.search(r"[^\W\d_]{3,}", p)]


def only_in(source: str, other: str) -> list[str]:
    """Pieces of `source` that its counterpart `other` does not contain."""
    return [f for f in fragments(source) if f not in other.replace("&", "")]


def shown_strings(root: QWidget) -> set[str]:
    """Every string a user can see in `root` and its children: texts, titles, tooltips,
    status tips, placeholders, tab texts, combo and list items, actions, menus."""
    found: list[str] = []
    for w in [root, *root.findChildren(QWidget)]:
        if w.isWindow():
            found.append(w.windowTitle())
        found += [w.toolTip(), w.statusTip(), w.whatsThis()]
        if isinstance(w, (QLabel, QAbstractButton)):
            found.append(w.text())
        if isinstance(w, QGroupBox):
            found.append(w.title())
        if isinstance(w, QTabWidget):
            for i in range(w.count()):
                found += [w.tabText(i), w.tabToolTip(i)]
        if isinstance(w, QLineEdit):
            found.append(w.placeholderText())
        if isinstance(w, QComboBox):
            found += [w.itemText(i) for i in range(w.count())]
        if isinstance(w, QAbstractItemView):  # lists and tables: headers and cells
            found += item_texts(w.model())
        if isinstance(w, (QMenu, QToolBar)):
            found += [w.title() if isinstance(w, QMenu) else w.windowTitle()]
    for act in root.findChildren(QAction):
        found += [act.text(), act.toolTip(), act.statusTip(), act.iconText()]
    if isinstance(root, QMainWindow):
        found.append(root.statusBar().currentMessage())
        found += root.view.drawn_labels  # the legend of the 3-D view and its target labels
        found += list(root.view.target_names().values())
    return {s.replace("&", "") for s in found if s and LETTERS.search(s)}


def item_texts(model) -> list[str]:
    """Header texts and tooltips and the cells of an item model."""
    found = []
    root = QModelIndex()
    columns = 1 if isinstance(model, QAbstractListModel) else model.columnCount(root)
    for orientation, count in ((Qt.Orientation.Horizontal, columns),
                               (Qt.Orientation.Vertical, model.rowCount(root))):
        for i in range(count):
            for role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.ToolTipRole):
                found.append(model.headerData(i, orientation, role))
    for r in range(model.rowCount(root)):
        for c in range(columns):
            found.append(model.data(model.index(r, c)))
    return [f for f in found if isinstance(f, str)]


def same_is_allowed(text: str) -> bool:
    return text in SAME_IN_BOTH or any(re.fullmatch(p, text) for p in SAME_PATTERNS)


@pytest.fixture
def language():
    """Switch the application's language for one test; English again afterwards."""
    yield i18n.install
    i18n.install("en")


def settle(qtbot, w) -> None:
    """Wait until the demo patient's rows, comparison, training box and figure are shown."""
    qtbot.waitUntil(lambda: all(w.results.outcome(k) for k in ("V1", "V2", "V3", "Vh")),
                    timeout=WAIT_MS)
    qtbot.waitUntil(lambda: len(w.training.gain_lines()) == 3 and bool(w.training.reach_text()),
                    timeout=TRAIN_MS)
    qtbot.waitUntil(lambda: "\n" in w.comparison.deficit.text(), timeout=WAIT_MS)
    qtbot.waitUntil(lambda: {"V1", "V2", "V3", "Vh"} <= set(w.surface.values()), timeout=WAIT_MS)
    qtbot.waitUntil(lambda: w.view.is_idle() and bool(w.view.drawn_labels), timeout=WAIT_MS)


def dialogs_strings(qtbot, w, pdf: Path) -> set[str]:
    """What the patients dialog, the user guide and the report preview show."""
    from awsapp.gui.help import HelpDialog
    from awsapp.gui.patients import PatientListDialog
    from awsapp.gui.report_preview import ReportPreview

    found: set[str] = set()
    for dialog in (PatientListDialog(w.db, w), HelpDialog(w), ReportPreview(pdf, w)):
        dialog.show()
        qtbot.waitExposed(dialog)
        found |= shown_strings(dialog)
        dialog.close()
        dialog.deleteLater()  # else the window's walk would meet it again
    qtbot.wait(10)
    return found


def small_pdf(path: Path) -> Path:
    from reportlab.pdfgen import canvas

    pdf = canvas.Canvas(str(path))
    pdf.drawString(100, 700, "report")
    pdf.save()
    return path


def test_every_shown_string_is_translated_and_none_leaks_into_the_other_language(
        qtbot, language, tmp_path):
    from awsapp.records.database import Database

    db = Database()
    db.save_patient(demo_patient())
    pdf = small_pdf(tmp_path / "report.pdf")
    w = make_window(qtbot, demo_patient(), db=db)
    try:
        settle(qtbot, w)
        english = shown_strings(w) | dialogs_strings(qtbot, w, pdf)
        w.set_language("sl")
        assert i18n.current() == "sl"
        settle(qtbot, w)
        slovenian = shown_strings(w) | dialogs_strings(qtbot, w, pdf)
        rsa = w.surface.values()
    finally:
        close_window(w)
        db.close()

    # nothing stays English in Slovenian, unless it reads the same in both (listed above)
    assert sorted(s for s in english & slovenian if not same_is_allowed(s)) == []
    assert not any(s.startswith("Open a patient") for s in slovenian)  # no stale dialog
    pairs = [(src, tr.text or "") for _ctx, src, tr in messages()]
    english_only = {f for src, sl in pairs for f in only_in(src, sl)}
    slovenian_only = {f for src, sl in pairs for f in only_in(sl, src)}

    def leaks(shown: set[str], words: set[str]) -> list[tuple[str, str]]:
        return [(f, s) for s in shown for f in words
                if re.search(rf"(?<!\w){re.escape(f)}(?!\w)", s)]

    assert leaks(slovenian, english_only) == []
    assert leaks(english, slovenian_only) == []
    # Slovenian writes a decimal comma; English has no Slovenian letters but the language name
    assert [s for s in slovenian if re.search(r"\d\.\d", DATE.sub("", s))] == []
    assert [s for s in english if re.search("[čšžČŠŽ]", s)] == ["Slovenščina"]
    # the walk did see the parts that change with the state: results, training, comparison
    assert any(s.startswith("+") and "več" in s for s in slovenian)
    assert any(s.startswith("Doseže") or s.startswith("Ne doseže") for s in slovenian)
    assert any(s.startswith("V1 = ") and "," in s for s in slovenian)
    assert {"Zapri", "Odpri", "Prekliči", "Predogled poročila", "Skupaj"} <= slovenian
    assert {"V1", "V2", "V3", "Vh"} <= set(rsa)  # the check below is not over an empty tab
    assert all(re.fullmatch(r"[01],\d\d", v) for line in rsa.values() for v in line)
    assert any(s.startswith("Vn = ") and "," in s for s in slovenian)


def test_every_message_has_a_finished_translation_and_only_the_listed_ones_are_unchanged():
    found = messages()
    assert len(found) > 200
    unfinished = [(ctx, src) for ctx, src, tr in found
                  if tr.get("type") or not (tr.text or "").strip()]
    assert unfinished == []
    unchanged = {src for _ctx, src, tr in found if tr.text == src}
    assert unchanged == set(SAME_IN_BOTH) - {"AWS", "English", "Slovenščina", "H =", "cm"}
    assert all(src in SAME_IN_BOTH for src in unchanged)
    for _ctx, src, tr in found:  # every placeholder survives the translation
        assert sorted(PLACEHOLDER.findall(src)) == sorted(PLACEHOLDER.findall(tr.text)), src


def test_the_committed_translation_files_match_the_code(tmp_path):
    """lupdate over today's code finds no new or vanished string, and lrelease of the
    committed .ts gives the committed .qm byte for byte."""
    shutil.copy(TS, tmp_path / TS.name)
    tools = Path(os.environ.get("PYSIDE_BIN", Path(sys.executable).parent))
    env = dict(os.environ, I18N_DIR=str(tmp_path), PYSIDE_BIN=str(tools))
    subprocess.run(["bash", str(ROOT / "installer" / "update-translations.sh")], env=env,
                   check=True, capture_output=True, timeout=120)
    assert (tmp_path / TS.name).read_bytes() == TS.read_bytes()
    assert (tmp_path / QM.name).read_bytes() == QM.read_bytes()


def test_switching_language_keeps_what_was_typed_even_a_wrong_value(qtbot, language):
    w = make_window(qtbot)  # no database: nothing typed is saved anywhere but the form
    try:
        w.header.name.setText("Ana Novak")
        w.arm.precise.setChecked(True)
        row = w.table.visits[1]
        values = {"flexion": "6x5", "retroflexion": "40", "abduction": "90,5",
                  "adduction": "10", "external_rotation": "45", "internal_rotation": "50"}
        type_row(qtbot, row, values)
        row.mode.setCurrentIndex(1)
        w.table.add_row()
        w.controls.row_boxes["V2"].setChecked(True)
        w.compare_tabs.setCurrentIndex(1)
        english = row.edits["flexion"].error
        assert english == parse_errors(sheet_fields(values))["flexion"]
        w.set_language("sl")

        row = w.table.visits[1]
        assert len(w.table.visits) == 7 and w.header.name.text() == "Ana Novak"
        assert {n: row.edits[n].text() for n in values} == values
        assert row.mode.currentData() == "passive" and row.mode.currentText() == "pasivni"
        assert w.arm.precise.isChecked() and w.compare_tabs.currentIndex() == 1
        assert w.controls.row_boxes["V2"].isChecked()
        message = "Fl.: »6x5« ni število"
        assert row.edits["flexion"].error == message == row.edits["flexion"].toolTip()
        assert row.result.text() == message
        assert w.menuBar().actions()[0].text() == "&Datoteka"
        assert i18n.saved_language() == "sl"

        w.set_language("en")
        row = w.table.visits[1]
        assert row.edits["flexion"].text() == "6x5" and row.edits["flexion"].error == english
        assert w.table.visits[1].mode.currentText() == "passive"
    finally:
        close_window(w)


def parse_errors(fields: dict) -> dict[str, str]:
    with pytest.raises(InputError) as info:
        parse_sheet(fields)
    return info.value.errors


def test_a_field_message_is_slovenian_with_a_decimal_comma(qtbot, language):
    language("sl")
    w = make_window(qtbot)
    try:
        row = w.table.visits[0]
        type_row(qtbot, row, {"flexion": "200,5", "retroflexion": "40"})
        assert row.edits["flexion"].error == "Fl. 200,5°: več, kot zmore sklep (največ 180°)"
        assert row.result.text() == row.edits["flexion"].error
        focus(qtbot, w.arm.height)
        w.arm.height.selectAll()
        qtbot.keyClicks(w.arm.height, "300.5")
        assert w.arm.height_error.text() == \
            "Telesna višina 300,5 cm ni mogoča (50–250 cm)"
    finally:
        close_window(w)


def test_the_language_menu_switches_the_window(qtbot, language):
    w = make_window(qtbot, demo_patient())
    try:
        menu = next(a.menu() for a in w.menuBar().actions() if a.text() == "&Language")
        choice = next(a for a in menu.actions() if a.text() == "Slovenščina")
        assert choice.isCheckable() and not choice.isChecked()
        choice.trigger()
        qtbot.waitUntil(lambda: i18n.current() == "sl", timeout=5000)
        titles = [a.text() for a in w.menuBar().actions()]
        assert titles == ["&Datoteka", "&Urejanje", "&Izračun", "&Jezik", "&Pomoč"]
        assert w.findChild(QAction, "language_sl").isChecked()
        assert w.windowTitle() == "V. D. — AWS — delovni prostor roke"
        assert "Slovenščina" in w.statusBar().currentMessage()
    finally:
        close_window(w)


def test_the_language_setting_survives_a_broken_file_and_yields_to_aws_lang(monkeypatch):
    prefs = Path(os.environ["AWS_DATA_DIR"]) / preferences.FILE
    assert i18n.saved_language() == "en"  # nothing chosen yet
    i18n.save_language("sl")
    assert json.loads(prefs.read_text(encoding="utf-8")) == {"language": "sl"}
    assert i18n.saved_language() == i18n.start_language() == "sl"
    assert [p.name for p in prefs.parent.iterdir()] == [prefs.name]  # no temporary left
    monkeypatch.setenv("AWS_LANG", "en")
    assert i18n.start_language() == "en"
    monkeypatch.setenv("AWS_LANG", "klingon")
    assert i18n.start_language() == "sl"
    for broken in ("{not json", "[1, 2]", '{"language": "xx"}', ""):
        prefs.write_text(broken, encoding="utf-8")
        assert i18n.saved_language() == "en"


def test_numbers_follow_the_language(language):
    assert i18n.number(65.5) == "65.5" and i18n.localized("V1 = 190.4 dm³") == "V1 = 190.4 dm³"
    language("sl")
    assert i18n.number(65.5) == "65,5" and i18n.number(12.345, ".2f") == "12,35"
    assert i18n.localized("V1 = 190.4 dm³ ± 21.04 dm³ (0.5 %)") == \
        "V1 = 190,4 dm³ ± 21,04 dm³ (0,5 %)"


def test_the_guide_is_in_the_interface_language_or_english(monkeypatch, tmp_path, language):
    from awsapp.gui import help as help_module

    (tmp_path / "help").mkdir()
    for name in ("guide_en.html", "guide_sl.html"):
        (tmp_path / "help" / name).write_text(f"<p>{name}</p>", encoding="utf-8")
    monkeypatch.setattr(help_module, "resource", lambda *parts: tmp_path.joinpath(*parts))
    assert help_module.guide_path().name == "guide_en.html"
    language("sl")
    assert help_module.guide_path().name == "guide_sl.html"
    (tmp_path / "help" / "guide_sl.html").unlink()
    assert help_module.guide_path().name == "guide_en.html"
    monkeypatch.undo()  # the bundled guides: both languages exist
    assert help_module.guide_path("sl") == resource("help", "guide_sl.html")
    assert help_module.guide_path("en") == resource("help", "guide_en.html")


@pytest.mark.slow(cpu_s=55)
def test_print_makes_the_report_in_the_interface_language(qtbot, window, monkeypatch,
                                                        language):
    """In Slovenian, Print runs `awsapp report --lang sl`: the PDF and its preview are
    Slovenian."""
    from pypdf import PdfReader

    from awsapp.gui import report_preview

    opened = []
    monkeypatch.setattr(report_preview.ReportPreview, "open", lambda self: opened.append(self))
    window.load_patient(demo_patient())
    window.set_language("sl")
    with qtbot.waitSignal(window.report_ready, timeout=240_000) as blocker:
        window.print_report()
        args = window.report.arguments()
        assert args[args.index("--lang") + 1] == "sl"
    text = "".join(page.extract_text() for page in PdfReader(blocker.args[0]).pages)
    assert "Delovni prostor roke" in text and "Arm-reachable workspace" not in text
    assert [page.windowTitle() for page in opened] == ["Predogled poročila"]
    assert window.statusBar().currentMessage() == "Poročilo je pripravljeno"
    for page in opened:
        page.close()


def test_every_database_action_is_marked_for_translation():
    """An action `reported_as` names but ACTIONS does not list would stay English."""
    from awsapp.records.store import ACTIONS

    used = {m for f in (ROOT / "awsapp").rglob("*.py")
            for m in re.findall(r'@reported_as\("([^"]+)"\)', f.read_text(encoding="utf-8"))}
    assert len(used) >= 15 and used <= set(ACTIONS)


def test_a_database_error_reads_in_the_windows_language(language, tmp_path, monkeypatch):
    """sqlite's full disk through the database's own wrapper: the sentence stays English
    for the command line, the window writes it in Slovenian, and other errors as they
    are."""
    import sqlite3

    from awsapp.records.database import Database
    from awsapp.records.patient import Patient
    from awsapp.records.store import DatabaseError

    def full_disk():
        raise sqlite3.OperationalError("database or disk is full")

    with Database(tmp_path / "patients.sqlite3") as db:
        monkeypatch.setattr(db, "_transaction", full_disk)
        with pytest.raises(DatabaseError) as raised:
            db.save_patient(Patient(name="Ana", height_cm=180.0, side="left"))
    english = "The patient could not be saved: the disk is full."
    assert str(raised.value) == i18n.error_text(raised.value) == english
    language("sl")
    assert i18n.error_text(raised.value) == "Pacienta ni bilo mogoče shraniti: disk je poln."
    assert str(raised.value) == english
    assert i18n.error_text(OSError("no such file")) == "no such file"
    from awsapp.records.store import PatientDeletedError, StaleRevisionError

    assert i18n.error_text(StaleRevisionError(7, 2, 3)) == (
        "tega pacienta je medtem spremenilo drugo okno ali drug računalnik (različica 3, ta "
        "obrazec ima 2)")
    assert i18n.error_text(PatientDeletedError(7)).startswith(
        "Pacienta ni bilo mogoče shraniti: medtem je bil premaknjen v koš")
    assert str(StaleRevisionError(7, 2, 3)) == ("this patient was changed meanwhile in "
                                                "another window or on another computer "
                                                "(revision 3, this form has 2)")


def test_the_changed_meanwhile_question_says_why_in_the_windows_language(qtbot, language):
    """The refused revision's reason, translated and read as a sentence, in the real box;
    "Decide later" answers it."""
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication, QPushButton, QWidget

    from awsapp.gui import questions
    from awsapp.records.store import StaleRevisionError

    language("sl")
    parent = QWidget()
    qtbot.addWidget(parent)
    seen = []

    def answer():
        box = QApplication.activeModalWidget()
        seen.append(box.informativeText())
        box.findChild(QPushButton, "answer_later").click()

    QTimer.singleShot(0, answer)
    reason = i18n.reason_text(str(StaleRevisionError(7, 2, 3)))
    assert questions.changed_meanwhile(parent, reason) == "later"
    assert len(seen) == 1
    assert seen[0].startswith("Tega pacienta je medtem spremenilo drugo okno ali drug "
                              "računalnik (različica 3, ta obrazec ima 2).\n\nNaloži znova")
