"""Result cache: in memory and on disk, keyed by (inputs, settings, engine version).

Reopening a patient or printing a report must not recompute. Disk entries are .npz files
read with allow_pickle=False (never unpickled) in the user's cache folder; a damaged entry
is ignored and recomputed.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import tempfile
import threading
import zipfile
from collections import OrderedDict
from pathlib import Path

import numpy as np

ENGINE_VERSION = "9"
"""Bump whenever a change alters computed numbers, so old cache entries are not used."""

_MEMORY_ENTRIES = 64

STORED = frozenset({"points"})
"""Arrays written to the .npz without compression: the wrist points are float32
coordinates that deflate by 7 % at zlib's level 6, for 3-4 ms of a cohort row's 200
(issue 28). The others (the occupancy field, mostly zeros) deflate at level 1: 0.7 ms
instead of 2.4 ms, 10 kB instead of 6 kB. np.load reads either member alike, and entries
written by np.savez_compressed before read as they always did."""


def cache_dir() -> Path:
    """AWS_CACHE_DIR if set (tests, portable installs), else the platform's user cache."""
    env = os.environ.get("AWS_CACHE_DIR")
    if env:
        return Path(env)
    import platformdirs

    return Path(platformdirs.user_cache_dir("aws", "aws")) / "results"


def result_key(inputs_dict: dict, settings_dict: dict) -> str:
    blob = json.dumps({"inputs": inputs_dict, "settings": settings_dict,
                       "engine": ENGINE_VERSION}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


class ResultCache:
    """Thread-safe two-level cache of plain dicts of arrays and JSON scalars."""

    def __init__(self, directory: Path | None = None, disk: bool = True):
        self._memory: OrderedDict[str, dict] = OrderedDict()
        self._lock = threading.Lock()
        self._directory = directory
        self.disk = disk

    @property
    def directory(self) -> Path:
        return self._directory or cache_dir()

    def get(self, key: str) -> dict | None:
        with self._lock:
            if key in self._memory:
                self._memory.move_to_end(key)
                return self._memory[key]
        if not self.disk:
            return None
        path = self.directory / f"{key}.npz"
        try:
            with np.load(path, allow_pickle=False) as data:
                entry = {k: data[k] for k in data.files}
            entry["meta"] = json.loads(str(entry["meta"]))
        except (OSError, ValueError, KeyError):
            return None
        self._remember(key, entry)
        return entry

    def put(self, key: str, entry: dict) -> None:
        self._remember(key, entry)
        if not self.disk:
            return
        try:
            directory = self.directory
            directory.mkdir(parents=True, exist_ok=True, mode=0o700)
            fd, tmp = tempfile.mkstemp(dir=directory, suffix=".tmp")
            with os.fdopen(fd, "wb") as fh:
                _write_npz(fh, entry)
            os.replace(tmp, directory / f"{key}.npz")
        except OSError:
            pass  # a cache that cannot be written only costs time

    def clear_memory(self) -> None:
        with self._lock:
            self._memory.clear()

    def _remember(self, key: str, entry: dict) -> None:
        with self._lock:
            self._memory[key] = entry
            self._memory.move_to_end(key)
            while len(self._memory) > _MEMORY_ENTRIES:
                self._memory.popitem(last=False)


def _write_npz(fh, entry: dict) -> None:
    """The entry as np.savez_compressed writes it (meta as a JSON string array, one .npy
    member per array), each member compressed or stored as STORED says."""
    arrays = {"meta": np.array(json.dumps(entry["meta"])),
              **{k: v for k, v in entry.items() if k != "meta"}}
    with zipfile.ZipFile(fh, "w", allowZip64=True) as zf:
        for name, value in arrays.items():
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.asanyarray(value), allow_pickle=False)
            if name in STORED:
                zf.writestr(f"{name}.npy", buf.getvalue(), zipfile.ZIP_STORED)
            else:
                zf.writestr(f"{name}.npy", buf.getvalue(), zipfile.ZIP_DEFLATED, 1)


DEFAULT_CACHE = ResultCache()
