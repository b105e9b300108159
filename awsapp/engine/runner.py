"""Runs one computation's kernel calls over chunks, with progress and cancel.

The kernels release the GIL, so the chunks (the sweep's ranges of abduction, continuum.py's
blocks of points) run on a thread pool shared by every computation of the process; the
runner collects their results in order, moves the progress through the share of the work
it is given and raises Cancelled between chunks once the caller asks to stop. It knows
nothing of volumes, which is why it is apart from volume.py; Cancelled and the runner stay
importable from there (as volume.Cancelled and volume._Runner).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor


class Cancelled(Exception):
    """Raised inside compute when the caller asked to stop."""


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


class Runner:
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
