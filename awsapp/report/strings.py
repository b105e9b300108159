"""Every user-visible string of the report, one dict per language.

Each language's dict is a module of its own (strings_en.py, strings_sl.py); this module
gathers them. Adding a language is adding one such module and its dict to STRINGS, with
the same keys as "en" (the tests check that every language has every key, nested dicts
included, and the same {placeholders}). Numbers and dates are formatted by the conventions
stored there too, so a language also brings its decimal separator and date style. The
engine keeps ids (settings, limits, targets, input messages); the words a reader sees for
them are in these dicts.
"""

from __future__ import annotations

from .strings_en import EN
from .strings_sl import SL

STRINGS: dict[str, dict] = {"en": EN, "sl": SL}
"""Language code -> strings; every language has the keys of EN."""

LANGUAGES = {"en": "English", "sl": "slovenščina"}
"""Language code -> the language's own name, for choosing one."""


class UnknownLanguage(ValueError):
    """The report has no strings for the requested language."""


def strings_for(lang: str) -> dict:
    try:
        return STRINGS[lang]
    except KeyError:
        raise UnknownLanguage(f"unknown language '{lang}' "
                              f"(available: {', '.join(sorted(STRINGS))})") from None
