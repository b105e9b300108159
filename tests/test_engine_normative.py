"""The normal arm: normative RoM, its inputs and its workspace against the engine."""

from dataclasses import asdict, replace

import numpy as np
import pytest

from awsapp.engine.inputs import ANGLE_FIELDS, InputError, Segments
from awsapp.engine.normative import (
    NORMATIVE_SOURCES,
    normative_inputs,
    normative_reference,
    normative_rom,
)
from awsapp.engine.settings import Settings
from awsapp.engine.workspace import compute
from awsapp.records.demo import demo_patient


def test_aaos_values_and_caps():
    rom = normative_rom("AAOS")
    assert (rom.flexion, rom.retroflexion, rom.abduction, rom.adduction) == (180, 60, 180, 10)
    assert (rom.external_rotation, rom.internal_rotation) == (90, 70)
    assert (rom.elbow_flexion, rom.elbow_extension) == (150, 0)
    for name, value in asdict(rom).items():
        assert ANGLE_FIELDS[name][2] <= value <= ANGLE_FIELDS[name][1]
    assert "Norkin" in NORMATIVE_SOURCES["AAOS"] and "Greene" in NORMATIVE_SOURCES["AAOS"]


def test_inputs_carry_height_side_and_segments():
    inputs = normative_inputs(172, "right")
    assert (inputs.height_cm, inputs.side, inputs.mode) == (172.0, "right", "active")
    assert inputs.rom == normative_rom()
    assert inputs.segments_cm is None
    measured = Segments(22.0, 31.0, 25.0)
    assert normative_inputs("172,0", "left", segments_cm=measured).segments == measured


def test_bad_input_gets_field_messages():
    with pytest.raises(InputError) as err:
        normative_inputs(20, "up")
    assert set(err.value.errors) == {"height_cm", "side"}
    with pytest.raises(InputError) as err:
        normative_rom("WHO")
    assert "AAOS" in err.value.errors["normative_source"]


def test_volume_is_the_engines_volume_for_the_normative_rom():
    settings = Settings(rel_error=0.05)
    ref = normative_reference(180, "left", settings)
    direct = compute(normative_inputs(180, "left"), settings, cache=None)
    assert not direct.from_cache
    assert ref.volume_dm3 == pytest.approx(direct.volume_dm3, rel=1e-12)
    assert ref.inputs.rom == normative_rom()
    again = normative_reference(180, "left", settings)
    assert again.from_cache and again.volume_dm3 == ref.volume_dm3


CONVERGED_DM3 = {"W_L1": 231.9, "W_L2": 359.9, "W_L3": 398.3, "W_R0": 573.1}
"""The demo rows' converged volumes, H = 180 cm (docs/model.md, "Reproducing the 2004 paper")."""


def test_larger_than_every_demo_row_at_the_same_height():
    patient = demo_patient()
    normal = normative_reference(patient.height_cm, patient.side)
    assert normal.volume_dm3 == pytest.approx(601.95, abs=0.05)  # docs/model.md, "The normal arm"
    for name, volume in CONVERGED_DM3.items():
        assert normal.volume_dm3 > volume + normal.error_dm3, name


def test_scales_with_height_cubed_and_is_side_independent():
    tall = normative_reference(180, "left")
    short = normative_reference(150, "left")
    assert short.volume_dm3 / tall.volume_dm3 == pytest.approx((150 / 180) ** 3, rel=0.02)
    right = normative_reference(180, "right")
    assert right.volume_dm3 == pytest.approx(tall.volume_dm3, rel=0.01)
    assert right.shoulder_cm[0] > 0 > tall.shoulder_cm[0]


@pytest.mark.parametrize("model", ["simplified", "shoulder-complex"])
def test_a_workspace_scaled_to_another_height_is_the_one_computed_there(model):
    """Similarity in H (`WorkspaceResult.scaled`), against direct computations at 150 and
    195 cm from 180 cm, both sides. The papers' method gives the same points, grid, volume
    and bound to rounding (before the sweep snapped points on a cell face, 4-6 of the
    simplified model's 85 184 cells went one way or the other with the sign of a rounding
    error: 0.01 % of V). The converged method's exact test decides some lattice corners on
    its margin's zero plateau by rounding (docs/cohorts.md), so there the scaled and the
    direct volume agree within their bounds, which agree to a few per cent (checked on the
    default model, the batch's)."""
    paper = Settings(model=model, method="paper", resolution_deg=5.0, rel_error=0.1)
    base = compute(normative_inputs(180, "left"), paper, cache=None)
    for height, side in ((150, "right"), (195, "left")):
        want = compute(normative_inputs(height, side), paper, cache=None)
        got = base.scaled(normative_inputs(height, side))
        assert got.volume_dm3 == pytest.approx(want.volume_dm3, rel=1e-12)
        assert got.error_dm3 == pytest.approx(want.error_dm3, rel=1e-12)
        assert got.points.shape == want.points.shape
        assert np.allclose(got.points, want.points, rtol=0, atol=1e-4)  # float32 in cache
        assert np.allclose(got.occupancy.origin, want.occupancy.origin, rtol=1e-12)
        assert np.array_equal(got.occupancy.fraction, want.occupancy.fraction)
        assert got.shoulder_cm == pytest.approx(want.shoulder_cm, rel=1e-12)
        assert got.indices["compactness"] == pytest.approx(want.indices["compactness"],
                                                           rel=1e-9)
    if model != "simplified":  # the converged shoulder complex takes 3x longer; same code
        return
    converged = Settings(model=model)
    base = compute(normative_inputs(180, "left"), converged, cache=None)
    want = compute(normative_inputs(195, "left"), converged, cache=None)
    got = base.scaled(normative_inputs(195, "left"))
    assert got.error_dm3 == pytest.approx(base.error_dm3 * (195 / 180) ** 3, rel=1e-12)
    assert abs(got.volume_dm3 - want.volume_dm3) <= got.error_dm3 + want.error_dm3
    assert got.error_dm3 == pytest.approx(want.error_dm3, rel=0.05)
    assert got.converged and want.converged
    with pytest.raises(ValueError, match="same ranges"):
        base.scaled(replace(normative_inputs(195, "left"), mode="passive"))
    with pytest.raises(ValueError, match="from the height"):
        base.scaled(normative_inputs(195, "left", segments_cm=Segments(25, 33, 27)))


def test_a_cohorts_normal_arms_are_one_computation_scaled(tmp_path):
    """scaled=True (the batch, the cohort window): one workspace per model and settings, at
    180 cm on the left, whatever the heights and sides asked; the patient's own (default)
    is computed at its height."""
    from awsapp.engine.cache import ResultCache
    from awsapp.engine.normative import REFERENCE_HEIGHT_CM

    paper = Settings(method="paper", resolution_deg=5.0, rel_error=0.1)
    cache = ResultCache(tmp_path)
    got = {(h, side): normative_reference(h, side, paper, cache=cache, scaled=True)
           for h, side in ((150, "left"), (163, "right"), (195, "right"))}
    assert len(list(tmp_path.glob("*.npz"))) == 1  # the reference arm only
    base = compute(normative_inputs(REFERENCE_HEIGHT_CM, "left"), paper, cache=None)
    for (h, side), result in got.items():
        assert result.inputs == normative_inputs(h, side)
        assert result.volume_dm3 == pytest.approx(base.volume_dm3 * (h / 180) ** 3, rel=1e-12)
        assert (result.shoulder_cm[0] > 0) == (side == "right")
    normative_reference(163, "right", paper, cache=cache)
    assert len(list(tmp_path.glob("*.npz"))) == 2  # the direct one is computed at 163 cm
