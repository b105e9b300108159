"""docs/architecture.md matches the code: every module it names exists, and the window's
modules stay small (issue 25: MainWindow < 500 lines, no module > 500)."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "architecture.md"


def test_every_module_the_architecture_names_exists():
    named = set(re.findall(r"`((?:awsapp|tests)/[\w/]+\.py)`", DOC.read_text()))
    assert len(named) >= 20  # the document really lists the modules
    missing = sorted(p for p in named if not (ROOT / p).is_file())
    assert missing == []


def test_the_window_and_every_module_stay_under_500_lines():
    """Issue 25 set it for the window's modules; every module of the package keeps it."""
    sizes = {str(p.relative_to(ROOT)): len(p.read_text().splitlines())
             for p in (ROOT / "awsapp").rglob("*.py")}
    assert len(sizes) > 80 and sizes["awsapp/gui/main_window.py"] < 500
    assert {name: n for name, n in sizes.items() if n > 500} == {}
