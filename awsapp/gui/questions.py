"""The questions the window asks before anything typed could be lost.

Each returns the therapist's choice as a word, so the window's flow reads plainly and tests
can answer them (monkeypatch) without clicking through message boxes.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication
from PySide6.QtWidgets import QMessageBox

TEXT = {
    "unsaved": QT_TRANSLATE_NOOP("Questions", "Unsaved changes"),
    "unsaved_text": QT_TRANSLATE_NOOP("Questions",
                                      "This patient's latest changes are not saved."),
    "reason": QT_TRANSLATE_NOOP("Questions", "Reason: {0}"),
    "retry": QT_TRANSLATE_NOOP("Questions", "Save again"),
    "copy": QT_TRANSLATE_NOOP("Questions", "Keep mine as a copy"),
    "file": QT_TRANSLATE_NOOP("Questions", "Save to file…"),
    "discard": QT_TRANSLATE_NOOP("Questions", "Discard them"),
    "cancel": QT_TRANSLATE_NOOP("Questions", "Cancel"),
    "changed": QT_TRANSLATE_NOOP("Questions", "Changed meanwhile"),
    "changed_text": QT_TRANSLATE_NOOP("Questions", "This patient was saved meanwhile somewhere "
                                                   "else, so your changes were not saved over "
                                                   "it."),
    "changed_detail": QT_TRANSLATE_NOOP("Questions", "{0}.\n\nReload shows the saved version "
                                                     "(your changes since are dropped); Keep "
                                                     "mine as a copy stores your version as a "
                                                     "new patient beside it."),
    "reload": QT_TRANSLATE_NOOP("Questions", "Reload"),
    "later": QT_TRANSLATE_NOOP("Questions", "Decide later"),
    "open": QT_TRANSLATE_NOOP("Questions", "Open"),
    "file_changed": QT_TRANSLATE_NOOP("Questions", "{file} holds {name}, who is already "
                                                   "stored here, with other values."),
    "a_patient": QT_TRANSLATE_NOOP("Questions", "a patient"),
    "file_detail": QT_TRANSLATE_NOOP("Questions", "Update replaces the stored patient with the "
                                                  "file's version; Keep both stores the file "
                                                  "as a second patient."),
    "update": QT_TRANSLATE_NOOP("Questions", "Update"),
    "both": QT_TRANSLATE_NOOP("Questions", "Keep both"),
}


def _tr(key: str) -> str:
    return QCoreApplication.translate("Questions", TEXT[key])


def _ask(parent, title: str, text: str, detail: str, answers: list[tuple[str, object]],
         default: str) -> str:
    """A warning box with one button per (word, role); returns the clicked button's word
    (its label is TEXT[word]), "cancel" if the box was closed otherwise."""
    box = QMessageBox(QMessageBox.Icon.Warning, title, text, parent=parent)
    box.setInformativeText(detail)
    words = {}
    for word, role in answers:
        button = box.addButton(_tr(word), role)
        button.setObjectName(f"answer_{word}")
        words[button] = word
        if word == default:
            box.setDefaultButton(button)
    box.exec()
    return words.get(box.clickedButton(), "cancel")


def unsaved_edits(parent, reason: str, conflict: bool) -> str:
    """The form holds edits the database does not have, and it is about to be replaced or
    closed: "retry", "file" (save them as a .aws file), "copy" (after a conflict: keep them
    as a new patient), "discard" or "cancel"."""
    role = QMessageBox.ButtonRole
    first = "copy" if conflict else "retry"
    return _ask(parent, _tr("unsaved"), _tr("unsaved_text"), _tr("reason").format(reason),
                [(first, role.AcceptRole), ("file", role.ActionRole),
                 ("discard", role.DestructiveRole), ("cancel", role.RejectRole)], first)


def changed_meanwhile(parent, reason: str) -> str:
    """A save met a newer revision of the patient: "reload" (take the stored one), "copy"
    (keep this form's version as a new patient) or "later" (decide when leaving)."""
    role = QMessageBox.ButtonRole
    sentence = reason[:1].upper() + reason[1:]  # the reason reads as a clause elsewhere
    return _ask(parent, _tr("changed"), _tr("changed_text"),
                _tr("changed_detail").format(sentence),
                [("reload", role.AcceptRole), ("copy", role.ActionRole),
                 ("later", role.RejectRole)], "reload")


def file_changed(parent, name: str, file_name: str) -> str:
    """A .aws file holds a patient stored here, with other values: "update" the stored
    patient from the file, keep "both", or "cancel"."""
    role = QMessageBox.ButtonRole
    return _ask(parent, _tr("open"),
                _tr("file_changed").format(file=file_name, name=name or _tr("a_patient")),
                _tr("file_detail"),
                [("update", role.AcceptRole), ("both", role.ActionRole),
                 ("cancel", role.RejectRole)], "update")
