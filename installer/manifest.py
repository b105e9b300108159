"""Write what a freshly built bundle is made of (installer/build.sh runs this last).

  python installer/manifest.py --bundle dist/awsapp --lock LOCK --commit SHA --locked yes

Into the bundle's resources folder it writes licences/distributions/<name> <version>.txt
(each bundled distribution's licence texts, awsapp/licences.py) and then build.json: the
version, the build id (awsapp/build_info.py: a hash of the commit and the lock), the lock's
sha256, whether the environment was installed from the lock, the version of every bundled
distribution and the sorted list of every file in the bundle. build.json is a pure function
of those inputs (no dates, no absolute paths, keys and lists sorted), so two builds from the
same commit and lock that collect the same files write the same bytes; a difference between
two manifests is a difference between the bundles.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from awsapp import __version__, build_info, licences  # noqa: E402

RESOURCES = Path("_internal") / "resources"


def manifest(files: list[str], lock_text: str, commit: str, distributions: dict[str, str],
             locked: bool, version: str = __version__) -> dict:
    """The manifest's content. With `locked`, every distribution must have the lock's
    version (pip's --require-hashes saw to it; this says so in the record)."""
    lock_sha = hashlib.sha256(lock_text.encode()).hexdigest()
    if locked:
        pins = build_info.pins(lock_text)
        wrong = [f"{n} {v} (lock: {pins.get(n, 'absent')})" for n, v in distributions.items()
                 if pins.get(n) != v]
        if wrong:
            raise SystemExit(f"manifest.py: not the lock's versions: {', '.join(wrong)}")
    return {"version": version, "commit": commit, "lock_sha256": lock_sha,
            "build_id": build_info.build_id(commit, lock_sha), "installed_from_lock": locked,
            "distributions": dict(sorted(distributions.items())), "files": sorted(files)}


def bundle_files(bundle: Path) -> list[str]:
    """Every file of the bundle, as a path relative to it (the manifest itself left out)."""
    skip = (RESOURCES / build_info.MANIFEST).as_posix()
    return sorted(p.relative_to(bundle).as_posix() for p in bundle.rglob("*")
                  if (p.is_file() or p.is_symlink()) and p.relative_to(bundle).as_posix() != skip)


def write_licences(folder: Path) -> dict[str, str]:
    """One text per bundled distribution; returns name -> version of each."""
    folder.mkdir(parents=True, exist_ok=True)
    versions = {}
    for name, dist in licences.bundled_distributions().items():
        if not licences.has_licence_text(dist):
            raise SystemExit(f"manifest.py: {name} ships no licence text; add a note to "
                             f"resources/licences/ and awsapp/licences.py's NOTES")
        (folder / f"{name} {dist.version}.txt").write_text(licences.distribution_text(dist),
                                                           encoding="utf-8")
        versions[name] = dist.version
    return versions


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bundle", type=Path, required=True)
    parser.add_argument("--lock", type=Path, required=True)
    parser.add_argument("--commit", required=True)
    parser.add_argument("--locked", choices=("yes", "no"), required=True)
    args = parser.parse_args()
    resources = args.bundle / RESOURCES
    versions = write_licences(resources / "licences" / "distributions")
    data = manifest(bundle_files(args.bundle), args.lock.read_text(encoding="utf-8"),
                    args.commit, versions, args.locked == "yes")
    (resources / build_info.MANIFEST).write_text(json.dumps(data, indent=1) + "\n",
                                                 encoding="utf-8")
    print(f"manifest: build {data['build_id']}, {len(versions)} distributions, "
          f"{len(data['files'])} files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
