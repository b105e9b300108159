"""The offline installer: resource paths in and out of the bundle, the selftest, the icon,
the desktop entry and (slow) the real PyInstaller bundle run with no Python around it."""

import configparser
import importlib.util
import os
import re
import socket
import subprocess
import sys
import tarfile
from pathlib import Path
from types import SimpleNamespace

import pytest

from awsapp import __version__, paths
from awsapp.cli import selftest

ROOT = Path(__file__).resolve().parent.parent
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
    assert desk["Exec"] == "awsapp" and desk["Icon"] == "awsapp"
    assert desk["Terminal"] == "false"
    assert desk["Categories"].endswith(";")


# --- the real bundle (slow) -----------------------------------------------------------

def _bare_env(home: Path) -> dict:
    """No Python anywhere: an empty PATH, no PYTHONPATH/PYTHONHOME/virtualenv, a fresh HOME
    (so numba's cache and the user folders start empty) and no display."""
    return {"HOME": str(home), "PATH": str(home / "empty-bin"), "LANG": "C.UTF-8"}


@pytest.mark.slow
def test_bundle_builds_installs_and_passes_its_selftest(tmp_path):
    if importlib.util.find_spec("PyInstaller") is None:
        pytest.skip("PyInstaller is not installed (pip install '.[installer]')")
    build = subprocess.run(["bash", str(ROOT / "installer" / "build.sh"), "--python",
                            sys.executable], cwd=ROOT, capture_output=True, text=True,
                           timeout=1800)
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
    for run in ("cold", "warm"):  # cold: numba compiles; warm: it loads its cache
        proc = subprocess.run([str(program), "--selftest"], env=_bare_env(home), cwd=home,
                              capture_output=True, text=True, timeout=900)
        assert proc.returncode == 0, f"{run}: {proc.stderr[-3000:]}"
        match = SUMMARY.match(proc.stdout.strip())
        assert match, proc.stdout
        assert match[1] == "bundle"
    # the installed folder stays as installed; numba's cache is in the user's cache folder
    assert sorted(p.relative_to(prefix) for p in prefix.rglob("*")) == before
    assert list((home / ".cache" / "numba").rglob("sweep.*.nbi"))

    # a failure is reported: the bundle's own error path, with an unusable output folder
    (home / "blocked").write_text("a file, not a folder")
    proc = subprocess.run([str(program), "--selftest", "--out", str(home / "blocked")],
                          env=_bare_env(home), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 1
    assert "awsapp selftest: FAILED" in proc.stderr
