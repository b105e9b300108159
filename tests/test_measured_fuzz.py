"""The fuzz harness (tests/fuzz/fuzz_readers.py) in CI: mutated C3D, TRC and CSV files are
read or refused in one line, never a traceback, in bounded memory. CI runs a few hundred
cases; `python -m tests.fuzz.fuzz_readers --count 10000` is the long run."""

from __future__ import annotations

from tests.fuzz import fuzz_readers


def test_mutated_recordings_give_no_traceback_and_bounded_memory():
    # the public recordings join the seeds in the long run; here the written ones suffice
    out = fuzz_readers.fuzz(500, seed=7, public=False)
    assert out["tracebacks"] == 0, "\n".join(out["failures"][:3])
    assert out["read"] > 50 and out["refused"] > 50  # the mutations reach both outcomes
    assert out["rss_growth_mb"] < 200
