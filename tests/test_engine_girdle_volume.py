"""The shoulder complex with the girdle fixed by the humerus: exact test and converged volume."""

import json
from pathlib import Path

import numpy as np
import pytest

from awsapp.engine import girdle_reach as GR
from awsapp.engine.forward import pose, pose_angles
from awsapp.engine.limits import rotation_range
from awsapp.engine.params import P_RM, P_RMAX
from awsapp.engine.settings import Settings
from awsapp.engine.volume import parameter_vector, pose_domain
from awsapp.engine.workspace import compute
from tests.helpers import arm

FIXTURE = json.loads((Path(__file__).parent / "fixtures" / "bruteforce.json").read_text())
GIRDLE_CASES = sorted(k for k, v in FIXTURE.items() if v.get("model") == "shoulder-complex")
FROZEN = (105, 30, 50, 0, 5, 35)  # 2007 Table 1, first row: Fl, R.Fl, Abd, Add, Ext.r, Int.r


def _test(inputs, settings):
    P = parameter_vector(inputs, settings)
    table = GR.girdle_table(np.full((1, 2), 0.5), pose_domain(inputs, settings).girdle_shift_cm)
    return P, table


def _margins(P, table, pts):
    return np.array([GR.girdle_margin(P, table, *p) for p in pts])


@pytest.mark.parametrize("order", ["RR*RA*RF", "RA*RF*RR"])
@pytest.mark.parametrize("rom, height", [(None, 180), (FROZEN, 158)])
def test_every_forward_pose_is_reachable(order, rom, height):
    """Wrist points of random valid poses (engine forward kinematics, middle girdle)."""
    inputs = arm("W_R0" if rom is None else rom, height=height)
    settings = Settings(model="shoulder-complex", girdle="middle", rotation_order=order)
    P, table = _test(inputs, settings)
    rng = np.random.default_rng(11)
    out, u, pts = np.zeros(9), np.full(6, 0.5), []
    while len(pts) < 1500:
        u[:4] = rng.random(4)
        if pose(P, u, out) == 0:
            pts.append(out[6:].copy())
    hits = np.zeros(len(pts), dtype=np.uint8)
    GR.reachable_points(P, table, np.array(pts), hits)
    assert hits.all()


@pytest.mark.parametrize("order", ["RR*RA*RF", "RA*RF*RR"])
def test_points_beyond_the_limits_are_not_reachable(order):
    """A nearly straight arm 120° abducted puts the wrist where only a humeral elevation
    near 120° gets it: the healthy arm reaches it, the frozen shoulder (at most about 105°
    of elevation) does not. Points beyond reach from any girdle position and inside the
    trunk are never reachable."""
    settings = Settings(model="shoulder-complex", rotation_order=order)
    healthy = _test(arm("W_R0"), settings)
    frozen_inputs = arm(FROZEN, height=180)
    frozen = _test(frozen_inputs, settings)
    P = healthy[0]
    lo, hi = rotation_range(P[P_RM], P[P_RMAX], 120.0, 0.0)
    out = np.zeros(9)
    assert pose_angles(P, 120.0, 0.0, (lo + hi) / 2, -85.0, 0.5, 0.5, out) == 0
    wide = out[6:].copy()
    assert _margins(*healthy, [wide])[0] >= 0
    assert _margins(*frozen, [wide])[0] < 0
    seg = frozen_inputs.segments
    shift = pose_domain(frozen_inputs, settings).girdle_shift_cm
    far = [-seg.shoulder_girdle, 0.0, -(seg.reach + shift + 1)]
    trunk = [0.0, 0.0, -20.0]
    assert (_margins(*healthy, [far, trunk]) < 0).all()


@pytest.mark.parametrize("name", GIRDLE_CASES)
def test_converged_volume_agrees_with_brute_force(name):
    """ν = 1 %: within 1 % of the independent dense sweep, the ± containing it."""
    entry = FIXTURE[name]
    FM, Fm, AM, Am, RM, Rm = entry["limits_FM_Fm_AM_Am_RM_Rm"]
    inputs = arm((FM, -Fm, AM, -Am, RM, -Rm), height=entry["height_cm"])
    settings = Settings(model="shoulder-complex", girdle=entry["girdle"],
                        rotation_order=entry["rotation_order"], rel_error=0.01)
    result = compute(inputs, settings, cache=None)
    ref = entry["volume_dm3"]
    assert result.method == "continuum" and result.converged
    assert abs(result.volume_dm3 - ref) / ref < 0.01
    assert result.rel_error < 0.01
    # the reported ± contains the reference, give or take the reference's own uncertainty
    assert abs(result.volume_dm3 - ref) <= result.error_dm3 + entry["uncertainty_dm3"]


def test_a_swept_girdle_keeps_the_papers_sweep_and_says_so():
    result = compute(arm(FROZEN, height=158), Settings(model="shoulder-complex", girdle="sweep",
                                                      rel_error=0.1, max_level=1), cache=None)
    assert result.method == "paper"
    assert any("sweep" in note for note in result.notes)
