"""Worker-thread tasks in the style of Orange3's `concurrent` helpers.

A task is a plain function `fn(state, *args)` that knows nothing of Qt: it reports through
`state.set_progress(fraction)` (and an answer before its last through
`state.set_partial(data)`) and polls `state.is_interruption_requested()` (or passes
`state.cancel_event` to the engine). It returns plain data (arrays, results, meshes), never
widgets. A `Lane` runs tasks on its own QThreadPool, one live task per key: starting a task
for a key cancels the one before it, so a row being edited never receives an old answer.
Outcomes arrive on the GUI thread through Qt signals, tagged with the key and the task's
serial number so late messages from a cancelled task are dropped.

The window has one `TaskRunner` whose lanes are its kinds of work (rows, the normal arm,
comparison, training, RSA): one place to cancel and to wait for everything when the window
closes or is rebuilt. Each lane keeps its own threads, so a row being typed never waits
behind a training or an RSA already running.
"""

from __future__ import annotations

import os
import threading
import traceback
from dataclasses import dataclass, field

from PySide6.QtCore import QObject, QRunnable, Qt, QThreadPool, Signal, Slot

from awsapp.engine.workspace import Cancelled


class Refused(Exception):
    """A task that will not do its work for a reason the user must read (such as settings
    over the memory budget): not a failure of the program, so its message is shown as it
    is, with no type name and no traceback (`Lane.refused`)."""


@dataclass
class TaskState:
    """What a running task sees of the world: a progress sink and a cancel flag."""

    cancel_event: threading.Event = field(default_factory=threading.Event)
    _emit_progress: object = None
    _emit_partial: object = None

    def set_progress(self, fraction: float) -> None:
        if self._emit_progress is not None and not self.cancel_event.is_set():
            self._emit_progress(float(fraction))

    def set_partial(self, data) -> None:
        """An answer to show until a better one comes (Lane.partial; the task's return
        value is the final one)."""
        if self._emit_partial is not None and not self.cancel_event.is_set():
            self._emit_partial(data)

    def is_interruption_requested(self) -> bool:
        return self.cancel_event.is_set()

    def request_interruption(self) -> None:
        self.cancel_event.set()


WORKER_NICENESS = 10
"""Workers run at a lower CPU priority than the GUI thread: on a 2-core laptop two rows
computing would otherwise leave the window's painting a third of a core."""


def _yield_to_gui() -> None:
    """Lower this worker thread's priority (Linux: per-thread nice, inherited by the
    engine's own helper threads); elsewhere a no-op."""
    if hasattr(os, "setpriority") and hasattr(threading, "get_native_id"):
        try:
            tid = threading.get_native_id()
            os.setpriority(os.PRIO_PROCESS, tid, max(os.getpriority(os.PRIO_PROCESS, tid),
                                                     WORKER_NICENESS))
        except OSError:
            pass  # not permitted here: run at normal priority


class _Relay(QObject):
    """Carries a task's messages from its worker thread to the GUI thread.

    Every message names (key, serial); the runner receives them through queued connections
    to its own slots, so they are handled on the thread the runner lives on.
    """

    progress = Signal(object, int, float)
    partial = Signal(object, int, object)
    done = Signal(object, int, object)
    failed = Signal(object, int, str)
    refused = Signal(object, int, str)
    cancelled = Signal(object, int)


class _Job(QRunnable):
    def __init__(self, key, serial: int, fn, args, state: TaskState, relay: _Relay):
        super().__init__()
        self.setAutoDelete(True)
        self._key, self.serial = key, serial
        self._fn, self._args, self._state, self._relay = fn, args, state, relay

    def run(self) -> None:  # in a worker thread
        key, serial, state, relay = self._key, self.serial, self._state, self._relay
        _yield_to_gui()
        if state.is_interruption_requested():
            relay.cancelled.emit(key, serial)
            return
        try:
            result = self._fn(state, *self._args)
        except Cancelled:
            relay.cancelled.emit(key, serial)
        except Refused as exc:
            relay.refused.emit(key, serial, str(exc))
        except Exception as exc:  # a task failure is reported, never raised into Qt
            traceback.print_exc()
            relay.failed.emit(key, serial, f"{type(exc).__name__}: {exc}")
        else:
            if state.is_interruption_requested():
                relay.cancelled.emit(key, serial)
            else:
                relay.done.emit(key, serial, result)


class Lane(QObject):
    """Runs keyed tasks in worker threads; signals carry (key, ...) on the GUI thread."""

    started = Signal(object)
    progress = Signal(object, float)
    partial = Signal(object, object)  # (key, data) a task sent before its result
    finished = Signal(object, object)
    failed = Signal(object, str)
    refused = Signal(object, str)
    cancelled = Signal(object)
    busy_changed = Signal(bool)

    def __init__(self, parent: QObject | None = None, max_threads: int = 2):
        super().__init__(parent)
        self._pool = QThreadPool(self)
        self._pool.setMaxThreadCount(max_threads)
        self._live: dict[object, tuple[int, TaskState, _Relay]] = {}
        self._relays: dict[int, _Relay] = {}  # kept alive until their last message arrived
        self._serial = 0
        self._held = False
        self._queued: list[_Job] = []  # started while held: they begin on release

    def hold(self, held: bool) -> None:
        """While held, a task started waits (it counts as running, and a new start or a
        cancel replaces or drops it) and begins when the lane is released: the window holds
        its secondary lanes while the 3-D view is drawn, so the render has the cores."""
        self._held = held
        if held:
            return
        queued, self._queued = self._queued, []
        for job in queued:
            self._pool.start(job)

    def start(self, key, fn, *args) -> None:
        """Run fn(state, *args) in a worker; cancels the task already running for key."""
        if self._drop(key):
            self.cancelled.emit(key)
        self._serial += 1
        serial = self._serial
        state = TaskState()
        relay = _Relay()
        state._emit_progress = lambda f: relay.progress.emit(key, serial, f)
        state._emit_partial = lambda data: relay.partial.emit(key, serial, data)
        queued = Qt.ConnectionType.QueuedConnection
        relay.progress.connect(self._on_progress, queued)
        relay.partial.connect(self._on_partial, queued)
        relay.done.connect(self._on_done, queued)
        relay.failed.connect(self._on_failed, queued)
        relay.refused.connect(self._on_refused, queued)
        relay.cancelled.connect(self._on_cancelled, queued)
        was_busy = self.is_busy()
        self._live[key] = (serial, state, relay)
        self._relays[serial] = relay
        job = _Job(key, serial, fn, args, state, relay)
        if self._held:
            self._queued.append(job)
        else:
            self._pool.start(job)
        self.started.emit(key)
        if not was_busy:
            self.busy_changed.emit(True)

    def cancel(self, key) -> bool:
        """Ask the task for key to stop; its outcome will be ignored. True if one ran."""
        if not self._drop(key):
            return False
        self.cancelled.emit(key)
        self._idle_check()
        return True

    def _drop(self, key) -> bool:
        entry = self._live.pop(key, None)
        if entry is None:
            return False
        entry[1].request_interruption()
        waiting = [job for job in self._queued if job.serial == entry[0]]
        for job in waiting:  # never started: nothing will report, so forget it here
            self._queued.remove(job)
            self._relays.pop(job.serial, None)
        return True

    def cancel_all(self) -> None:
        for key in list(self._live):
            self.cancel(key)

    def is_busy(self) -> bool:
        return bool(self._live)

    def is_running(self, key) -> bool:
        return key in self._live

    def running_keys(self) -> list:
        return list(self._live)

    def shutdown(self, timeout_ms: int = 5000) -> bool:
        """Cancel everything and wait for the workers; True if they all stopped in time."""
        self.cancel_all()
        return self._pool.waitForDone(timeout_ms)

    def wait(self, timeout_ms: int = -1) -> bool:
        return self._pool.waitForDone(timeout_ms)

    # --- messages from workers, on the GUI thread -------------------------------------
    def _current(self, key, serial) -> bool:
        entry = self._live.get(key)
        return entry is not None and entry[0] == serial

    @Slot(object, int, float)
    def _on_progress(self, key, serial, fraction) -> None:
        if self._current(key, serial):
            self.progress.emit(key, fraction)

    @Slot(object, int, object)
    def _on_partial(self, key, serial, data) -> None:
        if self._current(key, serial):
            self.partial.emit(key, data)

    def _take(self, key, serial) -> bool:
        """Forget a finished task; True if it was still the live one for its key."""
        self._relays.pop(serial, None)
        if not self._current(key, serial):
            return False
        del self._live[key]
        return True

    def _idle_check(self) -> None:
        if not self.is_busy():
            self.busy_changed.emit(False)

    @Slot(object, int, object)
    def _on_done(self, key, serial, result) -> None:
        if self._take(key, serial):
            self.finished.emit(key, result)
            self._idle_check()

    @Slot(object, int, str)
    def _on_failed(self, key, serial, message) -> None:
        if self._take(key, serial):
            self.failed.emit(key, message)
            self._idle_check()

    @Slot(object, int, str)
    def _on_refused(self, key, serial, message) -> None:
        if self._take(key, serial):
            self.refused.emit(key, message)
            self._idle_check()

    @Slot(object, int)
    def _on_cancelled(self, key, serial) -> None:
        if self._take(key, serial):
            self._idle_check()


WINDOW_LANES = {"rows": 2, "estimate": 1, "normal": 1, "compare": 1, "train": 1, "rsa": 1,
                "sync": 1, "measured": 1}
"""The window's kinds of work and their threads: two rows at once (two cores), the rows'
first estimates one at a time beside them (tens of ms each), one task at a time for
everything else (each is started again whenever its input changes; one
synchronisation with the clinic at a time)."""


class TaskRunner(QObject):
    """The window's lanes of work under one owner: `lane(name)` to start and listen,
    `cancel_all` and `shutdown` for all of them at once."""

    def __init__(self, parent: QObject | None = None, lanes: dict[str, int] | None = None):
        super().__init__(parent)
        self._lanes = {name: Lane(self, max_threads=threads)
                       for name, threads in (lanes or WINDOW_LANES).items()}

    def lane(self, name: str) -> Lane:
        return self._lanes[name]

    def cancel_all(self) -> None:
        for lane in self._lanes.values():
            lane.cancel_all()

    def is_busy(self) -> bool:
        return any(lane.is_busy() for lane in self._lanes.values())

    def shutdown(self, timeout_ms: int = 5000) -> bool:
        """Cancel every lane's tasks, then wait for their workers; True if all stopped."""
        self.cancel_all()
        return all([lane.wait(timeout_ms) for lane in self._lanes.values()])
