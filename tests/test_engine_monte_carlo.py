"""The converged method's Monte Carlo: sample sizes follow the bound, the estimate stays
unbiased (issue 28).

The reference volumes are the independent brute-force sweeps of tests/fixtures/
bruteforce.json (their own code, their own sampling), not the strata under test.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from awsapp.engine import continuum as C
from awsapp.engine.grid import CANDIDATE
from awsapp.engine.settings import Settings
from awsapp.engine.volume import _Problem, _Runner
from awsapp.engine.workspace import compute
from tests.helpers import arm

FIXTURE = json.loads((Path(__file__).parent / "fixtures" / "bruteforce.json").read_text())


def _goal(nu):
    """The bound the Monte Carlo aims at, as a share of V."""
    return min(C.MC_MARGIN * nu, C.MC_FLOOR)


def _inputs(name):
    entry = FIXTURE[name]
    if "limits_FM_Fm_AM_Am_RM_Rm" in entry:
        FM, Fm, AM, Am, RM, Rm = entry["limits_FM_Fm_AM_Am_RM_Rm"]
        return arm((FM, -Fm, AM, -Am, RM, -Rm), height=entry["height_cm"])
    return arm(name)


def _settings(name, nu):
    entry = FIXTURE[name]
    if entry.get("model") == "shoulder-complex":
        return Settings(model="shoulder-complex", girdle=entry["girdle"],
                        rotation_order=entry["rotation_order"], rel_error=nu)
    return Settings(rel_error=nu)


@pytest.mark.parametrize("name", ["W_L1", "W_R0", "SC_V1"])
def test_the_default_volume_holds_its_bound_and_the_reference(name):
    """ν = 10 %: the bound is below ν of V, and below the Monte Carlo's aim (1 % of V, the
    floor), and contains the brute-force volume, give or take the reference's own
    uncertainty."""
    result = compute(_inputs(name), _settings(name, 0.10), cache=None)
    ref = FIXTURE[name]
    assert result.method == "continuum" and result.converged
    assert result.error_dm3 <= _goal(0.10) * result.volume_dm3 < 0.10 * result.volume_dm3
    assert abs(result.volume_dm3 - ref["volume_dm3"]) <= result.error_dm3 + ref["uncertainty_dm3"]


def _strata(name, nu):
    """The strata the converged method measures at level 1, and what stratified_volume
    needs beside them."""
    prob = _Problem(_inputs(name), _settings(name, nu), 1)
    runner = _Runner(None, None, 1)
    test, origin, n, h = prob.reach_test(), prob.origin, prob.n0, prob.h0
    grid = np.full((n, n, n), CANDIDATE, dtype=np.uint8)
    prob.sweep(runner, grid, h, (0.0, 1.0))
    inner, cells, masks, _ = C.first_level(runner, test, origin, h, n, grid, (0.0, 1.0))
    inner1, cells1, masks1, _ = C.refine(runner, test, origin, h, cells, masks, (0.0, 1.0))
    inner_cm3 = len(inner) * h ** 3 + len(inner1) * (h / 2) ** 3
    strata = C.Strata([inner, inner1], cells1, 1, n)
    return runner, test, origin, h / 2, strata, masks1, inner_cm3


@pytest.mark.parametrize("name", ["W_L1", "SC_V1"])
def test_the_estimate_is_unbiased_over_seeds(name):
    """Eight runs of the Monte Carlo with other seeds, ν = 10 %: each bound holds, and their
    mean lies within three standard errors of the mean of the brute-force volume."""
    runner, test, origin, h, strata, masks, inner_cm3 = _strata(name, 0.10)
    runs = [C.stratified_volume(runner, test, origin, h, strata, masks, inner_cm3, seed,
                                (0.0, 1.0), 0.10) for seed in range(8)]
    estimates = np.array([r.estimate for r in runs]) / 1000
    sigmas = np.array([r.sigma for r in runs]) / 1000
    assert (3 * sigmas <= _goal(0.10) * estimates).all()
    assert len(set(estimates)) == len(runs)  # the seeds drew different points
    ref = FIXTURE[name]
    mean_sigma = np.sqrt((sigmas ** 2).sum()) / len(runs)
    assert abs(estimates.mean() - ref["volume_dm3"]) <= 3 * mean_sigma + ref["uncertainty_dm3"]
    # the stated σ is the spread the runs show (not far too small)
    assert estimates.std(ddof=1) <= 2.5 * np.sqrt((sigmas ** 2).mean())


def test_points_follow_the_bound():
    """A bound of 1 % of V (ν = 10 %, the floor) asks for fewer points than one of 0.5 %
    (ν = 1 %, half of ν): σ ∝ 1/sqrt(n) where points fall on both sides, 1/n in a stratum
    bounded by the rule of three. Every stratum gets at least its pilot, and far fewer
    points are drawn than the 60 000 of the fixed sample sizes before (issue 28)."""
    runner, test, origin, h, strata, masks, inner_cm3 = _strata("W_L1", 0.10)
    coarse = C.stratified_volume(runner, test, origin, h, strata, masks, inner_cm3, 1,
                                 (0.0, 1.0), 0.10)
    fine = C.stratified_volume(runner, test, origin, h, strata, masks, inner_cm3, 1,
                               (0.0, 1.0), 0.01)
    assert set(coarse.drawn) == {"surface", "shell", "inner", "rest"}
    assert min(coarse.drawn.values()) >= C.MC_PILOT
    assert 3 * coarse.sigma <= _goal(0.10) * coarse.estimate
    assert 3 * fine.sigma <= _goal(0.01) * fine.estimate
    assert fine.tested > 1.5 * coarse.tested
    assert coarse.tested < 20_000


@pytest.mark.parametrize("name", ["W_L1", "SC_V1"])
def test_the_label_grid_and_the_sorted_keys_give_the_same_strata(name):
    """Strata label the cells of a finest grid up to DENSE_CELLS and keep sorted keys
    beyond: the same shell in the same order, the same rest, the same volume."""
    runner, test, origin, h, dense, masks, inner_cm3 = _strata(name, 0.10)
    keys = C.Strata([dense.inner_keys_cells(lv) for lv in range(2)], dense.surface, 1,
                    dense.n0, dense_cells=0)
    assert dense.label is not None and keys.label is None
    assert np.array_equal(dense.shell, keys.shell) and len(dense.shell) > 100
    cells = np.random.default_rng(3).integers(0, dense.size, size=(100_000, 3))
    assert np.array_equal(dense.in_rest(cells), keys.in_rest(cells))
    assert 0 < dense.in_rest(cells).sum() < len(cells)
    one, other = (C.stratified_volume(runner, test, origin, h, s, masks, inner_cm3, 5,
                                      (0.0, 1.0), 0.10) for s in (dense, keys))
    assert one.estimate == other.estimate and one.sigma == other.sigma
