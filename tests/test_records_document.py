"""The patient document (records.document): how a cell's text becomes the stored state, and
that every command's opposite gives back exactly what was there."""

from __future__ import annotations

import copy
import datetime as dt

import pytest

from awsapp.engine.numbers import NotANumber, number_text, parse_number
from awsapp.records.document import PATIENT, DocumentError, PatientDocument
from awsapp.records.patient import Patient, Visit
from tests.records_samples import MEASURED, tricky_patient


def test_one_number_reader_takes_the_decimal_comma_and_refuses_the_infinite():
    assert parse_number("65,5") == 65.5 == parse_number(" 65.5° ")
    assert parse_number(7) == 7.0
    for text in ("1e400", "nan", "-inf", 10 ** 400):
        with pytest.raises(NotANumber) as info:
            parse_number(text)
        assert not info.value.finite
    for text in ("a lot", "45-50", "", True):
        with pytest.raises(NotANumber):
            parse_number(text)


def test_a_number_is_written_to_its_last_digit():
    for value in (65.0, 65.5, 65.1234567, 172.33333333333334, 1e-7, -10.0):
        assert parse_number(number_text(value)) == value
    assert number_text(65.0) == "65" and number_text(65.1234567) == "65.1234567"


def test_a_cell_holds_its_value_or_its_text_never_both():
    doc = PatientDocument(Patient(height_cm=180.0))
    doc.apply(doc.cell_texts("V1", {"flexion": "100,5", "abduction": "190",
                                    "retroflexion": "45-50", "date": "3.4.2024"}))
    [visit] = doc.patient.visits
    assert (visit.flexion, visit.abduction, visit.retroflexion) == (100.5, None, None)
    assert visit.typed == {"abduction": "190", "retroflexion": "45-50"}
    assert visit.date == dt.date(2024, 4, 3)
    doc.apply(doc.cell_texts(PATIENT, {"height_cm": "1e400", "birth_date": "31.2.1968",
                                       "name": "  Ana  "}))
    assert doc.patient.height_cm is None and doc.patient.birth_date is None
    assert doc.patient.typed == {"height_cm": "1e400", "birth_date": "31.2.1968"}
    assert doc.patient.name == "Ana"


def test_a_date_or_a_note_alone_makes_a_visit_and_a_cleared_row_lets_go_of_its_reach():
    doc = PatientDocument(Patient())
    doc.apply(doc.cell_texts("V2", {"notes": "did not come"}))
    assert doc.patient.visits == [Visit(notes="did not come")]
    doc.apply(doc.cell_texts("V1", {"date": "1.2.2024"}))
    assert [v.date for v in doc.patient.visits] == [dt.date(2024, 2, 1), None]
    doc.apply(doc.measured("V1", MEASURED))
    doc.apply(doc.cell_texts("V1", {"date": ""}))
    assert doc.patient.visits == [Visit(notes="did not come")]
    assert doc.row("V1").measured is None


def test_every_change_is_undone_exactly_also_values_no_cell_could_show():
    patient = tricky_patient()
    patient.visits[0].flexion = 200.0  # the file may hold it; the engine refuses it
    before = copy.deepcopy(patient)
    doc = PatientDocument(patient)
    changes = [doc.cell_texts("V1", {"flexion": "65"}), doc.cell_texts("V2", {"abduction": ""}),
               doc.cell_texts("Vh", {"notes": "", "date": "2.3.2024"}),
               doc.cell_texts(PATIENT, {"name": "X", "height_cm": "300", "notes": ""}),
               doc.choice(PATIENT, "model", "simplified"), doc.choice("V3", "mode", "passive"),
               doc.view_choice(None), doc.measured("V1", None),
               doc.cell_texts("V7", {"notes": "a new row far below"})]
    undo = []
    for change in changes:
        assert doc.changes(change)
        undo.append(doc.apply(change))
    assert patient != before
    for change in reversed(undo):
        doc.apply(change)
    assert patient == before


def test_a_text_that_cannot_be_stored_is_refused_in_one_line():
    doc = PatientDocument(Patient())
    with pytest.raises(DocumentError) as info:
        doc.cell_texts(PATIENT, {"name": "Eve \ud800"})
    assert "\n" not in str(info.value) and "name" in str(info.value)
    assert doc.patient == Patient(uuid=doc.patient.uuid)


def test_a_cell_keeps_a_text_that_means_the_stored_value():
    doc = PatientDocument(Patient(height_cm=172.5))
    assert doc.shows(PATIENT, "height_cm", "172,5") and doc.cell_text(PATIENT, "height_cm") \
        == "172.5"
    assert not doc.shows(PATIENT, "height_cm", "172")


def test_a_new_sheet_with_only_a_note_is_a_patient_to_save(db):
    from awsapp.records.session import PatientSession

    session = PatientSession(db)
    doc = PatientDocument(session.patient)
    assert session.is_untouched_new()
    doc.apply(doc.cell_texts(PATIENT, {"notes": "phoned, comes Monday"}))
    session.edited()
    assert not session.is_untouched_new() and session.save().ok
    assert [db.load_patient(s.id).notes for s in db.list_patients()] == ["phoned, comes Monday"]


def test_a_row_emptied_before_later_visits_renames_the_view_choice_as_a_reopening_shows_it(db):
    """The saved visits close up over an empty row (V3 becomes V2), so the saved view
    choice must name them so, or a reopened patient draws and compares other rows; the
    sheet's own keys stay as they are while it is open, and undo gives both back."""
    choice = {"rows": ["V1", "V3", "Vh"], "compare": ["V3", "Vh"]}
    patient = Patient(height_cm=180.0, visits=[Visit(notes=n) for n in ("a", "b", "c")],
                      healthy=Visit(notes="h"), view_choice=choice)
    doc = PatientDocument(copy.deepcopy(patient))
    undo = doc.apply(doc.cell_texts("V2", {"notes": ""}))
    assert [v.notes for v in doc.patient.visits] == ["a", "c"]
    assert doc.patient.view_choice == {"rows": ["V1", "V2", "Vh"], "compare": ["V2", "Vh"]}
    assert doc.view_choice_on_sheet() == choice
    db.save_patient(doc.patient)
    reopened = PatientDocument(db.load_patient(doc.patient.id))
    assert reopened.view_choice_on_sheet() == {"rows": ["V1", "V2", "Vh"],
                                               "compare": ["V2", "Vh"]}
    assert reopened.row("V2").notes == "c"  # the row drawn and compared before: "c"

    doc.apply(undo)
    assert doc.patient.view_choice == choice and len(doc.patient.visits) == 3
    doc.apply(doc.cell_texts("V3", {"notes": ""}))  # the compared row itself emptied
    doc.apply(doc.cell_texts("V1", {"notes": ""}))  # ... and one before the rest
    assert doc.patient.view_choice is None  # nothing to compare: the sheet leads again
    doc.apply(doc.cell_texts("V3", {"notes": "c"}))
    assert doc.patient.view_choice == {"rows": ["V2", "Vh"], "compare": ["V2", "Vh"]}
    assert [v.notes for v in doc.patient.visits] == ["b", "c"]
