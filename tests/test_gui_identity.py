"""Issue 25's property: a patient goes document -> .aws -> database -> sync -> window ->
save -> export and comes out the same, field by field, whatever it holds (notes, typed
texts, visits of only a date, both models, measured reach, values no cell could show).

The window's row computations are replaced by a stub: what is stored never depends on
them, and thirty random patients' workspaces would take minutes on a shared 2-core
machine."""

from __future__ import annotations

import dataclasses
import datetime as dt
import itertools

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from awsapp.cli import main
from awsapp.gui import results as results_module
from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.document import PatientDocument
from awsapp.records.patient import REFERENCES, ROM_FIELDS, SHEET_MODELS, Patient, Visit
from awsapp.records.storage import open_storage
from awsapp.records.sync import sync
from tests.gui_support import close_window, make_window
from tests.records_samples import MEASURED

TEXT = st.text(st.characters(blacklist_categories=("Cs",)), max_size=40)
TYPED = st.text(st.characters(blacklist_categories=("Cs",)), min_size=1, max_size=30).filter(
    lambda t: t.strip())
DATES = st.dates(dt.date(1900, 1, 1), dt.date(2100, 12, 31))


@st.composite
def visits(draw) -> Visit:
    values, typed = {}, {}
    for name in ROM_FIELDS:
        lo, hi = (-180.0, 180.0) if name == "elbow_extension" else (0.0, 360.0)
        kind = draw(st.sampled_from(("none", "value", "round", "typed")))
        if kind == "value":
            values[name] = draw(st.floats(lo, hi, allow_nan=False))
        elif kind == "round":
            values[name] = float(draw(st.integers(int(lo), int(hi))))
        elif kind == "typed":
            typed[name] = draw(TYPED)
    date = draw(st.one_of(st.none(), DATES))
    if date is None and draw(st.booleans()):
        typed["date"] = draw(TYPED)
    return Visit(date=date, mode=draw(st.sampled_from(("active", "passive"))),
                 notes=draw(TEXT), typed=typed,
                 measured=draw(st.sampled_from((None, MEASURED))), **values)


@st.composite
def patients(draw) -> Patient:
    height = draw(st.one_of(st.none(), st.floats(1.0, 300.0, allow_nan=False)))
    birth = draw(st.one_of(st.none(), DATES))
    typed = {}
    if height is None and draw(st.booleans()):
        typed["height_cm"] = draw(TYPED)
    if birth is None and draw(st.booleans()):
        typed["birth_date"] = draw(TYPED)
    only_dated = [Visit(date=d, notes=n) for d, n in draw(st.lists(st.tuples(DATES, TEXT),
                                                                   max_size=2))]
    rows = draw(st.lists(visits(), max_size=4)) + only_dated
    segments = draw(st.sampled_from(({}, {"shoulder_girdle_cm": 22.1, "upper_arm_cm": 31.0,
                                          "forearm_cm": 25.4})))
    return Patient(name=draw(TEXT), birth_date=birth, register_number=draw(TEXT),
                   diagnosis=draw(TEXT), side=draw(st.sampled_from(("left", "right"))),
                   height_cm=height, segments_cm=segments,
                   visits=draw(st.permutations(rows)),
                   healthy=draw(st.one_of(st.none(), visits())),
                   reference=draw(st.sampled_from(REFERENCES)),
                   model=draw(st.sampled_from(SHEET_MODELS)),
                   view_choice=draw(st.sampled_from((None, {"rows": ["V1", "Vh"],
                                                            "compare": ["V1", "Vh"]}))),
                   notes=draw(TEXT), typed=typed)


def _fields(patient: Patient) -> dict:
    return {f.name: getattr(patient, f.name) for f in dataclasses.fields(Patient)
            if f.name not in ("id", "revision")}


def _not_computed(*_args, **_kwargs):
    raise RuntimeError("not computed in this test")


@pytest.mark.slow(cpu_s=45)  # fifteen patients through two databases, sync and the window
def test_a_patient_survives_every_store_and_the_window_field_by_field(qtbot, tmp_path,
                                                                      monkeypatch):
    monkeypatch.setattr(results_module, "compute_row", _not_computed)
    here, there = Database(tmp_path / "a.sqlite3"), Database(tmp_path / "b.sqlite3")
    server = open_storage(tmp_path / "server.sqlite3")
    window = make_window(qtbot, db=there)
    count = itertools.count()

    @settings(max_examples=15, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(patients())
    def round_trip(patient: Patient) -> None:
        n = next(count)
        expected = _fields(patient)
        document = PatientDocument(patient)
        path = tmp_path / f"{n}.aws"
        aws_file.save_patient(document.patient, path)
        here.save_patient(aws_file.load_patient(path))
        for laptop in (here, there):
            assert sync(laptop, server, server_key="identity").error is None
        number = there.id_of_uuid(patient.uuid)
        window.load_patient(there.load_patient(number))
        window.save_patient()  # a save of what the window holds, with no edit
        out = tmp_path / f"{n}-out.aws"
        assert main(["export", str(number), "--db", str(tmp_path / "b.sqlite3"),
                     "--out", str(out)]) == 0
        assert _fields(aws_file.load_patient(out)) == expected

    try:
        round_trip()
    finally:
        close_window(window)
        for db in (here, there, server):
            db.close()
