"""Every compiled kernel the engine calls from Python, with the one set of types it is called
with, so that all of them can be compiled (or loaded from numba's cache) before the first
computation, with progress: the window's "preparing the engine (first start only)", the
batch's workers, `dev-setup.sh`.

numba compiles a kernel the first time it is called with new argument types and keeps the
machine code in its cache (the source's __pycache__, the user's cache folder, or
NUMBA_CACHE_DIR); a later process loads it in milliseconds. Each kernel here has exactly one
signature: the engine calls it with C-contiguous float64 / uint8 arrays only (a second
signature, such as an int64 output array, is a second compile of the whole call tree).
`tests/test_engine_kernels.py` checks that after `prepare` computing every model compiles
nothing more. The weights are the kernels' compile times, in seconds of one core of the
development machine (measured 2026-12-22 with a cold cache, 116 s in all), for a progress
bar that moves evenly and for sharing the kernels among processes.

Compiling is one core's work per kernel, and four kernels are nine tenths of it, so a fresh
checkout (`dev-setup.sh`) compiles them in processes of their own, side by side:
`python -m awsapp.engine.kernels --jobs N`. Each process writes its kernels to the one cache
(numba writes a cache file whole and renames it into place), and a last `prepare` in the
parent loads them all and compiles whatever a process left out.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from collections.abc import Callable, Sequence

from numba import types as T

from . import forward, girdle_reach, grid, inverse, limits, sweep

_F1, _F2 = T.float64[::1], T.float64[:, ::1]
_U1, _U3 = T.uint8[::1], T.uint8[:, :, ::1]
_F, _I = T.float64, T.int64

KERNELS = (
    # (kernel, its signature, compile weight); the cheap ones first, so the first miss
    # (a cold cache) is known within a second
    (limits.humeral_elevation, (_F, _F), 1),
    (limits.girdle_ranges, (_F1, _F), 1),
    (limits.girdle_shoulder, (_F1, _F, _F, _F), 1),
    (limits.flexion_limits, (_F1, _F), 1),
    (limits.rotation_limits, (_F1, _F, _F), 1),
    (limits.limit_extent, (_F1, _F, _F, _I), 2),
    (limits.girdle_reach, (_F1, _F2), 2),
    (grid.classify, (_U3,), 1),
    (grid.refine_grid, (_U3, _U3), 1),
    (grid.pool_hits, (_U3, _I, _U3), 1),
    (forward.pose_angles, (_F1, _F, _F, _F, _F, _F, _F, _F1), 18),
    (forward.pose, (_F1, _F1, _F1), 21),
    (sweep.sweep_points, (_F1, _I, _I, _I, _F, _F2, _F1, _F, _U3, _F2, _I), 29),
    (inverse.reachable_points, (_F1, _F2, _U1), 31),
    (girdle_reach.reachable_points, (_F1, _F1, _F2, _U1), 9),
)


def prepare(progress: Callable[[float, int], None] | None = None,
            only: Sequence[int] | None = None) -> int:
    """Compile or load every kernel (or the KERNELS indices in `only`); progress(fraction
    done, kernels compiled so far) after each. Returns how many had to be compiled (0:
    numba's cache had them all)."""
    chosen = [KERNELS[i] for i in (range(len(KERNELS)) if only is None else only)]
    total = sum(weight for _, _, weight in chosen)
    done = compiled = 0
    for kernel, signature, weight in chosen:
        misses = sum(kernel.stats.cache_misses.values())
        kernel.compile(signature)
        compiled += sum(kernel.stats.cache_misses.values()) > misses
        done += weight
        if progress:
            progress(done / total, compiled)
    return compiled


def shares(jobs: int) -> list[list[int]]:
    """The KERNELS indices split into at most `jobs` groups of about equal compile time
    (heaviest first, each to the lightest group so far); no group is empty."""
    groups: list[list[int]] = [[] for _ in range(max(1, min(jobs, len(KERNELS))))]
    loads = [0] * len(groups)
    for i in sorted(range(len(KERNELS)), key=lambda i: -KERNELS[i][2]):
        lightest = loads.index(min(loads))
        groups[lightest].append(i)
        loads[lightest] += KERNELS[i][2]
    return [sorted(g) for g in groups]


def prepare_in_processes(jobs: int) -> int:
    """prepare() with the kernels shared among `jobs` processes side by side, then loaded
    here (and anything a process did not leave in the cache compiled). Returns how many
    kernels this process still had to compile (0 when the processes did their part)."""
    if jobs > 1:
        children = [subprocess.Popen([sys.executable, "-m", "awsapp.engine.kernels", "--only",
                                      ",".join(map(str, group))], env=dict(os.environ))
                    for group in shares(jobs)]
        for child in children:
            child.wait()
    return prepare()


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m awsapp.engine.kernels",
                                     description="Compile the engine's kernels into "
                                                 "numba's cache.")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="processes compiling side by side (default: one per core)")
    parser.add_argument("--only", help=argparse.SUPPRESS)  # a child's share of KERNELS
    args = parser.parse_args(argv)
    if args.only is not None:
        prepare(only=[int(i) for i in args.only.split(",")])
    else:
        left = prepare_in_processes(args.jobs)
        print(f"the engine's {len(KERNELS)} kernels are in numba's cache"
              + (f" ({left} compiled after the processes)" if left else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
