"""`awsapp bench`: the engine's speed and memory on the 2004 paper's cases.

Timings are medians of several warm runs (compiled kernels cached), without the result
cache. The plain-numpy baseline below materialises every wrist point of the same sweep and
then voxelises, as a straightforward implementation would; it runs in the same process right
after the engine, so the ratio is meaningful on a noisy machine. Every case also reports the
volume it produced, so speed is never bought with a different answer.
"""

from __future__ import annotations

import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from functools import partial

import numpy as np

from awsapp.engine import params
from awsapp.engine.inputs import ArmInputs, parse_sheet
from awsapp.engine.limits import flexion_range, rotation_range
from awsapp.engine.problem import grid_geometry, parameter_vector, pose_domain
from awsapp.engine.settings import (
    PAPER_SETTINGS,
    PRECISE_SETTINGS,
    SC_PAPER_SETTINGS,
    SC_PRECISE_SETTINGS,
    Settings,
)
from awsapp.engine.training import training_gains
from awsapp.engine.workspace import compute
from awsapp.records.demo import HEALTHY, TABLE_1

NAMES = ("flexion", "retroflexion", "abduction", "adduction", "external_rotation",
         "internal_rotation")


def _arm(values, side="left"):
    return parse_sheet(dict(zip(NAMES, values, strict=True), height_cm=180, side=side))


def _median_time(fn, repeat: int) -> tuple[float, object]:
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


# ------------------------------------------------------------------------------------------
# The plain-numpy baseline: same model, same sweep, same cube refinement, no compiled loops
# (the limit formulas are the engine's own, evaluated once per angle pair).
# ------------------------------------------------------------------------------------------

def _segment_hits_cylinder_np(p0, p1, cy, ra, rb, zlo, zhi):
    X0, Y0 = p0[:, 0] / ra, (p0[:, 1] - cy) / rb
    dX, dY = (p1[:, 0] - p0[:, 0]) / ra, (p1[:, 1] - p0[:, 1]) / rb
    qa, qb = dX * dX + dY * dY, 2 * (X0 * dX + Y0 * dY)
    qc = X0 * X0 + Y0 * Y0 - 1
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = qb * qb - 4 * qa * qc
        sq = np.sqrt(np.maximum(disc, 0))
        t_lo = np.where(qa < 1e-12, np.where(qc < 0, 0.0, 2.0), (-qb - sq) / (2 * qa))
        t_hi = np.where(qa < 1e-12, np.where(qc < 0, 1.0, -1.0), (-qb + sq) / (2 * qa))
        t_lo = np.where((qa >= 1e-12) & (disc <= 0), 2.0, t_lo)
        dz = p1[:, 2] - p0[:, 2]
        ta, tb = (zlo - p0[:, 2]) / dz, (zhi - p0[:, 2]) / dz
        flat = np.abs(dz) < 1e-12
        inside_z = (p0[:, 2] > zlo) & (p0[:, 2] < zhi)
        za = np.where(flat, np.where(inside_z, 0.0, 2.0), np.minimum(ta, tb))
        zb = np.where(flat, np.where(inside_z, 1.0, -1.0), np.maximum(ta, tb))
    lo = np.maximum(np.maximum(t_lo, za), 0.0)
    hi = np.minimum(np.minimum(t_hi, zb), 1.0)
    return hi - lo > 1e-9


def _segment_hits_sphere_np(p0, p1, cy, cz, r):
    d = p1 - p0
    c = np.array([0.0, cy, cz]) - p0
    dd = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", c, d) / np.where(dd < 1e-12, 1, dd), 0, 1)
    q = c - t[:, None] * d
    return np.einsum("ij,ij->i", q, q) < r * r


def _hits_body_np(P, p0, p1):
    return (_segment_hits_cylinder_np(p0, p1, P[params.P_TCY], P[params.P_TA], P[params.P_TB],
                                      P[params.P_TBOT], P[params.P_TTOP])
            | _segment_hits_cylinder_np(p0, p1, P[params.P_HCY], P[params.P_NR], P[params.P_NR],
                                        P[params.P_TTOP] - 1e-6, P[params.P_NTOP])
            | _segment_hits_sphere_np(p0, p1, P[params.P_HCY], P[params.P_HCZ], P[params.P_HR]))


def _lin(lo, width, step):
    n = max(1, math.ceil(width / step - 1e-9))
    return lo + width * np.arange(n + 1) / n


def plain_numpy_volume(inputs, settings) -> float:
    """Paper-method volume (dm³) by materialising every wrist point, then voxelising."""
    P = parameter_vector(inputs, settings)
    dom = pose_domain(inputs, settings)
    origin, h, n = grid_geometry(inputs, dom, settings.resolution_deg)
    lim, seg, step = inputs.limits, inputs.segments, settings.resolution_deg
    s = np.array([-seg.shoulder_girdle, 0.0, 0.0])
    e = np.radians(_lin(lim.EFm, lim.EFM - lim.EFm, step))
    v = np.stack([np.zeros_like(e), seg.forearm * np.cos(e), -seg.upper_arm +
                  seg.forearm * np.sin(e)], axis=1)
    points = []
    for a in _lin(lim.Am, lim.AM - lim.Am, step):
        f_lo, f_hi = flexion_range(lim.Fm, lim.FM, a)
        f_w = f_hi - f_lo
        if f_w < 0:
            continue
        for f in _lin(f_lo, f_w, step):
            r_lo, r_hi = rotation_range(lim.Rm, lim.RM, a, f)
            r_w = r_hi - r_lo
            if r_w < 0:
                continue
            r = np.radians(_lin(r_lo, r_w, step))
            ra, rf = math.radians(a), math.radians(f)
            RA = np.array([[math.cos(ra), 0, math.sin(ra)], [0, 1, 0],
                           [-math.sin(ra), 0, math.cos(ra)]])
            RF = np.array([[1, 0, 0], [0, math.cos(rf), -math.sin(rf)],
                           [0, math.sin(rf), math.cos(rf)]])
            RR = np.zeros((len(r), 3, 3))
            RR[:, 0, 0], RR[:, 0, 1], RR[:, 1, 0] = np.cos(r), -np.sin(r), np.sin(r)
            RR[:, 1, 1], RR[:, 2, 2] = np.cos(r), 1.0
            Q = (RA @ RF)[None] @ RR if settings.rotation_order == "RA*RF*RR" \
                else RR @ (RA @ RF)[None]
            elbow = s + Q @ np.array([0.0, 0.0, -seg.upper_arm])  # (nr, 3)
            wrist = s + np.einsum("rij,ej->rei", Q, v)  # (nr, ne, 3)
            el = np.repeat(elbow, len(e), axis=0)
            wr = wrist.reshape(-1, 3)
            bad = _hits_body_np(P, np.repeat(s[None], len(el), 0), el) | \
                _hits_body_np(P, el, wr)
            points.append(wr[~bad])
    pts = np.concatenate(points)
    return _voxelise(pts, origin, h, n, settings) / 1000


def _voxelise(pts, origin, h, n, settings) -> float:
    """The papers' cube refinement on a materialised point cloud (cm³)."""
    inner_up = np.zeros((n,) * 3, dtype=bool)  # inner cubes of coarser levels
    candidates = np.ones((n,) * 3, dtype=bool)
    inner_total, previous = 0.0, None
    for _ in range(settings.max_level + 1):
        occupied = np.zeros((n,) * 3, dtype=bool)
        idx = np.floor((pts - origin) / h).astype(int)
        idx = idx[np.all((idx >= 0) & (idx < n), axis=1)]
        occupied[tuple(idx.T)] = True
        filled = candidates & occupied
        pad = np.pad(filled | inner_up, 1)
        full = (pad[:-2, 1:-1, 1:-1] & pad[2:, 1:-1, 1:-1] & pad[1:-1, :-2, 1:-1]
                & pad[1:-1, 2:, 1:-1] & pad[1:-1, 1:-1, :-2] & pad[1:-1, 1:-1, 2:])
        surface, new_inner = filled & ~full, filled & full
        inner_total += new_inner.sum() * h ** 3
        volume = inner_total + surface.sum() * h ** 3 / 2
        if previous and abs(volume - previous) / previous < settings.rel_error:
            break
        previous = volume
        inner_up, candidates = _halve(inner_up | new_inner), _halve(surface)
        n, h = 2 * n, h / 2
    return volume


def _halve(mask: np.ndarray) -> np.ndarray:
    """Each cube as its eight children."""
    return mask.repeat(2, 0).repeat(2, 1).repeat(2, 2)


_COLD_CODE = """\
import json, resource, time
t = time.perf_counter()
from awsapp.engine.workspace import compute
from awsapp.engine.inputs import parse_sheet
from awsapp.engine.settings import Settings
arm = parse_sheet(dict(flexion=170, retroflexion=60, abduction=170, adduction=10,
                       external_rotation=90, internal_rotation=60, height_cm=180, side="right"))
compute(arm, Settings(model=%r), cache=None)
usage = resource.getrusage(resource.RUSAGE_SELF)
print(json.dumps({"s": time.perf_counter() - t, "cpu_s": usage.ru_utime + usage.ru_stime,
                  "peak_mb": usage.ru_maxrss / 1024}))
"""


def first_compute(model: str = "simplified", fresh_kernels: bool = True) -> dict:
    """A new process that imports AWS and computes one arm of `model` at the default
    settings, nothing in the result cache: {"s", "cpu_s", "peak_mb"}. fresh_kernels: with an
    empty numba cache folder too, as on a fresh install (numba compiles every kernel)."""
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, AWS_CACHE_DIR=os.path.join(tmp, "results"))
        if fresh_kernels:
            env["NUMBA_CACHE_DIR"] = os.path.join(tmp, "numba")
        out = subprocess.run([sys.executable, "-c", _COLD_CODE % model], env=env,
                             capture_output=True, text=True, timeout=3600, check=True)
        return json.loads(out.stdout.strip().splitlines()[-1])


def cold_report() -> dict:
    """The fresh install's first result of each model (bench keys cold_first_compute_*)."""
    report = {}
    for model, key in (("simplified", "simplified"), ("shoulder-complex", "sc")):
        cold = first_compute(model)
        report[f"cold_first_compute_{key}_s"] = cold["s"]
        report[f"cold_first_compute_{key}_cpu_s"] = cold["cpu_s"]
        report[f"cold_first_compute_{key}_peak_mb"] = cold["peak_mb"]
    return report


def _training_as_the_window_does(arm: ArmInputs) -> tuple[float, float]:
    """"Which motion to train" as the window runs it, nothing cached: the row's own result is
    there already, the papers' estimates come first. Returns the seconds to the first
    answer on show and to the converged one."""
    uncached = partial(compute, cache=None)
    base = uncached(arm, Settings())
    first = []
    start = time.perf_counter()
    training_gains(arm, Settings(), compute_fn=uncached, base=base,
                   on_partial=lambda _gains: first or first.append(time.perf_counter()))
    return first[0] - start, time.perf_counter() - start


def own_wrists(inputs, settings, n: int, seed: int = 0) -> np.ndarray:
    """Wrists (cm, the arm's side) of n random poses within the limits, clear of the body:
    a recording the model must contain, for the measured-reach case."""
    from awsapp.engine.forward import pose

    P = parameter_vector(inputs, settings)
    out = np.zeros(9)
    pts = [out[6:9].copy() for u in np.random.default_rng(seed).random((n, 6))
           if pose(P, np.concatenate([u[:4], [0.5, 0.5]]), out) == 0]
    pts = np.array(pts)
    return pts * np.array([-1.0, 1.0, 1.0]) if inputs.side == "right" else pts


def _measured_case(result) -> tuple[float, dict]:
    """compare_measured of 100 000 of the arm's own wrist points against its workspace."""
    from awsapp.measured.compare import compare_measured
    from awsapp.measured.placement import MeasuredReach

    pts = own_wrists(result.inputs, result.settings, 100_000)
    reach = MeasuredReach(pts, None, len(pts), "bench")
    return _median_time(lambda: compare_measured(reach, result, cache=None), 1)


def cohort_csv(path, n_rows: int, seed: int = 18) -> None:
    """A made-up cohort of `n_rows` measurements with mixed RoM, for the batch bench.

    Each angle is drawn between a stiff shoulder's (a quarter of the normal range) and the
    normal range, to the goniometer's 5°; heights 150-195 cm, both sides, ten visits per
    patient. Every row differs, so nothing is served twice from the cache."""
    import csv

    from awsapp.cohort.batch import INPUT_COLUMNS
    from awsapp.engine.normative import normative_rom

    rng = np.random.default_rng(seed)
    normal = normative_rom()
    with open(path, "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(INPUT_COLUMNS)
        for i in range(n_rows):
            patient = i // 10
            angles = [5 * round(rng.uniform(0.25, 1.0) * getattr(normal, name) / 5)
                      for name in NAMES]
            writer.writerow([f"P{patient:04d}", f"{1 + i % 10}.{1 + patient % 12}.2025",
                             ("left", "right")[patient % 2], 150 + patient % 46, *angles])


def batch_benchmark(n_rows: int = 1000, jobs: int | None = None,
                    threads: int | None = None) -> float:
    """Seconds for `awsapp batch` of `n_rows` mixed rows at the default settings, nothing
    cached (a fresh cache folder, shared by the batch's processes)."""
    from awsapp.cohort.batch import run_batch

    with tempfile.TemporaryDirectory() as tmp:
        saved = os.environ.get("AWS_CACHE_DIR")
        os.environ["AWS_CACHE_DIR"] = os.path.join(tmp, "cache")
        try:
            cohort_csv(os.path.join(tmp, "in.csv"), n_rows)
            start = time.perf_counter()
            run_batch(os.path.join(tmp, "in.csv"), os.path.join(tmp, "out.csv"), Settings(),
                      jobs=jobs, threads=threads)
            return time.perf_counter() - start
        finally:
            if saved is None:
                del os.environ["AWS_CACHE_DIR"]
            else:
                os.environ["AWS_CACHE_DIR"] = saved


def batch_report() -> dict:
    return {"batch_100_rows_s": batch_benchmark(100), "batch_1000_rows_s": batch_benchmark(),
            "cpu_count": os.cpu_count()}


def _line(label: str, value: str) -> str:
    return f"{label:52s} {value}"


def _ms(seconds: float, volume: float | None = None) -> str:
    tail = f"  {volume:7.1f} dm³" if volume is not None else ""
    return f"{seconds * 1000:8.1f} ms{tail}"


def _healthy() -> ArmInputs:
    return _arm(HEALTHY, side="right")


def _sheet() -> list[ArmInputs]:
    return [_arm(row[1:]) for row in TABLE_1] + [_healthy()]


def part_paper(repeat: int) -> tuple[dict, list[str]]:
    """The healthy arm at the papers' settings, both models."""
    healthy = _healthy()
    compute(healthy, PAPER_SETTINGS, cache=None)  # load the kernels
    compute(healthy, SC_PAPER_SETTINGS, cache=None)
    paper_s, paper = _median_time(lambda: compute(healthy, PAPER_SETTINGS, cache=None), repeat)
    sc_s, sc = _median_time(lambda: compute(healthy, SC_PAPER_SETTINGS, cache=None), repeat)
    return ({"paper_settings_healthy_s": paper_s, "paper_settings_healthy_dm3": paper.volume_dm3,
             "sc_paper_settings_healthy_s": sc_s, "sc_paper_settings_healthy_dm3": sc.volume_dm3},
            [_line("healthy arm, paper settings (5°, ν 10 %)", _ms(paper_s, paper.volume_dm3)),
             _line("healthy arm, shoulder complex, paper settings", _ms(sc_s, sc.volume_dm3))])


def part_precise(repeat: int) -> tuple[dict, list[str]]:
    """The healthy arm converged to ν = 1 %, both models (issue 28's precise goals)."""
    healthy, report, lines = _healthy(), {}, []
    for key, settings, label in (
            ("precise_healthy", PRECISE_SETTINGS, "healthy arm, precise (ν 1 %)"),
            ("sc_precise_healthy", SC_PRECISE_SETTINGS,
             "healthy arm, shoulder complex, precise (ν 1 %)")):
        compute(healthy, settings, cache=None)  # load the kernels
        seconds, result = _median_time(lambda s=settings: compute(healthy, s, cache=None),
                                       max(3, repeat // 2))
        report.update({f"{key}_s": seconds, f"{key}_dm3": result.volume_dm3,
                       f"{key}_error_dm3": result.error_dm3})
        lines.append(_line(label, _ms(seconds, result.volume_dm3)))
    return report, lines


def part_sheet(repeat: int) -> tuple[dict, list[str]]:
    """The 2004 sheet's three visits and the healthy arm at the papers' settings."""
    sheet = _sheet()
    compute(sheet[0], PAPER_SETTINGS, cache=None)  # load the kernels
    seconds, results = _median_time(
        lambda: [compute(a, PAPER_SETTINGS, cache=None) for a in sheet], max(3, repeat // 2))
    return ({"sheet_s": seconds, "sheet_dm3": [r.volume_dm3 for r in results]},
            [_line("whole sheet (3 visits + healthy), paper settings", _ms(seconds))])


def part_plain(repeat: int) -> tuple[dict, list[str]]:
    """The plain-numpy baseline, and the engine timed right before it in this process, so
    that the ratio holds on a noisy machine."""
    healthy = _healthy()
    compute(healthy, PAPER_SETTINGS, cache=None)  # load the kernels
    engine_s, _ = _median_time(lambda: compute(healthy, PAPER_SETTINGS, cache=None), repeat)
    plain_s, volume = _median_time(lambda: plain_numpy_volume(healthy, PAPER_SETTINGS), 1)
    return ({"plain_numpy_s": plain_s, "plain_numpy_dm3": volume,
             "speedup_vs_plain": plain_s / engine_s},
            [_line("plain numpy, healthy arm, paper settings", _ms(plain_s, volume)),
             _line("speed-up over plain numpy", f"{plain_s / engine_s:8.0f} x")])


def part_training(repeat: int) -> tuple[dict, list[str]]:
    """"Which motion to train" for the first visit, default settings, nothing cached: the
    visit and its eight variants in one run (it takes seconds), then as the window runs it."""
    first_visit = _sheet()[0]
    seconds, gains = _median_time(lambda: training_gains(
        first_visit, Settings(), compute_fn=partial(compute, cache=None)), 1)
    first_s, window_s = _training_as_the_window_does(first_visit)
    return ({"training_gains_cold_s": seconds, "training_gains_top": gains[0].text,
             "training_first_answer_s": first_s, "training_window_s": window_s},
            [_line("training gains, cold (V1, default settings)",
                   f"{seconds:8.1f} s   {gains[0].text}"),
             _line("training, as the window: first estimate / converged",
                   f"{first_s:8.1f} s / {window_s:.1f} s")])


def part_measured(repeat: int) -> tuple[dict, list[str]]:
    """compare_measured of 100 000 of the healthy arm's own wrist points."""
    seconds, agreement = _measured_case(compute(_healthy(), PAPER_SETTINGS, cache=None))
    return ({"measured_100k_s": seconds,
             "measured_100k_inside_share": agreement["inside_share"]},
            [_line("measured reach, 100 000 own wrist points (healthy)",
                   f"{seconds:8.1f} s   inside {100 * agreement['inside_share']:.1f} %")])


def part_cold(repeat: int) -> tuple[dict, list[str]]:
    """A new process's first result, kernels cached, then a fresh install's of each model."""
    report = {"cold_start_cached_s": first_compute(fresh_kernels=False)["s"], **cold_report()}
    lines = [_line("cold start, kernels cached", f"{report['cold_start_cached_s']:8.1f} s")]
    for key, label in (("simplified", "simplified"), ("sc", "shoulder complex")):
        lines.append(_line(f"first compute, fresh install, {label}",
                           f"{report[f'cold_first_compute_{key}_s']:8.1f} s   "
                           f"(CPU {report[f'cold_first_compute_{key}_cpu_s']:.1f} s, peak "
                           f"{report[f'cold_first_compute_{key}_peak_mb']:.0f} MB)"))
    return report, lines


def part_batch(repeat: int) -> tuple[dict, list[str]]:
    """`awsapp batch` of 100 and of 1 000 mixed rows (issue 28's goal: 1 000 in 60 s)."""
    report = batch_report()
    return report, [_line(f"batch of {rows:,} mixed rows, default settings".replace(",", " "),
                          f"{report[f'batch_{rows}_rows_s']:8.1f} s") for rows in (100, 1000)]


PARTS = {"paper": part_paper, "precise": part_precise, "sheet": part_sheet,
         "plain": part_plain, "training": part_training, "measured": part_measured,
         "cold": part_cold, "batch": part_batch}
"""What `bench --only NAME,...` can run, in the order the full bench prints them."""
FULL_BENCH = ("paper", "precise", "sheet", "plain", "training", "measured", "cold")
"""The parts a plain `bench` runs: the batch's 1 000 rows take long enough to be asked for."""


def run_benchmark(parts=FULL_BENCH, as_json: bool = False, repeat: int = 5) -> int:
    """Run the named parts (PARTS) in PARTS' order and print their keys, with the peak
    memory and the number of cores."""
    unknown = [name for name in parts if name not in PARTS]
    if unknown:
        raise ValueError(f"no bench part {', '.join(unknown)}: the parts are "
                         f"{', '.join(PARTS)}")
    report, lines = {}, []
    for name in (name for name in PARTS if name in parts):
        keys, printed = PARTS[name](repeat)
        report.update(keys)
        lines += printed
    report["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    report["cpu_count"] = os.cpu_count()
    if as_json:
        print(json.dumps(report))
    else:
        print("\n".join(lines + [_line("peak memory", f"{report['peak_rss_mb']:8.0f} MB")]))
    return 0
