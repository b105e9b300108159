"""A normal arm when no healthy side exists: the workspace of normative ranges of motion.

When both arms are involved, % of the healthy arm and the deficit have no reference. This
module gives one: the engine's workspace for textbook ranges of motion at the patient's
height and side, computed (and cached) exactly like any sheet row.

Source "AAOS": the American Academy of Orthopaedic Surgeons' average ranges, as tabulated
by Norkin & White (Measurement of Joint Motion, 5th ed., 2016, table of shoulder and elbow
ROM) after Greene & Heckman (The Clinical Measurement of Joint Motion, AAOS 1994). Values
in degrees, as the sheet writes them (positive magnitudes from the reference pose):

- flexion 180 (Fl.) and extension 60 (R.Fl., the sheet's retroflexion);
- abduction 180 (Abd.);
- adduction 10 (Add.): AAOS gives no adduction from the anatomical position (the arm meets
  the trunk; its 'horizontal adduction' is measured from 90° of abduction and is not this
  angle). The sheet's Add. is measured from the reference pose, and the papers' healthy
  rows use 10 (2004 paper, Table 1), so 10 is used; caveat: a clinic convention, not AAOS;
- external (lateral) rotation 90 and internal (medial) rotation 70 (Ext.r., Int.r.),
  measured in AAOS with the arm abducted 90° and the elbow flexed 90°; the model applies
  them about the humerus at every elevation, like the clinic's own measurements;
- elbow flexion 150 and extension 0 (Elb.fl., Elb.ext.): AAOS lists no hyperextension.

AAOS values are averages of healthy adults and not age- or sex-specific; motions above 90°
of elevation in AAOS include the shoulder girdle (scapulothoracic motion), which the
simplified model folds into its one spherical joint, as it does for every sheet row. Every
value lies within the sheet's limits (`inputs.ANGLE_FIELDS`), so a normal arm is always a
valid sheet row.
"""

from __future__ import annotations

from dataclasses import asdict

from .cache import DEFAULT_CACHE, ResultCache
from .inputs import ANGLE_FIELDS, ArmInputs, InputError, Rom, Segments, parse_sheet
from .settings import Settings
from .workspace import WorkspaceResult, compute

NORMATIVE_SOURCES = {
    "AAOS": ("American Academy of Orthopaedic Surgeons, as tabulated by Norkin CC, White DJ. "
             "Measurement of Joint Motion: A Guide to Goniometry, 5th ed. F.A. Davis, 2016; "
             "after Greene WB, Heckman JD. The Clinical Measurement of Joint Motion. AAOS, "
             "1994. Adduction 10° (not in AAOS) as in the healthy row of Klopčar & "
             "Lenarčič, Informatica 28 (2004), Table 1."),
}
"""Normative RoM sources: name -> citation (with the values that do not come from it)."""

_NORMATIVE_ROM = {
    "AAOS": Rom(flexion=180.0, retroflexion=60.0, abduction=180.0, adduction=10.0,
                external_rotation=90.0, internal_rotation=70.0, elbow_flexion=150.0,
                elbow_extension=0.0),
}


def _checked_source(source: str) -> str:
    if source not in _NORMATIVE_ROM:
        raise InputError({"normative_source": (
            f"Unknown normative source '{source}' (known: {', '.join(NORMATIVE_SOURCES)})")})
    return source


def normative_rom(source: str = "AAOS") -> Rom:
    """The normative ranges of one source, each capped by the sheet's largest magnitude."""
    rom = asdict(_NORMATIVE_ROM[_checked_source(source)])
    return Rom(**{k: min(v, ANGLE_FIELDS[k][1]) for k, v in rom.items()})


def normative_inputs(height_cm, side: str, source: str = "AAOS",
                     segments_cm: Segments | None = None) -> ArmInputs:
    """Engine inputs of a normal arm at this height and side; raises InputError if invalid.

    Goes through `parse_sheet`, so a bad height, side or segment length gets the same
    message as on the form.
    """
    shared = {"height_cm": height_cm, "side": side}
    if segments_cm is not None:
        shared.update(shoulder_girdle_cm=segments_cm.shoulder_girdle,
                      upper_arm_cm=segments_cm.upper_arm, forearm_cm=segments_cm.forearm)
    return normative_row_inputs(shared, source)


def normative_row_inputs(shared: dict, source: str = "AAOS") -> ArmInputs:
    """Engine inputs of the normal arm as one more row of a sheet: `shared` holds what the
    sheet's rows share (height_cm, side, any segment lengths, as typed or stored); raises
    InputError with the form's messages."""
    return parse_sheet({**asdict(normative_rom(source)), "mode": "active", **shared})


REFERENCE_HEIGHT_CM = 180.0
"""The height at which the normal arm is computed; every other height is scaled from it
(at 180 cm, the demo patient's, the result is the direct one)."""


def normative_reference(height_cm, side: str, settings: Settings | None = None,
                        source: str = "AAOS", segments_cm: Segments | None = None,
                        progress=None, cancel=None,
                        cache: ResultCache | None = DEFAULT_CACHE,
                        scaled: bool = False) -> WorkspaceResult:
    """The workspace of the normal arm: `compute` of `normative_inputs`, cached likewise.

    scaled (for cohorts, the batch and the cohort window): with the segments from the
    height, the normal arm is computed once per model and settings, left, at
    REFERENCE_HEIGHT_CM, and scaled to the height and side asked (`WorkspaceResult.scaled`:
    the model is similar in H), so a cohort of many heights computes one normal arm instead
    of one per height and side (3 s of CPU each on the loaded machine). The scaled volume is
    as exact as a direct computation, within the same bound, but not the same number to the
    last digit: the converged method draws its Monte Carlo points and lattice corners at
    other places (docs/engine-speed.md, "Similarity in the height"). Without it, the
    patient's own height is computed directly, as the window's sheet row Vn is.
    """
    inputs = normative_inputs(height_cm, side, source, segments_cm)
    if not scaled or segments_cm is not None:  # measured lengths do not scale with H
        return compute(inputs, settings, progress=progress, cancel=cancel, cache=cache)
    base = compute(normative_inputs(REFERENCE_HEIGHT_CM, "left", source), settings,
                   progress=progress, cancel=cancel, cache=cache)
    return base.scaled(inputs)
