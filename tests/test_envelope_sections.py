"""Cross-section outlines agree with the engine's section areas."""

import numpy as np
import pytest
from envelope_fixtures import demo_rows

from awsapp.envelope.sections import PLANE_AXES, section_outlines


@pytest.fixture(scope="module")
def rows():
    r = demo_rows()
    r["healthy"] = r["healthy"].mirrored()
    return r


def enclosed_dm2(polys):
    """Shoelace area; holes wind the other way and subtract."""
    return abs(sum(0.5 * np.sum(q[:-1, 0] * q[1:, 1] - q[1:, 0] * q[:-1, 1])
                   for q in polys)) / 100


@pytest.mark.parametrize("plane", list(PLANE_AXES))
def test_outline_areas_match_engine_sections(rows, plane):
    outlines = section_outlines(rows, plane)
    assert [label for label, _ in outlines] == list(rows)
    for label, polys in outlines:
        assert polys, label
        for q in polys:
            assert q.shape[1] == 2 and np.allclose(q[0], q[-1])
        expected = rows[label].indices["section_area_dm2"][plane]
        assert enclosed_dm2(polys) == pytest.approx(expected, rel=0.03), label


def test_healthy_section_contains_the_first_visit(rows):
    outlines = dict(section_outlines([("V1", rows["V1"]), ("H", rows["healthy"])], "frontal"))
    v1 = np.vstack(outlines["V1"])
    h = np.vstack(outlines["H"])
    # both reach the side to the edge of the grid (full reach); only the healthy arm
    # reaches far overhead (the first visit has 65° flexion, 80° abduction). At the grid's
    # edge the outline lies where the edge cells' values cross 0.5, and each arm's surface
    # cubes are scaled to its own volume, so the two edges may differ by a fraction of a
    # millimetre (0.2 mm here, cells of 2.7 cm)
    assert h[:, 0].min() <= v1[:, 0].min() + 0.05
    assert h[:, 1].max() > v1[:, 1].max() + 20


def test_outline_is_relative_to_the_shoulder(rows):
    (_, polys), = section_outlines([rows["V2"]], "horizontal")
    pts = np.vstack(polys)
    assert pts[:, 0].min() < 0 < pts[:, 0].max()
    assert pts[:, 1].min() < 0 < pts[:, 1].max()


def test_unknown_plane_is_refused(rows):
    with pytest.raises(ValueError, match="unknown plane"):
        section_outlines([rows["V1"]], "oblique")
