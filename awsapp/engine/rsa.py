"""Relative surface area (RSA) per quadrant, for comparison with camera-based studies.

Definition, as Kurillo, Han et al. define it (Kurillo G, Han JJ, Abresch RT, Nicorici A,
Yan P, Bajcsy R. "Development and application of stereo camera-based upper extremity
workspace evaluation in patients with neuromuscular diseases", PLoS ONE 7(9): e45341, 2012;
Han JJ, Kurillo G, Abresch RT, Nicorici A, Bajcsy R, "Validity, reliability, and
sensitivity of a 3D vision sensor-based upper extremity reachable workspace evaluation in
neuromuscular diseases", PLoS Currents Muscular Dystrophy, 2013): the hand's reachable
envelope lies on a sphere centred on the shoulder, its surface area is normalised to the
arm's length, and only the frontal hemisphere counts (the hand path is projected to
spherical coordinates and the azimuth interval in front of the body, [π/2, 3π/2] in their
camera frame, is kept). That hemisphere is cut into four quadrants by the horizontal plane
through the shoulder (above / below) and the sagittal plane through the shoulder (medial =
towards and across the midline / lateral = on the arm's own side). The quadrants are named
as in the group's later papers (e.g. Hatch MN et al., Neuromuscul Disord 29:503, 2019):
Q1 upper medial, Q2 lower medial, Q3 upper lateral, Q4 lower lateral; the 2012 paper numbers
them in the camera's frame, so its Roman numerals differ between the arms. The RSA of a
quadrant is its reached area divided by the area of the whole unit hemisphere (2π), so the
four quadrant values add up to the total RSA, a quadrant reaches at most 0.25 and a fully
reached hemisphere gives 1 (in FSHD a camera-measured total below 0.70 marked difficulty
with daily activities: Muscle Nerve 63:250, 2021).
`fill` gives each quadrant's reached share of its own area (0..1).
Checked against the abstracts and figure captions of those papers; their full text was not
available offline, so the normalisation (by the whole hemisphere, not per quadrant) follows
the published quadrant ranges (0-0.25) rather than a quoted formula.

Deviations, all because the model knows more than a camera:
- Kurillo's subjects move with the elbow extended and a sphere is fitted to the measured
  hand path; here a direction counts as reached if the model's wrist can be at radius
  `radius_fraction` × reach in it. The sphere of radius = reach is the workspace's outer
  boundary (reached only with the elbow exactly straight, a set of zero volume), so it is
  sampled slightly inside: at 0.95 × reach the elbow is about 37° short of straight
  (law of cosines with Winter's dH, dF), a nearly extended arm as in the protocol, yet
  far enough inside that the sampled directions are not decided by round-off.
- The shoulder is the model's glenohumeral centre at rest, not a tracked joint; the arm
  length is dH + dF (glenohumeral centre to wrist).
- Reachability is the engine's exact test (`inverse.reachable_points`) for the models
  without a girdle; the girdle models move the shoulder, which that test does not, so for
  them the computed occupancy field is read instead (reached where at least half a cell).

Points: a Fibonacci (golden-angle) lattice on the hemisphere, uniform in the coordinate along
the anterior axis, so every point stands for the same area (Archimedes' hat-box theorem).
Not every point is tested (`lattice_reached`): a coarse grid of directions is tested first,
and a lattice point whose 4 × 4 surrounding grid nodes all agree takes their answer; only
points near the boundary of the reached region are tested one by one. So the exact test
runs about a quarter as often (a cohort's row spent a quarter of its time here), and the
answer differs from testing every point only where a reached or unreached patch smaller
than the grid's spacing (about 3° at 20 000 points) slips between nodes
(`tests/test_engine_rsa.py` holds both within their sampling error on 50 arms).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .cache import DEFAULT_CACHE, ResultCache, result_key
from .inputs import ArmInputs
from .inverse import reachable_points
from .settings import Settings
from .volume import Occupancy, has_girdle, parameter_vector

QUADRANTS = ("Q1", "Q2", "Q3", "Q4")
QUADRANT_NAMES = {"Q1": "upper medial", "Q2": "lower medial", "Q3": "upper lateral",
                  "Q4": "lower lateral"}
"""English names of the quadrants (display layers translate them by the Q keys)."""
DEFINITION = ("Kurillo et al., PLoS ONE 2012: frontal hemisphere of radius = arm length "
              "centred on the shoulder; quadrants split by the horizontal and sagittal planes "
              "through the shoulder (Q1 upper medial, Q2 lower medial, Q3 upper lateral, "
              "Q4 lower lateral); RSA = reached area / hemisphere area.")


def hemisphere_directions(n_points: int) -> np.ndarray:
    """(n, 3) unit vectors, quasi-uniform over the frontal hemisphere (y > 0)."""
    i = np.arange(n_points) + 0.5
    y = i / n_points  # uniform in y is uniform in area on the sphere
    ring = np.sqrt(1.0 - y * y)
    phi = i * math.pi * (3.0 - math.sqrt(5.0))  # golden angle
    return np.stack([ring * np.cos(phi), y, ring * np.sin(phi)], axis=1)


@lru_cache(maxsize=4)
def _directions(n_points: int) -> np.ndarray:
    """`hemisphere_directions`, read-only and made once per size: every row asks for the
    same 20 000 (0.7 ms of trigonometry a row)."""
    dirs = hemisphere_directions(n_points)
    dirs.flags.writeable = False
    return dirs


def occupancy_reached(occ: Occupancy, pts: np.ndarray) -> np.ndarray:
    """True where the occupancy field, interpolated trilinearly, is at least one half."""
    g = (np.asarray(pts, dtype=np.float64) - occ.origin) / occ.cell_cm - 0.5
    base = np.floor(g).astype(np.int64)
    t = g - base
    m = np.array(occ.fraction.shape)
    value = np.zeros(len(g))
    for corner in np.ndindex(2, 2, 2):
        idx = base + np.array(corner)
        inside = np.all((idx >= 0) & (idx < m), axis=1)
        w = np.prod(np.where(np.array(corner), t, 1.0 - t), axis=1)
        safe = np.clip(idx, 0, m - 1)
        value += np.where(inside, w * occ.fraction[safe[:, 0], safe[:, 1], safe[:, 2]], 0.0)
    return value >= 0.5


def _node_grid(n_points: int) -> tuple[int, int]:
    """Rows along y and nodes around of the coarse grid: about one node per six points."""
    ny = max(4, int(round(math.sqrt(n_points / 12.0))))
    return ny, 2 * ny


def lattice_reached(reached, dirs: np.ndarray) -> np.ndarray:
    """`reached(d)` (bool per direction) for every direction of the lattice `dirs`, with
    fewer calls: grid nodes (y = j / ny, azimuth 2πk / nφ) first, then only the directions
    whose 4 × 4 block of surrounding nodes is mixed."""
    ny, nphi = _node_grid(len(dirs))
    y = np.arange(ny + 1) / ny
    phi = 2.0 * math.pi * np.arange(nphi) / nphi
    ring = np.sqrt(1.0 - y * y)[:, None]
    nodes = np.stack([ring * np.cos(phi), np.broadcast_to(y[:, None], (ny + 1, nphi)),
                      ring * np.sin(phi)], axis=-1).reshape(-1, 3)
    value = np.asarray(reached(nodes), dtype=bool).reshape(ny + 1, nphi)
    j = np.minimum((dirs[:, 1] * ny).astype(np.int64), ny - 1)
    az = np.mod(np.arctan2(dirs[:, 2], dirs[:, 0]), 2.0 * math.pi)
    k = np.minimum((az / (2.0 * math.pi / nphi)).astype(np.int64), nphi - 1)
    # reached nodes of each grid cell's 4 × 4 block, counted once per cell (ny × nφ, a
    # sixth of the directions) and looked up per direction
    rows = np.clip(np.arange(ny)[:, None] + np.arange(-1, 3), 0, ny)
    cols = (np.arange(nphi)[:, None] + np.arange(-1, 3)) % nphi
    count = value[rows[:, :, None, None], cols].sum(axis=(1, 3))[j, k]
    hit = count == 16
    mixed = np.flatnonzero((count > 0) & (count < 16))
    if len(mixed):
        # cell by cell: the exact test starts each point where its neighbour was reached
        # (`inverse.reachable_points`); the lattice's own order jumps by the golden angle
        mixed = mixed[np.lexsort((k[mixed], j[mixed]))]
        hit[mixed] = np.asarray(reached(dirs[mixed]), dtype=bool)
    return hit


def _reached(inputs: ArmInputs, settings: Settings, pts: np.ndarray) -> np.ndarray:
    """Which world points (cm, on the arm's own side) the wrist reaches."""
    if has_girdle(settings):
        from .workspace import compute

        return occupancy_reached(compute(inputs, settings).occupancy, pts)
    left = pts * np.array([-1.0, 1.0, 1.0]) if inputs.side == "right" else pts
    out = np.zeros(len(left), dtype=np.uint8)
    reachable_points(parameter_vector(inputs, settings), np.require(left, np.float64, ['C', 'W']),
                     out)  # writable: a read-only array would be a second compile
    return out.astype(bool)


def relative_surface_area(inputs: ArmInputs, settings: Settings | None = None,
                          n_points: int = 20000, radius_fraction: float = 0.95,
                          cache: ResultCache | None = DEFAULT_CACHE) -> dict:
    """Total and per-quadrant RSA of one arm (see the module docstring for the definition).

    Returns {"total", "quadrants" (share of the hemisphere, summing to total), "fill" (share
    of each quadrant's own area), "radius_cm", "radius_fraction", "n_points", "definition"}.
    Kept in the result cache like a workspace, so the report process takes the window's
    answers instead of testing the 20 000 points again.
    """
    if not 0.0 < radius_fraction < 1.0:
        raise ValueError("radius_fraction must lie strictly between 0 and 1")
    if n_points < 100:
        raise ValueError("n_points must be at least 100")
    settings = settings or Settings()
    # "grid": answers of the node-grid lattice (lattice_reached), which may differ in the
    # last point from an earlier cache's every-point answers
    key = result_key(inputs.to_dict(), {**settings.to_dict(),
                                        "rsa": [n_points, radius_fraction, "grid"]})
    entry = cache.get(key) if cache is not None else None
    if entry is None:
        entry = {"meta": _surface_area(inputs, settings, n_points, radius_fraction)}
        if cache is not None:
            cache.put(key, entry)
    return dict(entry["meta"])


def _surface_area(inputs: ArmInputs, settings: Settings, n_points: int,
                  radius_fraction: float) -> dict:
    seg = inputs.segments
    radius = radius_fraction * seg.reach
    lateral = -1.0 if inputs.side == "left" else 1.0
    shoulder = np.array([lateral * seg.shoulder_girdle, 0.0, 0.0])
    dirs = _directions(n_points)
    hit = lattice_reached(lambda d: _reached(inputs, settings, shoulder + radius * d), dirs)
    out = lateral * dirs[:, 0] > 0
    above = dirs[:, 2] > 0
    masks = {"Q1": ~out & above, "Q2": ~out & ~above, "Q3": out & above, "Q4": out & ~above}
    quadrants = {q: float(np.count_nonzero(hit & masks[q])) / n_points for q in QUADRANTS}
    fill = {q: float(np.count_nonzero(hit & masks[q])) / max(1, int(masks[q].sum()))
            for q in QUADRANTS}
    return {"total": float(np.count_nonzero(hit)) / n_points, "quadrants": quadrants,
            "fill": fill, "radius_cm": float(radius), "radius_fraction": radius_fraction,
            "n_points": n_points, "definition": DEFINITION}
