"""The Graphics block draws the chosen rows in the embedded 3-D view; Comparison adds the
deficit as a shape."""

from __future__ import annotations

import numpy as np
import pytest

import awsapp.envelope.scene  # noqa: F401  (the view draws with it; a broken import fails)
from awsapp.records.demo import demo_patient
from tests.gui_support import WAIT_MS, close_window, make_window


@pytest.fixture
def demo_window(qtbot):
    w = make_window(qtbot, demo_patient())
    qtbot.waitUntil(lambda: len(w.results.current_keys()) == 4, timeout=WAIT_MS)
    yield w
    close_window(w)


def painted_share(plotter) -> float:
    image = np.asarray(plotter.screenshot(return_img=True))[..., :3]
    return float((image.min(axis=2) < 235).mean())


def test_the_view_shows_first_and_latest_visit_and_the_mirrored_healthy_arm(qtbot,
                                                                              demo_window):
    w = demo_window
    qtbot.waitUntil(lambda: w.view.drawn_labels == ["V1  4.7.2002", "V3  5.8.2002",
                                                    "Vh  healthy, mirrored"],
                    timeout=WAIT_MS)
    # the labels are set when the scene is built; Qt paints it on a later turn of the event
    # loop, and a screenshot taken in between under load was still blank (a CI run beside
    # another): wait for the painting, which fails if the view never shows it
    qtbot.waitUntil(lambda: painted_share(w.view.plotter) > 0.05, timeout=WAIT_MS)
    with qtbot.waitSignal(w.view.drawn, timeout=WAIT_MS):
        w.controls.row_boxes["V2"].setChecked(True)
    assert w.view.drawn_labels[1] == "V2  19.7.2002"
    names = set(w.view.plotter.actors)
    assert {"layer-0", "layer-1", "layer-2", "body-trunk", "body-head"} <= names
    with qtbot.waitSignal(w.view.drawn, timeout=WAIT_MS):
        w.controls.body.setChecked(False)
    assert not any(name.startswith("body-") for name in w.view.plotter.actors)


def test_standard_views_turn_the_camera(qtbot, demo_window):
    w = demo_window
    qtbot.waitUntil(lambda: bool(w.view.drawn_labels), timeout=WAIT_MS)
    positions = {}
    for name in ("anterior", "posterior", "lateral", "top"):
        qtbot.mouseClick(w.controls.findChild(type(w.add_row_button), f"view_{name}"),
                         left())
        positions[name] = tuple(np.round(w.view.plotter.camera_position[0], 3))
    assert len(set(positions.values())) == 4
    assert positions["anterior"][1] > 0 > positions["posterior"][1]  # y is anterior


def left():
    from PySide6.QtCore import Qt

    return Qt.MouseButton.LeftButton


def test_comparison_gives_the_deficit_as_a_shape(qtbot, demo_window):
    from awsapp.envelope.compare import overlap_and_deficit

    w = demo_window
    with qtbot.waitSignal(w.tasks.lane("compare").finished, timeout=WAIT_MS):
        w.comparison.pick("V1", "Vh")
    parts = overlap_and_deficit(w.results.outcome("V1").shown, w.results.outcome("Vh").shown)
    text = w.comparison.deficit.text()
    assert f"Not reached by V1: {parts['deficit_dm3']:.1f} dm³ of Vh" in text
    assert f"Overlap: {parts['overlap_dm3']:.1f} dm³" in text


def test_raw_cubes_and_points_are_drawn_on_request(qtbot, demo_window):
    """Each request ends drawn: a scene already being built when the box is ticked may be
    drawn first (its `drawn` signal is not this request's), so the test waits for what was
    asked for to be on screen, not for the next signal."""
    w = demo_window
    qtbot.waitUntil(lambda: bool(w.view.drawn_labels), timeout=WAIT_MS)
    w.controls.raw.setChecked(True)
    cubes = w.results.outcome("V1").cubes

    def raw_drawn():
        layer = w.view.plotter.actors.get("layer-0")
        return layer is not None and layer.mapper.dataset.n_cells == cubes.n_cells

    qtbot.waitUntil(raw_drawn, timeout=WAIT_MS)
    w.controls.points.setChecked(True)
    qtbot.waitUntil(lambda: "points-0" in w.view.plotter.actors, timeout=WAIT_MS)
    w.controls.shoulder.setChecked(True)
    qtbot.waitUntil(lambda: "shoulder-complex" in w.view.plotter.actors, timeout=WAIT_MS)
    assert w.controls.pose.isEnabled()
