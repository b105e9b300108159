"""Patients that are hard to store: diacritics, odd dates, empty angles, notes with quotes."""

from __future__ import annotations

import datetime as dt

from awsapp.records.patient import Patient, Visit

MEASURED = {"file": "Reach trial 3 ščž.c3d", "sha256": "0123456789abcdef" * 4, "format": "c3d",
            "wrist": ["RSTY", "USTY"], "shoulder": None,
            "shoulder_offset_cm": [12.5, -3.0, 140.25], "frames": 1200,
            "points_cm": [[20.5, 30.25, -10.0], [-1e-3, 59.99, 0.0], [22.0, 0.5, -40.125]],
            "planes": ["frontal", "sagittal", "frontal"]}
"""A measured reach of a visit (records.measured_data), awkward in name and numbers."""


def tricky_patient() -> Patient:
    return Patient(
        name="Čebašek Žiga Šušteršič",
        birth_date=dt.date(1900, 2, 28),
        register_number="ŽŠČ-0042/ć",
        diagnosis='Rotator cuff "tear", right → left?\nsecond line',
        side="right",
        height_cm=172.5,
        segments_cm={"shoulder_girdle_cm": 22.1, "upper_arm_cm": 31.0, "forearm_cm": 25.4},
        visits=[
            Visit(date=dt.date(2024, 2, 29), flexion=65.5, retroflexion=45, abduction=80,
                  adduction=10, external_rotation=25, internal_rotation=55,
                  elbow_flexion=140, elbow_extension=-10, mode="passive",
                  notes='Pain at 60°, "sharp"\nline 2 \'quoted\' \\ backslash; tab\there',
                  measured=MEASURED),
            Visit(date=None, flexion=None, retroflexion=None, abduction=95.25, adduction=None,
                  external_rotation=None, internal_rotation=None, notes=""),
            Visit(date=dt.date(2025, 12, 31), flexion=180, retroflexion=90, abduction=180,
                  adduction=90, external_rotation=135, internal_rotation=135,
                  notes="=SUM(A1:A9) looks like a formula"),
        ],
        healthy=Visit(flexion=170, retroflexion=60, abduction=170, adduction=10,
                      external_rotation=90, internal_rotation=60, notes="zdrava roka ščž"),
        reference="normal",
        model="shoulder-complex",
        view_choice={"rows": ["V1", "V3", "Vn"], "compare": ["V3", "Vn"]},
        notes="Opombe: ČŠŽ čšž ĆĐ ćđ\n\"quoted\" and 'single'\r\nCRLF line",
        uuid="1b4e28ba-2fa1-41d2-883f-0016d3cca427",
    )


def typed_patient() -> Patient:
    """What the form stores for cells that are not valid: each kept as typed, without a
    value (a refused flexion, a range, dates not in the calendar, a height of 300 cm)."""
    return Patient(
        name="Typed Cells",
        typed={"birth_date": "31.2.1968", "height_cm": "300"},
        visits=[
            Visit(date=dt.date(2024, 3, 1), flexion=100, retroflexion=40, abduction=90,
                  adduction=10, external_rotation=45, internal_rotation=50),
            Visit(retroflexion=40, adduction=10, external_rotation=45, internal_rotation=50,
                  typed={"flexion": "190", "abduction": "45-50", "date": "31.2.2024"}),
        ],
        healthy=Visit(typed={"flexion": "170?"}),  # only a cell that is not valid
        uuid="6f1c1d52-93a7-4bb1-a0a4-5b2f3c9d7e10",
    )
