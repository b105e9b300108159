"""Where numba keeps the compiled kernels: a folder named by a hash of the kernels' sources.

numba checks a cached kernel only against the file that defines it (its time stamp and
size). The engine's kernels call kernels of other files (sweep calls limits and collision,
inverse calls forward), and numba compiles the callees into the caller's machine code, so
after a change of limits.py a cached sweep kernel would still run the old limits: a wrong
workspace with no error. Keying the folder on every source the kernels are built from makes
any change of them a new folder, compiled afresh once (engine.kernels.prepare, the window's
"preparing the engine").

The folder is `awsapp/__pycache__/numba-<hash>` in a checkout or a writable install (older
folders of that tree are removed), else the user's cache folder. NUMBA_CACHE_DIR, when set,
wins (`bench --cold` uses a fresh one). A frozen bundle is left alone: numba keys its cache
on the executable there (installer/rthook_awsapp.py).

Every module that defines kernels takes `njit` from here, so the folder is set before its
first kernel whichever module is imported first, and only those modules import numba: the
records, sync and the command line import `awsapp.engine`'s plain modules (inputs,
settings) without numba's second of start-up.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import os
import shutil
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
KERNEL_SOURCES = ("engine", "measured")  # the folders whose modules define numba kernels


def sources_hash() -> str:
    """A short hash of every .py file of the folders that define kernels, and numba's version."""
    digest = hashlib.sha256(importlib.metadata.version("numba").encode())
    for folder in KERNEL_SOURCES:
        for path in sorted((PACKAGE / folder).glob("*.py")):
            digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:16]


def cache_folder() -> Path:
    """The folder for this tree's kernels (see the module's docstring)."""
    name = f"numba-{sources_hash()}"
    in_tree = PACKAGE / "__pycache__"
    try:
        in_tree.mkdir(exist_ok=True)
    except OSError:
        pass
    if os.access(in_tree, os.W_OK):
        for old in in_tree.glob("numba-*"):
            if old.name != name:
                shutil.rmtree(old, ignore_errors=True)
        return in_tree / name
    import platformdirs

    return Path(platformdirs.user_cache_dir("aws", "aws")) / name


def use_keyed_cache() -> None:
    """Point numba at cache_folder() before the first kernel is defined."""
    if getattr(sys, "frozen", False) or os.environ.get("NUMBA_CACHE_DIR"):
        return
    from numba.core import config

    config.CACHE_DIR = str(cache_folder())


use_keyed_cache()
from numba import njit  # noqa: E402  (after the cache folder is set)

__all__ = ["cache_folder", "njit", "sources_hash", "use_keyed_cache"]
