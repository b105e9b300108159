"""The licences of everything AWS ships: each bundled distribution's own licence texts, plus
the notes for what comes without one (Qt and PySide6 under the LGPL, Python, the fonts).

The bundle carries them in resources/licences/ (installer/manifest.py writes one file per
distribution into resources/licences/distributions/ when it builds); Help ▸ About shows them.
Run from source, the same texts are read from the installed distributions' metadata. Which
distributions are bundled is the dependency closure of awsapp's own requirements, the same
set PyInstaller collects from (the build tools, such as PyInstaller, stay outside).
"""

from __future__ import annotations

from importlib import metadata

from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from awsapp.paths import resource

LICENCE_WORDS = ("LICEN", "COPYING", "NOTICE")
"""A file whose name holds one of these (upper case) is a licence text."""
NOTES = {
    # distributions whose wheels carry no licence file: the committed note covers them
    "pyside6": "Qt-PySide6.txt", "pyside6-essentials": "Qt-PySide6.txt",
    "pyside6-addons": "Qt-PySide6.txt", "shiboken6": "Qt-PySide6.txt",
    "pyside6-pdf": "Qt-PySide6.txt", "pyside6-webengine": "Qt-PySide6.txt",
}
"""Distribution -> the note in resources/licences/ that gives its licence."""
OWN_NOTES = ("Qt-PySide6.txt", "LGPL-3.0.txt", "GPL-3.0.txt", "Python.txt")
FONTS = ("fonts", "DejaVu-LICENSE.txt")


def bundled_distributions(root: str = "awsapp") -> dict[str, metadata.Distribution]:
    """name -> distribution for every distribution `root` needs at run time (its
    requirements, their requirements with the extras asked for, ...), sorted by name."""
    found: dict[str, metadata.Distribution] = {}
    extras: dict[str, set[str]] = {}
    stack = [Requirement(r) for r in metadata.requires(root) or []]
    stack = [r for r in stack if _applies(r, {""})]
    while stack:
        req = stack.pop()
        name = canonicalize_name(req.name)
        wanted = set(req.extras) | {""}
        if name in found and wanted <= extras[name]:
            continue
        extras.setdefault(name, set()).update(wanted)
        found[name] = dist = metadata.distribution(req.name)
        stack += [r for r in map(Requirement, dist.requires or []) if _applies(r, extras[name])]
    return dict(sorted(found.items()))


def _applies(req: Requirement, extras: set[str]) -> bool:
    if req.marker is None:
        return True
    env = default_environment()
    return any(req.marker.evaluate({**env, "extra": e}) for e in extras)


def licence_name(dist: metadata.Distribution) -> str:
    """The licence as the distribution declares it: its SPDX expression, else the licence
    classifiers, else the first line of its License field."""
    meta = dist.metadata
    if meta.get("License-Expression"):
        return meta["License-Expression"]
    classifiers = [c.split(" :: ")[-1] for c in meta.get_all("Classifier") or []
                   if c.startswith("License ::")]
    if classifiers:
        return " / ".join(classifiers)
    return (meta.get("License") or "unknown").strip().splitlines()[0][:80]


def licence_files(dist: metadata.Distribution) -> list:
    """The distribution's own licence files (in its .dist-info or its package)."""
    return [f for f in dist.files or []
            if any(w in f.name.upper() for w in LICENCE_WORDS) and not f.name.endswith(".py")
            and f.locate().is_file()]


def distribution_text(dist: metadata.Distribution) -> str:
    """One distribution's entry: name, version, declared licence, then every licence text
    it ships, or the note that covers it."""
    name = canonicalize_name(dist.metadata["Name"])
    parts = [f"{dist.metadata['Name']} {dist.version}\nLicence: {licence_name(dist)}\n"
             f"Home page: {_home(dist)}\n"]
    for f in licence_files(dist):
        parts.append(f"----- {f} -----\n{f.locate().read_text(encoding='utf-8', errors='replace')}")
    if name in NOTES:
        parts.append(f"----- {NOTES[name]} -----\n" + resource("licences", NOTES[name])
                     .read_text(encoding="utf-8"))
    return "\n".join(parts)


def has_licence_text(dist: metadata.Distribution) -> bool:
    return bool(licence_files(dist)) or canonicalize_name(dist.metadata["Name"]) in NOTES


def _home(dist: metadata.Distribution) -> str:
    meta = dist.metadata
    if meta.get("Home-page"):
        return meta["Home-page"]
    urls = [u.split(",", 1)[-1].strip() for u in meta.get_all("Project-URL") or []]
    return urls[0] if urls else "-"


def texts() -> dict[str, str]:
    """Title -> text of every licence, for the About box: the bundle's files when they are
    there, else the installed distributions' own."""
    folder = resource("licences", "distributions")
    if folder.is_dir():
        shown = {p.stem: p.read_text(encoding="utf-8") for p in sorted(folder.glob("*.txt"))}
    else:
        shown = {f"{name} {d.version}": distribution_text(d)
                 for name, d in bundled_distributions().items()}
    shown["DejaVu fonts"] = resource(*FONTS).read_text(encoding="utf-8")
    for note in OWN_NOTES:
        shown[note.removesuffix(".txt")] = resource("licences", note).read_text(encoding="utf-8")
    return shown
