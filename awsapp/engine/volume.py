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

This module is the refinement itself: the two methods, the levels and the result they
return, and the memory budget their arrays are checked against before each split
(level_bytes counts the arrays the methods allocate, so it stays beside them). What a
computation works on (parameter vector, pose domain, grid, exact test, sweep) is in
problem.py, the thread pool that runs its kernels in runner.py; their names stay
importable from here.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np

from . import continuum as C
from .grid import CANDIDATE, INNER, SURFACE, classify, pool_hits, refine_grid
from .inputs import ArmInputs
from .problem import (
    CORNERS,
    MIDDLE,
    TARGET_POSES_PER_CHUNK,
    Domain,
    Problem,
    exact_reach_test,
    grid_geometry,
    has_exact_test,
    has_girdle,
    parameter_vector,
    pose_domain,
    rotation_span,
)
from .runner import CancelFn, Cancelled, ProgressFn, Runner
from .settings import Settings

__all__ = ["compute_volume", "VolumeResult", "Level", "Occupancy", "DISPLAY_LEVEL", "HIT_LEVEL",
           "MEMORY_BUDGET_BYTES", "FIELD_BYTES_PER_CELL", "SPARSE_BYTES_PER_CUBE",
           "MemoryBudgetError", "level_bytes", "memory_estimate", "check_memory",
           # moved to problem.py and runner.py: importable from here as before
           "parameter_vector", "rotation_span", "has_girdle", "has_exact_test",
           "exact_reach_test", "Domain", "CORNERS", "MIDDLE", "pose_domain", "grid_geometry",
           "TARGET_POSES_PER_CHUNK", "Cancelled", "ProgressFn", "CancelFn"]

_Problem = Problem  # the names the methods here, the tests and tests/tools use
_Runner = Runner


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
"""Peak bytes per surface cube split by the converged method: continuum.refine's keys of its
19 new corners, np.unique's sort, their points and the (m, 27) corner values (under 3 kB), and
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
