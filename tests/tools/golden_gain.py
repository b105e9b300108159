"""How much the golden-section refinement of `inverse.reach_margin` lifts an unreached point
(issue 28; docs/cohorts.md, "The exact tests of one row, by stage").

Collects the points the converged method hands to the exact test on a few rows of the
bench's made-up cohort (`row_profile`'s recorder) and random points in the shell of reach
of the reach-bits cases, then replays the kernel's scan and golden-section searches with
the kernel's own margin functions, recording for every point the scan leaves unreached the
sampled margin of each of the four candidates and what golden-section search made of it
(refined - sampled), and whether the refinement ever turned the answer to "reached".

    PYTHONPATH=. python tests/tools/golden_gain.py [--rows 3]   # docs/cohorts.md: --rows 3
"""

from __future__ import annotations

import argparse
import math
import os
import sys

import numpy as np
from numba import njit

sys.path.insert(0, os.path.dirname(__file__))
import row_profile as RP  # noqa: E402

from awsapp.engine import inverse as I  # noqa: E402
from awsapp.engine import volume as V  # noqa: E402
from awsapp.engine.params import P_RSCAN_HI, P_RSCAN_LO  # noqa: E402
from awsapp.engine.settings import Settings  # noqa: E402


@njit(cache=False)
def _replay(P, pts, out):
    """out[i]: status (0 outside ball/elbow, 1 reached by scan, 2 unreached after scan),
    then per candidate k (4): kind, sampled, refined (golden's best, or its first >= 0)."""
    for i in range(pts.shape[0]):
        x, y, z = pts[i, 0], pts[i, 1], pts[i, 2]
        out[i, :] = np.nan
        m = I.reach_margin(P, x, y, z)
        geo = np.empty(16)
        no_fibre, _ = I.fibre_geometry(P, x, y, z, geo)
        if no_fibre:
            out[i, 0] = 0
            continue
        e1, e2 = geo[12], geo[14]
        se = min(e1 - P[I.P_EM], P[I.P_EMAX] - e1)
        if P[I.P_EM] < -90.0:
            se = max(se, min(e2 - P[I.P_EM], P[I.P_EMAX] - e2))
        if se < -I.ELBOW_ROUNDING_DEG:
            out[i, 0] = 0
            continue
        starts = np.empty(4)
        steps = np.empty(4)
        values = np.full(4, -1e18)
        hit = False
        for kind in range(2):
            if kind == 0:
                lo, count = 0.0, I.SCAN_PSI
                step = 2.0 * math.pi / count
            else:
                lo = P[P_RSCAN_LO]
                count = max(2, int(math.ceil((P[P_RSCAN_HI] - lo) / I.SCAN_STEP_DEG)))
                step = (P[P_RSCAN_HI] - lo) / count
            for j0 in range(count + 1):
                t = lo + j0 * step
                g = I._g(P, x, y, z, geo, kind, t)
                if g >= 0.0:
                    hit = True
                    break
                j = 2 * kind
                if g > values[j]:
                    values[j + 1], starts[j + 1] = values[j], starts[j]
                    values[j], starts[j] = g, t
                elif g > values[j + 1]:
                    values[j + 1], starts[j + 1] = g, t
                steps[j], steps[j + 1] = step, step
            if hit:
                break
        if hit:
            out[i, 0] = 1
            continue
        out[i, 0] = 2
        out[i, 13] = m
        invphi = 0.6180339887498949
        for k in range(4):
            kind = k // 2
            out[i, 1 + 3 * k] = kind
            out[i, 2 + 3 * k] = values[k]
            if values[k] < -1e17:
                continue
            lo, hi = starts[k] - steps[k], starts[k] + steps[k]
            c = hi - invphi * (hi - lo)
            d = lo + invphi * (hi - lo)
            gc = I._g(P, x, y, z, geo, kind, c)
            gd = I._g(P, x, y, z, geo, kind, d)
            for _ in range(I.GOLDEN_STEPS):
                if max(gc, gd) >= 0.0:
                    break
                if gc > gd:
                    hi, d, gd = d, c, gc
                    c = hi - invphi * (hi - lo)
                    gc = I._g(P, x, y, z, geo, kind, c)
                else:
                    lo, c, gc = c, d, gd
                    d = lo + invphi * (hi - lo)
                    gd = I._g(P, x, y, z, geo, kind, d)
            out[i, 3 + 3 * k] = max(gc, gd)


def row_points(arm, settings):
    """The points the converged method tests on one row (row_profile's recorder)."""
    RP._RECORD.clear()
    RP._LEVEL[0] = 0
    RP.record_stages()
    try:
        V.compute_volume(arm, settings, threads=1, display_points=20000)
    finally:
        RP.stop_recording()
    return np.ascontiguousarray(np.concatenate([pts for _, pts, _ in RP._RECORD]))


def shell_points(name):
    from tests.fixtures.make_reach_bits import case_points
    P, _, pts = case_points(name)
    return P, pts


def summarise(label, res):
    """Print one set's distribution; return its candidates' (sampled, refined) margins and
    its points' (best sample, best after refining)."""
    un = res[res[:, 0] == 2]
    n_all = int((res[:, 0] != 0).sum())
    print(f"\n{label}: {len(res)} points, {n_all} in the ball, {len(un)} unreached after scan")
    if not len(un):
        return np.empty(0), np.empty(0), np.empty(0), np.empty(0)
    sampled = un[:, 2:13:3].ravel()
    refined = un[:, 3:13:3].ravel()
    kind = un[:, 1:13:3].ravel()
    ok = sampled > -1e17
    sampled, refined, kind = sampled[ok], refined[ok], kind[ok]
    gain = refined - sampled
    flips = int((un[:, 13] >= 0).sum())
    print(f"  golden turned {flips} points to reached")
    for kk, name in ((0, "psi"), (1, "R")):
        s = kind == kk
        if s.any():
            q = np.quantile(gain[s], [0.5, 0.99, 0.999, 1.0])
            print(f"  {name:3s}: gain (cm) median {q[0]:.3f}, 99% {q[1]:.3f}, 99.9% {q[2]:.3f}, "
                  f"max {q[3]:.3f}; sampled >= -2 cm: {np.mean(sampled[s] >= -2):.2f}, "
                  f">= -5: {np.mean(sampled[s] >= -5):.2f}, "
                  f">= -10: {np.mean(sampled[s] >= -10):.2f}")
    point_best = un[:, 2:13:3].max(axis=1)
    for G in (2.0, 5.0, 10.0):
        print(f"  best sample < -{G:g} cm (all 4 golden searches skippable): "
              f"{np.mean(point_best < -G):.2f} of the unreached")
    if flips:
        print(f"  the flipped points' best sample: min {point_best[un[:, 13] >= 0].min():.3f} cm")
    point_refined = np.fmax(np.nanmax(un[:, 3:13:3], axis=1), point_best)
    return sampled, refined, point_best, point_refined


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=3)
    args = ap.parse_args()
    all_s, all_f, all_b, all_r = [], [], [], []
    simplified = Settings()
    for i, arm in enumerate(RP.rows(args.rows)):
        for model in ("simplified", "no-girdle"):
            st = simplified.with_changes(model=model)
            pts = row_points(arm, st)
            P = V._Problem(arm, st, 1).P
            res = np.empty((len(pts), 14))
            _replay(P, pts, res)
            label = f"row {i + 1} (H {arm.height_cm:g}, {arm.side}), {model}"
            for lst, v in zip((all_s, all_f, all_b, all_r), summarise(label, res), strict=True):
                lst.append(v)
    from tests.fixtures.make_reach_bits import CASES
    for name in CASES:
        if CASES[name][2] != "simplified":
            continue
        P, pts = shell_points(name)
        res = np.empty((len(pts), 14))
        _replay(P, pts, res)
        for lst, v in zip((all_s, all_f, all_b, all_r), summarise(f"shell of {name}", res),
                          strict=True):
            lst.append(v)
    s, f = np.concatenate(all_s), np.concatenate(all_f)
    g = f - s
    print(f"\nall: {len(s)} candidates, largest gain {g.max():.3f} cm")
    for lo in (-1, -2, -3, -5, -10, -20):
        sel = s < lo
        if sel.any():
            print(f"  sampled < {lo} cm: {sel.sum()} candidates ({np.mean(sel):.2f}), "
                  f"max gain {g[sel].max():.3f} cm, max refined {f[sel].max():.3f} cm")
    b, r = np.concatenate(all_b), np.concatenate(all_r)
    print(f"per point (best of the 4 samples -> best after refining), {len(b)} points: "
          f"largest gain {(r - b).max():.3f} cm")
    for lo in (-1, -2, -3, -5, -10, -20):
        sel = b < lo
        if sel.any():
            real = sel & ~((r > -0.01) & (r < 0.0))  # within 0.01 cm below 0: the fold's
            print(f"  best sample < {lo} cm: {sel.sum()} points ({np.mean(sel):.2f}), "
                  f"max gain {(r - b)[sel].max():.3f} cm, max refined {r[sel].max():.3f} cm; "
                  f"without the fold's -0: max gain {(r - b)[real].max():.3f} cm, "
                  f"max refined {r[real].max():.3f} cm")
    print("  (the fold's -0: R's margin beyond the fibre's fold is minus the distance to it,")
    print("   which golden-section search drives to -0 at the fold, where the poses' slack")
    print("   takes over; it stays below 0)")
    gains = r - b
    for q in (0.5, 0.9, 0.99, 0.999):
        print(f"  per-point gain quantile {q}: {np.quantile(gains, q):.3f} cm")
    print(f"  points turned to reached: {(r >= 0).sum()}, their best sample from "
          f"{b[r >= 0].min():.3f} cm")


if __name__ == "__main__":
    main()
