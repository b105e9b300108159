"""Measured reach against the calculated workspace: the agreement figures.

- inside_share: share of measured points inside the calculated workspace or no farther
  outside it than the tolerance. Inside is the engine's exact reachability test where the
  model has one (every model but the swept girdles), otherwise its occupancy field at least
  one half (engine.rsa.occupancy_reached), good to one cell of the field. The tolerance
  (stated in the answer, in mm) is by default the wrist markers' own error (their median
  C3D residual; none for TRC and CSV, which record none) plus the model's bound, the
  papers' (dH + dF) tan 5° below: a point 1 mm outside is not a miss. Each point's
  distance outside comes from the exact Euclidean distance transform of the occupancy
  field (its cells at least half inside), less half a cell: good to one cell;
- inside_share_strict: the same without a tolerance;
- coverage: share of the calculated volume within `distance_cm` of a measured point.
  The default distance is the papers' cube edge criterion (dH + dF) tan 5°, the wrist's
  displacement for the goniometer's 5° error (2004 paper, eq. 13). Distances are exact, from
  each cell centre of the occupancy field, so the figure is good to the field's cell;
- planes: measured outline against the section in the frontal, sagittal and horizontal
  planes (planes.py);
- rsa_measured: the relative surface area by the RSA tab's definition (engine.rsa): a
  direction of the frontal hemisphere counts as reached when a measured point lies at least
  radius_fraction x reach (less the tolerance) from the shoulder within RSA_CONE_DEG of it,
  as the camera studies project the hand path onto the sphere; rsa_model is the engine's
  own figure. Each plane also gives the share of its points inside within the tolerance.
"""

from __future__ import annotations

import math

import numpy as np

from awsapp.engine.cache import DEFAULT_CACHE
from awsapp.engine.rsa import QUADRANTS, hemisphere_directions, occupancy_reached
from awsapp.engine.rsa import relative_surface_area as model_rsa
from awsapp.engine.volume import exact_reach_test
from awsapp.kernel_cache import njit

from .placement import MeasuredReach
from .planes import compare_plane, plane_mask, plane_points

RSA_CONE_DEG = 10.0
"""Angular tolerance of the measured RSA: the sector width of the plane comparison. An
estimate: the camera studies fit a surface to the hand path and give no such figure."""
RSA_POINTS = 20000
RSA_RADIUS_FRACTION = 0.95


def inside(result, points: np.ndarray) -> np.ndarray:
    """Which points (cm, the patient's side) lie in the calculated workspace."""
    test = exact_reach_test(result.inputs, result.settings)
    if test is None:
        return occupancy_reached(result.occupancy, points)
    left = points * np.array([-1.0, 1.0, 1.0]) if result.inputs.side == "right" else points
    out = np.zeros(len(left), dtype=np.uint8)
    # writable too: numba compiles a read-only array (a C3D reader's) as a second type
    test(np.require(left, np.float64, ['C', 'W']), out)
    return out.astype(bool)


def default_distance_cm(reach_cm: float) -> float:
    return reach_cm * math.tan(math.radians(5.0))


def distance_outside(result, points: np.ndarray, inside_mask: np.ndarray) -> np.ndarray:
    """Each point's distance (cm) outside the calculated workspace, 0 inside: the distance
    to the nearest cell centre at least half inside, less half a cell (for a point beyond
    the field's box: from the nearest cell centre of the box on)."""
    occ = result.occupancy
    cell = float(occ.cell_cm)
    d2 = squared_distance_field(np.asarray(occ.fraction) >= 0.5)
    shape = np.array(d2.shape)
    g = (np.asarray(points, dtype=np.float64) - occ.origin) / cell
    idx = np.clip(np.floor(g).astype(np.int64), 0, shape - 1)
    beyond = np.linalg.norm(g - np.clip(g, 0.5, shape - 0.5), axis=1) * cell
    inner = np.sqrt(d2[idx[:, 0], idx[:, 1], idx[:, 2]]) * cell
    out = np.maximum(0.0, inner + beyond - 0.5 * cell)
    out[inside_mask] = 0.0
    return out


def squared_distance_field(mask: np.ndarray) -> np.ndarray:
    """Squared distance (in cells) from each cell to the nearest cell of `mask`: the exact
    transform of Felzenszwalb and Huttenlocher (2012, Theory of Computing 8: 415), one axis
    after the other, in place in one float32 field (4 bytes a cell). A field with no cell
    of `mask` is everywhere far (1e12)."""
    f = np.where(mask, np.float32(0.0), np.float32(1e12))
    _edt3(f)
    return f


@njit(nogil=True, cache=True)
def _edt3(f):
    n0, n1, n2 = f.shape
    m = max(n0, n1, n2)
    g, d = np.empty(m), np.empty(m)
    v, z = np.zeros(m, np.int64), np.empty(m + 1)
    for j in range(n1):
        for k in range(n2):
            for i in range(n0):
                g[i] = f[i, j, k]
            _edt_line(g, d, v, z, n0)
            for i in range(n0):
                f[i, j, k] = d[i]
    for i in range(n0):
        for k in range(n2):
            for j in range(n1):
                g[j] = f[i, j, k]
            _edt_line(g, d, v, z, n1)
            for j in range(n1):
                f[i, j, k] = d[j]
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                g[k] = f[i, j, k]
            _edt_line(g, d, v, z, n2)
            for k in range(n2):
                f[i, j, k] = d[k]


@njit(nogil=True, cache=True)
def _edt_line(g, d, v, z, n):
    """The lower envelope of parabolas over g[:n] (squared distances) into d[:n]."""
    k = 0
    v[0] = 0
    z[0] = -np.inf
    z[1] = np.inf
    for q in range(1, n):
        s = ((g[q] + q * q) - (g[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]))
        while s <= z[k]:
            k -= 1
            s = ((g[q] + q * q) - (g[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]))
        k += 1
        v[k] = q
        z[k] = s
        z[k + 1] = np.inf
    k = 0
    for q in range(n):
        while z[k + 1] < q:
            k += 1
        d[q] = (q - v[k]) ** 2 + g[v[k]]


def coverage(occ, points: np.ndarray, distance_cm: float) -> float:
    """Share of the occupancy's volume whose cell centres lie within distance_cm of a point."""
    f = np.ascontiguousarray(occ.fraction, dtype=np.float32)
    total = float(f.sum())
    if total <= 0 or len(points) == 0:
        return 0.0
    lo = occ.origin - distance_cm
    bucket = np.floor((points - lo) / distance_cm).astype(np.int64)
    shape = np.array(f.shape) * occ.cell_cm / distance_cm + 3
    dims = np.ceil(shape).astype(np.int64)
    keep = np.all((bucket >= 0) & (bucket < dims), axis=1)
    pts, bucket = points[keep], bucket[keep]
    key = (bucket[:, 0] * dims[1] + bucket[:, 1]) * dims[2] + bucket[:, 2]
    order = np.argsort(key, kind="stable")
    starts = np.searchsorted(key[order], np.arange(dims.prod() + 1))
    near = _near_volume(f, np.asarray(occ.origin, dtype=np.float64), float(occ.cell_cm),
                        np.ascontiguousarray(pts[order], dtype=np.float64), starts, dims,
                        lo, float(distance_cm))
    return near / total


@njit(nogil=True, cache=True)
def _near_volume(f, origin, cell, pts, starts, dims, lo, d):
    """Sum of f over cells whose centre lies within d of a point (points bucketed by d)."""
    near = 0.0
    d2 = d * d
    for i in range(f.shape[0]):
        for j in range(f.shape[1]):
            for k in range(f.shape[2]):
                if f[i, j, k] <= 0.0:
                    continue
                c0 = origin[0] + (i + 0.5) * cell
                c1 = origin[1] + (j + 0.5) * cell
                c2 = origin[2] + (k + 0.5) * cell
                b0 = int((c0 - lo[0]) // d)
                b1 = int((c1 - lo[1]) // d)
                b2 = int((c2 - lo[2]) // d)
                found = False
                for a in range(max(0, b0 - 1), min(dims[0], b0 + 2)):
                    for b in range(max(0, b1 - 1), min(dims[1], b1 + 2)):
                        for c in range(max(0, b2 - 1), min(dims[2], b2 + 2)):
                            key = (a * dims[1] + b) * dims[2] + c
                            for p in range(starts[key], starts[key + 1]):
                                dx = pts[p, 0] - c0
                                dy = pts[p, 1] - c1
                                dz = pts[p, 2] - c2
                                if dx * dx + dy * dy + dz * dz <= d2:
                                    found = True
                                    break
                            if found:
                                break
                        if found:
                            break
                    if found:
                        break
                if found:
                    near += f[i, j, k]
    return near


def measured_rsa(points: np.ndarray, shoulder: np.ndarray, reach_cm: float, side: str,
                 tolerance_cm: float = 0.0) -> dict:
    """Total and per-quadrant RSA of measured points (engine.rsa's quadrants and norm); a
    point counts on the sphere when it is within the tolerance of its radius."""
    rel = points - shoulder
    r = np.linalg.norm(rel, axis=1)
    radius = max(0.0, RSA_RADIUS_FRACTION * reach_cm - tolerance_cm)
    far = rel[(r >= radius) & (r > 0)]
    dirs = hemisphere_directions(RSA_POINTS)
    hit = np.zeros(len(dirs), dtype=bool)
    if len(far):
        unit = far / np.linalg.norm(far, axis=1)[:, None]
        unit = np.unique(np.round(unit * 200) / 200, axis=0)  # ~0.3° apart: same direction
        cos_cone = math.cos(math.radians(RSA_CONE_DEG))
        for start in range(0, len(unit), 2000):
            hit |= (dirs @ unit[start:start + 2000].T >= cos_cone).any(axis=1)
    lateral = -1.0 if side == "left" else 1.0
    out = lateral * dirs[:, 0] > 0
    above = dirs[:, 2] > 0
    masks = {"Q1": ~out & above, "Q2": ~out & ~above, "Q3": out & above, "Q4": out & ~above}
    return {"total": float(hit.mean()),
            "quadrants": {q: float(np.count_nonzero(hit & masks[q])) / len(dirs)
                          for q in QUADRANTS},
            "radius_cm": radius, "cone_deg": RSA_CONE_DEG}


def default_tolerance(measured: MeasuredReach, reach_cm: float) -> tuple[float, str]:
    """(cm, how): the wrist markers' own error plus the model's bound."""
    bound = default_distance_cm(reach_cm)
    error = measured.marker_error_cm
    marker = (f"marker error {10 * error:.1f} mm (median residual)" if error is not None
              else "marker error not recorded (0 mm)")
    return (error or 0.0) + bound, f"{marker} + model bound {10 * bound:.0f} mm " \
                                   "(reach x tan 5°)"


def compare_measured(measured: MeasuredReach, result, distance_cm: float | None = None,
                     cache=DEFAULT_CACHE, tolerance_cm: float | None = None) -> dict:
    """Every agreement figure of measured reach against one computed WorkspaceResult; the
    model's RSA comes from `cache` when the RSA tab or a report already made it."""
    inputs, settings = result.inputs, result.settings
    reach = inputs.segments.reach
    distance = default_distance_cm(reach) if distance_cm is None else float(distance_cm)
    if not distance > 0:
        raise ValueError("the coverage distance must be positive")
    if tolerance_cm is None:
        tolerance, tolerance_from = default_tolerance(measured, reach)
    else:
        tolerance, tolerance_from = float(tolerance_cm), "given (--tolerance)"
    if not tolerance >= 0:
        raise ValueError("the tolerance must be zero or more")
    pts = measured.points
    strict = inside(result, pts)
    outside_cm = distance_outside(result, pts, strict)
    near = outside_cm <= tolerance
    sections = result.sections()
    planes = {}
    for name, section in sections.items():
        plane = compare_plane(plane_points(pts, measured.planes, result.shoulder_cm, name),
                              section, name, inputs.side)
        mask = plane_mask(pts, measured.planes, result.shoulder_cm, name)
        plane["inside_share"] = float(near[mask].mean()) if mask.any() else None
        planes[name] = plane
    rsa_model = model_rsa(inputs, settings, n_points=RSA_POINTS,
                          radius_fraction=RSA_RADIUS_FRACTION, cache=cache)
    missed = outside_cm[~near]
    return {
        "points": int(len(pts)),
        "frames": measured.frames,
        "format": measured.source,
        "inside_share": float(near.mean()),
        "inside_share_strict": float(strict.mean()),
        "tolerance_mm": 10 * tolerance,
        "tolerance_from": tolerance_from,
        "distance_outside_cm": np.round(outside_cm, 2).tolist(),
        "outside_median_cm": float(np.median(missed)) if len(missed) else 0.0,
        "outside_max_cm": float(missed.max()) if len(missed) else 0.0,
        "coverage": coverage(result.occupancy, pts, distance),
        "coverage_distance_cm": distance,
        "planes": planes,
        "rsa_measured": measured_rsa(pts, result.shoulder_cm, reach, inputs.side, tolerance),
        "rsa_model": {"total": rsa_model["total"], "quadrants": rsa_model["quadrants"]},
        "frame": measured.frame,
        "markers": measured.markers,
        "system": measured.system,
        "model": settings.model,
        "side": inputs.side,
    }
