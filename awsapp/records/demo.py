"""The demo patient: the hemiplegic patient of the 2004 paper (Informatica 28, Table 1).

Left (involved) arm, H = 180 cm, visits 4.7.02, 19.7.02 and 5.8.02, and the healthy right
arm. The paper gives the initials "V. D." and the birth year 1958 only; the day and month
below are placeholders of this demo, marked as such in its notes.
"""

from __future__ import annotations

import datetime as dt

from .patient import Patient, Visit

# (date, Fl., R.Fl., Abd., Add., Ext.r., Int.r.) from Table 1 / Fig. 6
TABLE_1 = (
    (dt.date(2002, 7, 4), 65, 45, 80, 10, 25, 55),
    (dt.date(2002, 7, 19), 140, 55, 95, 10, 40, 60),
    (dt.date(2002, 8, 5), 120, 80, 95, 10, 50, 45),
)
HEALTHY = (170, 60, 170, 10, 90, 60)
DEMO_UUID = "00000000-0000-4000-8000-000000002004"
"""The demo patient's fixed identity: the window tells it is the demo by it."""
PUBLISHED_DM3 = {"W_L1": 190.4, "W_L2": 401.4, "W_L3": 364.3, "W_R0": 598.2}
"""Table 2 of the 2004 paper (ν <= 10 %, H = 180 cm)."""


def _visit(values, date=None) -> Visit:
    fl, rfl, abd, add, ext, int_ = values
    return Visit(date=date, flexion=fl, retroflexion=rfl, abduction=abd, adduction=add,
                 external_rotation=ext, internal_rotation=int_, mode="active")


def demo_patient() -> Patient:
    return Patient(
        name="V. D.",
        birth_date=dt.date(1958, 1, 1),
        register_number="DEMO-2004",
        diagnosis="Hemiplegia, left side (demo: Klopčar & Lenarčič, Informatica 2004)",
        side="left",
        height_cm=180.0,
        visits=[_visit(row[1:], row[0]) for row in TABLE_1],
        healthy=_visit(HEALTHY),
        notes="Demo patient from the 2004 paper; birth day and month are not published.",
        uuid=DEMO_UUID,
    )
