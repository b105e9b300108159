"""The offline installer: resource paths in and out of the bundle, the selftest, the icon,
the desktop entry and (slow) the real PyInstaller bundle run with no Python around it."""

import configparser
import importlib.util
import json
import os
import re
import socket
import sqlite3
import subprocess
import sys
import tarfile
from pathlib import Path
from types import SimpleNamespace

import pytest

from awsapp import __version__, paths
from awsapp.cli import selftest

ROOT = Path(__file__).resolve().parent.parent
GUI_OPEN_LIMIT_S = 300
"""How long the bundle's window may take to open its database before the test calls it
hung (see the margin at its use)."""
SUMMARY = re.compile(
    r"^awsapp \S+ selftest ok \((source|bundle)\): V1 (\d+\.\d), V2 (\d+\.\d), V3 (\d+\.\d), "
    r"healthy (\d+\.\d) dm³; deficit of V1 (\d+\.\d) dm³; "
    r"envelope-anterior\.png \d+ kB, report\.pdf \d+ kB; languages en, sl; "
    r"compute \d+\.\d s, render \d+\.\d s, report \d+\.\d s, total \d+\.\d s$")


# --- resource paths -------------------------------------------------------------------

def test_resources_resolve_in_the_source_checkout(monkeypatch):
    monkeypatch.delattr(sys, "_MEIPASS", raising=False)
    assert paths.resources_dir() == ROOT / "resources"
    assert paths.resource("fonts", "DejaVuSans.ttf").is_file()
    assert paths.resource("icons", "awsapp.svg").is_file()
    assert paths.resource("icons", "awsapp.png").is_file()


def test_resources_resolve_in_a_frozen_bundle(tmp_path, monkeypatch):
    fake = tmp_path / "_internal"
    (fake / "resources" / "fonts").mkdir(parents=True)
    (fake / "resources" / "fonts" / "DejaVuSans.ttf").write_bytes(b"font")
    monkeypatch.setattr(sys, "_MEIPASS", str(fake), raising=False)
    assert paths.resources_dir() == fake / "resources"
    assert paths.resource("fonts", "DejaVuSans.ttf").read_bytes() == b"font"
    assert not str(paths.resource("icons", "awsapp.png")).startswith(str(ROOT))


# --- the selftest ---------------------------------------------------------------------

def test_python_m_awsapp_selftest(tmp_path):
    """The same check the bundle runs, from the source tree: exit 0, one summary line with
    the demo volumes, and the picture and the report it kept in --out."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "awsapp", "--selftest", "--out", str(out)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert len(lines) == 1
    match = SUMMARY.match(lines[0])
    assert match, lines[0]
    assert match[1] == "source"
    v1, v2, v3, healthy = (float(match[i]) for i in range(2, 6))
    assert v1 < v3 < healthy and v2 < healthy
    assert (out / "report.pdf").read_bytes().startswith(b"%PDF-")
    assert (out / "envelope-anterior.png").stat().st_size > 10_000
    assert "FAILED" not in proc.stderr


def test_selftest_failure_exits_1_with_the_reason(monkeypatch, capsys, tmp_path):
    """A wrong volume (here: a published figure the engine cannot meet) fails the check."""
    from awsapp.records import demo

    monkeypatch.setitem(demo.PUBLISHED_DM3, "W_L1", 1000.0)
    assert selftest.run(SimpleNamespace(out=str(tmp_path))) == 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "awsapp selftest: FAILED: V1: volume 231" in captured.err
    assert "published 1000.0 dm³" in captured.err


def test_selftest_notices_a_bundle_without_its_translations(monkeypatch, tmp_path):
    """A bundle that lost resources/i18n (or the Slovenian guide) fails its selftest."""
    import shutil

    assert selftest._languages() == "languages en, sl"
    copy = tmp_path / "resources"
    shutil.copytree(paths.resources_dir(), copy, ignore=shutil.ignore_patterns("i18n"))
    monkeypatch.setattr(paths, "resources_dir", lambda: copy)
    with pytest.raises(selftest.SelftestError, match="Slovenian translation does not load"):
        selftest._languages()
    shutil.copytree(ROOT / "resources" / "i18n", copy / "i18n")
    (copy / "help" / "guide_sl.html").unlink()
    with pytest.raises(selftest.SelftestError, match="Slovenian user guide is missing"):
        selftest._languages()


def test_selftest_subcommand_and_flag_are_the_same(monkeypatch):
    from awsapp import cli

    seen = []
    monkeypatch.setattr(selftest, "run", lambda args: seen.append(args.out) or 0)
    assert cli.main(["--selftest", "--out", "x"]) == 0
    assert cli.main(["selftest"]) == 0
    assert seen == ["x", None]


def test_the_network_is_refused_and_recorded(tmp_path):
    original = socket.socket.connect
    with selftest.refused_network() as attempts:
        with pytest.raises(OSError, match="refused by the selftest"):
            socket.create_connection(("127.0.0.1", 9), timeout=1)
        with pytest.raises(OSError, match="refused by the selftest"):
            socket.getaddrinfo("example.org", 443)
        server = socket.socket(socket.AF_UNIX)  # local sockets stay allowed
        server.bind(str(tmp_path / "s"))
        server.listen(1)
        with socket.socket(socket.AF_UNIX) as client:
            client.connect(str(tmp_path / "s"))
        server.close()
    assert any("127.0.0.1" in a for a in attempts)
    assert any("example.org" in a for a in attempts)
    assert socket.socket.connect is original


# --- icon and desktop entry -----------------------------------------------------------

def test_icon_png_is_rendered_from_the_svg(qapp, tmp_path):
    """The committed PNGs match what installer/make_icon_png.py makes from the SVG now."""
    import numpy as np
    from PIL import Image

    spec = importlib.util.spec_from_file_location("make_icon_png",
                                                  ROOT / "installer" / "make_icon_png.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name, size in module.SIZES.items():
        fresh = tmp_path / name
        module.render(ROOT / "resources" / "icons" / "awsapp.svg", fresh, size)
        committed = np.asarray(Image.open(module.ICONS / name).convert("RGBA"), dtype=float)
        rendered = np.asarray(Image.open(fresh).convert("RGBA"), dtype=float)
        assert committed.shape == (size, size, 4)
        assert np.abs(committed - rendered).mean() < 1.0, name
        assert 0.3 < (committed[..., 3] > 0).mean() < 1.0  # a tile with transparent corners


def test_desktop_entry():
    entry = configparser.ConfigParser(interpolation=None)
    entry.optionxform = str
    entry.read(ROOT / "installer" / "linux" / "awsapp.desktop")
    desk = entry["Desktop Entry"]
    assert desk["Type"] == "Application"
    assert desk["Exec"] == "awsapp %f" and desk["Icon"] == "awsapp"
    assert desk["MimeType"] == "application/x-aws-patient;"  # `awsapp FILE.aws`
    assert desk["Terminal"] == "false"
    assert desk["Categories"].endswith(";")


# --- the real bundle (slow) -----------------------------------------------------------

def _bare_env(home: Path) -> dict:
    """No Python anywhere: an empty PATH, no PYTHONPATH/PYTHONHOME/virtualenv, a fresh HOME
    (so numba's cache and the user folders start empty) and no display."""
    return {"HOME": str(home), "PATH": str(home / "empty-bin"), "LANG": "C.UTF-8"}


@pytest.mark.slow(cpu_s=400)  # PyInstaller, a frozen cold compile, the GUI smoke run, the upgrade
def test_bundle_builds_installs_and_passes_its_selftest(tmp_path):
    if importlib.util.find_spec("PyInstaller") is None:
        pytest.skip("PyInstaller is not installed (pip install '.[installer]')")
    build = subprocess.run(["bash", str(ROOT / "installer" / "build.sh"), "--python",
                            sys.executable, "--gzip-level", "1"],  # 47 s of CPU less
                           cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    archives = list((ROOT / "dist").glob(f"awsapp-{__version__}-linux-*.tar.gz"))
    assert len(archives) == 1

    # what the IT person does: unpack the archive, install it, run the installed program
    with tarfile.open(archives[0]) as tar:
        tar.extractall(tmp_path / "unpacked", filter="tar")
    home = tmp_path / "home"
    (home / "empty-bin").mkdir(parents=True)
    prefix = tmp_path / "prefix"
    env = _bare_env(home)
    env["PATH"] = "/usr/bin:/bin"  # install.sh itself needs cp, sed, ...
    install = subprocess.run(["bash", str(tmp_path / "unpacked" / "awsapp" / "install.sh"),
                              "--prefix", str(prefix), "--no-selftest"], env=env,
                             capture_output=True, text=True, timeout=600)
    assert install.returncode == 0, install.stderr
    program = prefix / "bin" / "awsapp"
    desktop = (prefix / "share" / "applications" / "awsapp.desktop").read_text()
    assert f"Exec={prefix}/lib/awsapp/awsapp" in desktop
    assert (prefix / "share" / "icons" / "hicolor" / "256x256" / "apps" / "awsapp.png").is_file()

    before = sorted(p.relative_to(prefix) for p in prefix.rglob("*"))
    proc = subprocess.run([str(program), "--selftest"], env=_bare_env(home), cwd=home,
                          capture_output=True, text=True, timeout=900)  # numba compiles
    assert proc.returncode == 0, proc.stderr[-3000:]
    match = SUMMARY.match(proc.stdout.strip())
    assert match, proc.stdout
    assert match[1] == "bundle"
    # the installed folder stays as installed; numba's cache is in the user's cache folder
    assert sorted(p.relative_to(prefix) for p in prefix.rglob("*")) == before
    kernels = home / ".cache" / "numba"
    assert list(kernels.rglob("sweep.*.nbi"))
    # a later start loads them: a computation in a new process writes nothing to the cache
    cached = {p: p.stat().st_mtime_ns for p in kernels.rglob("*") if p.is_file()}
    proc = subprocess.run([str(program), "compute", "--height", "180", "--side", "left",
                           "--flexion", "65", "--retroflexion", "45", "--abduction", "80",
                           "--adduction", "10", "--external-rotation", "25",
                           "--internal-rotation", "55", "--json"], env=_bare_env(home),
                          cwd=home, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert json.loads(proc.stdout)["volume_dm3"] == pytest.approx(float(match[2]), abs=0.05)
    assert {p: p.stat().st_mtime_ns for p in kernels.rglob("*") if p.is_file()} == cached

    _check_what_the_bundle_records(prefix / "lib" / "awsapp", home)
    _gui_smoke_run(program, home)
    _upgrade_keeps_every_patient(tmp_path, tmp_path / "unpacked" / "awsapp")

    # a failure is reported: the bundle's own error path, with an unusable output folder
    (home / "blocked").write_text("a file, not a folder")
    proc = subprocess.run([str(program), "--selftest", "--out", str(home / "blocked")],
                          env=_bare_env(home), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 1
    assert "awsapp selftest: FAILED" in proc.stderr


def _check_what_the_bundle_records(installed: Path, home: Path) -> None:
    """The manifest lists exactly the bundle's files and the build's versions, which
    `--version --verbose` prints; every bundled distribution has its licence text; the
    SBOM is there; and what the spec leaves out is out."""
    from awsapp import licences

    data = json.loads((installed / "_internal" / "resources" / "build.json").read_text())
    files = sorted(p.relative_to(installed).as_posix() for p in installed.rglob("*")
                   if p.is_file() or p.is_symlink())
    assert data["files"] == [f for f in files if f != "_internal/resources/build.json"]
    proc = subprocess.run([str(installed / "awsapp"), "--version", "--verbose"],
                          env=_bare_env(home), capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[1] == f"build {data['build_id']} (bundle)"
    assert dict(line.split() for line in lines[4:]) == data["distributions"]
    texts = {p.name for p in (installed / "_internal" / "resources" / "licences" /
                              "distributions").iterdir()}
    assert texts == {f"{n} {v}.txt" for n, v in data["distributions"].items()}
    assert set(data["distributions"]) == set(licences.bundled_distributions())
    assert json.loads((installed / "sbom.cdx.json").read_text())["bomFormat"] == "CycloneDX"
    assert not [f for f in files if "libQt6Quick" in f or "QtWebEngine" in f
                or "vtkFiltersParallel" in f]


def _gui_smoke_run(program: Path, home: Path) -> None:
    """The desktop program starts on the test's display, opens its database, shows the demo
    patient and keeps running without an error for 20 s; then it is stopped."""
    import time

    env = dict(_bare_env(home), DISPLAY=os.environ["DISPLAY"],
               AWS_DATA_DIR=str(home / "gui-data"))
    if "XAUTHORITY" in os.environ:  # xvfb-run's cookie
        env["XAUTHORITY"] = os.environ["XAUTHORITY"]
    gui = subprocess.Popen([str(program)], env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
    try:
        started = time.monotonic()  # clock: 27x margin (opened in 10.8 s at load 27)
        while not (home / "gui-data" / "aws.sqlite3").exists():
            assert gui.poll() is None, gui.communicate()[1][-3000:]
            waited = time.monotonic() - started  # clock: 27x margin (as above)
            assert waited < GUI_OPEN_LIMIT_S, "the window never opened its database"
            time.sleep(0.5)
        print(f"the bundle's window opened its database after "
              f"{time.monotonic() - started:.1f} s")  # clock: not asserted
        time.sleep(20)  # the demo patient computes and draws meanwhile
        assert gui.poll() is None, gui.communicate()[1][-3000:]
    finally:
        gui.terminate()
        _, err = gui.communicate(timeout=60)
    assert "Traceback" not in err, err[-3000:]


# --- an upgrade over the version before the last schema change (slow, with the bundle) ----

def _commit_before_the_last_schema_change() -> tuple[str, int]:
    """The newest commit whose database schema is older than today's, and its version: the
    parent of the commit that brought the current schema version."""
    from awsapp.records import schema

    def latest(commit: str) -> int:
        text = subprocess.run(["git", "-C", str(ROOT), "show",
                               f"{commit}:awsapp/records/schema.py"], capture_output=True,
                              text=True, check=True).stdout
        return max(int(n) for n in re.findall(r"(\d+): V\d+_STEP", text))

    log = subprocess.run(["git", "-C", str(ROOT), "log", "--format=%H", "--",
                          "awsapp/records/schema.py"], capture_output=True, text=True,
                         check=True).stdout.split()
    for commit in log:
        before = latest(f"{commit}^")
        if before < schema.LATEST:
            return f"{commit}^", before
    raise AssertionError("no commit with an older schema in this checkout's history")


_OLD_VERSION_SCRIPT = r"""
import json, sys
from awsapp import preferences
from awsapp.records import aws_file
from awsapp.records.database import Database
from awsapp.records.demo import demo_patient
from tests.records_samples import tricky_patient

preferences.put("language", "sl")
with Database() as db:
    for patient in (demo_patient(), tricky_patient()):
        db.save_patient(patient)
    out = {"patients": {}}
    for summary in db.list_patients():
        patient = db.load_patient(summary.id)
        out["patients"][patient.uuid] = aws_file.to_document(patient)
json.dump(out, sys.stdout)
"""

# the engine's inputs of every visit (or why there are none), once from the upgraded
# database and once from the documents the old version wrote (stdin): the upgrade hands the
# engine the same inputs. The engine is deterministic in its inputs and settings, so equal
# inputs are equal volumes; computing them here cost a minute of CPU and proved no more.
_NEW_VERSION_INPUTS = r"""
import json, sys
from awsapp.records import aws_file
from awsapp.records.database import Database

def inputs(patient):
    found = []
    for visit in patient.visits:
        try:
            found.append(repr(patient.visit_inputs(visit)))
        except Exception as exc:
            found.append(type(exc).__name__)
    return [patient.model, found]

with Database() as db:
    upgraded = {patient.uuid: inputs(patient)
                for patient in map(db.load_patient, (s.id for s in db.list_patients()))}
written = {uuid: inputs(aws_file.from_document(doc))
           for uuid, doc in json.load(sys.stdin).items()}
json.dump({"upgraded": upgraded, "written": written}, sys.stdout)
"""


def _upgrade_keeps_every_patient(tmp_path: Path, unpacked: Path) -> None:
    """The clinic's upgrade, as close as one build allows: the "old installation" is the
    source of the commit before the last schema change (git archive) behind a bundle-shaped
    folder installed with install.sh; it saves two patients and a preference and notes
    their documents. The current bundle is then installed over it, and its own `awsapp`
    upgrades the database, lists every patient and exports each: the documents are the old
    ones, the preference and the backups are there, and the current program hands the engine
    the same inputs from the upgraded database as from the documents the old version wrote
    (an engine may change between versions; the inputs it is handed may not).

    What this does not prove: that an old *bundle* (its frozen libraries) wrote the file,
    since no earlier release is tagged yet; tag this one and the next release can install
    the real previous bundle instead of the source."""
    from awsapp.records import aws_file, schema

    commit, old_schema = _commit_before_the_last_schema_change()
    old = tmp_path / "old-source"
    old.mkdir()
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", commit, "awsapp",
                              "tests/records_samples.py"], capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(old)], input=archive.stdout, check=True)
    old_bundle = tmp_path / "old-bundle" / "awsapp"
    (old_bundle / "_internal").mkdir(parents=True)
    (old_bundle / "awsapp").write_text(f'#!/bin/sh\nPYTHONPATH="{old}" exec "{sys.executable}"'
                                       f' -m awsapp "$@"\n')
    (old_bundle / "awsapp").chmod(0o755)
    for source, name in ((ROOT / "installer" / "linux" / "install.sh", "install.sh"),
                         (ROOT / "installer" / "linux" / "awsapp.desktop", "awsapp.desktop"),
                         (ROOT / "resources" / "icons" / "awsapp.png", "awsapp.png")):
        (old_bundle / name).write_bytes(source.read_bytes())
    home, prefix, data = tmp_path / "up-home", tmp_path / "up-prefix", tmp_path / "up-data"
    home.mkdir()
    env = {"HOME": str(home), "PATH": "/usr/bin:/bin", "AWS_DATA_DIR": str(data),
           "AWS_CACHE_DIR": str(tmp_path / "up-cache"), "LANG": "C.UTF-8"}
    for bundle in (old_bundle, unpacked):
        proc = subprocess.run(["bash", str(bundle / "install.sh"), "--prefix", str(prefix),
                               "--no-selftest"], env=env, capture_output=True, text=True,
                              timeout=600)
        assert proc.returncode == 0, proc.stderr
        if bundle is old_bundle:  # the old version at work: patients, a preference
            made = subprocess.run([sys.executable, "-c", _OLD_VERSION_SCRIPT],
                                  env=dict(env, PYTHONPATH=str(old)), cwd=old,
                                  capture_output=True, text=True, timeout=600)
            assert made.returncode == 0, made.stderr[-3000:]
            before = json.loads(made.stdout)
            conn = sqlite3.connect(data / "aws.sqlite3")
            assert conn.execute("PRAGMA user_version").fetchone()[0] == old_schema
            conn.close()
    assert "upgrading the AWS in" in proc.stdout
    assert list((data / "backups").glob("before-install-*/aws.sqlite3"))

    program = prefix / "bin" / "awsapp"
    bare = dict(_bare_env(home), AWS_DATA_DIR=str(data))
    listed = subprocess.run([str(program), "patients"], env=bare, capture_output=True,
                            text=True, timeout=300)
    assert listed.returncode == 0, listed.stderr
    conn = sqlite3.connect(data / "aws.sqlite3")
    assert conn.execute("PRAGMA user_version").fetchone()[0] == schema.LATEST
    conn.close()
    assert (data / f"aws-before-v{schema.LATEST}.sqlite3").is_file()  # its own copy
    ids = [line.split()[0] for line in listed.stdout.splitlines() if line[:1].isdigit()]
    assert len(ids) == len(before["patients"]) == 2
    after = {}
    for patient_id in ids:
        out = tmp_path / f"exported-{patient_id}.aws"
        proc = subprocess.run([str(program), "export", patient_id, "--out", str(out)],
                              env=bare, capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr
        patient = aws_file.load_patient(out)
        after[patient.uuid] = aws_file.to_document(patient)["patient"]
    # every field the old version wrote reads back the same (fields added since, such as a
    # visit's "measured", take their defaults: the old document read by the new program)
    assert after == {uuid: aws_file.to_document(aws_file.from_document(doc))["patient"]
                     for uuid, doc in before["patients"].items()}
    old_visits = {u: doc["patient"]["visits"] for u, doc in before["patients"].items()}
    assert old_visits == {u: [{k: v for k, v in visit.items() if k in old_visit}
                              for visit, old_visit in zip(p["visits"], old_visits[u],
                                                          strict=True)]
                          for u, p in after.items()}
    assert json.loads((data / "preferences.json").read_text())["language"] == "sl"
    handed = subprocess.run([sys.executable, "-c", _NEW_VERSION_INPUTS],
                             input=json.dumps(before["patients"]),
                             env=dict(env, PYTHONPATH=str(ROOT)), capture_output=True,
                             text=True, timeout=600)
    assert handed.returncode == 0, handed.stderr[-3000:]
    found = json.loads(handed.stdout)
    assert found["upgraded"] == found["written"]
    assert sum(v.startswith("ArmInputs(") for _model, vs in found["upgraded"].values()
               for v in vs) >= 4
