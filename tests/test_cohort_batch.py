"""`awsapp batch`: a cohort's CSV computed row by row, as `compute --json` computes each row.

Coarse settings (ν = 0.3) keep every computation well under a second.
"""

import csv
import json

import pytest

from awsapp.cli import main
from awsapp.cohort import batch
from awsapp.cohort.batch import RESULT_COLUMNS, TARGET_NAMES, run_batch
from awsapp.engine.settings import Settings
from awsapp.engine.targets import TARGETS

NU = "0.3"
SETTINGS = Settings(rel_error=float(NU))
HEADER = ["diagnosis", "patient_id", "date", "side", "height_cm", "flexion", "retroflexion",
          "abduction", "adduction", "external_rotation", "internal_rotation", "elbow_flexion"]
ROWS = [
    ["frozen shoulder", "P1", "4.7.2002", "left", "180", "65", "45", "80", "10", "25", "55", ""],
    ["frozen shoulder", "P1", "15.9.2002", "left", "180", "140", "55", "95", "10", "40", "60",
     "140"],
    ["healthy", "P2", "2024-03-01", "right", "165", "170", "60", "170", "10", "90", "60", ""],
]
BAD = ["typo", "P3", "1.2.2024", "left", "170", "abc", "45", "80", "10", "25", "55", ""]


def write_csv(path, rows, header=HEADER):
    with open(path, "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)
    return path


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def compute_json(row, capsys):
    values = dict(zip(HEADER, row, strict=True))
    argv = ["compute", "--json", "--rsa", "--targets", "--rel-error", NU,
            "--height", values["height_cm"], "--side", values["side"]]
    for name in HEADER[5:]:
        if values[name]:
            argv += ["--" + name.replace("_", "-"), values[name]]
    capsys.readouterr()
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_each_row_equals_compute_json_and_the_extra_columns_are_kept(tmp_path, capsys):
    out = tmp_path / "out.csv"
    code = main(["batch", str(write_csv(tmp_path / "in.csv", ROWS)), "--out", str(out),
                 "--rel-error", NU, "--jobs", "1"])
    assert code == 0
    assert "done: 3 rows, 3 computed, 0 from an earlier run, 0 with an error" in \
        capsys.readouterr().err
    got = read_csv(out)
    assert list(got[0]) == HEADER + list(RESULT_COLUMNS)
    assert [r["row"] for r in got] == ["1", "2", "3"]
    for row, record in zip(ROWS, got, strict=True):
        assert [record[c] for c in HEADER] == row  # carried through unchanged
        want = compute_json(row, capsys)
        assert float(record["volume_dm3"]) == want["volume_dm3"]
        assert float(record["error_dm3"]) == want["error_dm3"]
        assert float(record["rel_error"]) == want["rel_error"]
        assert float(record["compactness"]) == want["indices"]["compactness"]
        for part, pct in want["indices"]["parts_pct"].items():
            assert float(record[f"{part}_pct"]) == pct
        assert float(record["rsa_total"]) == want["rsa"]["total"]
        assert [float(record[f"rsa_q{i}"]) for i in range(1, 5)] == \
            [want["rsa"]["quadrants"][q] for q in ("Q1", "Q2", "Q3", "Q4")]
        assert {t for t in TARGET_NAMES if record[f"reach_{t}"] == "1"} == \
            {t for t, ok in want["targets"].items() if ok}
        assert int(record["targets_reached"]) == sum(want["targets"].values())
        assert json.loads(record["settings"]) == want["settings"]
        height_m = want["height_cm"] / 100
        assert float(record["v_per_h3"]) == pytest.approx(
            want["volume_dm3"] / 1000 / height_m ** 3, rel=1e-12)
        assert record["error"] == ""
    # the healthy arm is near the AAOS normal arm (its RoM is close to AAOS: 98-102 %)
    assert 90 < float(got[2]["pct_normal"]) < 110
    assert float(got[0]["pct_normal"]) < 50  # the stiff first visit
    assert set(TARGET_NAMES) == set(TARGETS)


def test_a_bad_row_in_the_middle_leaves_the_others_as_they_were(tmp_path):
    good = run_batch(write_csv(tmp_path / "a.csv", ROWS), tmp_path / "a_out.csv", SETTINGS,
                     jobs=1)
    mixed = run_batch(write_csv(tmp_path / "b.csv", [ROWS[0], BAD, ROWS[1], ROWS[2]]),
                      tmp_path / "b_out.csv", SETTINGS, jobs=1)
    assert (good.failed, mixed.failed, mixed.computed) == (0, 1, 4)
    a, b = read_csv(tmp_path / "a_out.csv"), read_csv(tmp_path / "b_out.csv")
    assert b[1]["error"] == "flexion: Fl. is not a number: 'abc'"
    assert b[1]["volume_dm3"] == "" and b[1]["diagnosis"] == "typo"
    for x, y in zip(a, [b[0], b[2], b[3]], strict=True):
        assert {k: v for k, v in x.items() if k not in ("row", "row_key")} == \
            {k: v for k, v in y.items() if k not in ("row", "row_key")}


def test_an_interrupted_batch_resumes_without_recomputing_or_duplicating(tmp_path,
                                                                         monkeypatch):
    rows = ROWS + [ROWS[0]]  # the same measurement twice is two output rows, computed once
    source = write_csv(tmp_path / "in.csv", rows)
    out = tmp_path / "out.csv"
    measured = []
    real = batch.measure
    monkeypatch.setattr(batch, "measure",
                        lambda inputs, *a: measured.append(inputs) or real(inputs, *a))

    def stop_after_two(record):
        if len(read_csv(out)) == 2:
            raise KeyboardInterrupt

    first = run_batch(source, out, SETTINGS, jobs=1, on_row=stop_after_two)
    assert first.interrupted and first.computed == 2
    assert sorted(r["row"] for r in read_csv(out)) == ["1", "4"]  # one computation for both
    assert len(measured) == 1

    second = run_batch(source, out, SETTINGS, jobs=1)
    assert not second.interrupted
    assert (second.kept, second.computed) == (2, 2)
    assert len(measured) == 3  # rows 2 and 3
    done = read_csv(out)
    assert [r["row"] for r in done] == ["1", "2", "3", "4"]
    assert len({r["row_key"] for r in done}) == 4
    assert done[3]["volume_dm3"] == done[0]["volume_dm3"] != ""

    third = run_batch(source, out, SETTINGS, jobs=1)  # all done: nothing computed again
    assert (third.kept, third.computed, len(measured)) == (4, 0, 3)
    assert read_csv(out) == done


def test_jobs_1_and_jobs_2_give_the_same_file(tmp_path, monkeypatch):
    source = write_csv(tmp_path / "in.csv", [ROWS[0], BAD, ROWS[2]])
    outputs = []
    for jobs in (1, 2):
        monkeypatch.setenv("AWS_CACHE_DIR", str(tmp_path / f"cache{jobs}"))  # no sharing
        batch_out = tmp_path / f"out{jobs}.csv"
        assert main(["batch", str(source), "--out", str(batch_out), "--rel-error", NU,
                     "--jobs", str(jobs)]) == 0
        outputs.append(batch_out.read_bytes())
    assert outputs[0] == outputs[1]
    assert any((tmp_path / "cache2").iterdir())  # the processes computed, not the cache


def test_json_lines_and_bad_files_get_one_line(tmp_path, capsys):
    source = write_csv(tmp_path / "in.csv", [BAD])
    assert main(["batch", str(source), "--out", str(tmp_path / "o.csv"), "--json-lines"]) == 0
    (line,) = capsys.readouterr().out.splitlines()
    record = json.loads(line)
    assert record["error"].startswith("flexion:") and record["volume_dm3"] is None
    assert record["height_cm"] == "170" and record["row"] == 1

    no_side = write_csv(tmp_path / "x.csv", [r[:3] + r[4:] for r in ROWS],
                        header=HEADER[:3] + HEADER[4:])
    assert main(["batch", str(no_side), "--out", str(tmp_path / "y.csv")]) == 2
    assert capsys.readouterr().err.strip().endswith("missing column side")
    (tmp_path / "notes.csv").write_text("my,own\n1,2\n")
    assert main(["batch", str(source), "--out", str(tmp_path / "notes.csv")]) == 2
    assert "is not a batch output" in capsys.readouterr().err
    assert (tmp_path / "notes.csv").read_text() == "my,own\n1,2\n"
    assert main(["batch", str(source), "--out", str(tmp_path / "o.csv"),
                 "--rel-error", "x"]) == 2
    assert main(["batch", str(source), "--out", str(tmp_path / "o.csv"), "--jobs", "0"]) == 2
