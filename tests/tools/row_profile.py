"""Where the exact reachability tests of one cohort row go (issue 28; docs/cohorts.md).

Runs the converged method on a few rows of the bench's made-up cohort (`bench.cohort_csv`)
with one engine thread, records every point handed to the exact test together with the
stage that asked for it (level-0 corners, level-1 corners, ..., and the Monte Carlo's
strata), then times the test again on each stage's points split into those outside the
ball of the arm's reach (the kernel's cheap early return), reached and unreached.

    PYTHONPATH=. python tests/tools/row_profile.py [--rows 6] [--sc-rows 1]
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
import tempfile
import time
from collections import defaultdict

import numpy as np

from awsapp.bench import cohort_csv
from awsapp.engine import continuum as C
from awsapp.engine import volume as V
from awsapp.engine.inputs import parse_sheet
from awsapp.engine.params import P_DF, P_DH, P_DSG
from awsapp.engine.settings import Settings

_RECORD: list = []
_LEVEL = [0]  # refine calls so far in this compute
_original = C._reachable
_original_in_order = C._reachable_in_order


def _stage(frame) -> str:
    """Name the stage from the caller of continuum._reachable."""
    name, local = frame.f_code.co_name, frame.f_locals
    if name == "first_level":
        return "level-0 corners"
    if name == "refine":
        _LEVEL[0] += 1
        return f"level-{_LEVEL[0]} corners"
    if name == "stratified_volume":
        if "rest" in local:
            return "MC rest"
        if "pick" in local:
            return "MC inner"
        return f"MC {local['name']}"
    return name


def _recording_in_order(runner, test, origin, h, pts, span):
    """The Monte Carlo's rounds (tested cube by cube), recorded in the order drawn."""
    C._reachable = _original
    try:
        out = _original_in_order(runner, test, origin, h, pts, span)
    finally:
        C._reachable = _recording
    return _record(sys._getframe(1), pts, out)


def _recording(runner, test, pts, span):
    return _record(sys._getframe(1), pts, _original(runner, test, pts, span))


def _record(caller, pts, out):
    draws = caller.f_locals.get("draws")
    if caller.f_code.co_name == "stratified_volume" and draws is not None:
        at = 0  # one round tests the points of several strata at once
        for stratum, k in draws:
            _RECORD.append((f"MC {stratum.name}", np.array(pts[at:at + k]),
                            out[at:at + k].copy()))
            at += k
        return out
    _RECORD.append((_stage(caller), np.array(pts), out.copy()))
    return out


def record_stages() -> None:
    """Record every exact test of the computations that follow (undo: `stop_recording`)."""
    C._reachable = _recording
    C._reachable_in_order = _recording_in_order


def stop_recording() -> None:
    C._reachable = _original
    C._reachable_in_order = _original_in_order


def rows(n: int) -> list:
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "in.csv")
        cohort_csv(path, n * 70)
        with open(path) as fh:
            table = list(csv.DictReader(fh))
    picked = table[::70][:n]  # patients 0, 7, 14, ...: heights 150-185 cm, both sides
    keys = ("flexion", "retroflexion", "abduction", "adduction", "external_rotation",
            "internal_rotation")
    return [parse_sheet({**{k: float(r[k]) for k in keys}, "height_cm": float(r["height_cm"]),
                         "side": r["side"]}) for r in picked]


def profile(arm, settings: Settings) -> dict:
    _RECORD.clear()
    _LEVEL[0] = 0
    record_stages()
    try:
        start = time.process_time()
        result = V.compute_volume(arm, settings, threads=1, display_points=20000)
        total_cpu = time.process_time() - start
    finally:
        stop_recording()
    prob = V._Problem(arm, settings, 1)
    test = prob.reach_test()
    P = prob.P
    dh, df = P[P_DH], P[P_DF]
    shift = prob.dom.girdle_shift_cm if V.has_girdle(settings) else 0.0
    stages = defaultdict(lambda: defaultdict(lambda: [0, 0.0]))
    for stage, pts, out in _RECORD:
        r = np.linalg.norm(pts + [P[P_DSG], 0.0, 0.0], axis=1)
        ball = (r - shift >= dh + df) | (r + shift <= abs(dh - df))
        for kind, sel in (("outside the ball", ball), ("reached", ~ball & (out == 1)),
                          ("unreached", ~ball & (out == 0))):
            sub = np.ascontiguousarray(pts[sel])
            res = np.zeros(len(sub), dtype=np.uint8)
            t0 = time.process_time()
            if len(sub):
                test(sub, res)
            cpu = time.process_time() - t0
            assert np.array_equal(res, out[sel])
            stages[stage][kind][0] += len(sub)
            stages[stage][kind][1] += cpu
    return {"volume": result.volume_cm3 / 1000, "error": result.error_cm3 / 1000,
            "levels": len(result.levels) - 1, "cpu": total_cpu, "stages": stages}


def _print(label: str, report: dict) -> None:
    print(f"\n{label}: {report['volume']:.1f} ± {report['error']:.2f} dm³, "
          f"{report['levels']} levels, {report['cpu']:.2f} s CPU in compute_volume")
    print(f"  {'stage':18s} {'tests':>7s} {'CPU s':>7s} | {'outside':>14s} | "
          f"{'reached':>14s} | {'unreached':>14s}   (tests, CPU s, µs/test)")
    n_all = cpu_all = 0.0
    for stage, kinds in report["stages"].items():
        n = sum(v[0] for v in kinds.values())
        cpu = sum(v[1] for v in kinds.values())
        n_all += n
        cpu_all += cpu
        cells = []
        for kind in ("outside the ball", "reached", "unreached"):
            k, c = kinds[kind]
            cells.append(f"{k:6d} {c:5.2f} {1e6 * c / max(k, 1):4.0f}")
        print(f"  {stage:18s} {n:7d} {cpu:7.2f} | " + " | ".join(cells))
    print(f"  {'all':18s} {int(n_all):7d} {cpu_all:7.2f}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=6)
    ap.add_argument("--sc-rows", type=int, default=1)
    ap.add_argument("--nu", type=float, default=0.10)
    args = ap.parse_args()
    arms = rows(max(args.rows, args.sc_rows))
    simplified = Settings(rel_error=args.nu)
    V.compute_volume(arms[0], simplified, threads=1)  # load the kernels
    for i, arm in enumerate(arms[:args.rows]):
        _print(f"row {i + 1} (H {arm.height_cm:g}, {arm.side}), simplified",
               profile(arm, simplified))
    sc = Settings(model="shoulder-complex", rel_error=args.nu)
    V.compute_volume(arms[0], sc, threads=1)
    for i, arm in enumerate(arms[:args.sc_rows]):
        _print(f"row {i + 1} (H {arm.height_cm:g}, {arm.side}), shoulder complex",
               profile(arm, sc))


if __name__ == "__main__":
    main()
