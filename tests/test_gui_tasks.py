"""The window's task runner on its own, with plain functions instead of the engine: a
replaced task's answer never arrives, a cancel beats a result already on its way, and
shutdown ends every lane's threads."""

from __future__ import annotations

import threading

from PySide6.QtCore import QCoreApplication

from awsapp.gui.tasks import WINDOW_LANES, Lane, Refused, TaskRunner


def _wait_for(event: threading.Event):
    def task(state, value):
        event.wait(10)
        return value
    return task


def test_a_replaced_task_never_delivers_its_answer(qtbot):
    lane = Lane(max_threads=2)
    first_may_end = threading.Event()
    got = []
    lane.finished.connect(lambda key, value: got.append((key, value)))
    lane.start("V1", _wait_for(first_may_end), "old")
    lane.start("V1", lambda state, value: value, "new")  # the row was edited meanwhile
    qtbot.waitUntil(lambda: got == [("V1", "new")], timeout=5000)
    first_may_end.set()  # the old task ends now, with its stale serial
    assert lane.wait(5000)
    QCoreApplication.processEvents()
    assert got == [("V1", "new")]
    assert not lane.is_busy()


def test_cancel_while_the_result_is_on_its_way_drops_it(qtbot):
    lane = Lane(max_threads=1)
    got, cancelled = [], []
    lane.finished.connect(lambda key, value: got.append(value))
    lane.cancelled.connect(cancelled.append)
    lane.start("train", lambda state: "answer")
    assert lane.wait(5000)  # the worker is done: its answer waits in the event queue
    assert lane.is_running("train")
    assert lane.cancel("train")
    QCoreApplication.processEvents()
    assert got == [] and cancelled == ["train"]
    assert not lane.is_busy()


def test_progress_and_failure_reach_the_gui_thread_tagged_with_their_key(qtbot):
    lane = Lane(max_threads=1)
    progress, failed, threads = [], [], []
    lane.progress.connect(lambda key, f: progress.append((key, f)))
    lane.failed.connect(lambda key, message: failed.append((key, message)))

    def task(state):
        threads.append(threading.current_thread())
        state.set_progress(0.5)
        raise RuntimeError("no such limit")

    lane.start("V2", task)
    qtbot.waitUntil(lambda: bool(failed), timeout=5000)
    assert progress == [("V2", 0.5)]
    assert failed == [("V2", "RuntimeError: no such limit")]
    assert threads[0] is not threading.main_thread()


def test_shutdown_cancels_every_lane_and_waits_for_its_threads(qtbot):
    runner = TaskRunner()
    assert set(WINDOW_LANES) == {"rows", "estimate", "normal", "compare", "train", "rsa",
                                 "sync", "measured"}
    started = {name: threading.Event() for name in WINDOW_LANES}
    stopped = []

    def polite(state, name):
        started[name].set()
        while not state.is_interruption_requested():
            state.cancel_event.wait(0.01)
        stopped.append(name)

    got = []
    for name in WINDOW_LANES:
        runner.lane(name).finished.connect(lambda key, value: got.append(key))
        runner.lane(name).start(f"{name}-task", polite, name)
    for event in started.values():
        assert event.wait(5)
    assert runner.is_busy()
    assert runner.shutdown(5000)
    assert sorted(stopped) == sorted(WINDOW_LANES)  # every task saw the cancel and ended
    QCoreApplication.processEvents()
    assert got == [] and not runner.is_busy()


def test_a_long_task_in_one_lane_does_not_hold_back_another(qtbot):
    runner = TaskRunner()
    training_may_end = threading.Event()
    rows = []
    runner.lane("train").start("train", _wait_for(training_may_end), "gains")
    runner.lane("rows").finished.connect(lambda key, value: rows.append(key))
    runner.lane("rows").start("V1", lambda state: 1)
    qtbot.waitUntil(lambda: rows == ["V1"], timeout=5000)
    assert runner.lane("train").is_running("train")
    training_may_end.set()
    assert runner.shutdown(5000)


def test_a_refused_task_gives_its_reason_as_it_is(qtbot):
    lane = Lane(max_threads=1)
    refused, failed = [], []
    lane.refused.connect(lambda key, message: refused.append((key, message)))
    lane.failed.connect(lambda key, message: failed.append(message))

    def over_budget(state):
        raise Refused("Not computed: these settings need about 5.6 GB of memory")

    lane.start("V1", over_budget)
    qtbot.waitUntil(lambda: bool(refused), timeout=5000)
    assert refused == [("V1", "Not computed: these settings need about 5.6 GB of memory")]
    assert failed == [] and not lane.is_busy()


def test_partial_answers_come_in_order_before_the_result_and_a_replaced_task_sends_none(qtbot):
    lane = Lane(max_threads=2)
    partial, got = [], []
    lane.partial.connect(lambda key, data: partial.append((key, data)))
    lane.finished.connect(lambda key, value: got.append((key, value)))
    old_may_go_on = threading.Event()

    def old(state):
        old_may_go_on.wait(10)
        state.set_partial("stale estimate")  # sent after the row was edited: dropped
        return "stale"

    def task(state):
        for step in ("estimate", "one refined"):
            state.set_partial(step)
        return "final"

    lane.start("train", old)
    lane.start("train", task)
    qtbot.waitUntil(lambda: got == [("train", "final")], timeout=5000)
    old_may_go_on.set()
    assert lane.wait(5000)
    QCoreApplication.processEvents()
    assert partial == [("train", "estimate"), ("train", "one refined")]
    assert got == [("train", "final")]


def test_a_held_lane_starts_its_tasks_on_release_and_drops_those_replaced_or_cancelled(qtbot):
    lane = Lane(max_threads=2)
    ran, got, cancelled = [], [], []
    lane.finished.connect(lambda key, value: got.append((key, value)))
    lane.cancelled.connect(cancelled.append)

    def task(state, value):
        ran.append(value)
        return value

    lane.hold(True)
    lane.start("train", task, "old")
    lane.start("train", task, "new")  # replaces the waiting one
    lane.start("rsa", task, "rsa")
    lane.start("compare", task, "compare")
    assert lane.cancel("compare")
    assert lane.is_running("train") and lane.is_running("rsa")  # waiting counts as running
    assert lane.wait(1000) and ran == []  # nothing began while held
    lane.hold(False)
    qtbot.waitUntil(lambda: len(got) == 2, timeout=5000)
    assert lane.wait(5000)
    QCoreApplication.processEvents()
    assert sorted(ran) == ["new", "rsa"] and sorted(got) == [("rsa", "rsa"), ("train", "new")]
    assert cancelled == ["train", "compare"] and not lane.is_busy()
