"""The three-way merge of a patient changed on both sides since the last sync.

A sync (sync.py) merges the laptop's and the server's versions against the content both
come from, so that two therapists adding visits to one patient need nobody to choose;
only a change that cannot be joined without a judgement (a header field changed
differently on both sides, a visit of the base changed or removed) is left to the
therapist as a conflict (sync_conflicts.py). Apart from the exchange because it is a rule
about content alone (dicts of the .aws patient object, no database to reach): what counts
as the common base, and which of two versions' changes are kept.
"""

from __future__ import annotations

import json

from . import aws_file
from .patient import Patient
from .sync_state import SyncRecord, content_without_uuid, patient_from_content


def merge(base: dict, mine: dict, theirs: dict) -> dict | None:
    """The three-way merge of two versions' content against their common base, or None
    when it needs the therapist: a header field changed differently on both sides, or a
    visit of the base changed or removed on either side. Visits only one side added are
    all kept (mine's order, then theirs' additions); one added identically on both, once."""
    out = {}
    for key in (base.keys() | mine.keys() | theirs.keys()) - {"visits"}:
        b, m, t = base.get(key), mine.get(key), theirs.get(key)
        if m == t or t == b:
            out[key] = m
        elif m == b:
            out[key] = t
        else:
            return None
    mine_added = _minus(mine["visits"], base["visits"], strict=True)
    theirs_added = _minus(theirs["visits"], base["visits"], strict=True)
    if mine_added is None or theirs_added is None:
        return None
    out["visits"] = mine["visits"] + _minus(theirs_added, mine_added, strict=False)
    return out


def _minus(items: list, remove: list, strict: bool) -> list | None:
    """items without remove (as multisets); strict: None if one of remove is not there."""
    rest = list(items)
    for item in remove:
        if item in rest:
            rest.remove(item)
        elif strict:
            return None
    return rest


def merge_base(rec: SyncRecord | None, theirs: Patient) -> dict | None:
    """The content both versions come from, for the three-way merge: the last sync's, or,
    when the server holds exactly what this laptop was pushing when it was interrupted,
    the laptop's content that push was made from. None: no common base (never synced)."""
    if rec is None:
        return None
    text = rec.base
    if rec.pushing is not None and _stripped(rec.pushing) == content_without_uuid(theirs):
        text = rec.pushing_from or rec.pushing
    return None if text is None else _stripped(text)


def _stripped(text: str) -> dict:
    """A stored content without its uuid, read back through the current format, so that a
    base stored by an earlier version (before a field such as a visit's "measured" was
    added) equals the same content now instead of looking changed on both sides."""
    data = json.loads(text)
    try:
        return content_without_uuid(patient_from_content(
            {k: v for k, v in data.items() if k != "uuid"},
            data.get("uuid") or "00000000-0000-4000-8000-000000000000"))
    except aws_file.PatientDataError:
        del data["uuid"]
        return data
