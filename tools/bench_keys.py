"""The bench's batch_N_rows_s, precise_healthy_s and sc_precise_healthy_s keys alone, with
awsapp.bench's own functions, plus the batch's CPU per row (children and self):

    PYTHONPATH=. python tools/bench_keys.py [ROWS]   # ROWS default 100

`bench --batch` also runs 1 000 rows, which takes the better part of an hour today."""
import json, os, resource, sys, time
from awsapp import bench as B
from awsapp.engine.settings import PRECISE_SETTINGS, SC_PRECISE_SETTINGS
from awsapp.engine.workspace import compute
from awsapp.records.demo import HEALTHY
def main():
    healthy = B._arm(HEALTHY, side="right")
    compute(healthy, PRECISE_SETTINGS, cache=None); compute(healthy, SC_PRECISE_SETTINGS, cache=None)
    rep = {"python_path": os.environ.get("PYTHONPATH"), "load_before": os.getloadavg()[0]}
    t0 = time.process_time()
    rep["precise_healthy_s"], p = B._median_time(lambda: compute(healthy, PRECISE_SETTINGS, cache=None), 3)
    rep["precise_healthy_cpu_s"] = (time.process_time() - t0) / 3
    rep["precise_healthy_dm3"], rep["precise_healthy_error_dm3"] = p.volume_dm3, p.error_dm3
    t0 = time.process_time()
    rep["sc_precise_healthy_s"], p = B._median_time(lambda: compute(healthy, SC_PRECISE_SETTINGS, cache=None), 3)
    rep["sc_precise_healthy_cpu_s"] = (time.process_time() - t0) / 3
    rep["sc_precise_healthy_dm3"], rep["sc_precise_healthy_error_dm3"] = p.volume_dm3, p.error_dm3
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN); s0 = resource.getrusage(resource.RUSAGE_SELF)
    rep[f"batch_{rows}_rows_s"] = B.batch_benchmark(rows)
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN); s1 = resource.getrusage(resource.RUSAGE_SELF)
    cpu = (c1.ru_utime + c1.ru_stime - c0.ru_utime - c0.ru_stime) + (s1.ru_utime + s1.ru_stime - s0.ru_utime - s0.ru_stime)
    rep["batch_cpu_per_row_s"] = cpu / rows
    rep["load_after"] = os.getloadavg()[0]
    print(json.dumps(rep))


if __name__ == '__main__':
    main()
