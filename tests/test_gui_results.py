"""The form computes as the therapist types: results match the engine, never stale."""

from __future__ import annotations

import pytest

from awsapp.engine.inputs import parse_sheet
from awsapp.engine.workspace import compute
from awsapp.gui.fields import ResultLabel
from awsapp.records.demo import demo_patient
from tests.gui_support import (
    TRAIN_MS,
    WAIT_MS,
    close_window,
    fresh_row,
    make_window,
    sheet_fields,
    type_row,
)


def wait_result(qtbot, window, key):
    return qtbot.waitSignal(window.results.result_ready, timeout=WAIT_MS,
                            check_params_cb=lambda k, _o: k == key)


def test_typed_row_shows_the_engines_result(qtbot, window):
    row = window.table.visits[0]
    values = fresh_row()
    with wait_result(qtbot, window, "V1"):
        type_row(qtbot, row, values)
    expected = compute(parse_sheet(sheet_fields(values)), cache=None)
    assert row.result.text() == expected.sheet_text("V1")
    assert row.result.state == ResultLabel.CURRENT
    assert not row.result.font().strikeOut()
    assert window.results.outcome("V1").result.volume_dm3 == pytest.approx(
        expected.volume_dm3)


@pytest.mark.slow(cpu_s=33)
def test_percent_of_healthy_and_comparison(qtbot, window):
    visit, healthy = window.table.visits[0], window.table.healthy
    values, healthy_values = fresh_row(), fresh_row((165, 55, 165, 20, 80, 60))
    with wait_result(qtbot, window, "V1"):
        type_row(qtbot, visit, values)
    with wait_result(qtbot, window, "Vh"):
        type_row(qtbot, healthy, healthy_values)
    v1 = compute(parse_sheet(sheet_fields(values)), cache=None).volume_dm3
    vh = compute(parse_sheet(sheet_fields(healthy_values, side="right")), cache=None).volume_dm3
    assert healthy.result.text().startswith(f"Vh = {vh:.1f} dm³")
    assert visit.percent.text() == f"{100 * v1 / vh:.0f} %"
    assert visit.percent.state == ResultLabel.CURRENT
    window.comparison.pick("V1", "Vh")
    assert window.comparison.difference.text() == f"Vh − V1 = {vh - v1:.1f} dm³"
    assert window.comparison.ratio.text() == f"V1 / Vh = {100 * v1 / vh:.0f} %"
    assert f"{100 - 100 * v1 / vh:.0f} %" in window.comparison.deficit.text()


def test_edited_row_shows_its_old_result_as_stale_until_the_new_one(qtbot, window):
    row = window.table.visits[0]
    values = fresh_row()
    with wait_result(qtbot, window, "V1"):
        type_row(qtbot, row, values)
    old = row.result.text()
    edit = row.edits["abduction"]
    edit.setFocus()
    edit.end(False)
    qtbot.keyClick(edit, "5")  # 90 -> 905: invalid first, then corrected
    assert row.result.state == ResultLabel.ERROR
    assert window.results.outcome("V1") is None
    qtbot.keyClick(edit, "\b")
    qtbot.keyClick(edit, "\b")  # 9: valid, different from before
    assert row.result.state == ResultLabel.STALE
    assert row.result.text() == old
    assert row.result.font().strikeOut()
    assert window.results.outcome("V1") is None  # nothing else may read it as current
    assert window.comparison.ratio.text() == ""
    with wait_result(qtbot, window, "V1"):
        pass
    new = compute(parse_sheet(sheet_fields(dict(values, abduction="9"))), cache=None)
    assert row.result.text() == new.sheet_text("V1") != old
    assert row.result.state == ResultLabel.CURRENT
    assert not row.result.font().strikeOut()


def test_reverting_an_edit_restores_the_current_result_without_recomputing(qtbot, window):
    row = window.table.visits[0]
    with wait_result(qtbot, window, "V1"):
        type_row(qtbot, row, fresh_row())
    old = row.result.text()
    edit = row.edits["adduction"]
    edit.setFocus()
    edit.end(False)
    qtbot.keyClicks(edit, ",5")  # 10,5: a decimal comma, as therapists write it
    assert row.result.state == ResultLabel.STALE
    qtbot.keyClick(edit, "\b")
    qtbot.keyClick(edit, "\b")
    assert row.result.state == ResultLabel.CURRENT and row.result.text() == old
    assert not window.runner.is_busy()


def test_cancel_stops_the_computation_without_result_or_error(qtbot, window):
    window.arm.precise.setChecked(True)
    row = window.table.visits[1]
    with qtbot.waitSignal(window.runner.started, timeout=WAIT_MS):
        type_row(qtbot, row, fresh_row())
    assert window.cancel_button.isVisible()
    with qtbot.assertNotEmitted(window.results.result_ready, wait=1500), \
            qtbot.assertNotEmitted(window.runner.failed):
        qtbot.mouseClick(window.cancel_button, qtbot_left())
        assert not window.runner.is_busy()
    assert window.runner.wait(30_000)  # the worker really stopped (at its next chunk)
    assert window.results.outcome("V2") is None
    assert row.result.state != ResultLabel.CURRENT
    assert "cancelled" in row.result.text()
    assert not window.cancel_button.isVisible()


def qtbot_left():
    from PySide6.QtCore import Qt

    return Qt.MouseButton.LeftButton


def test_typing_a_row_draws_the_figure_once_after_its_result_and_builds_nothing_on_the_gui_thread(
        qtbot, monkeypatch):
    """A row typed into the demo patient key by key (real key events, the event loop
    running between them) until its result, the comparison, the training gains (estimates,
    then converged), the RSA and the figure are all shown: the scene is built in the view's
    worker, never on the GUI thread; it is populated once and drawn once, after the new
    visit's result arrived (not per key), and the render window renders nothing before that
    result (typing costs no render). How long the GUI thread is away
    meanwhile is bench --gui's `typing_worst_gap_s` (goal 0.1 s; docs/speed.md, "Typing without
    hitches"): a clock cannot be bounded here on a machine shared with other work."""
    import threading

    from awsapp.envelope import scene as envelope_scene
    from awsapp.gui import graphics
    from awsapp.gui.latency import settled, type_row

    window = make_window(qtbot, demo_patient())
    try:
        qtbot.waitUntil(lambda: settled(window) and window.training.reach_text() != "",
                        timeout=TRAIN_MS)
        row = window.table.visits[3]
        assert row.is_blank()
        gui_thread = threading.get_ident()
        events = []  # (what, on the GUI thread, the new visit's result there)
        build, populate = graphics._build_scene, envelope_scene.populate

        def has_result():
            return window.results.outcome("V4") is not None

        def counted(name, fn):
            def wrapper(*args, **kwargs):
                events.append((name, threading.get_ident() == gui_thread, has_result()))
                return fn(*args, **kwargs)
            return wrapper

        monkeypatch.setattr(graphics, "_build_scene", counted("build", build))
        monkeypatch.setattr(envelope_scene, "populate", counted("populate", populate))
        renders = []  # every real render of the view's window: was the new result there?
        window.view.plotter.render_window.AddObserver(
            "StartEvent", lambda *_: renders.append(has_result()))
        drawn = []
        window.view.drawn.connect(lambda: drawn.append(has_result()))
        type_row(row, fresh_row())
        qtbot.waitUntil(has_result, timeout=WAIT_MS)
        qtbot.waitUntil(lambda: settled(window), timeout=TRAIN_MS)
        assert window.comparison.keys() == ("V4", "Vh")  # the sheet led to the new visit
        assert window.training.title.text() == "V4: which motion to train"
        assert len(window.training.gain_lines()) == 3
        assert any(label.startswith("V4") for label in window.view.drawn_labels)
        assert [e for e in events if e[0] == "populate"] == [("populate", True, True)]
        assert drawn == [True]  # once, with the new visit
        assert renders and all(renders), renders  # none while typing, before its result
        builds = [e for e in events if e[0] == "build"]
        assert builds and not any(on_gui for _, on_gui, _ in builds), events
        assert builds[-1][2]  # the scene drawn was built with the new visit's result
    finally:
        close_window(window)


def test_closing_the_window_during_a_computation_is_clean(qtbot):
    w = make_window(qtbot)
    w.arm.precise.setChecked(True)
    with qtbot.waitSignal(w.runner.started, timeout=WAIT_MS):
        type_row(qtbot, w.table.visits[0], fresh_row())
    assert w.runner.is_busy()
    with qtbot.assertNotEmitted(w.runner.failed):
        close_window(w)
    assert w.runner.wait(0)  # nothing left running after close
    assert not w.runner.is_busy()
    assert w.view.plotter is None


def test_settings_over_the_memory_budget_show_the_message_at_the_row(qtbot, window):
    """A 0.25° resolution is refused at the row, before its worker allocates any grid."""
    from awsapp.engine.settings import Settings

    window.results.settings = Settings(resolution_deg=0.25)
    row = window.table.visits[0]
    type_row(qtbot, row, fresh_row())
    qtbot.waitUntil(lambda: row.result.text().startswith("Not computed"), timeout=WAIT_MS)
    assert row.result.state == ResultLabel.ERROR
    assert row.result.text().endswith(
        "GB of memory, more than the 2 GB allowed; choose a resolution of at least 0.4°")
    assert window.results.outcome("V1") is None
