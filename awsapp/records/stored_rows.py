"""A patient as table rows and back, the same on the laptop (SQLite) and on the clinic's
server (PostgreSQL): the columns, the values written, and the reading that never crashes on
a damaged cell (a damaged view choice, typed text or measured reach reads as none)."""

from __future__ import annotations

import datetime as dt
import json

from . import aws_file
from .measured_data import check_measured
from .patient import ROM_FIELDS, Patient, Visit, check_view_choice

PATIENT_COLUMNS = ("uuid", "name", "birth_date", "register_number", "diagnosis", "side",
                   "height_cm", "shoulder_girdle_cm", "upper_arm_cm", "forearm_cm", "notes",
                   "reference", "model", "view_choice", "typed")
ROW_COLUMNS = ("date", "mode", *ROM_FIELDS, "notes", "typed", "measured")


def checked_as_file(patient: Patient) -> Patient:
    """The patient as its .aws file would load back, or PatientDataError: the database holds
    only what a file can."""
    return aws_file.from_document({"format": aws_file.FORMAT, "version": aws_file.VERSION,
                                   "patient": aws_file.patient_dict(patient)})


def patient_values(p: Patient) -> dict:
    seg = p.segments_cm
    return {"uuid": p.uuid, "name": p.name, "birth_date": _iso(p.birth_date),
            "register_number": p.register_number, "diagnosis": p.diagnosis, "side": p.side,
            "height_cm": _float(p.height_cm), "shoulder_girdle_cm": seg.get("shoulder_girdle_cm"),
            "upper_arm_cm": seg.get("upper_arm_cm"), "forearm_cm": seg.get("forearm_cm"),
            "notes": p.notes, "reference": p.reference, "model": p.model,
            "view_choice": None if p.view_choice is None else json.dumps(p.view_choice),
            "typed": _typed_json(p.typed)}


def _view_choice(text: str | None) -> dict | None:
    """The stored view choice; a damaged one means 'the sheet leads', never a crash."""
    try:
        return check_view_choice(None if text is None else json.loads(text))
    except ValueError:
        return None


def _typed_json(typed: dict[str, str]) -> str | None:
    return json.dumps(typed, ensure_ascii=False, sort_keys=True) if typed else None


def _typed(text: str | None) -> dict[str, str]:
    """The typed texts as stored; a damaged entry is dropped rather than crash the form."""
    try:
        data = json.loads(text) if text else {}
    except ValueError:
        return {}
    if not isinstance(data, dict):
        return {}
    return {k: v for k, v in data.items() if isinstance(k, str) and isinstance(v, str)}


def row_values(v: Visit) -> tuple:
    return (_iso(v.date), v.mode, *(_float(getattr(v, n)) for n in ROM_FIELDS), v.notes,
            _typed_json(v.typed),
            None if v.measured is None else json.dumps(v.measured, separators=(",", ":")))


def _visit(row) -> Visit:
    data = dict(zip(ROW_COLUMNS, row, strict=True))
    data["date"] = stored_date(data["date"])
    data["typed"] = _typed(data["typed"])
    data["measured"] = _measured(data["measured"])
    return Visit(**data)


def _measured(text: str | None) -> dict | None:
    """The stored measured reach; a damaged one reads as none rather than crash the form."""
    try:
        return check_measured(None if text is None else json.loads(text), "measured")
    except ValueError:
        return None


def patient_from_rows(patient_id: int, row, visits, healthy) -> Patient:
    """The Patient of a patients row (PATIENT_COLUMNS, then revision), its visit rows and
    its healthy row (ROW_COLUMNS each): the same on the laptop and on the server (whose
    dates arrive as dates, where SQLite keeps ISO text)."""
    data = dict(zip((*PATIENT_COLUMNS, "revision"), row, strict=True))
    segments = {k: data.pop(k) for k in aws_file.SEGMENT_KEYS}
    return Patient(
        name=data["name"], birth_date=stored_date(data["birth_date"]),
        register_number=data["register_number"], diagnosis=data["diagnosis"],
        side=data["side"], height_cm=data["height_cm"],
        segments_cm={k: v for k, v in segments.items() if v is not None},
        visits=[_visit(v) for v in visits],
        healthy=None if healthy is None else _visit(healthy),
        reference=data["reference"], model=data["model"],
        view_choice=_view_choice(data["view_choice"]), notes=data["notes"],
        typed=_typed(data["typed"]), uuid=data["uuid"], id=patient_id,
        revision=data["revision"])


def _float(value) -> float | None:
    return None if value is None else float(value)


def _iso(value: dt.date | None) -> str | None:
    return None if value is None else value.isoformat()


def stored_date(value: str | dt.date | None) -> dt.date | None:
    """A stored date: ISO text in SQLite, a date from the server."""
    if value is None or isinstance(value, dt.date):
        return value
    return dt.date.fromisoformat(value)


def stored_timestamp(text: str | None) -> dt.datetime | None:
    return None if text is None else dt.datetime.fromisoformat(text)
