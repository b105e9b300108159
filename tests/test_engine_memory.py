"""The memory budget: the estimate against measured peaks, refusal before allocating."""

from __future__ import annotations

import json
import subprocess
import sys
import tracemalloc

import pytest

from awsapp.engine import volume
from awsapp.engine.settings import PAPER_SETTINGS, Settings
from awsapp.engine.training import training_gains
from awsapp.engine.volume import MEMORY_BUDGET_BYTES, MemoryBudgetError, check_memory
from awsapp.engine.workspace import compute
from tests.helpers import TABLE_1, arm

HEALTHY = arm("W_R0")


def _estimate_of_run(settings: Settings, result) -> int:
    """The estimate for the levels the run went through, from the counts it reports."""
    _, _, n0 = volume.grid_geometry(HEALTHY, volume.pose_domain(HEALTHY, settings),
                                    settings.resolution_deg)
    surface = [round(lv["surface_dm3"] * 1000 / lv["cell_cm"] ** 3) for lv in result.levels]
    return max(volume.level_bytes(volume._method(settings), n0, lv, surface[lv - 1] if lv else 0)
               for lv in range(len(result.levels)))


@pytest.mark.parametrize("settings", [
    Settings(), Settings(resolution_deg=2.0), PAPER_SETTINGS,
    Settings(method="paper", resolution_deg=2.0),
    Settings(model="constant-girdle")], ids=["adaptive", "adaptive-2", "paper", "paper-2",
                                              "constant-girdle"])
def test_estimate_bounds_the_measured_peak(settings):
    """numpy's allocations (tracemalloc) stay under the estimate, by at most 3x (docs/speed.md)."""
    # every kernel the run calls loaded first (numba's loading would count in the peak):
    # the same settings at a coarse resolution refine as the run does
    compute(HEALTHY, settings.with_changes(resolution_deg=15.0), cache=None)
    tracemalloc.start()
    try:
        result = compute(HEALTHY, settings, cache=None)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    estimate = _estimate_of_run(settings, result)
    assert peak <= estimate <= 3 * peak


@pytest.mark.parametrize("method", ["paper", "adaptive"])
def test_a_quarter_degree_is_refused_with_the_resolution_that_fits(method):
    settings = Settings(method=method, resolution_deg=0.25)
    with pytest.raises(MemoryBudgetError) as caught:
        check_memory(HEALTHY, settings)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.need_bytes > MEMORY_BUDGET_BYTES
    assert str(error) == (f"these settings need about {error.need_gb:.1f} GB of memory, more "
                          f"than the 2 GB budget; choose a resolution of at least "
                          f"{error.resolution_deg:g}°")
    check_memory(HEALTHY, settings.with_changes(resolution_deg=error.resolution_deg))
    with pytest.raises(MemoryBudgetError):
        check_memory(HEALTHY, settings.with_changes(resolution_deg=error.resolution_deg - 0.05))


def test_a_deeper_level_over_the_budget_stops_the_split_with_a_note(monkeypatch):
    """ν = 0.1 % would split down to level 5; a budget of level 2 ends it at level 2."""
    settings = Settings(method="paper", rel_error=0.001)
    _, _, n0 = volume.grid_geometry(HEALTHY, volume.pose_domain(HEALTHY, settings), 5.0)
    monkeypatch.setattr(volume, "MEMORY_BUDGET_BYTES", volume.level_bytes("paper", n0, 2))
    result = compute(HEALTHY, settings, cache=None)
    assert len(result.levels) == 3
    assert not result.converged
    assert result.notes[0].startswith("stopped at level 2: the next would need about")


def test_training_counts_its_two_computations_at_once():
    """Two computations run side by side, so each must fit in half the budget."""
    single = Settings(resolution_deg=0.4)
    check_memory(HEALTHY, single)
    with pytest.raises(MemoryBudgetError):
        training_gains(HEALTHY, single, workers=2)


MAXRSS_CHILD = """
import resource, subprocess, sys
proc = subprocess.run(sys.argv[1:], capture_output=True, text=True)
print(proc.returncode)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
sys.stdout.write(proc.stderr)
"""


def test_compute_command_refuses_before_allocating(tmp_path):
    values = dict(zip(("flexion", "retroflexion", "abduction", "adduction",
                       "external-rotation", "internal-rotation"), TABLE_1["W_R0"], strict=True))
    argv = [sys.executable, "-m", "awsapp", "compute", "--height", "180", "--side", "left",
            "--resolution", "0.25", "--no-cache"]
    for name, value in values.items():
        argv += [f"--{name}", str(value)]
    out = subprocess.run([sys.executable, "-c", MAXRSS_CHILD, *argv], capture_output=True,
                         text=True, check=True, env={**_env(), "AWS_CACHE_DIR": str(tmp_path)})
    code, maxrss_kb, *stderr = out.stdout.splitlines()
    assert code == "2"
    assert stderr == ["awsapp compute: these settings need about 5.6 GB of memory, more than "
                      "the 2 GB budget; choose a resolution of at least 0.4°"]
    assert int(maxrss_kb) < 400_000  # the import alone; the hit grid would be 2.3 GB


def _env():
    import os

    return {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}


def test_report_command_refuses_such_settings(tmp_path, capsys):
    from awsapp.cli import main
    from awsapp.records.aws_file import save_patient
    from awsapp.records.demo import demo_patient

    save_patient(demo_patient(), tmp_path / "p.aws")
    (tmp_path / "s.json").write_text(json.dumps(Settings(resolution_deg=0.25).to_dict()))
    code = main(["report", str(tmp_path / "p.aws"), "--out", str(tmp_path / "r.pdf"),
                 "--settings", str(tmp_path / "s.json")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("awsapp report: --settings: these settings need about ")
    assert err.strip().endswith("choose a resolution of at least 0.4°")
    assert not (tmp_path / "r.pdf").exists()
