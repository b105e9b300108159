"""What one volume computation works on, derived once from the inputs and the settings.

The float vector the kernels read (parameter_vector), the widths of the swept ranges and
the girdle's reach (pose_domain), the cube centred in the shoulder and its level-0 grid
(grid_geometry, eq. 13), which models have an exact reachability test, and `Problem`, which
holds all of it for one computation and gives both methods of volume.py the papers' sweep
and the exact test. It is apart from the cube refinement because other modules need it
without refining anything: RSA, the targets, the girdle and the envelope read the parameter
vector, the measured comparison the exact test, bench the grid, the memory budget the
domain and the grid. Everything here stays importable from volume.py, where it was.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import partial

import numpy as np

from . import girdle_reach as GR
from . import inverse
from .inputs import ArmInputs
from .limits import girdle_ranges, girdle_reach, limit_extent
from .params import (
    MODEL_CODES,
    ORDER_CODES,
    P_AM,
    P_AMAX,
    P_BODY,
    P_DF,
    P_DH,
    P_DSG,
    P_EMAX,
    P_HCY,
    P_HCZ,
    P_HR,
    P_MODEL,
    P_NR,
    P_NTOP,
    P_ORDER,
    P_RM,
    P_RMAX,
    P_RSCAN_HI,
    P_RSCAN_LO,
    P_SIZE,
    P_TA,
    P_TB,
    P_TBOT,
    P_TCY,
    P_TTOP,
)
from .settings import Settings
from .sweep import sweep_points


def parameter_vector(inputs: ArmInputs, settings: Settings) -> np.ndarray:
    """Pack limits, lengths and body into the float vector the kernels read (left arm)."""
    lim = inputs.limits
    seg = inputs.segments
    H = inputs.height_cm
    b = settings.body
    P = np.zeros(P_SIZE)
    P[P_MODEL] = MODEL_CODES[settings.model]
    P[P_ORDER] = ORDER_CODES[settings.rotation_order]
    P[P_AM:P_EMAX + 1] = [lim.Am, lim.AM, lim.Fm, lim.FM, lim.Rm, lim.RM, lim.EFm, lim.EFM]
    P[P_DSG], P[P_DH], P[P_DF] = seg.shoulder_girdle, seg.upper_arm, seg.forearm
    P[P_BODY] = 1.0 if b.enabled else 0.0
    P[P_TA], P[P_TB] = b.trunk_width * H / 2, b.trunk_depth * H / 2
    P[P_TCY], P[P_TTOP], P[P_TBOT] = b.trunk_center_y * H, b.trunk_top * H, b.trunk_bottom * H
    P[P_NR], P[P_NTOP] = b.neck_radius * H, b.neck_top * H
    P[P_HR], P[P_HCZ], P[P_HCY] = b.head_radius * H, b.head_center_z * H, b.head_center_y * H
    P[P_RSCAN_LO], P[P_RSCAN_HI] = rotation_span(P)
    return P


def rotation_span(P: np.ndarray) -> tuple[float, float]:
    """Lowest and highest rotation angle the limits allow anywhere, with 1° to spare
    (degrees): the range the inverse test scans."""
    _, _, lo, hi = limit_extent(P, P[P_AM], P[P_AMAX], 91)
    if lo > hi:
        return P[P_RM], P[P_RMAX]
    return lo - 1.0, hi + 1.0


def has_girdle(settings: Settings) -> bool:
    return settings.model in ("shoulder-complex", "constant-girdle")


def has_exact_test(settings: Settings) -> bool:
    """Whether an exact reachability test exists: the shoulder fixed, or fixed by the humerus."""
    if not has_girdle(settings):
        return True
    return settings.model == "shoulder-complex" and settings.girdle != "sweep"


def exact_reach_test(inputs: ArmInputs, settings: Settings):
    """The exact test `test(pts, out)` (left arm, cm, out uint8 1 = reachable) the adaptive
    method runs, or None for the models that only have the sweep. For measured points, which
    lie anywhere, not only at the cube corners."""
    if not has_exact_test(settings):
        return None
    return Problem(inputs, settings, 1).reach_test()


@dataclass(frozen=True)
class Domain:
    """Largest width (degrees) of each swept range, and the girdle's reach."""

    widths: np.ndarray  # A, F, R, E and, for girdle models, the girdle's two angles
    girdle_shift_cm: float  # how far the girdle can move the shoulder from rest


CORNERS = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
"""Girdle positions as shares of the (elevation, protraction) ranges: the four ends."""
MIDDLE = np.full((1, 2), 0.5)
"""The one girdle position of girdle "middle" (and the fixed shoulder without a girdle)."""


def pose_domain(inputs: ArmInputs, settings: Settings) -> Domain:
    """The ranges' widths (to size the sweep's chunks) and the girdle's reach (the cube)."""
    lim = inputs.limits
    P = parameter_vector(inputs, settings)
    wf, wr, _, _ = limit_extent(P, lim.Am, lim.AM, 181)
    widths = [lim.AM - lim.Am, wf, max(wr, 0.0), lim.EFM - lim.EFm]
    shift = 0.0
    if has_girdle(settings):
        ranges = np.array([girdle_ranges(P, phi) for phi in np.linspace(-180, 180, 721)])
        widths += [float(np.max(ranges[:, 1] - ranges[:, 0])),
                   float(np.max(ranges[:, 3] - ranges[:, 2]))]
        # farthest the shoulder gets from rest: the middle, or the corners of the ranges
        shift = girdle_reach(P, MIDDLE if settings.girdle == "middle" else CORNERS)
    return Domain(np.array(widths), shift)


def grid_geometry(inputs: ArmInputs, dom: Domain, resolution_deg: float):
    """Cube centred in the shoulder, edge 2(dH + dF) (plus the girdle's reach), n from eq. 13."""
    seg = inputs.segments
    half = seg.reach + dom.girdle_shift_cm
    edge = 2.0 * half
    limit = seg.reach * math.tan(math.radians(resolution_deg))
    n = int(math.floor(edge / limit))
    if edge / n <= limit:
        n -= 1
    n = max(n, 2)
    origin = np.array([-seg.shoulder_girdle - half, -half, -half])
    return origin, edge / n, n


TARGET_POSES_PER_CHUNK = 400_000


class Problem:
    """Everything one computation needs, derived once from inputs and settings."""

    def __init__(self, inputs: ArmInputs, settings: Settings, display_points: int):
        self.inputs, self.settings = inputs, settings
        self.P = parameter_vector(inputs, settings)
        self.dom = pose_domain(inputs, settings)
        self.origin, self.h0, self.n0 = grid_geometry(inputs, self.dom, settings.resolution_deg)
        self.display_points = max(1, display_points)

    def span(self, level: int) -> tuple[float, float]:
        """Progress share of a level: level 0 up to 10 %, the later ones share the rest."""
        if level == 0:
            return 0.0, 0.1
        shares = max(1, self.settings.max_level)
        return 0.1 + 0.9 * (level - 1) / shares, 0.1 + 0.9 * level / shares

    def girdle_rows(self) -> np.ndarray:
        """Girdle coordinates visited for each humeral orientation by the sweep."""
        st = self.settings
        if not has_girdle(st) or st.girdle == "middle":  # one shoulder position per pose
            return MIDDLE
        if st.girdle == "extremes":
            return CORNERS
        # sweep: both girdle angles in steps of at most the resolution
        w = self.dom.widths[4:6]
        counts = np.maximum(1, np.ceil(w / st.resolution_deg - 1e-9)).astype(int)
        u, v = np.meshgrid(np.linspace(0, 1, counts[0] + 1), np.linspace(0, 1, counts[1] + 1),
                           indexing="ij")
        return np.stack([u.ravel(), v.ravel()], axis=1)

    def reach_test(self):
        """The exact test continuum.py runs on chunks of points, `test(pts, out)`."""
        if has_girdle(self.settings):
            table = GR.girdle_table(self.girdle_rows(), self.dom.girdle_shift_cm + 0.1)
            return partial(GR.reachable_points, self.P, table)
        return partial(inverse.reachable_points, self.P)

    def sweep(self, runner, grid, h, span, keep: str = "display"):
        """The papers' sweep at the set resolution, marking `grid` at cell size h.

        keep: "display" returns a thinned cloud of wrist points, "none" nothing.
        Returns (poses visited, points).
        """
        st, dom = self.settings, self.dom
        step = st.resolution_deg
        n_a = max(1, int(math.ceil(dom.widths[0] / step - 1e-9)))
        girdle = self.girdle_rows()
        per_a = (int(math.ceil(dom.widths[1] / step)) + 2) * \
            (int(math.ceil(dom.widths[2] / step)) + 2) * \
            (int(math.ceil(dom.widths[3] / step)) + 2) * len(girdle)
        stride = max(1, per_a * (n_a + 1) // self.display_points)
        per_chunk = max(1, TARGET_POSES_PER_CHUNK // per_a)
        chunks = [(a, min(n_a + 1, a + per_chunk)) for a in range(0, n_a + 1, per_chunk)]

        def work(chunk):
            rows = 0 if keep == "none" else (chunk[1] - chunk[0]) * per_a // stride + 1
            out = np.empty((rows, 3))
            written, visited = sweep_points(self.P, chunk[0], chunk[1], n_a, step, girdle,
                                              self.origin, h, grid, out, stride)
            return visited, out[:written]

        results = [r for r in runner.map(work, chunks, span) if r is not None]
        points = np.concatenate([r[1] for r in results]) if results else np.zeros((0, 3))
        return sum(r[0] for r in results), points
