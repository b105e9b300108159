"""The workspace volume by cube refinement (2004 paper, section 3), and its continuum limit.

The wrist points lie in a cube of edge L = 2(dH + dF) centred in the shoulder joint, cut
into n^3 cubes with L/n > (dH + dF) tan 5° (eq. 13). Cubes holding no wrist point are
dropped; surface cubes (an empty face neighbour) are split into eight, and each level gives
V = V_I + V_S / 2 (eq. 14) until the relative change falls below ν (eq. 15). The result is
reported as V ± V_S / 2. The 2007 reading (every cube holding a point, stop at V_S/V < ν)
is the other counting and stop rule (settings.COUNTINGS, STOP_RULES).

Method "paper" keeps the papers' fixed 5° sweep at every level (`_forward`). Method
"adaptive" replaces the sweep by an exact reachability test at cube corners and measures
the volume by stratified Monte Carlo (`_continuum`, continuum.py), so V converges to the
volume of the model's continuous workspace. The test exists for a shoulder that does not
move (inverse.py) and for the shoulder complex with one girdle position per humeral
orientation (girdle_reach.py); a girdle swept over its ranges (and the constant-girdle
baseline) adds two free angles to the inverse problem, so those use the papers' sweep, the
girdle in its positions (settings GIRDLE_MODES) for each humeral orientation.
"""

from __future__ import annotations

import math
import os
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from . import continuum as C
from . import girdle_reach as GR
from . import inverse
from .grid import CANDIDATE, INNER, SURFACE, classify, pool_hits, refine_grid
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


class Cancelled(Exception):
    """Raised inside compute when the caller asked to stop."""


@dataclass
class Level:
    """One refinement step: grid resolution and the volumes it gave (cm^3)."""

    n: int
    cell_cm: float
    inner_cm3: float
    surface_cm3: float
    volume_cm3: float
    work: int  # poses swept or points tested at this level


@dataclass
class Occupancy:
    """Share of each cell (0..1) that belongs to the workspace, for the left arm."""

    fraction: np.ndarray  # float32 (m, m, m)
    origin: np.ndarray  # corner of cell (0, 0, 0), cm
    cell_cm: float


@dataclass
class VolumeResult:
    levels: list[Level]
    occupancy: Occupancy
    points: np.ndarray  # a thinned sample of level-0 wrist points, cm, left arm
    volume_cm3: float
    error_cm3: float
    converged: bool
    method: str  # what ran: "paper", "continuum" or "forward-adaptive"
    notes: list[str] = field(default_factory=list)


DISPLAY_LEVEL = 3
"""Finest level kept for display and indices (22 * 2^3 = 176 cells a side at 5°)."""

HIT_LEVEL = 2
"""Level at which the paper method records its sweep's hits once (88^3 bytes at 5°);
the paper's ν = 10 % ends at level 1 or 2, deeper levels sweep again."""

MEMORY_BUDGET_BYTES = 2_000_000_000
"""Most memory one computation's arrays may take (2 GB). The program runs on clinic laptops
with 8 GB shared by the operating system, the window (its 3-D views, the report's pictures)
and a second computation beside this one; settings that would ask for more are refused
(MemoryBudgetError) instead of swapping the laptop to a standstill or failing half-way."""

FIELD_BYTES_PER_CELL = 4 + 4 + 8 + 8 + 1
"""Bytes per cell of the display field while compute() finishes a result: the float32 field,
its mirror (right arm), and compute_indices' float64 copy, one float64 product and a bool."""

SPARSE_BYTES_PER_CUBE = 12_000
"""Peak bytes per surface cube split by the converged method: continuum.refine's (m, 27, 3)
int64 block, its (m, 19, 3) new corners, their keys and np.unique's sort (about 3 kB), and
for each of its about four surface children (the surface quadruples with each halving)
Strata's (27, 3) int64 neighbourhood and stratified_volume's points, up to 32 per cube,
with their random draws and hits (about 2.2 kB). Measured peaks are 2-2.5 times lower
(docs/speed.md, "Memory budget"): the measurement seldom needs 32 points per cube."""

LABELLED_BYTES_PER_CUBE = 3_000
"""The same where the strata label the cells of the finest grid (continuum.DENSE_CELLS, the
label grid counted apart): refine's arrays (about 2 kB) and the Monte Carlo's points, without
the neighbourhood arrays of sorted keys. Measured: 1.5 kB a cube at 5°, where the refinement
is the peak; at 2° the display field is (docs/speed.md, "Memory budget")."""


class MemoryBudgetError(ValueError):
    """The settings would need more memory than MEMORY_BUDGET_BYTES."""

    def __init__(self, need_bytes: int, resolution_deg: float):
        self.need_bytes, self.resolution_deg = need_bytes, resolution_deg
        self.need_gb = need_bytes / 1e9
        self.budget_gb = MEMORY_BUDGET_BYTES / 1e9
        super().__init__(f"these settings need about {self.need_gb:.1f} GB of memory, more "
                         f"than the {self.budget_gb:g} GB budget; choose a resolution of at "
                         f"least {resolution_deg:g}°")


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
    return _Problem(inputs, settings, 1).reach_test()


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


def _field_bytes(n0: int, level: int) -> int:
    """The display field a computation ending at `level` leaves, while compute() finishes it."""
    return FIELD_BYTES_PER_CELL * (n0 << min(level, DISPLAY_LEVEL)) ** 3


def level_bytes(method: str, n0: int, level: int, surface_cells: int = 0) -> int:
    """Peak bytes of a computation that ends at `level` (n0 cubes a side at level 0).

    "paper": the hit grid, the previous and the new grid of the last split, the bool of
    the display pooling (_forward). "continuum": the level-0 hit grid and, at level 0, the
    (n0 + 1)^3 corner lattice (first_level); deeper, the sparse arrays of `surface_cells`
    surface cubes of the level before (_continuum). Both end with the display field.
    """
    n = n0 << level
    if method == "paper":
        grids = (n0 << HIT_LEVEL) ** 3 + (n >> 1) ** 3 * (level > 0) + 2 * n ** 3
    elif level == 0:  # the corners' points and reachability, then the cubes' classification
        grids = n0 ** 3 + (n0 + 1) ** 3 + max(3 * 8 * (n0 + 1) ** 3,
                                                int(C.LEVEL0_CELL_BYTES * n0 ** 3))
    else:
        cells = (n0 << level) ** 3
        if cells <= C.DENSE_CELLS:  # the strata's label grid and its three masks
            grids = n0 ** 3 + LABELLED_BYTES_PER_CUBE * surface_cells + 4 * cells
        else:
            grids = n0 ** 3 + SPARSE_BYTES_PER_CUBE * surface_cells
    return grids + _field_bytes(n0, level)


def memory_estimate(inputs: ArmInputs, settings: Settings) -> int:
    """Peak bytes of the arrays `compute` asks for with these settings, before it starts.

    Level 0 always runs; whether deeper levels run depends on the stop rule, so before each
    split the methods ask `level_bytes` again with what they then know and stop splitting
    where the next level would not fit (a note says so).
    """
    dom = pose_domain(inputs, settings)
    return _level0_bytes(inputs, settings, dom, settings.resolution_deg)


def _level0_bytes(inputs: ArmInputs, settings: Settings, dom: Domain, resolution: float) -> int:
    _, _, n0 = grid_geometry(inputs, dom, resolution)
    return level_bytes(_method(settings), n0, 0)


def _method(settings: Settings) -> str:
    return "continuum" if settings.method == "adaptive" and has_exact_test(settings) \
        else "paper"


def check_memory(inputs: ArmInputs, settings: Settings, copies: int = 1) -> None:
    """Raise MemoryBudgetError if `copies` computations at once would exceed the budget,
    naming the finest resolution (in steps of 0.05°) that fits."""
    dom = pose_domain(inputs, settings)
    need = copies * _level0_bytes(inputs, settings, dom, settings.resolution_deg)
    if need <= MEMORY_BUDGET_BYTES:
        return
    steps = range(int(math.ceil(settings.resolution_deg * 20)), 15 * 20)
    fits = next((k / 20 for k in steps if copies * _level0_bytes(inputs, settings, dom, k / 20)
                 <= MEMORY_BUDGET_BYTES), 15.0)  # at 15° a computation takes a few MB
    raise MemoryBudgetError(need, fits)


ProgressFn = Callable[[float], None]
CancelFn = Callable[[], bool]


_POOLS: dict[int, ThreadPoolExecutor] = {}
_POOLS_LOCK = threading.Lock()


def _shared_pool(threads: int) -> ThreadPoolExecutor:
    """One long-lived pool per size: starting threads for every computation costs ms."""
    with _POOLS_LOCK:
        if threads not in _POOLS:
            _POOLS[threads] = ThreadPoolExecutor(threads, thread_name_prefix="aws-engine")
        return _POOLS[threads]


class _Runner:
    """Runs kernel calls over chunks on a shared thread pool, with progress and cancel.

    Chunks of one computation are submitted together and collected in order; several
    computations (worker threads of the GUI) share the pool's threads fairly.
    """

    def __init__(self, progress: ProgressFn | None, cancel: CancelFn | None, threads: int):
        self.progress = progress
        self.cancel = cancel or (lambda: False)
        self.pool = _shared_pool(threads) if threads > 1 else None
        self._last = 0.0

    def report(self, fraction: float) -> None:
        fraction = min(1.0, max(self._last, fraction))
        self._last = fraction
        if self.progress:
            self.progress(fraction)

    def check(self) -> None:
        if self.cancel():
            raise Cancelled()

    def map(self, fn, chunks, span: tuple[float, float]):
        """Apply fn to each chunk; progress moves through span; returns results in order."""
        results = []
        total = len(chunks)
        if self.pool is None:
            for i, c in enumerate(chunks):
                self.check()
                results.append(fn(c))
                self.report(span[0] + (span[1] - span[0]) * (i + 1) / total)
            return results
        futures = []
        try:
            for c in chunks:
                futures.append(self.pool.submit(self._guarded, fn, c))
            for i, fut in enumerate(futures):
                while True:
                    try:
                        results.append(fut.result(timeout=0.02))
                        break
                    except TimeoutError:
                        self.check()
                self.check()
                self.report(span[0] + (span[1] - span[0]) * (i + 1) / total)
        finally:
            for f in futures:
                f.cancel()
            for f in futures:
                if not f.cancelled():
                    f.exception()  # wait: the kernels write into this computation's arrays
        return results

    def _guarded(self, fn, c):
        if self.cancel():
            return None
        return fn(c)


TARGET_POSES_PER_CHUNK = 400_000


class _Problem:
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


def compute_volume(inputs: ArmInputs, settings: Settings, progress: ProgressFn | None = None,
                   cancel: CancelFn | None = None, threads: int | None = None,
                   display_points: int = 20000) -> VolumeResult:
    """Run the cube refinement for the left arm; the caller mirrors for the right arm."""
    check_memory(inputs, settings)
    prob = _Problem(inputs, settings, display_points)
    runner = _Runner(progress, cancel, threads or min(2, os.cpu_count() or 1))
    if settings.method == "adaptive" and has_exact_test(settings):
        result = _continuum(prob, runner)
    else:
        result = _forward(prob, runner)
    runner.report(1.0)
    return result


def _stop(levels: list[Level], rel_error: float) -> bool:
    """Eq. 15: stop when the relative change of V falls below ν."""
    if len(levels) < 2:
        return False
    prev, now = levels[-2].volume_cm3, levels[-1].volume_cm3
    return prev > 0 and abs(now - prev) / prev < rel_error


def _budget_note(level: int, need: int) -> list[str]:
    return [f"stopped at level {level}: the next would need about {need / 1e9:.1f} GB of "
            f"memory, more than the {MEMORY_BUDGET_BYTES / 1e9:g} GB budget"]


def _not_converged_note(settings: Settings) -> list[str]:
    return [f"stopped at the finest level ({settings.max_level}) before the change fell "
            f"below {settings.rel_error:.0%}"]


def _forward(prob: _Problem, runner: _Runner) -> VolumeResult:
    """The papers' method: a fixed sweep, its hits pooled (or swept again) at every level.

    Counting "half-surface" (2004 eq. 14): V = V_I + V_S/2, ± V_S/2; "every-cube" (2007
    section 2.2): V = V_I + V_S, every cube holding a point, ± V_S. Stop rule "change"
    (2004 eq. 15): the relative change of V is below ν; "surface-share" (2007): the
    relative error V_S/V is below ν.
    """
    st = prob.settings
    share = 0.5 if st.counting == "half-surface" else 1.0  # of a surface cube in V

    def done(levels: list[Level]) -> bool:
        if st.stop_rule == "change":
            return _stop(levels, st.rel_error)
        last = levels[-1]
        return last.volume_cm3 > 0 and last.surface_cm3 / last.volume_cm3 < st.rel_error

    n, h = prob.n0, prob.h0
    grid = np.full((n, n, n), CANDIDATE, dtype=np.uint8)
    hits = np.full((n << HIT_LEVEL,) * 3, CANDIDATE, dtype=np.uint8)
    poses, points = prob.sweep(runner, hits, h / 2 ** HIT_LEVEL, prob.span(0))
    pool_hits(hits, 2 ** HIT_LEVEL, grid)
    surface, inner = classify(grid)
    inner_cm3 = inner * h ** 3
    levels = [Level(n, h, inner_cm3, surface * h ** 3, inner_cm3 + share * surface * h ** 3,
                    poses)]
    level = 0
    budget_note = []
    while level < st.max_level and surface > 0 and not done(levels):
        if level_bytes("paper", prob.n0, level + 1) > MEMORY_BUDGET_BYTES:
            budget_note = _budget_note(level, level_bytes("paper", prob.n0, level + 1))
            break
        runner.check()
        fine = np.empty((2 * n, 2 * n, 2 * n), dtype=np.uint8)
        refine_grid(grid, fine)
        grid, n, h = fine, 2 * n, h / 2.0
        level += 1
        if level <= HIT_LEVEL:
            pool_hits(hits, 2 ** (HIT_LEVEL - level), grid)
        else:
            poses, _ = prob.sweep(runner, grid, h, prob.span(level), keep="none")
        surface, inner_new = classify(grid)
        inner_cm3 += inner_new * h ** 3
        levels.append(Level(n, h, inner_cm3, surface * h ** 3,
                            inner_cm3 + share * surface * h ** 3, poses))
    converged = surface == 0 or done(levels)
    display = min(level, DISPLAY_LEVEL)
    f = 2 ** (level - display)
    m = n // f
    blocks = grid.reshape(m, f, m, f, m, f)  # one bool of the grid's size at a time
    frac = (blocks == INNER).sum(axis=(1, 3, 5), dtype=np.float32)
    frac += np.float32(share) * (blocks == SURFACE).sum(axis=(1, 3, 5), dtype=np.float32)
    frac /= np.float32(f ** 3)
    notes = [] if converged else budget_note or _not_converged_note(st)
    if st.method == "adaptive":
        notes.append("a girdle swept over its ranges uses the papers' fixed sweep; the "
                     "converged method needs one girdle position per humeral orientation")
    last = levels[-1]
    return VolumeResult(levels, Occupancy(frac, prob.origin, h * f), points, last.volume_cm3,
                        share * last.surface_cm3, converged, "paper", notes)


def _continuum(prob: _Problem, runner: _Runner) -> VolumeResult:
    """Corner-tested refinement plus stratified Monte Carlo (see continuum.py).

    Cubes are refined while the corner-based estimate still changes by more than ν
    (eq. 15, after at least one split); then the volume is measured by stratified Monte
    Carlo over inner cubes, surface cubes, the empty shell around them and the rest of the
    cube, with the exact reachability test, in rounds until three standard errors (99.7 %)
    are below ν·V/2 (continuum.MC_MARGIN); where MC_MAX_POINTS do not get there, the cubes
    are refined and measured again. The error reported is the three standard errors.
    """
    st, test, origin = prob.settings, prob.reach_test(), prob.origin
    n, h = prob.n0, prob.h0
    grid = np.full((n, n, n), CANDIDATE, dtype=np.uint8)
    poses, points = prob.sweep(runner, grid, h, (0.0, 0.04))
    inner, cells, masks, work = C.first_level(runner, test, origin, h, n, grid, (0.04, 0.1))
    inner_by_level = [inner]
    inner_cm3 = len(inner) * h ** 3
    levels = [Level(n, h, inner_cm3, len(cells) * h ** 3,
                    inner_cm3 + C.corner_share(masks) * h ** 3, work + poses)]
    level = 0
    budget_note = []
    while True:
        deeper = level < st.max_level and len(cells) > 0
        if deeper and level_bytes("continuum", prob.n0, level + 1, len(cells)) \
                > MEMORY_BUDGET_BYTES:
            deeper = False
            budget_note = _budget_note(
                level, level_bytes("continuum", prob.n0, level + 1, len(cells)))
        if level >= 1 and _stop(levels, st.rel_error) or not deeper:
            strata = C.Strata(inner_by_level, cells, level, prob.n0)
            runner.check()
            mc = C.stratified_volume(runner, test, origin, h, strata, masks, inner_cm3,
                                     1000 + level, prob.span(level), st.rel_error)
            estimate, sigma = mc.estimate, mc.sigma
            last = levels[-1]
            levels[-1] = Level(last.n, last.cell_cm, last.inner_cm3, last.surface_cm3,
                               estimate, last.work + mc.tested)
            converged = bool(3.0 * sigma <= st.rel_error * estimate)
            if converged or not deeper:
                break
        runner.check()
        level += 1
        inner, cells, masks, work = C.refine(runner, test, origin, h, cells, masks,
                                             prob.span(level))
        n, h = 2 * n, h / 2.0
        inner_by_level.append(inner)
        inner_cm3 += len(inner) * h ** 3
        levels.append(Level(n, h, inner_cm3, len(cells) * h ** 3,
                            inner_cm3 + C.corner_share(masks) * h ** 3, work))
    display = min(level, DISPLAY_LEVEL)
    m = prob.n0 * 2 ** display
    frac = np.zeros((m, m, m), dtype=np.float32)
    # The field shows the inner cubes by their stratum's reached share and each surface
    # cube by its share inside the surface midway between its reached and unreached
    # corners (continuum.midway_share), scaled so that the surface cubes hold the rest of
    # the estimate: the shell's and the rest of the cube's reachable parts lie against the
    # surface cubes and have no cubes of their own here (spread evenly over the shell they
    # would sit below the envelope's 0.5 level). Empty cells keep their exact 0.
    inner_share = mc.shares.get("inner", 1.0)
    for lv, c in enumerate(inner_by_level):
        _deposit(frac, c, lv, display, np.full(len(c), inner_share))
    corners = C.midway_share(masks)
    surface_cm3 = estimate - inner_share * inner_cm3
    if len(corners) and corners.sum() > 0:
        corners = np.minimum(1.0, corners * max(surface_cm3, 0.0) / (corners.sum() * h ** 3))
    elif len(corners):
        corners[:] = min(1.0, max(surface_cm3, 0.0) / (len(corners) * h ** 3))
    _deposit(frac, strata.surface, level, display, corners)
    cell = prob.h0 / 2 ** display
    return VolumeResult(levels, Occupancy(frac, origin, cell), points,
                        estimate, 3.0 * sigma, converged, "continuum",
                        [] if converged else budget_note or _not_converged_note(st))


def _deposit(frac: np.ndarray, cells: np.ndarray, level: int, display: int,
             weights: np.ndarray) -> None:
    """Add cells of `level` with `weights` into the display field of level `display`."""
    if len(cells) == 0:
        return
    if level <= display:
        f = 2 ** (display - level)
        off = np.stack(np.meshgrid(*(np.arange(f),) * 3, indexing="ij"), -1).reshape(-1, 3)
        fine = (cells[:, None, :] * f + off[None]).reshape(-1, 3)
        np.add.at(frac, tuple(fine.T), np.repeat(weights, len(off)).astype(np.float32))
    else:
        f = 2 ** (level - display)
        np.add.at(frac, tuple((cells // f).T), (weights / f ** 3).astype(np.float32))
