"""`awsapp bench --only PART,...`: the engine's bench one part at a time, with the same keys
and the same answers as the full bench (its volumes, not its clock: the machine is shared)."""

from __future__ import annotations

import json

import pytest

from awsapp.bench import FULL_BENCH, PARTS
from awsapp.cli import main

PAPER_2004_DM3 = [244.3, 382.0, 420.0, 603.6]
"""The sheet's three visits and the healthy arm at the papers' settings (docs/model.md,
"Reproducing the 2004 paper", the paper method's column)."""


def test_only_the_named_parts_run_and_give_the_papers_volumes(capsys):
    assert main(["bench", "--only", "sheet, paper", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert set(report) == {"paper_settings_healthy_s", "paper_settings_healthy_dm3",
                           "sc_paper_settings_healthy_s", "sc_paper_settings_healthy_dm3",
                           "sheet_s", "sheet_dm3", "peak_rss_mb", "cpu_count"}
    assert report["paper_settings_healthy_dm3"] == pytest.approx(603.63, abs=0.01)
    assert report["sc_paper_settings_healthy_dm3"] == pytest.approx(774.38, abs=0.01)
    assert report["sheet_dm3"] == pytest.approx(PAPER_2004_DM3, abs=0.05)
    assert report["sheet_dm3"][-1] == report["paper_settings_healthy_dm3"]
    assert all(report[key] > 0 for key in ("paper_settings_healthy_s", "sheet_s"))


def test_the_printed_form_has_one_line_per_case_and_the_memory(capsys):
    assert main(["bench", "--only", "paper"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line[:52].rstrip() for line in lines] == [
        "healthy arm, paper settings (5°, ν 10 %)",
        "healthy arm, shoulder complex, paper settings", "peak memory"]
    assert lines[0].endswith("603.6 dm³") and lines[1].endswith("774.4 dm³")


def test_an_unknown_part_is_one_line_naming_the_parts(capsys):
    assert main(["bench", "--only", "paper,speed"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no bench part speed" in err
    assert all(name in err for name in PARTS)


def test_the_full_bench_runs_every_part_but_the_batch():
    assert set(FULL_BENCH) == set(PARTS) - {"batch"}
    assert list(FULL_BENCH) == [name for name in PARTS if name != "batch"]
