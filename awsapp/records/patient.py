"""The patient as the sheet holds it: header, involved side, height, dated RoM rows and the
healthy (other) arm. Plain dataclasses without Qt, shared by the form, the database, the
.aws files and the reports.

Angles are the sheet's positive magnitudes in degrees, None where nothing was entered. A
missing elbow value means a healthy elbow (150° flexion, 0° extension).
"""

from __future__ import annotations

import datetime as dt
import re
import uuid as _uuid
from dataclasses import dataclass, field, fields

from awsapp.engine.inputs import ArmInputs, parse_sheet

from .limits import REFERENCES, ROM_FIELDS, SHEET_MODELS  # noqa: F401 (their home, re-exported)

SHEET_LABELS = {"flexion": "Fl.", "retroflexion": "R.Fl.", "abduction": "Abd.",
                "adduction": "Add.", "external_rotation": "Ext.r.",
                "internal_rotation": "Int.r.", "elbow_flexion": "Elb.fl.",
                "elbow_extension": "Elb.ext."}

# REFERENCES (records.limits): what % and deficit are relative to: the measured healthy
# arm, or a normal arm (AAOS ranges of motion at the patient's height and involved side,
# `awsapp.engine.normative`). SHEET_MODELS: the two published systems a patient's sheet
# can be computed with (awsapp.engine.settings): the 2004 simplified model and the 2007
# shoulder-complex model.

NEW_PATIENT_MODEL = "shoulder-complex"
"""The model File ▸ New starts a patient with. The 2007 paper, the later work of the same
group, recommends its shoulder complex for clinical evaluation: it "considers the SG's
kinematics, which gives a more exact ARW than the models from previous studies", and its
cross-sections agreed with measured reach in all three planes (section 4). Stored patients
keep the model they were computed with (`Patient.model`; older records: simplified)."""

VIEW_KEY = re.compile(r"V([1-9][0-9]{0,3}|h|n)\Z")
"""A row key as the figure and the comparison name rows: V1.., Vh (healthy), Vn (normal)."""


def check_view_choice(value) -> dict | None:
    """A view choice as stored (None: follow the sheet) or ValueError saying what is wrong.

    {"rows": [keys drawn], "compare": [row, reference]}, keys as VIEW_KEY.
    """
    if value is None:
        return None
    if not isinstance(value, dict) or set(value) != {"rows", "compare"}:
        raise ValueError("must be null or an object with 'rows' and 'compare'")
    rows, compare = value["rows"], value["compare"]
    if not isinstance(rows, list) or len(rows) > 1000 or \
            not all(isinstance(k, str) and VIEW_KEY.match(k) for k in rows):
        raise ValueError("'rows' must be a list of row keys such as 'V1' or 'Vh'")
    if not isinstance(compare, list) or len(compare) != 2 or \
            not all(isinstance(k, str) and VIEW_KEY.match(k) for k in compare):
        raise ValueError("'compare' must be two row keys such as ['V2', 'Vh']")
    return {"rows": list(dict.fromkeys(rows)), "compare": list(compare)}


def other_side(side: str) -> str:
    return "right" if side == "left" else "left"


@dataclass
class Visit:
    """One dated row of the sheet (or the healthy row, whose date is optional)."""

    date: dt.date | None = None
    flexion: float | None = None
    retroflexion: float | None = None
    abduction: float | None = None
    adduction: float | None = None
    external_rotation: float | None = None
    internal_rotation: float | None = None
    elbow_flexion: float | None = None
    elbow_extension: float | None = None
    mode: str = "active"  # active or passive RoM
    notes: str = ""
    # the text of each cell that holds no value: typed but not (yet) valid, such as a
    # refused "190" or "45-50" (keys: ROM_FIELDS and "date"); see TYPED_VISIT_KEYS
    typed: dict[str, str] = field(default_factory=dict)
    # the measured reach of this row (awsapp.records.measured_data), None: none imported
    measured: dict | None = None

    def rom_values(self) -> dict[str, float | None]:
        return {name: getattr(self, name) for name in ROM_FIELDS}

    def is_empty(self) -> bool:
        """No shoulder value (typed texts that are not valid do not count)."""
        return all(getattr(self, n) is None for n in ROM_FIELDS[:6])


@dataclass
class Patient:
    name: str = ""  # name and surname, as written on the sheet
    birth_date: dt.date | None = None
    register_number: str = ""
    diagnosis: str = ""
    side: str = "left"  # the involved shoulder; the healthy row is the other arm
    height_cm: float | None = None
    # measured segment lengths in cm (keys shoulder_girdle_cm, upper_arm_cm, forearm_cm);
    # empty means lengths from height (Winter)
    segments_cm: dict[str, float] = field(default_factory=dict)
    visits: list[Visit] = field(default_factory=list)
    healthy: Visit | None = None
    reference: str = "healthy"  # one of REFERENCES
    model: str = "simplified"  # one of SHEET_MODELS, for every row and the reference arms
    # the rows drawn and compared, once the therapist picked them (check_view_choice);
    # None: the sheet leads (the newest complete visit against the reference)
    view_choice: dict | None = None
    notes: str = ""
    # the text of a header cell that holds no value (keys "birth_date", "height_cm")
    typed: dict[str, str] = field(default_factory=dict)
    uuid: str = field(default_factory=lambda: str(_uuid.uuid4()))
    id: int | None = None  # database row id, None until stored
    # the database's revision of this patient when it was loaded or saved (0: never stored);
    # a save against an older revision is refused (awsapp.records.database.StaleRevisionError).
    # Bookkeeping of one database, like id, but not part of what two patients compare by.
    revision: int = field(default=0, compare=False)

    def sheet_fields(self, visit: Visit, side: str | None = None) -> dict:
        """The typed values of one row in the form parse_sheet takes."""
        data = {k: v for k, v in visit.rom_values().items()}
        data.update(height_cm=self.height_cm, side=side or self.side, mode=visit.mode)
        data.update(self.segments_cm)
        return data

    def visit_inputs(self, visit: Visit) -> ArmInputs:
        """Engine inputs of a visit of the involved arm; raises InputError if invalid."""
        return parse_sheet(self.sheet_fields(visit))

    def healthy_inputs(self) -> ArmInputs | None:
        """Engine inputs of the healthy (other) arm, or None if nothing was typed in its row;
        raises InputError if it is not valid (also when it holds only typed texts)."""
        if self.healthy is None or self.healthy.is_empty() and not self.healthy.typed:
            return None
        return parse_sheet(self.sheet_fields(self.healthy, other_side(self.side)))

    def normal_inputs(self) -> ArmInputs:
        """Engine inputs of the normal arm (AAOS) at this height, on the involved side, with
        the measured segment lengths if given; raises InputError as the form's rows do."""
        # here, not at the top: normative.py computes workspaces (numba's kernels), and
        # reading, writing and syncing records must not pay numba's start-up
        from awsapp.engine.normative import normative_row_inputs

        return normative_row_inputs({"height_cm": self.height_cm, "side": self.side,
                                     **self.segments_cm})


TYPED_VISIT_KEYS = (*ROM_FIELDS, "date")
TYPED_PATIENT_KEYS = ("birth_date", "height_cm")
"""Where a typed text is kept when the cell holds no value. A cell holds its value or its
text, never both: a valid cell is stored as the value (shown again the way the form writes
it), a cell that is not valid as exactly what was typed, so nothing typed is lost."""


VISIT_FIELDS = tuple(f.name for f in fields(Visit))
PATIENT_FIELDS = tuple(f.name for f in fields(Patient))
