"""The bench's batch_N_rows_s, precise_healthy_s and sc_precise_healthy_s keys alone, with
awsapp.bench's own functions, plus the CPU seconds behind them (the batch's: its worker
processes and this one, per row), which `bench --only precise` does not give, for any
number of rows (`bench --only batch` runs 100 and 1 000, the better part of an hour today,
issue 28).

    PYTHONPATH=. python tests/tools/bench_keys.py [ROWS]   # ROWS default 100
"""

from __future__ import annotations

import json
import os
import resource
import sys
import time

from awsapp import bench as B
from awsapp.engine.settings import PRECISE_SETTINGS, SC_PRECISE_SETTINGS
from awsapp.engine.workspace import compute
from awsapp.records.demo import HEALTHY


def _cpu() -> float:
    """CPU seconds of this process and its finished children."""
    total = 0.0
    for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN):
        usage = resource.getrusage(who)
        total += usage.ru_utime + usage.ru_stime
    return total


def _precise(report: dict, key: str, arm, settings) -> None:
    compute(arm, settings, cache=None)  # load the kernels
    start = time.process_time()
    report[f"{key}_s"], result = B._median_time(lambda: compute(arm, settings, cache=None), 3)
    report[f"{key}_cpu_s"] = (time.process_time() - start) / 3
    report[f"{key}_dm3"], report[f"{key}_error_dm3"] = result.volume_dm3, result.error_dm3


def main() -> None:
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    healthy = B._arm(HEALTHY, side="right")
    report = {"load_before": os.getloadavg()[0]}
    _precise(report, "precise_healthy", healthy, PRECISE_SETTINGS)
    _precise(report, "sc_precise_healthy", healthy, SC_PRECISE_SETTINGS)
    start = _cpu()
    report[f"batch_{rows}_rows_s"] = B.batch_benchmark(rows)
    report["batch_cpu_per_row_s"] = (_cpu() - start) / rows
    report["load_after"] = os.getloadavg()[0]
    print(json.dumps(report))


if __name__ == "__main__":  # the batch's worker processes import this file again
    main()
