"""The occupancy grid of the papers' cube method: cell states, surface/inner classification,
splitting and pooling of a finer grid's hits (2004 section 3, 2007 section 2.2).

Cell states (uint8): EMPTY 0, SURFACE 1, INNER 2, CANDIDATE 3 (may hold points, not yet
seen), HIT 4 (a point fell in it at this level).
"""

from __future__ import annotations

from awsapp.kernel_cache import njit

EMPTY, SURFACE, INNER, CANDIDATE, HIT = 0, 1, 2, 3, 4


@njit(nogil=True, cache=True)
def classify(grid):
    """Turn HIT cells into SURFACE (an empty face neighbour) or INNER; unhit candidates empty.

    Returns (surface count, new inner count). Cells outside the grid count as empty.
    """
    n = grid.shape[0]
    surface = 0
    inner = 0
    for i in range(n):
        for j in range(n):
            for k in range(n):
                if grid[i, j, k] != HIT:
                    continue
                exposed = i == 0 or j == 0 or k == 0 or i == n - 1 or j == n - 1 or k == n - 1
                if not exposed:
                    for v in (grid[i - 1, j, k], grid[i + 1, j, k], grid[i, j - 1, k],
                              grid[i, j + 1, k], grid[i, j, k - 1], grid[i, j, k + 1]):
                        if v == EMPTY or v == CANDIDATE:
                            exposed = True
                            break
                if exposed:
                    grid[i, j, k] = SURFACE
                    surface += 1
                else:
                    grid[i, j, k] = INNER
                    inner += 1
    for i in range(n):
        for j in range(n):
            for k in range(n):
                if grid[i, j, k] == CANDIDATE:
                    grid[i, j, k] = EMPTY
    return surface, inner


@njit(nogil=True, cache=True)
def refine_grid(coarse, fine):
    """Halve every cell: INNER stays INNER, SURFACE becomes eight CANDIDATE cells."""
    n = coarse.shape[0]
    for i in range(n):
        for j in range(n):
            for k in range(n):
                v = coarse[i, j, k]
                child = INNER if v == INNER else (CANDIDATE if v == SURFACE else EMPTY)
                for a in range(2):
                    for b in range(2):
                        for c in range(2):
                            fine[2 * i + a, 2 * j + b, 2 * k + c] = child



@njit(nogil=True, cache=True)
def pool_hits(fine, factor, grid):
    """Mark CANDIDATE cells of `grid` as HIT when any of their factor^3 fine cells is HIT."""
    n = grid.shape[0]
    for i in range(n):
        for j in range(n):
            for k in range(n):
                if grid[i, j, k] != CANDIDATE:
                    continue
                hit = False
                for a in range(i * factor, (i + 1) * factor):
                    for b in range(j * factor, (j + 1) * factor):
                        for c in range(k * factor, (k + 1) * factor):
                            if fine[a, b, c] == HIT:
                                hit = True
                                break
                        if hit:
                            break
                    if hit:
                        break
                if hit:
                    grid[i, j, k] = HIT
