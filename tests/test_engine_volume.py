"""Workspace volumes: the paper's figures, convergence to brute force, symmetry, monotony."""

import json
from pathlib import Path

import numpy as np
import pytest

from awsapp.engine.settings import PAPER_SETTINGS, PRECISE_SETTINGS, BodySettings, Settings
from awsapp.engine.workspace import compute
from awsapp.records.demo import PUBLISHED_DM3
from tests.helpers import arm

FIXTURE = json.loads((Path(__file__).parent / "fixtures" / "bruteforce.json").read_text())


@pytest.fixture(scope="module")
def paper_volumes():
    return {name: compute(arm(name), PAPER_SETTINGS, cache=None) for name in PUBLISHED_DM3}


def test_paper_method_reproduces_the_2004_table(paper_volumes):
    """The paper's procedure (5°, ν = 10 %, H = 180 cm) against Table 2.

    The healthy arm and the second visit come within the paper's own ±10 %; the first and
    third visits come out larger than published (about +28 % and +15 %) with every
    convention we tried (docs/model.md, "Reproducing the 2004 paper") and every body of
    docs/fidelity.md (§1, §5: W_L1's Table 1 row and its 190.4 dm³ are inconsistent under
    the paper's own equations). These bounds pin that.
    """
    dev = {k: paper_volumes[k].volume_dm3 / PUBLISHED_DM3[k] - 1 for k in PUBLISHED_DM3}
    assert abs(dev["W_R0"]) < 0.05
    assert abs(dev["W_L2"]) < 0.10
    assert 0.0 < dev["W_L3"] < 0.20
    assert 0.0 < dev["W_L1"] < 0.35
    # the paper's own ordering of the involved arm against the healthy one
    assert max(paper_volumes[k].volume_dm3 for k in ("W_L1", "W_L2", "W_L3")) < \
        paper_volumes["W_R0"].volume_dm3
    # relative errors of the order the sheet prints (8 % to 11 %)
    for result in paper_volumes.values():
        assert 0.05 < result.rel_error < 0.13
        assert len(result.levels) == 2  # one refinement, as ν = 10 % ends it


def test_paper_method_levels_follow_eq_13(paper_volumes):
    level0 = paper_volumes["W_R0"].levels[0]
    assert level0["n"] == 22  # L/n > (dH + dF) tan 5° for L = 2 (dH + dF)
    assert level0["cell_cm"] == pytest.approx(2 * (33.3 + 26.28) / 22)


@pytest.mark.parametrize("name", sorted(k for k, v in FIXTURE.items()
                                         if v.get("model", "simplified") == "simplified"))
def test_precise_volume_agrees_with_brute_force(name):
    ref = FIXTURE[name]["volume_dm3"]
    result = compute(arm(name), PRECISE_SETTINGS, cache=None)
    assert result.converged
    assert abs(result.volume_dm3 - ref) / ref < 0.01
    assert result.rel_error < 0.01
    # the reported ± contains the reference, give or take the reference's own uncertainty
    # (the spread of its extrapolation to zero voxel size, see make_bruteforce.py)
    assert abs(result.volume_dm3 - ref) <= result.error_dm3 + FIXTURE[name]["uncertainty_dm3"]


def test_left_and_right_arm_are_mirror_images():
    left = compute(arm("W_L2", side="left"), cache=None)
    right = compute(arm("W_L2", side="right"), cache=None)
    assert left.volume_dm3 == pytest.approx(right.volume_dm3)
    assert left.shoulder_cm[0] == -right.shoulder_cm[0] < 0
    assert left.indices["parts_dm3"]["lateral"] == pytest.approx(
        right.indices["parts_dm3"]["lateral"], rel=1e-6)
    assert left.indices["centroid_cm"]["lateral"] == pytest.approx(
        right.indices["centroid_cm"]["lateral"])
    assert np.allclose(left.occupancy.fraction[::-1], right.occupancy.fraction)


def test_the_two_sides_of_one_row_share_a_cache_entry():
    """A right arm is the left one mirrored, so the cache hands the left arm's entry to the
    right one (a cohort's identical rows on opposite sides compute once); what comes back
    is the mirror image, as a computation of its own gives it."""
    from awsapp.engine.cache import ResultCache

    quick = Settings(resolution_deg=12.0, max_level=1)
    cache = ResultCache(disk=False)
    right = compute(arm("W_L2", side="right"), quick, cache=cache)
    left = compute(arm("W_L2", side="left"), quick, cache=cache)
    assert not right.from_cache and left.from_cache
    alone = compute(arm("W_L2", side="left"), quick, cache=None)
    assert left.volume_dm3 == alone.volume_dm3 and left.error_dm3 == alone.error_dm3
    assert np.array_equal(left.occupancy.fraction, alone.occupancy.fraction)
    assert np.array_equal(right.occupancy.fraction, alone.occupancy.fraction[::-1])
    assert left.shoulder_cm[0] == -right.shoulder_cm[0] < 0


@pytest.mark.parametrize("field, more", [("flexion", 30), ("external_rotation", 20),
                                         ("abduction", 20), ("retroflexion", 15)])
def test_larger_range_never_gives_smaller_volume(field, more):
    base = list(arm("W_L1").rom.__dict__.values())[:6]
    names = ("flexion", "retroflexion", "abduction", "adduction", "external_rotation",
             "internal_rotation")
    bigger = [v + more if n == field else v for n, v in zip(names, base, strict=True)]
    small = compute(arm(tuple(base)), cache=None)
    large = compute(arm(tuple(bigger)), cache=None)
    assert large.volume_dm3 > small.volume_dm3 - (small.error_dm3 + large.error_dm3)
    paper_small = compute(arm(tuple(base)), PAPER_SETTINGS, cache=None)
    paper_large = compute(arm(tuple(bigger)), PAPER_SETTINGS, cache=None)
    assert paper_large.volume_dm3 >= paper_small.volume_dm3 * 0.99


def test_body_only_removes_workspace():
    with_body = compute(arm("W_R0"), cache=None)
    without = compute(arm("W_R0"), Settings(body=BodySettings(enabled=False)), cache=None)
    assert without.volume_dm3 > with_body.volume_dm3 + 5


def test_volume_scales_with_height_cubed():
    small = compute(arm("W_L3", height=150), cache=None)
    tall = compute(arm("W_L3", height=200), cache=None)
    assert tall.volume_dm3 / small.volume_dm3 == pytest.approx((200 / 150) ** 3, rel=0.02)


def test_indices_are_consistent():
    result = compute(arm("W_R0"), cache=None)
    ind = result.indices
    parts = ind["parts_dm3"]
    for a, b in (("anterior", "posterior"), ("superior", "inferior"), ("medial", "lateral")):
        assert parts[a] + parts[b] == pytest.approx(result.volume_dm3, rel=1e-3)
    assert 0.3 < ind["compactness"] <= 1.0
    assert parts["anterior"] > parts["posterior"]  # the healthy arm reaches mostly forward
    assert parts["lateral"] > parts["medial"]
    assert ind["extent_cm"]["lateral"] > 50
    sections = result.sections()
    assert set(sections) == {"frontal", "sagittal", "horizontal"}
    for s in sections.values():
        assert s["fraction"].ndim == 2 and s["fraction"].max() > 0.9


def test_compactness_of_a_ball_is_one():
    from awsapp.engine.indices import compute_indices
    from awsapp.engine.volume import Occupancy

    m, cell = 80, 1.0
    c = (np.arange(m) + 0.5 - m / 2) * cell
    x, y, z = np.meshgrid(c, c, c, indexing="ij")
    ball = (x ** 2 + y ** 2 + z ** 2 <= 30 ** 2).astype(np.float32)
    occ = Occupancy(ball, np.array([-m / 2 * cell] * 3), cell)
    ind = compute_indices(occ, np.zeros(3), "left")
    assert ind["compactness"] == pytest.approx(1.0, abs=0.01)
    assert ind["volume_dm3"] == pytest.approx(4 / 3 * np.pi * 30 ** 3 / 1000, rel=0.01)
    assert ind["parts_pct"]["anterior"] == pytest.approx(50, abs=0.5)
