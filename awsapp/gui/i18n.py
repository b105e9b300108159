"""The interface language: English (the source) or Slovenian, and the setting that keeps it.

Strings are translated by Qt: resources/i18n/awsapp_<lang>.qm (compiled from the .ts file
that `installer/update-translations.sh` extracts from awsapp/gui and the engine's marked
messages) is installed as a QTranslator, with Qt's own catalogue for its dialogs where
PySide6 ships one. English needs no file: the source strings are English.

The chosen language is kept in the user's preferences (`awsapp.preferences`:
preferences.json in the data folder, which tests make private); AWS_LANG overrides it for
one start. A missing or broken file means English, never a crash.

Numbers in translated texts follow the language: `number()` writes 65,5 in Slovenian.
Engine messages (InputError) arrive in English with their template and params
(`InputError.details`); `field_messages()` gives them in the interface language.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from PySide6.QtCore import (
    QT_TRANSLATE_NOOP,
    QCoreApplication,
    QLibraryInfo,
    QLocale,
    QTranslator,
)

from awsapp import preferences
from awsapp.paths import resource

LANGUAGES = {"en": "English", "sl": "Slovenščina"}
"""Language code -> its name in that language (the Language menu shows these)."""
DEFAULT = "en"
LOCALES = {"en": "en_GB", "sl": "sl_SI"}
ENV = "AWS_LANG"

STANDARD_BUTTONS = (
    QT_TRANSLATE_NOOP("QPlatformTheme", "OK"), QT_TRANSLATE_NOOP("QPlatformTheme", "Open"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "Save"), QT_TRANSLATE_NOOP("QPlatformTheme", "Cancel"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "Close"), QT_TRANSLATE_NOOP("QPlatformTheme", "Apply"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "Help"), QT_TRANSLATE_NOOP("QPlatformTheme", "&Yes"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "&No"), QT_TRANSLATE_NOOP("QPlatformTheme", "Discard"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "Reset"), QT_TRANSLATE_NOOP("QPlatformTheme", "Retry"),
    QT_TRANSLATE_NOOP("QPlatformTheme", "Abort"), QT_TRANSLATE_NOOP("QPlatformTheme", "Ignore"),
)
"""The texts of Qt's standard dialog buttons (QPlatformTheme::defaultStandardButtonText).
PySide6 ships no Slovenian qtbase catalogue, so awsapp_sl.ts carries them: listed here only
for pyside6-lupdate, Qt itself asks for them in context "QPlatformTheme"."""
_translators: list[QTranslator] = []
_current = DEFAULT


def current() -> str:
    """The language the interface is in now."""
    return _current


def catalogue(lang: str) -> Path:
    """The compiled translation file of `lang` (none exists for English)."""
    return resource("i18n", f"awsapp_{lang}.qm")


def install(lang: str) -> str:
    """Switch the application's translators and number locale to `lang` (unknown: English).

    Widgets built afterwards are in the new language; the main window rebuilds itself.
    """
    global _current
    lang = lang if lang in LANGUAGES else DEFAULT
    app = QCoreApplication.instance()
    for translator in _translators:
        app.removeTranslator(translator)
    _translators.clear()
    if lang != DEFAULT:
        qt_folder = QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)
        for name, folder in ((f"qtbase_{lang}", qt_folder), (f"qt_{lang}", qt_folder),
                             (catalogue(lang).stem, str(catalogue(lang).parent))):
            translator = QTranslator(app)
            if translator.load(name, folder):
                app.installTranslator(translator)  # the last installed is asked first
                _translators.append(translator)
    QLocale.setDefault(QLocale(LOCALES[lang]))
    _current = lang
    return lang


# --- the setting ----------------------------------------------------------------------
def saved_language() -> str:
    """The language chosen last time; English when none was chosen or the file is broken."""
    lang = preferences.get("language")
    return lang if lang in LANGUAGES else DEFAULT


def start_language() -> str:
    """The language to start in: AWS_LANG if it names a known language, else the setting."""
    env = os.environ.get(ENV, "").strip().lower()
    return env if env in LANGUAGES else saved_language()


def save_language(lang: str) -> None:
    """Keep `lang` for the next start; a folder that cannot be written raises OSError."""
    preferences.put("language", lang)


# --- numbers and engine messages --------------------------------------------------------
_DECIMAL_POINT = re.compile(r"(?<=\d)\.(?=\d)")


def localized(text: str) -> str:
    """An English-formatted text with the decimal points of its numbers in the current
    language's form (190.4 dm³ -> 190,4 dm³ in Slovenian)."""
    point = QLocale().decimalPoint()
    return text if point == "." else _DECIMAL_POINT.sub(point, text)


def number(value: float, spec: str = "g") -> str:
    """A number formatted like format(value, spec), with the language's decimal sign."""
    return localized(format(value, spec))


def translate_message(template: str, params: dict, context: str = "InputError") -> str:
    """An engine message (template marked in `context`) in the interface language: the
    template and `label` params translated, float params as numbers of the language."""
    shown = {}
    for key, value in params.items():
        if isinstance(value, float):
            shown[key] = number(value)
        elif key == "label":
            shown[key] = QCoreApplication.translate(context, value)
        else:
            shown[key] = value
    return QCoreApplication.translate(context, template).format(**shown)


def reason_text(reason: str | None) -> str:
    """Why the database failed, in the interface language where the records layer kept its
    template (`records.store.Reason`, context "DatabaseReason"); other reasons (the
    system's own words) as they are."""
    from awsapp.records.store import Reason

    if isinstance(reason, Reason) and reason.template:
        return translate_message(reason.template, reason.params, "DatabaseReason")
    return reason or ""


def error_text(exc: BaseException) -> str:
    """An error's sentence for the window: a DatabaseError that `reported_as` made
    ("<action>: <reason>.") in the interface language (context "DatabaseAction" and
    `reason_text`), one whose sentence is a Reason (a revision refused, a patient in the
    trash, a conflict copy) translated, any other error as its own text."""
    action = getattr(exc, "action", None)
    if action is None:
        return reason_text(str(exc))
    done = QCoreApplication.translate("DatabaseAction", action)
    return f"{done}: {reason_text(getattr(exc, 'reason', None))}."


def field_messages(error) -> dict[str, str]:
    """InputError -> field -> message in the interface language (the English message where
    the engine gave no template)."""
    return {field: (translate_message(*error.details[field]) if field in error.details
                    else message) for field, message in error.errors.items()}


def sheet_label(field: str) -> str:
    """The sheet's abbreviation of an angle field (Fl., R.Fl., ...) in the interface
    language; the engine marks these labels in context "InputError"."""
    from awsapp.records.patient import SHEET_LABELS

    return QCoreApplication.translate("InputError", SHEET_LABELS[field])
