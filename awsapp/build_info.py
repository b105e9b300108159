"""Which build of AWS this is: its version, build id and the exact version of every library.

A report must say which program computed it, and "0.1.0" is not enough when two builds of
0.1.0 can carry different numba, VTK or Qt. A bundle is built from one commit and one lock
file (installer/requirements-linux-py311.txt), so its build id is a hash of the two, and the
manifest installer/manifest.py writes into the bundle (resources/build.json) lists every
distribution's version. Run from a source checkout there is no manifest: the id is made the
same way from the checkout's commit and lock file, marked "+source" because the environment
need not match the lock, and the versions are the installed ones.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import metadata
from pathlib import Path

from awsapp import __version__
from awsapp.paths import resource

LOCK = Path("installer") / "requirements-linux-py311.txt"
"""The lock file, relative to the top of the source checkout."""
MANIFEST = "build.json"
"""The bundle's manifest, in its resources folder."""
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;\\]+)", re.MULTILINE)


@dataclass(frozen=True)
class BuildInfo:
    version: str
    build_id: str
    commit: str
    lock_sha256: str
    kind: str  # "bundle" or "source"
    distributions: dict[str, str] = field(default_factory=dict)

    def lines(self) -> list[str]:
        """What `awsapp --version --verbose` prints: one line per fact, then each library."""
        head = [f"awsapp {self.version}", f"build {self.build_id} ({self.kind})",
                f"commit {self.commit}", f"lock sha256 {self.lock_sha256}"]
        return head + [f"  {name} {version}" for name, version in self.distributions.items()]


def build_id(commit: str, lock_sha256: str) -> str:
    """12 hex digits that change when the commit or the lock changes, and only then."""
    return hashlib.sha256(f"{commit}\n{lock_sha256}".encode()).hexdigest()[:12]


def pins(lock_text: str) -> dict[str, str]:
    """name -> version of every `name==version` line of a lock file, sorted by name."""
    return dict(sorted((name.lower(), version) for name, version in _PIN.findall(lock_text)))


@lru_cache(maxsize=1)
def current() -> BuildInfo:
    """This program's build: from the bundle's manifest, else from the source checkout."""
    manifest = resource(MANIFEST)
    if manifest.is_file():
        data = json.loads(manifest.read_text(encoding="utf-8"))
        return BuildInfo(data["version"], data["build_id"], data["commit"],
                         data["lock_sha256"], "bundle", data["distributions"])
    return _from_source(Path(__file__).resolve().parent.parent)


def _from_source(root: Path) -> BuildInfo:
    lock = root / LOCK
    text = lock.read_text(encoding="utf-8") if lock.is_file() else ""
    lock_sha = hashlib.sha256(text.encode()).hexdigest() if text else "none"
    commit = _git_commit(root)
    installed = {}
    for name in pins(text):
        try:
            installed[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed[name] = "not installed"
    return BuildInfo(__version__, build_id(commit, lock_sha) + "+source", commit, lock_sha,
                     "source", installed)


def _git_commit(root: Path) -> str:
    try:
        out = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"],
                             capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() if out.returncode == 0 else "unknown"
