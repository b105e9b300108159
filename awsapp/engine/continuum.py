"""The continuum volume: cube refinement with an exact reachability test at cube corners.

An exact test decides for any point whether the wrist can be there: `inverse.reach_margin`
for models whose shoulder does not move (simplified, no-girdle), by searching the circle of
elbow positions that put it there, and `girdle_reach.girdle_margin` for the shoulder complex
with the girdle fixed by the humerus. The functions here take that test as a callable
`test(pts, out)` and run it in chunks. Cubes are classified by their eight corners: all reachable is
inner, none reachable is empty, mixed is surface. Surface cubes are split into eight and
only their new corners are tested, so the work follows the surface, not the volume.

A cube whose corners are all unreachable but which holds a point of the level-0 sweep is
kept as surface too, so that thin parts of the workspace are not lost at the coarse level.

The corners shape the refinement and its stopping (the corner-share estimate's change,
eq. 15); the volume itself is then measured by stratified Monte Carlo with the exact test
(`stratified_volume`), because at coarse levels a cube with eight reachable corners can
still hold unreachable pockets and an empty one can still be entered by the workspace.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .grid import HIT

_OFF3 = np.stack(np.meshgrid(range(3), range(3), range(3), indexing="ij"), -1).reshape(-1, 3)
_EVEN = np.all(_OFF3 % 2 == 0, axis=1)
_NEW = ~_EVEN
# bit b of a cube's corner mask is corner (b>>2 & 1, b>>1 & 1, b & 1)
_CORNERS = np.array([[(b >> 2) & 1, (b >> 1) & 1, b & 1] for b in range(8)])
_BITS = (1 << np.arange(8)).astype(np.uint8)
_POPCOUNT = np.unpackbits(np.arange(256, dtype=np.uint8)[:, None], axis=1).sum(axis=1)
"""Reachable corners of each corner mask (a look-up: unpacking the bits of every cube cost
a cohort row 1 ms)."""
# refine: the fine-lattice position (in a cube's 3 x 3 x 3 block) of child c's corner b
_CHILD_CORNERS = np.array([[(ci + i) * 9 + (cj + j) * 3 + ck + k for i, j, k in _CORNERS]
                           for ci, cj, ck in _CORNERS])


CHUNK_MOST, CHUNK_LEAST, CHUNKS = 4096, 512, 8


def _reachable(runner, test, pts, span):
    """Reachability (uint8) of many points, in chunks on the runner's threads.

    A call is cut into at least CHUNKS chunks (of CHUNK_LEAST points or more, CHUNK_MOST at
    most): the threads take chunks as they finish, so a last, smaller chunk no longer
    leaves one core idle (the shoulder complex's precise volume: 4 930 points in one chunk
    of 4 096 and one of 834 ran 65 ms on two cores for 83 ms of work).
    """
    out = np.zeros(len(pts), dtype=np.uint8)
    step = min(CHUNK_MOST, max(CHUNK_LEAST, -(-len(pts) // CHUNKS)))
    parts = [(i, min(len(pts), i + step)) for i in range(0, len(pts), step)]

    def work(part):
        test(pts[part[0]:part[1]], out[part[0]:part[1]])
        return part[1] - part[0]

    runner.map(work, parts or [(0, 0)], span)
    return out


def _reachable_in_order(runner, test, origin, h, pts, span):
    """`_reachable` of random points, tested cube by cube: the exact test starts each point
    where the last reachable one was reached (`inverse.reachable_points`), which pays off
    for neighbours only. The answers are the same in any order."""
    cells = np.floor((pts - origin) / h).astype(np.int64)
    cells -= cells.min(axis=0) if len(cells) else 0
    size = int(cells.max()) + 1 if len(cells) else 1
    order = np.argsort(_keys(cells, size), kind="stable")
    hit = np.empty(len(pts), dtype=np.uint8)
    hit[order] = _reachable(runner, test, np.ascontiguousarray(pts[order]), span)
    return hit


LEVEL0_CELL_BYTES = 5 + 48 * 0.55
"""Peak bytes per level-0 cube while first_level classifies them, once the corner points are
freed: the corner mask, a product, the hit and kept bools, their union, and argwhere's
int64 indices (twice: nonzero's and their transpose) of the kept cubes, which lie in the
ball of the arm's reach, about π/6 of the cube."""


def _lattice(origin, h, n):
    """The (n + 1)^3 corners of the level-0 cubes as one (m, 3) array, without temporaries."""
    axis = np.arange(n + 1) * h
    pts = np.empty((n + 1, n + 1, n + 1, 3))
    pts[..., 0] = origin[0] + axis[:, None, None]
    pts[..., 1] = origin[1] + axis[None, :, None]
    pts[..., 2] = origin[2] + axis[None, None, :]
    return pts.reshape(-1, 3)


def first_level(runner, test, origin, h, n, hit_grid, span):
    """Classify the level-0 cubes: (inner cells, surface cells, their masks, points tested)."""
    inside = _reachable(runner, test, _lattice(origin, h, n), span).reshape(n + 1, n + 1, n + 1)
    mask = np.zeros((n, n, n), dtype=np.uint8)
    for b, (i, j, k) in enumerate(_CORNERS):
        mask |= inside[i:i + n, j:j + n, k:k + n] * np.uint8(1 << b)
    hit = hit_grid == HIT
    return (*_classify(mask, np.argwhere((mask > 0) | hit), hit), (n + 1) ** 3)


def _classify(mask_grid, cells, hit_grid):
    """Split level-0 cells into inner / surface by corner masks and sweep hits."""
    masks = mask_grid[tuple(cells.T)]
    count = _POPCOUNT[masks]
    inner = count == 8
    surface = ~inner & ((count > 0) | hit_grid[tuple(cells.T)])
    return cells[inner], cells[surface], masks[surface]


def _midway_shares(samples: int = 6) -> np.ndarray:
    """For each of the 256 corner masks, the share of its cube where the trilinear
    interpolation of the corners (1 reached, 0 not) is at least 1/2, on samples³ points."""
    t = (np.arange(samples) + 0.5) / samples
    x, y, z = np.meshgrid(t, t, t, indexing="ij")
    weights = np.stack([(x if i else 1 - x) * (y if j else 1 - y) * (z if k else 1 - z)
                        for i, j, k in _CORNERS])  # (8, s, s, s)
    bits = (np.arange(256)[:, None] >> np.arange(8)[None, :]) & 1
    return (np.tensordot(bits, weights, axes=(1, 0)) >= 0.5).mean(axis=(1, 2, 3))


_MIDWAY = _midway_shares()


def midway_share(masks: np.ndarray) -> np.ndarray:
    """Each cube's share inside the surface that passes midway between its reached and
    unreached corners: what the window's envelope shows of a surface cube. Its plain share
    of reachable corners (the mean of that interpolation) is a blurred occupancy, whose
    smoothed 0.5 contour came out 2.4 % inside the workspace (V1)."""
    return _MIDWAY[masks]


def corner_share(masks: np.ndarray) -> float:
    """Estimated number of cubes filled, counting each by its share of reachable corners."""
    return float(_POPCOUNT[masks].sum()) / 8.0


def refine(runner, test, origin, h, cells, masks, span):
    """Split surface cubes (level cell size h) into children of size h/2 and classify them.

    Returns (inner children, surface children, their masks, points tested).
    """
    m = len(cells)
    if m == 0:
        return cells, cells, masks, 0
    hc = h / 2.0
    # the new corners' keys on the fine lattice: a cube's key at twice its cell plus each
    # offset's key (integers, so the same keys as of the corners themselves); the largest
    # coordinate, 2 max + 2, is a new corner's
    size = 2 * int(cells.max()) + 4
    offsets = (_OFF3[_NEW, 0] * size + _OFF3[_NEW, 1]) * size + _OFF3[_NEW, 2]
    keys = (_keys(2 * cells, size)[:, None] + offsets[None, :]).reshape(-1)
    uniq, inverse = _unique(keys, size ** 3)
    coords = np.stack([uniq // (size * size), (uniq // size) % size, uniq % size], axis=1)
    values = _reachable(runner, test, origin + coords * hc, span)
    vals = np.zeros((m, 27), dtype=np.uint8)
    vals[:, _NEW] = values[inverse].reshape(m, _NEW.sum())
    parent_bits = ((masks[:, None] & _BITS[None, :]) > 0).astype(np.uint8)  # (m, 8)
    vals[:, _EVEN] = parent_bits  # the parent's corners sit at even positions
    # child-major, as the children are listed: (8, m) masks, one bit per corner
    child_masks = (vals[:, _CHILD_CORNERS] * _BITS).sum(axis=2, dtype=np.uint8).T.reshape(-1)
    child_cells = (2 * cells[None, :, :] + _CORNERS[:, None, :]).reshape(-1, 3)
    count = _POPCOUNT[child_masks]
    surface = (count > 0) & (count < 8)
    return child_cells[count == 8], child_cells[surface], child_masks[surface], len(uniq)


def _unique(keys: np.ndarray, span: int) -> tuple[np.ndarray, np.ndarray]:
    """np.unique(keys, return_inverse=True) of keys in [0, span): from tables of the keys
    seen and of their ranks, instead of sorting the 19 new corners of every cube (2 ms of a
    cohort row), where the tables take no more than the strata's label grid and its masks
    after them (DENSE_CELLS cells, 4 bytes a cell: volume.level_bytes)."""
    if span > DENSE_CELLS:
        return np.unique(keys, return_inverse=True)
    seen = np.zeros(span, dtype=bool)
    seen[keys] = True
    uniq = np.flatnonzero(seen)
    del seen
    rank = np.empty(span, dtype=np.int32)
    rank[uniq] = np.arange(len(uniq), dtype=np.int32)
    return uniq, rank[keys]


def _keys(cells: np.ndarray, size: int) -> np.ndarray:
    c = cells.astype(np.int64)
    return (c[:, 0] * size + c[:, 1]) * size + c[:, 2]


DENSE_CELLS = 1 << 24
"""Finest grids up to this many cells (16 MB of labels; the default 5° ends at 46³ or
92³) keep a label per cell, whose membership tests are look-ups; finer ones keep sorted
keys (np.unique, np.isin), which a cohort row's strata spent 18 ms on."""

_REST, _INNER, _SURFACE, _SHELL = 0, 1, 2, 3


class Strata:
    """Which cells of the finest level belong to which stratum of the volume estimate.

    inner: cubes all of whose corners are reachable (at any level); surface: the finest
    level's surface cubes; shell: empty cubes of the finest level touching a surface cube
    (26-neighbourhood); rest: everything else in the cube around the shoulder.
    """

    def __init__(self, inner_by_level, surface, level, n0, dense_cells: int = DENSE_CELLS):
        self.level, self.n0 = level, n0
        self.size = n0 << level
        self.inner_keys = [np.sort(_keys(c, n0 << lv)) for lv, c in enumerate(inner_by_level)]
        self.surface = surface
        self.label = None
        if self.size ** 3 <= dense_cells:
            self._label_cells(inner_by_level)
            self.shell = np.argwhere(self.label == _SHELL)  # in key order, as np.unique's
            self.shell_keys = _keys(self.shell, self.size)
            return
        self.surface_keys = np.sort(_keys(surface, self.size))
        off = np.stack(np.meshgrid(*(np.arange(-1, 2),) * 3, indexing="ij"), -1).reshape(-1, 3)
        around = (surface[:, None, :] + off[None]).reshape(-1, 3)
        around = around[np.all((around >= 0) & (around < self.size), axis=1)]
        keys = np.unique(_keys(around, self.size))
        coords = np.stack([keys // self.size ** 2, (keys // self.size) % self.size,
                           keys % self.size], axis=1)
        keep = ~self._in_inner(coords) & ~np.isin(keys, self.surface_keys)
        self.shell = coords[keep]
        self.shell_keys = keys[keep]

    def _label_cells(self, inner_by_level) -> None:
        """The label grid: inner cubes of every level over their finest cells, the surface
        cubes, and the shell as the surface dilated by one cell (26-neighbourhood: one
        pass per axis) where nothing else is."""
        size = self.size
        label = np.zeros((size, size, size), dtype=np.uint8)
        for lv, cells in enumerate(inner_by_level):
            if len(cells):
                b, s = 1 << (self.level - lv), self.n0 << lv
                label.reshape(s, b, s, b, s, b)[cells[:, 0], :, cells[:, 1], :,
                                                cells[:, 2], :] = _INNER
        surface = np.zeros_like(label, dtype=bool)
        surface[tuple(self.surface.T)] = True
        near = surface.copy()
        for axis in range(3):  # numpy buffers overlapping operands: each is a one-cell shift
            lead = [slice(None)] * 3
            trail = [slice(None)] * 3
            lead[axis], trail[axis] = slice(1, None), slice(None, -1)
            near[tuple(lead)] |= near[tuple(trail)]
            near[tuple(trail)] |= near[tuple(lead)]
        label[surface] = _SURFACE
        label[near & (label == _REST)] = _SHELL
        self.label = label

    def inner_keys_cells(self, lv: int) -> np.ndarray:
        """The inner cubes of level lv as cells (in key order)."""
        size, keys = self.n0 << lv, self.inner_keys[lv]
        return np.stack([keys // size ** 2, (keys // size) % size, keys % size], axis=1)

    def _in_inner(self, cells: np.ndarray) -> np.ndarray:
        inside = np.zeros(len(cells), dtype=bool)
        for lv, keys in enumerate(self.inner_keys):
            if len(keys):
                inside |= np.isin(_keys(cells >> (self.level - lv), self.n0 << lv), keys)
        return inside

    def in_rest(self, cells: np.ndarray) -> np.ndarray:
        if self.label is not None:
            return self.label[tuple(cells.T)] == _REST
        k = _keys(cells, self.size)
        return ~(self._in_inner(cells) | np.isin(k, self.surface_keys)
                 | np.isin(k, self.shell_keys))


MC_MARGIN = 0.5
"""The Monte Carlo stops once 3σ ≤ MC_MARGIN · ν · V (or MC_FLOOR · V): half of what ν
allows, so the reported bound stays well below ν even where the variance estimate of a
round was low by chance (the estimate's own error, about 1/sqrt(2n) of σ, is then far from
the margin)."""

MC_FLOOR = 0.01
"""The bound is never looser than 1 % of V, whatever ν: the training's gains of 10° are
differences of two volumes, often 5-20 dm³, which a bound of ν/2 = 5 % of V at the
default ν = 10 % (15-30 dm³) would drown (every gain "no measurable gain"; before issue
28 the Monte Carlo's fixed sample sizes gave 0.25-0.5 % at ν = 10 %)."""

MC_PILOT = 64
"""Points of every stratum in the first round, and the fewest any stratum ever has, so its
share and variance are estimated from more than a handful of points."""

MC_GROWTH = 8.0
"""A round draws at most this many times the points drawn so far: a pilot that saw too
little variance cannot ask for too few points at once, nor a noisy one for far too many."""

MC_MAX_POINTS = 400_000
"""Most points of one volume's Monte Carlo; where the bound is not met with them, the cubes
are refined (strata more homogeneous) and measured again (volume._continuum)."""


@dataclass
class MonteCarlo:
    """A stratified Monte Carlo volume: the estimate (cm³) and its standard error, and per
    stratum (surface, shell, inner, rest) its volume (cm³), points drawn and reached share;
    tested: all points drawn."""

    estimate: float
    sigma: float
    volumes: dict
    drawn: dict
    shares: dict
    tested: int


class _Stratum:
    """One stratum: a volume and a way to draw n uniform points in it.

    `draw(n)` gives the points and a control value for each (or None): a function whose
    mean over the stratum, `control_mean`, is known exactly. The share is estimated as that
    mean plus the mean of (reached - control), which is unbiased for any control and has a
    small variance when the control follows the reachable set (the surface cubes' corners,
    interpolated)."""

    def __init__(self, name: str, volume: float, draw, control_mean: float = 0.0):
        self.name, self.volume, self.draw = name, volume, draw
        self.control_mean = control_mean
        self.n = 0
        self.hits = 0
        self.sum_d = self.sum_d2 = 0.0

    def add(self, hit: np.ndarray, control) -> None:
        d = hit.astype(np.float64) - (0.0 if control is None else control)
        self.n += len(hit)
        self.hits += int(hit.sum())
        self.sum_d += float(d.sum())
        self.sum_d2 += float((d * d).sum())

    def share(self) -> float:
        return self.control_mean + self.sum_d / self.n if self.n else 0.0

    def spread(self) -> float:
        """The standard deviation of (reached - control), at least that of a share of 3/n
        (the rule of three, 95 %): a stratum whose every point fell on one side, or agreed
        with its control, is not claimed exact."""
        mean = self.sum_d / self.n
        var = max(self.sum_d2 / self.n - mean * mean, 0.0) * self.n / max(self.n - 1, 1)
        q = 3.0 / self.n
        return math.sqrt(max(var, q * (1.0 - q)))

    def variance(self) -> float:
        return (self.volume * self.spread()) ** 2 / max(self.n - 1, 1)


def _picker(rng, weights: np.ndarray):
    """`pick(n)`: `rng.choice(len(weights), size=n, p=weights)` as numpy 2 draws it (the
    cumulative weights over their last, one `rng.random` number per point, the first cube
    whose cumulative weight exceeds it), so the same cubes from the same stream; but each
    point starts from a guide table of 2 m slots and steps up to its cube, instead of a
    binary search whose mispredicted branches cost 1.4 ms per 20 000 points."""
    cdf = weights.cumsum()
    cdf /= cdf[-1]
    slots = 2 * len(cdf)
    guide = np.searchsorted(cdf, np.arange(slots) / slots, side="right")

    def pick(n):
        u = rng.random(n)
        # the slot below u's own, whose first cube is surely not past u's
        idx = guide[np.maximum((u * slots).astype(np.int64) - 1, 0)]
        todo = np.flatnonzero(cdf[idx] <= u)
        while len(todo):
            idx[todo] += 1
            todo = todo[cdf[idx[todo]] <= u[todo]]
        return idx
    return pick


def _union_draw(rng, origin, cells, sizes, masks=None):
    """Uniform points over the union of cubes (corner `cells` in units of `sizes`, cm); with
    the cubes' corner masks, each point's control is the trilinear interpolation of its
    cube's eight corner values (its mean over a cube is the cube's corner share)."""
    pick_cubes = _picker(rng, sizes ** 3 / (sizes ** 3).sum())
    bits = None if masks is None else \
        ((masks[:, None] & _BITS[None, :]) > 0).astype(np.float64)  # (m, 8)

    def draw(n):
        pick = pick_cubes(n)
        local = rng.random((n, 3))
        pts = origin + (cells[pick] + local) * sizes[pick, None]
        if bits is None:
            return pts, None
        # corner (i, j, k)'s weight, ((x or 1 - x) (y or 1 - y)) (z or 1 - z), added corner
        # by corner as a sum of the eight; the four (x, y) products are shared
        axes = (1.0 - local, local)
        xy = {(i, j): axes[i][:, 0] * axes[j][:, 1] for i in (0, 1) for j in (0, 1)}
        chosen = bits[pick]
        control = np.zeros(n)
        for b, (i, j, k) in enumerate(_CORNERS):
            control += chosen[:, b] * (xy[i, j] * axes[k][:, 2])
        return pts, control
    return draw


def _rest_draw(rng, origin, h, strata: Strata):
    """Uniform points over the rest of the cube: uniform in the cube, kept where no other
    stratum is."""
    total = strata.size * h

    def draw(n):
        kept = []
        count = 0
        while count < n:
            pts = origin + rng.random((max(2 * (n - count), 64), 3)) * total
            cells = np.minimum((pts - origin) // h, strata.size - 1).astype(np.int64)
            pts = pts[strata.in_rest(cells)]
            kept.append(pts)
            count += len(pts)
        return np.concatenate(kept)[:n], None
    return draw


def stratified_volume(runner, test, origin, h, strata: Strata, surface_masks: np.ndarray,
                      inner_cm3: float, seed, span, rel_error: float) -> MonteCarlo:
    """Unbiased volume of the reachable set (cm³) by stratified Monte Carlo, in rounds.

    Four strata: the finest level's surface cubes, the empty shell around them, the inner
    cubes of every level and the rest of the cube, each sampled uniformly over its union.
    The surface stratum's points are measured against the trilinear interpolation of
    their cube's corners (a control variate of known mean, `_Stratum`). A pilot of MC_PILOT
    points each, then rounds that draw what Neyman's allocation
    (n_k ∝ V_k s_k) needs for 3σ ≤ min(MC_MARGIN · ν, MC_FLOOR) · V, until the bound is met (or
    MC_MAX_POINTS). The corner classification only shapes the strata (homogeneous strata
    give small variance); reachability is measured by the exact test everywhere, so a cube
    wrongly called inner or empty costs precision, never correctness.
    """
    rng = np.random.default_rng(seed)
    cube = h ** 3
    strata_list = []
    if len(strata.surface):
        strata_list.append(_Stratum("surface", len(strata.surface) * cube, _union_draw(
            rng, origin, strata.surface, np.full(len(strata.surface), h), surface_masks),
            corner_share(surface_masks) / len(strata.surface)))
    if len(strata.shell):
        strata_list.append(_Stratum("shell", len(strata.shell) * cube, _union_draw(
            rng, origin, strata.shell, np.full(len(strata.shell), h))))
    if inner_cm3 > 0:
        cells, sizes = [], []
        for lv, keys in enumerate(strata.inner_keys):
            cells.append(strata.inner_keys_cells(lv))
            sizes.append(np.full(len(keys), h * 2 ** (strata.level - lv)))
        strata_list.append(_Stratum("inner", inner_cm3, _union_draw(
            rng, origin, np.concatenate(cells), np.concatenate(sizes))))
    rest_cm3 = (strata.size * h) ** 3 - inner_cm3 \
        - (len(strata.surface) + len(strata.shell)) * cube
    if rest_cm3 > 0:
        strata_list.append(_Stratum("rest", rest_cm3, _rest_draw(rng, origin, h, strata)))
    want = {s.name: MC_PILOT for s in strata_list}
    lo, hi = span
    while True:
        draws = [(s, want[s.name] - s.n) for s in strata_list if want[s.name] > s.n]
        if draws:
            drawn_now = [s.draw(k) for s, k in draws]
            hit = _reachable_in_order(runner, test, origin, h,
                                      np.concatenate([d[0] for d in drawn_now]),
                                      (lo, lo + (hi - lo) / 2))
            lo += (hi - lo) / 2
            at = 0
            for (s, k), (_, control) in zip(draws, drawn_now, strict=True):
                s.add(hit[at:at + k], control)
                at += k
        estimate = sum(s.volume * s.share() for s in strata_list)
        sigma = math.sqrt(sum(s.variance() for s in strata_list))
        drawn = sum(s.n for s in strata_list)
        goal = min(MC_MARGIN * rel_error, MC_FLOOR) * estimate / 3.0  # σ meeting the bound
        if sigma <= goal or drawn >= MC_MAX_POINTS or goal <= 0:
            break
        weights = {s.name: s.volume * s.spread() for s in strata_list}
        total = sum(weights.values())
        need = min((total / goal) ** 2, MC_GROWTH * drawn, MC_MAX_POINTS)
        want = {name: max(MC_PILOT, int(math.ceil(need * w / total)))
                for name, w in weights.items()}
        if all(want[s.name] <= s.n for s in strata_list):  # Neyman asks nothing new: grow
            want = {s.name: int(math.ceil(1.5 * s.n)) for s in strata_list}
    return MonteCarlo(estimate, sigma, {s.name: s.volume for s in strata_list},
                      {s.name: s.n for s in strata_list},
                      {s.name: s.share() for s in strata_list}, drawn)
