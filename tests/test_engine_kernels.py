"""engine.kernels: every kernel the engine calls is listed with the one signature it is
called with, so that preparing them leaves nothing for a computation to compile."""

from __future__ import annotations

import importlib
import os
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from numba.core.registry import CPUDispatcher

import awsapp.engine as engine
from awsapp import kernel_cache
from awsapp.engine.forward import pose
from awsapp.engine.kernels import KERNELS, prepare
from awsapp.engine.rsa import relative_surface_area
from awsapp.engine.settings import Settings
from awsapp.engine.targets import reachable_targets
from awsapp.engine.volume import parameter_vector
from awsapp.engine.workspace import compute
from tests.helpers import arm


def _signatures() -> dict[str, list]:
    """Every compiled signature of every kernel of the engine's modules."""
    found = {}
    for info in pkgutil.iter_modules(engine.__path__):
        module = importlib.import_module(f"awsapp.engine.{info.name}")
        for name, obj in vars(module).items():
            if isinstance(obj, CPUDispatcher) and obj.__module__ == module.__name__:
                found[f"{info.name}.{name}"] = list(obj.signatures)
    return found


def _after_prepare_no_model_compiles_anything_more():
    calls = []
    prepare(lambda fraction, compiled: calls.append(fraction))
    assert calls[-1] == 1.0 and calls == sorted(calls) and len(calls) == len(KERNELS)
    before = _signatures()
    for kernel, signature, _ in KERNELS:
        assert kernel.signatures == [signature]
    inputs = arm("W_L1", side="right")
    coarse = {"resolution_deg": 12.0, "max_level": 1}
    for model, method in (("simplified", "adaptive"), ("shoulder-complex", "adaptive"),
                          ("simplified", "paper"), ("constant-girdle", "paper")):
        settings = Settings(model=model, method=method, **coarse)
        result = compute(inputs, settings, cache=None)
        assert result.volume_dm3 > 0
        assert relative_surface_area(inputs, settings, n_points=200, cache=None)["total"] > 0
        assert any(reachable_targets(inputs, settings, compute_fn=lambda i, s, r=result: r)
                   .values())
    assert pose(parameter_vector(inputs, Settings()), np.full(6, 0.5), np.zeros(9)) == 0
    assert _signatures() == before


def test_a_change_of_any_kernel_source_is_a_new_cache_folder(tmp_path, monkeypatch):
    """numba checks a cached kernel only against its own file; sweep's machine code holds
    limits' and collision's too, so the folder is keyed on all of them (kernel_cache)."""
    copy = tmp_path / "awsapp"
    for folder in kernel_cache.KERNEL_SOURCES:
        shutil.copytree(kernel_cache.PACKAGE / folder, copy / folder,
                        ignore=shutil.ignore_patterns("__pycache__"))
    here = kernel_cache.sources_hash()
    monkeypatch.setattr(kernel_cache, "PACKAGE", copy)
    assert kernel_cache.sources_hash() == here
    old = copy / "__pycache__" / "numba-0123456789abcdef"
    old.mkdir(parents=True)
    assert kernel_cache.cache_folder() == copy / "__pycache__" / f"numba-{here}"
    assert not old.exists()  # a tree keeps only the folder of its present sources
    limits = copy / "engine" / "limits.py"
    limits.write_text(limits.read_text() + "\n# a callee of sweep changed\n")
    assert kernel_cache.sources_hash() != here


def test_every_kernel_is_cached_in_the_folder_of_its_sources():
    folder = kernel_cache.cache_folder()
    for kernel, _signature, _weight in KERNELS:
        assert Path(kernel._cache._cache_path).is_relative_to(folder), kernel


def _read_only_points_compile_nothing_more():
    """A recording's points may arrive read-only (a reader's buffer); numba would compile a
    read-only array as a second type of the whole exact test (about 12 s of one core) on
    the therapist's machine. The callers hand the kernels a writable copy instead."""
    from awsapp.measured.compare import inside

    prepare()
    result = compute(arm("W_L1", side="left"), Settings(resolution_deg=12.0, max_level=1),
                     cache=None)
    points = np.zeros((10, 3))
    points.setflags(write=False)
    assert inside(result, points).shape == (10,)
    for kernel, signature, _ in KERNELS:
        assert kernel.signatures == [signature], kernel


@pytest.mark.parametrize("check", ["_after_prepare_no_model_compiles_anything_more",
                                   "_read_only_points_compile_nothing_more"])
def test_in_a_fresh_process(check):
    """Each check in a process of its own: the signatures a kernel holds are the process's,
    and another test file run before in the same process (pytest -n) may have called a
    kernel with other types on purpose."""
    root = Path(__file__).resolve().parent.parent
    proc = subprocess.run([sys.executable, "-c", f"from tests.test_engine_kernels import "
                           f"{check}; {check}()"], cwd=root, capture_output=True, text=True,
                          timeout=900, env=dict(os.environ, PYTHONPATH=str(root)))
    assert proc.returncode == 0, proc.stderr[-3000:]



def test_records_sync_and_the_plain_engine_modules_do_not_import_numba():
    """A sync from a laptop's scheduled task, or reading a patient file, needs no kernel:
    importing numba costs a second of CPU and 80 MB (a sync started in 0.22 s of CPU and
    20 MB without it, 1.1 s and 102 MB with it, measured here)."""
    code = ("import sys, awsapp.records.sync, awsapp.records.aws_file, awsapp.engine.inputs, "
            "awsapp.engine.settings, awsapp.cli\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('numba', 'llvmlite')))")
    root = Path(__file__).resolve().parent.parent
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=root, env={**os.environ, "PYTHONPATH": str(root)}, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


def test_a_kernel_module_imported_first_still_uses_the_keyed_folder():
    """Whichever kernel module is imported first (measured's, before any engine module),
    its kernels are cached in the folder keyed on the sources."""
    code = ("from awsapp.measured import compare\nfrom awsapp import kernel_cache\n"
            "from pathlib import Path\n"
            "kernel = next(v for v in vars(compare).values() if hasattr(v, '_cache'))\n"
            "print(Path(kernel._cache._cache_path).is_relative_to(kernel_cache.cache_folder()))")
    root = Path(__file__).resolve().parent.parent
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=root, env={**env, "PYTHONPATH": str(root)}, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "True"


def test_the_shares_of_processes_hold_every_kernel_once_and_about_evenly():
    from awsapp.engine.kernels import shares

    for jobs in (1, 2, 3, 4, 40):
        groups = shares(jobs)
        assert sorted(i for g in groups for i in g) == list(range(len(KERNELS)))
        assert len(groups) == min(jobs, len(KERNELS)) and all(groups)
        loads = [sum(KERNELS[i][2] for i in g) for g in groups]
        assert max(loads) - min(loads) <= max(weight for _, _, weight in KERNELS), jobs
    assert shares(1) == [list(range(len(KERNELS)))]


def test_a_process_of_its_own_leaves_its_share_in_the_cache(tmp_path):
    """`python -m awsapp.engine.kernels --only ...` compiles its kernels into numba's cache
    (here a fresh one), and a later process loads them without compiling; a kernel outside
    the share is still to compile. (The three cheapest kernels: a second each.)"""
    root = Path(__file__).resolve().parent.parent
    env = {**os.environ, "PYTHONPATH": str(root), "NUMBA_CACHE_DIR": str(tmp_path)}
    child = subprocess.run([sys.executable, "-m", "awsapp.engine.kernels", "--only", "3,4"],
                           capture_output=True, text=True, cwd=root, env=env, timeout=300)
    assert child.returncode == 0, child.stderr[-3000:]
    code = ("from awsapp.engine.kernels import prepare\n"
            "print(prepare(only=[3, 4]), prepare(only=[1]))")
    later = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           cwd=root, env=env, timeout=300)
    assert later.returncode == 0, later.stderr[-3000:]
    assert later.stdout.split() == ["0", "1"]  # loaded both; compiled the one left out
