"""The patient document: the one truth about the patient a window shows and edits (no Qt).

Until issue 25 the window was the truth: every save rebuilt the patient from the widgets,
so whatever the sheet had no widget for (a visit's notes, the healthy row's date, a visit
holding only a date) was erased by the next autosave. Now the stored `Patient` is loaded
once into a `PatientDocument`, every edit is a `Change` made by one of its commands (set a
cell's text, a choice, the view choice, a row's measured reach), and a save writes the
document's patient. A field no command touches is never changed, however often it is saved.

A `Change` holds the raw new state of the fields it touches, and `apply` returns the
change that undoes it (the old raw state), so undo gives back exactly what was stored,
also a value no cell could show (the window's QUndoStack keeps these pairs).

How a cell's text becomes the stored state (one rule, here): a text the engine takes on its
own is stored as its number (`awsapp.engine.numbers`: 65,5 is 65.5) or its date; any other
non-empty text is kept in `typed` exactly as typed; an empty cell holds nothing. A visit
row is a visit while it holds anything (a value, a typed text, a date or a note); a row
cleared of all of these is no visit and lets go of its measured reach.
"""

from __future__ import annotations

import copy
import datetime as dt
from dataclasses import dataclass

from awsapp.engine.inputs import cell_value
from awsapp.engine.numbers import number_text

from .dates import BIRTH, VISIT, DateError, parse_date, show
from .patient import ROM_FIELDS, Patient, Visit, check_view_choice

PATIENT = "patient"
"""The target of a Change to the patient's own fields (the others are row keys V1.., Vh)."""
HEALTHY = "Vh"
TEXT_FIELDS = ("name", "register_number", "diagnosis")
"""Header cells kept as text, without the spaces around it."""
HEADER_CELLS = (*TEXT_FIELDS, "birth_date", "height_cm", "notes")
ROW_CELLS = (*ROM_FIELDS, "date", "notes")
CHOICES = {PATIENT: ("side", "model", "reference"), "row": ("mode",)}
TYPED_PREFIX = "typed:"

class DocumentError(ValueError):
    """An edit the document refuses (a text that cannot be stored); one line."""

@dataclass(frozen=True)
class Change:
    """One command's effect: the raw new state of some fields of one target.

    Keys are field names, "typed:<cell>" (the text kept for a cell without a value, None:
    none) and, for a row, "present" (whether the row is a visit)."""

    target: str
    fields: tuple[tuple[str, object], ...]

    def get(self, key: str, default=None):
        return dict(self.fields).get(key, default)

    def merged(self, later: Change) -> Change:
        """This change followed by `later` (same target), as one."""
        return Change(self.target, tuple({**dict(self.fields), **dict(later.fields)}.items()))

def checked_text(text: str, where: str) -> str:
    """A text that a file and the database can hold, or DocumentError in one line."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise DocumentError(f"{where}: character {exc.start + 1} cannot be stored (a lone "
                            "surrogate, half of a pasted character)") from None
    return text

def has_content(visit: Visit) -> bool:
    """What makes a row a visit: a value, a typed text, a date or a note."""
    return any(getattr(visit, n) is not None for n in ROM_FIELDS) or bool(visit.typed) \
        or visit.date is not None or bool(visit.notes.strip())

class PatientDocument:
    """A patient and the rows of its sheet; changed only through `apply`."""

    def __init__(self, patient: Patient):
        self.patient = patient
        self._rows: list[Visit] = list(patient.visits)  # the sheet's rows V1.. in order
        self._present: list[bool] = [True] * len(self._rows)
        self._healthy = patient.healthy if patient.healthy is not None else Visit()
        self._healthy_present = patient.healthy is not None
        # the view choice in the sheet's row keys; the patient's own names its visits
        # (the same while no row before a visit is empty: see _publish)
        self._view_choice = patient.view_choice

    # --- reading ----------------------------------------------------------------------
    def row(self, key: str) -> Visit:
        """The visit behind a sheet row (a blank one beyond the stored visits)."""
        if key == HEALTHY:
            return self._healthy
        index = _index(key)
        while len(self._rows) <= index:
            self._rows.append(Visit())
            self._present.append(False)
        return self._rows[index]

    def row_count(self) -> int:
        return len(self._rows)

    def view_choice_on_sheet(self) -> dict | None:
        """The rows drawn and compared, in the sheet's row keys (the window's)."""
        return copy.deepcopy(self._view_choice)

    def is_present(self, key: str) -> bool:
        if key == HEALTHY:
            return self._healthy_present
        index = _index(key)
        return index < len(self._present) and self._present[index]

    # --- commands ---------------------------------------------------------------------
    def cell_texts(self, target: str, texts: dict[str, str]) -> Change:
        """Set cells' texts (a row's ROW_CELLS, or the header's HEADER_CELLS)."""
        if target == PATIENT:
            return Change(PATIENT, tuple(self._header_fields(texts).items()))
        visit = copy.deepcopy(self.row(target))
        fields: dict[str, object] = {}
        for cell, text in texts.items():
            fields.update(self._row_cell(visit, cell, text, target))
        for key, value in fields.items():
            _set(visit, key, value)
        present = has_content(visit)
        fields["present"] = present
        if not present:
            fields["measured"] = None  # a cleared row lets go of its recording
        return Change(target, tuple(fields.items()))

    def choice(self, target: str, name: str, value) -> Change:
        """Side, model or reference of the patient, or a row's mode."""
        allowed = CHOICES[PATIENT if target == PATIENT else "row"]
        if name not in allowed:
            raise DocumentError(f"{name}: not a choice of {target}")
        return Change(target, ((name, value),))

    def view_choice(self, value: dict | None) -> Change:
        return Change(PATIENT, (("view_choice", check_view_choice(value)),))

    def measured(self, key: str, record: dict | None) -> Change:
        return Change(key, (("measured", record),))

    def changes(self, change: Change) -> bool:
        """Whether applying the change would change anything."""
        return any(self._value(change.target, key) != value for key, value in change.fields)

    def shows(self, target: str, cell: str, text: str) -> bool:
        """Whether a cell's text gives what the document holds (a cell keeps what was
        typed, 65,0 for 65, while it means the stored state)."""
        try:
            fields = (self._header_fields({cell: text}) if target == PATIENT else
                      self._row_cell(self.row(target), cell, text, target))
        except DocumentError:
            return False
        owner = self.patient if target == PATIENT else self.row(target)
        return all(_get(owner, key) == value for key, value in fields.items())

    def cell_text(self, target: str, cell: str) -> str:
        """The text a cell shows for what the document holds: the value (to its last
        digit), the date, or the text kept as typed."""
        owner = self.patient if target == PATIENT else self.row(target)
        kept = owner.typed.get(cell)
        if kept is not None:
            return kept
        value = getattr(owner, cell)
        if value is None:
            return ""
        if isinstance(value, str):
            return value
        if isinstance(value, dt.date):
            return show(value)
        return number_text(value)

    def apply(self, change: Change) -> Change:
        """Make the change; returns the change that undoes it."""
        target = self.patient if change.target == PATIENT else self.row(change.target)
        old = []
        for key, value in change.fields:
            old.append((key, self._value(change.target, key)))
            if key == "present":
                self._set_present(change.target, bool(value))
            elif change.target == PATIENT and key == "view_choice":
                self._view_choice = copy.deepcopy(value)
            else:
                _set(target, key, copy.deepcopy(value))
        self._publish()
        return Change(change.target, tuple(old))

    def _value(self, target: str, key: str):
        """A field's raw state as a Change holds it (the view choice in sheet keys)."""
        if key == "present":
            return self.is_present(target)
        if target == PATIENT and key == "view_choice":
            return copy.deepcopy(self._view_choice)
        return _get(self.patient if target == PATIENT else self.row(target), key)

    # --- how a text becomes the stored state ------------------------------------------
    def _header_fields(self, texts: dict[str, str]) -> dict[str, object]:
        fields: dict[str, object] = {}
        for cell, text in texts.items():
            text = checked_text(text, cell)
            if cell in TEXT_FIELDS:
                fields[cell] = text.strip()
            elif cell == "notes":
                fields[cell] = text
            elif cell == "birth_date":
                fields.update(_dated("birth_date", text, BIRTH, None))
            elif cell == "height_cm":
                fields.update(_valued("height_cm", text))
            else:
                raise DocumentError(f"{cell}: not a cell of the header")
        return fields

    def _row_cell(self, visit: Visit, cell: str, text: str, target: str) -> dict:
        text = checked_text(text, f"{target} {cell}")
        if cell == "notes":
            return {"notes": text}
        if cell == "date":
            return _dated("date", text, VISIT, self.patient.birth_date)
        if cell in ROM_FIELDS:
            return _valued(cell, text)
        raise DocumentError(f"{cell}: not a cell of a row")

    def _set_present(self, key: str, present: bool) -> None:
        if key == HEALTHY:
            self._healthy_present = present
        else:
            self.row(key)
            self._present[_index(key)] = present

    def _publish(self) -> None:
        """The patient's visits are the present rows, in sheet order, and its view choice
        names them so: a row emptied before later visits (Clear row) makes the next visit
        V2 where the sheet says V3, as a reopened patient shows it."""
        self.patient.visits = [v for v, p in zip(self._rows, self._present, strict=True) if p]
        self.patient.healthy = self._healthy if self._healthy_present else None
        self.patient.view_choice = _in_visit_keys(self._view_choice, self._present)

def _in_visit_keys(choice: dict | None, present: list[bool]) -> dict | None:
    """A view choice in sheet keys renamed for the visits the present rows make. While no
    empty row lies before a present one the names are the same (a choice may name rows
    not typed yet). Else each present row takes its visit's number, an empty row's key is
    dropped from the rows drawn, and a comparison of an empty row gives no choice (the
    sheet leads again)."""
    last = max((i for i, p in enumerate(present) if p), default=-1)
    if choice is None or all(present[:last + 1]):
        return choice
    renamed = {f"V{i + 1}": f"V{n}" for n, i in
               enumerate((i for i, p in enumerate(present) if p), start=1)}

    def name(key: str) -> str | None:
        return renamed.get(key) if key[1:].isdigit() else key

    compare = [name(key) for key in choice["compare"]]
    if None in compare:
        return None
    return {"rows": [key for key in map(name, choice["rows"]) if key is not None],
            "compare": compare}


def _valued(cell: str, text: str) -> dict[str, object]:
    """A number cell: its value, or its text kept as typed (see the module's docstring)."""
    value = cell_value(cell, text) if text.strip() else None
    kept = text if text.strip() and value is None else None
    return {cell: value, TYPED_PREFIX + cell: kept}

def _dated(cell: str, text: str, kind: str, birth) -> dict[str, object]:
    try:
        day = parse_date(text, kind, birth=birth)
    except DateError:
        day = None
    kept = text if text.strip() and day is None else None
    return {cell: day, TYPED_PREFIX + cell: kept}

def _index(key: str) -> int:
    if not (key.startswith("V") and key[1:].isdigit() and int(key[1:]) >= 1):
        raise DocumentError(f"{key}: not a row of the sheet")
    return int(key[1:]) - 1

def _get(target, key: str):
    if key.startswith(TYPED_PREFIX):
        return target.typed.get(key[len(TYPED_PREFIX):])
    return copy.deepcopy(getattr(target, key))

def _set(target, key: str, value) -> None:
    if key.startswith(TYPED_PREFIX):
        cell = key[len(TYPED_PREFIX):]
        if value is None:
            target.typed.pop(cell, None)
        else:
            target.typed[cell] = value
        return
    if not hasattr(target, key):
        raise DocumentError(f"{key}: not a field")
    setattr(target, key, value)
