"""Relative surface area per quadrant (Kurillo et al. 2012) from the engine's workspace."""

from dataclasses import replace

import numpy as np
import pytest

from awsapp.engine import rsa
from awsapp.engine.inputs import ANGLE_FIELDS, parse_sheet
from awsapp.engine.rsa import (
    QUADRANTS,
    hemisphere_directions,
    occupancy_reached,
    relative_surface_area,
)
from awsapp.engine.settings import BodySettings, Settings
from awsapp.engine.volume import Occupancy
from awsapp.records.demo import demo_patient

FULL = dict(height_cm=180, side="left", flexion=180, retroflexion=90, abduction=180,
            adduction=90, external_rotation=135, internal_rotation=135)


def _demo_rows():
    p = demo_patient()
    return [("healthy", p.healthy_inputs())] + [
        (f"V{i + 1}", p.visit_inputs(v)) for i, v in enumerate(p.visits)]


def test_lattice_is_uniform_on_the_frontal_hemisphere():
    d = hemisphere_directions(20000)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0)
    assert (d[:, 1] > 0).all()
    # equal-area: the mean of y over a hemisphere is 1/2, each quadrant holds a quarter
    assert d[:, 1].mean() == pytest.approx(0.5, abs=1e-3)
    for sx in (1, -1):
        for sz in (1, -1):
            share = np.mean((sx * d[:, 0] > 0) & (sz * d[:, 2] > 0))
            assert share == pytest.approx(0.25, abs=0.002)


def test_full_hemisphere_gives_one(monkeypatch):
    monkeypatch.setattr(rsa, "_reached", lambda inputs, settings, pts: np.ones(len(pts), bool))
    r = relative_surface_area(parse_sheet(FULL), cache=None)
    assert r["total"] == pytest.approx(1.0, abs=1e-9)
    for q in QUADRANTS:
        assert r["quadrants"][q] == pytest.approx(0.25, abs=0.002)
        assert r["fill"][q] == pytest.approx(1.0, abs=1e-9)


def test_upper_half_only_gives_one_half(monkeypatch):
    def above(inputs, settings, pts):
        return pts[:, 2] > 0

    monkeypatch.setattr(rsa, "_reached", above)
    r = relative_surface_area(parse_sheet(FULL), cache=None)
    assert r["total"] == pytest.approx(0.5, abs=0.002)
    assert r["quadrants"]["Q4"] == r["quadrants"]["Q2"] == 0
    assert r["fill"]["Q3"] == r["fill"]["Q1"] == 1


def test_engine_full_rom_without_body_reaches_the_whole_hemisphere():
    inputs = parse_sheet(FULL)
    free = relative_surface_area(inputs, Settings(body=BodySettings(enabled=False)),
                                 n_points=4000)
    assert free["total"] == pytest.approx(1.0, abs=0.005)
    with_body = relative_surface_area(inputs, n_points=4000)
    # the trunk blocks reaching across and down the body, never on the arm's own side
    assert with_body["fill"]["Q2"] < 0.97
    assert with_body["fill"]["Q3"] == pytest.approx(1.0, abs=0.005)


def test_occupancy_reading_matches_a_synthetic_ball():
    cell = 2.0
    m = 40
    origin = np.array([-40.0, -40.0, -40.0])
    c = origin[0] + (np.arange(m) + 0.5) * cell
    x, y, z = np.meshgrid(c, c, c, indexing="ij")
    occ = Occupancy((x ** 2 + y ** 2 + z ** 2 <= 30.0 ** 2).astype(np.float32), origin, cell)
    d = hemisphere_directions(500)
    assert occupancy_reached(occ, 25.0 * d).all()
    assert not occupancy_reached(occ, 35.0 * d).any()
    assert not occupancy_reached(occ, np.array([[100.0, 0.0, 0.0]])).any()  # off the grid


def test_demo_rows_are_shares_and_healthy_beats_visit_1():
    values = {name: relative_surface_area(inputs) for name, inputs in _demo_rows()}
    for r in values.values():
        assert 0.0 <= r["total"] <= 1.0
        assert sum(r["quadrants"].values()) == pytest.approx(r["total"], abs=1e-9)
        for q in QUADRANTS:
            assert 0.0 <= r["quadrants"][q] <= 0.25 + 0.002
            assert 0.0 <= r["fill"][q] <= 1.0
    healthy, v1 = values["healthy"], values["V1"]
    # docs/model.md, "Relative surface area": demo V1 0.34, healthy 0.89
    assert (round(v1["total"], 2), round(healthy["total"], 2)) == (0.34, 0.89)
    for q in QUADRANTS:
        if abs(healthy["quadrants"][q] - v1["quadrants"][q]) > 0.002:
            assert healthy["quadrants"][q] > v1["quadrants"][q], q
        else:  # equal only where the visit already reaches the whole quadrant
            assert v1["fill"][q] > 0.99, q


def test_left_and_right_agree_with_sides_swapped_correctly():
    healthy = dict(_demo_rows())["healthy"]
    right = relative_surface_area(replace(healthy, side="right"))
    left = relative_surface_area(replace(healthy, side="left"))
    for q in QUADRANTS:
        assert right["quadrants"][q] == pytest.approx(left["quadrants"][q], abs=0.005), q
    # on both sides, the body blocks the contralateral, lower quadrant most
    for r in (left, right):
        assert r["fill"]["Q2"] < r["fill"]["Q4"] - 0.2


def test_bad_arguments_are_refused():
    inputs = parse_sheet(FULL)
    with pytest.raises(ValueError, match="radius_fraction"):
        relative_surface_area(inputs, radius_fraction=1.0)
    with pytest.raises(ValueError, match="n_points"):
        relative_surface_area(inputs, n_points=10)


def test_occupancy_reading_agrees_with_the_exact_test():
    """On a computed field, the occupancy path gives what the exact reachability test gives
    (both computed here, not read from a cache another test may have filled)."""
    from awsapp.engine.workspace import compute

    settings = Settings(model="no-girdle")
    for _, inputs in _demo_rows()[:2]:
        exact = relative_surface_area(inputs, settings, cache=None)
        occ = compute(inputs, settings, cache=None).occupancy
        pts = exact["radius_cm"] * hemisphere_directions(exact["n_points"])
        shoulder = np.array([(1 if inputs.side == "right" else -1)
                             * inputs.segments.shoulder_girdle, 0.0, 0.0])
        read = occupancy_reached(occ, shoulder + pts)
        assert read.mean() == pytest.approx(exact["total"], abs=0.01)


def test_girdle_models_read_the_occupancy(monkeypatch):
    """The exact test assumes a fixed shoulder; girdle models must use the computed field."""
    import awsapp.engine.workspace as workspace

    class Fake:
        occupancy = Occupancy(np.ones((4, 4, 4), np.float32), np.full(3, -200.0), 100.0)

    def refuse(*args):
        raise AssertionError("exact test used for a girdle model")

    monkeypatch.setattr(workspace, "compute", lambda inputs, settings: Fake())
    monkeypatch.setattr(rsa, "reachable_points", refuse)
    r = relative_surface_area(parse_sheet(FULL), Settings(model="shoulder-complex"), cache=None)
    assert r["total"] == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("side", ["left", "right"])
def test_quadrants_are_named_anatomically_on_both_sides(monkeypatch, side):
    """Q1 is upper medial: above the shoulder and towards the midline (x = 0), either arm."""
    inputs = parse_sheet({**FULL, "side": side})
    shoulder_x = (1 if side == "right" else -1) * inputs.segments.shoulder_girdle

    def upper_medial(inputs, settings, pts):
        towards_midline = (pts[:, 0] - shoulder_x) * np.sign(shoulder_x) < 0
        return towards_midline & (pts[:, 2] > 0)

    monkeypatch.setattr(rsa, "_reached", upper_medial)
    r = relative_surface_area(inputs, cache=None)
    assert r["fill"]["Q1"] > 0.99
    assert r["fill"]["Q2"] == r["fill"]["Q3"] == r["fill"]["Q4"] == 0
    assert set(rsa.QUADRANT_NAMES) == set(QUADRANTS)


def test_an_answer_is_kept_so_the_report_does_not_test_the_points_again(monkeypatch, tmp_path):
    from awsapp.engine.cache import ResultCache

    inputs = parse_sheet(FULL)
    first = relative_surface_area(inputs, n_points=500, cache=ResultCache(tmp_path))

    def refuse(*args):
        raise AssertionError("the points were tested again")

    monkeypatch.setattr(rsa, "_reached", refuse)
    again = relative_surface_area(inputs, n_points=500, cache=ResultCache(tmp_path))  # disk
    assert again == first
    with pytest.raises(AssertionError, match="tested again"):  # other settings: computed
        relative_surface_area(inputs, n_points=600, cache=ResultCache(tmp_path))


def test_the_coarse_grid_gives_the_rsa_of_every_point_tested_on_50_arms(monkeypatch):
    """Testing grid nodes first and only the lattice points near the reached region's
    boundary one by one gives every arm's RSA within the lattice's own sampling error of
    testing every point (random valid angle sets, both sides, 150-195 cm), with fewer
    tests. At 1 000 points the grid is coarser (10°) than at the default 20 000 (3°).
    Each point is tested once: the grid's way reads the lattice points from a memo."""
    from awsapp.engine.inputs import SHOULDER_FIELDS

    rng = np.random.default_rng(28)
    n = 1000
    asked = {"grid": 0, "every": 0}
    reached = rsa._reached
    every_point = rsa.lattice_reached
    for _ in range(50):
        row = {f: float(rng.integers(0, int(ANGLE_FIELDS[f][1]) // 5 + 1) * 5)
               for f in SHOULDER_FIELDS}
        inputs = parse_sheet({**row, "height_cm": float(rng.integers(150, 196)),
                              "side": ("left", "right")[rng.integers(2)]})
        memo = {}
        results = {}
        for way in ("every", "grid"):
            def counted(i, s, pts, way=way, memo=memo):
                asked[way] += len(pts)
                keys = [p.tobytes() for p in pts]
                new = [k for k in keys if k not in memo]
                if new:
                    fresh = reached(i, s, np.frombuffer(b"".join(new)).reshape(-1, 3))
                    memo.update(zip(new, fresh, strict=True))
                return np.array([memo[k] for k in keys], dtype=bool)

            monkeypatch.setattr(rsa, "_reached", counted)
            monkeypatch.setattr(rsa, "lattice_reached", every_point if way == "grid"
                                else lambda f, d: f(d))
            results[way] = relative_surface_area(inputs, n_points=n, cache=None)
        new, old = results["grid"], results["every"]
        pairs = [(new["total"], old["total"])] + [
            (new["quadrants"][q], old["quadrants"][q]) for q in QUADRANTS]
        for a, b in pairs:
            sampling = np.sqrt(max(b * (1 - b), 1.0 / n) / n)
            assert abs(a - b) <= sampling, (row, a, b)
    assert asked["every"] == 50 * n
    assert asked["grid"] < 0.7 * asked["every"]
