"""Result cache: in memory and on disk, keyed by (inputs, settings, engine version).

Reopening a patient or printing a report must not recompute. Disk entries are .npz files
read with allow_pickle=False (never unpickled) in the user's cache folder; a damaged entry
is ignored and recomputed.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import threading
from collections import OrderedDict
from pathlib import Path

import numpy as np

ENGINE_VERSION = "8"
"""Bump whenever a change alters computed numbers, so old cache entries are not used."""

_MEMORY_ENTRIES = 64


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
            arrays = {k: v for k, v in entry.items() if k != "meta"}
            fd, tmp = tempfile.mkstemp(dir=directory, suffix=".tmp")
            with os.fdopen(fd, "wb") as fh:
                np.savez_compressed(fh, meta=np.array(json.dumps(entry["meta"])), **arrays)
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


DEFAULT_CACHE = ResultCache()
