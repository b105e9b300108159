"""The exact reachability test answers as it did before it was made cheaper (issue 28).

tests/fixtures/reach_bits.json holds the answers of the test as it was, on random points in
the shell of the arm's reach, for both models and both rotation orders
(tests/fixtures/make_reach_bits.py); speeding the test up must not move one of them.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from tests.fixtures.make_reach_bits import CASES, case_points, reach_bits

FIXTURE = json.loads((Path(__file__).parent / "fixtures" / "reach_bits.json").read_text())


@pytest.mark.parametrize("name", sorted(CASES))
def test_every_answer_is_the_frozen_one(name):
    entry = FIXTURE[name]
    pts = case_points(name)[2]
    assert len(pts) == entry["points"]
    assert pts.sum() == pytest.approx(entry["point_sum"], rel=1e-12)  # same random points
    frozen = np.unpackbits(np.frombuffer(bytes.fromhex(entry["bits"]), dtype=np.uint8))
    bits = reach_bits(name)
    assert 0 < entry["reached"] < len(pts)  # both answers occur
    assert np.flatnonzero(bits != frozen[:len(bits)]).tolist() == []
