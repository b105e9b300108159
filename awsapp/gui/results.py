"""Live results of the sheet's rows: validate at once, compute shortly after, never stale.

Every edit validates the row immediately with the engine's `parse_sheet` (messages go to
the cells) and turns a shown result into an out-of-date one. When the row is complete and
valid and the therapist pauses (DEBOUNCE_MS), its computation starts in a worker; a new
edit cancels it. Results come back on the GUI thread and are shown only if they belong to
exactly what the row holds now.

Besides the sheet's rows there is one computed row without cells, the normal arm "Vn"
(`awsapp.engine.normative`, AAOS ranges at the typed height, on the involved side). It is
kept current whenever height, side or settings change, so it can be the reference for %
and deficit when no arm is healthy, and be drawn and compared like a row. It has its own
lane of work (one thread), so the rows' workers, progress and "busy" stay the sheet's own.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, QTimer, Signal

from awsapp.analysis.relative import relative
from awsapp.engine.inputs import ArmInputs, InputError, parse_sheet
from awsapp.engine.normative import normative_row_inputs
from awsapp.engine.settings import Settings
from awsapp.engine.volume import has_girdle
from awsapp.records.patient import ROM_FIELDS

from .i18n import field_messages, localized, number, sheet_label
from .jobs import RowEstimate, RowOutcome, compute_row, estimate_row
from .rom_table import RomRow, RomTable
from .tasks import Lane

DEBOUNCE_MS = 300
METHOD_TEXT = {"adaptive": QT_TRANSLATE_NOOP("RowResults", "adaptive"),
               "paper": QT_TRANSLATE_NOOP("RowResults", "paper's")}
MODEL_TEXT = {"simplified": QT_TRANSLATE_NOOP("RowResults", "simplified"),
              "shoulder-complex": QT_TRANSLATE_NOOP("RowResults", "shoulder-complex"),
              "no-girdle": QT_TRANSLATE_NOOP("RowResults", "no-girdle"),
              "constant-girdle": QT_TRANSLATE_NOOP("RowResults", "constant-girdle")}
"""The engine's method and model ids (awsapp.engine.settings) as the result's tooltip
names them."""
ROW_FIELDS = set(ROM_FIELDS) | {"mode"}
NORMAL_KEY = "Vn"
REFERENCE_KEYS = {"healthy": "Vh", "normal": NORMAL_KEY}
"""Patient.reference -> the key of the row that % and deficit are relative to."""


class RowResults(QObject):
    """Keeps each row's result in step with what is typed; owns the row workers."""

    result_ready = Signal(str, object)  # key, RowOutcome
    changed = Signal(str)  # a row's result became current, stale or absent
    context_errors = Signal(dict)  # errors of height/side/segments, shown in the header
    message = Signal(str)  # for the status bar
    normal_text = Signal(str)  # the normal arm's volume, or why there is none yet

    def __init__(self, table: RomTable, context: Callable[[], dict], runner: Lane,
                 normal_runner: Lane, estimator: Lane, settings: Settings | None = None,
                 parent=None):
        super().__init__(parent)
        self.table = table
        self._context = context  # height_cm, side (and segments) as typed in the header
        self.runner = runner
        self.settings = settings or Settings()
        self._outcomes: dict[str, RowOutcome] = {}
        self._current: set[str] = set()
        self._timers: dict[str, QTimer] = {}
        self.reference = "healthy"
        self.normal_runner = normal_runner
        self.estimator = estimator  # the first estimates, ahead of the converged volumes
        table.row_edited.connect(self.row_edited)
        estimator.finished.connect(self._on_estimate)
        runner.finished.connect(self._on_finished)
        runner.failed.connect(self._on_failed)
        runner.refused.connect(self._on_refused)
        self.normal_runner.finished.connect(lambda _key, outcome: self._normal_finished(outcome))
        self.normal_runner.failed.connect(lambda _key, message: self._normal_failed(message))
        self.normal_runner.refused.connect(lambda _key, message: self._normal_refused(message))

    # --- what the rest of the window asks ---------------------------------------------
    def outcome(self, key: str) -> RowOutcome | None:
        """The row's result if it is current (matches what the row holds), else None."""
        return self._outcomes.get(key) if key in self._current else None

    def last_outcome(self, key: str) -> RowOutcome | None:
        return self._outcomes.get(key)

    def is_current(self, key: str) -> bool:
        return key in self._current

    def current_keys(self) -> list[str]:
        return [r.key for r in self.table.rows() if r.key in self._current]

    def has_pending(self) -> bool:
        """A row waits for the typing to pause (DEBOUNCE_MS) before it is computed."""
        return any(timer.isActive() for timer in self._timers.values())

    def set_settings(self, settings: Settings) -> None:
        self.settings = settings
        self.refresh_all()

    def reference_key(self) -> str:
        return REFERENCE_KEYS[self.reference]

    def set_reference(self, reference: str) -> None:
        """% and deficit relative to the healthy ("healthy") or the normal arm ("normal")."""
        self.reference = reference
        self._update_percents()
        self.changed.emit(self.reference_key())

    def normal_inputs(self) -> ArmInputs | None:
        """The normal arm's inputs at the typed height and side, None while those are bad."""
        try:
            return normative_row_inputs(self._context())
        except InputError:
            return None

    # --- edits ------------------------------------------------------------------------
    def refresh_all(self) -> None:
        """Height, side or settings changed: every row is re-validated and recomputed."""
        for row in self.table.rows():
            self.row_edited(row)
        self.refresh_normal()

    def refresh_normal(self) -> None:
        """Keep the normal arm in step with height, side and settings (computed at once:
        these change rarely, and nothing is typed into it)."""
        inputs = self.normal_inputs()
        old = self._outcomes.get(NORMAL_KEY)
        if inputs is not None and old is not None and old.inputs == inputs \
                and old.settings == self.settings:
            if NORMAL_KEY not in self._current:
                self._current.add(NORMAL_KEY)
                self._update_percents()
                self.changed.emit(NORMAL_KEY)
            return
        self.normal_runner.cancel(NORMAL_KEY)
        self.estimator.cancel(NORMAL_KEY)
        was_current = NORMAL_KEY in self._current
        self._current.discard(NORMAL_KEY)
        if inputs is None:
            self._outcomes.pop(NORMAL_KEY, None)
            self.normal_text.emit(self.tr("Vn: needs a valid height"))
        else:
            self.normal_text.emit(self.tr("Vn: computing …"))
            self.estimator.start(NORMAL_KEY, estimate_row, NORMAL_KEY, inputs, self.settings)
            self.normal_runner.start(NORMAL_KEY, compute_row, NORMAL_KEY, inputs, self.settings,
                                     False)
        if was_current:
            self._update_percents()
            self.changed.emit(NORMAL_KEY)

    def reset(self) -> None:
        """A different patient: forget every result and cancel every worker."""
        for key in list(self._timers):
            self._timers[key].stop()
        for row in self.table.rows():
            self._cancel(row.key)
            row.result.clear_result()
            row.percent.clear_result()
        self.normal_runner.cancel(NORMAL_KEY)
        self.estimator.cancel_all()
        self._outcomes.clear()
        self._current.clear()

    def row_edited(self, row: RomRow) -> None:
        inputs, _ = self._validate(row, show=False)
        key = row.key
        old = self._outcomes.get(key)
        if inputs is not None and old is not None and old.inputs == inputs \
                and old.settings == self.settings:
            self._timer(key).stop()
            self._cancel(key)
            self._validate(row)  # clears the messages of the edit that was undone
            self._show_current(row, old)
            return
        was_current = key in self._current
        self._current.discard(key)
        self._cancel(key)
        row.result.mark_stale()
        self._validate(row)  # messages over the stale result where the row is wrong
        if inputs is None:
            self._timer(key).stop()
            if row.is_blank():
                self._outcomes.pop(key, None)
                row.result.clear_result()
        else:
            self._timer(key).start()
        if was_current or inputs is None:
            self._update_percents()
            self.changed.emit(key)

    def _timer(self, key: str) -> QTimer:
        timer = self._timers.get(key)
        if timer is None:
            timer = QTimer(self)
            timer.setSingleShot(True)
            timer.setInterval(DEBOUNCE_MS)
            timer.timeout.connect(lambda k=key: self._start(k))
            self._timers[key] = timer
        return timer

    def compute_now(self, row: RomRow) -> None:
        """Start the row's computation without waiting for the pause (opening a patient)."""
        inputs, _ = self._validate(row)
        if inputs is not None and row.key not in self._current:
            self._timer(row.key).stop()
            self._launch(row, inputs)

    def _start(self, key: str) -> None:
        row = self.table.row(key)
        inputs, _ = self._validate(row)
        if inputs is not None:
            self._launch(row, inputs)

    def _launch(self, row: RomRow, inputs) -> None:
        if row.result.state != row.result.STALE:
            row.result.show_note(self.tr("computing …"))
        self.estimator.start(row.key, estimate_row, row.key, inputs, self.settings)
        self.runner.start(row.key, compute_row, row.key, inputs, self.settings, row.healthy)

    def _cancel(self, key: str) -> None:
        """A row's computations are no longer wanted: its estimate and its converged one."""
        self.estimator.cancel(key)
        self.runner.cancel(key)

    # --- validation -------------------------------------------------------------------
    def _validate(self, row: RomRow, show: bool = True):
        """(ArmInputs or None, complete); shows the messages at the cells and in the row."""
        context = self._context()
        fields = dict(row.typed())
        fields.update(context)
        if row.healthy:
            fields["side"] = "right" if context.get("side") == "left" else "left"
        try:
            inputs = parse_sheet(fields)
            errors: dict[str, str] = {}
            shown: dict[str, str] = {}
        except InputError as exc:
            inputs, errors, shown = None, exc.errors, field_messages(exc)
        filled = dict(zip(ROM_FIELDS[:6], row.shoulder_filled(), strict=True))
        complete = all(filled.values())
        if not complete:  # a row being typed: only what is there can be wrong
            errors = {k: v for k, v in errors.items() if filled.get(k, True) and
                      not v.endswith("is empty")}
        errors = {k: shown[k] for k in errors}  # in the interface language
        row_errors = {k: v for k, v in errors.items() if k in ROW_FIELDS}
        context_errors = {k: v for k, v in errors.items() if k not in ROW_FIELDS}
        if show:
            self._show_messages(row, row_errors, context_errors, filled)
        return (inputs if complete else None), complete

    def _show_messages(self, row: RomRow, row_errors: dict, context_errors: dict,
                       filled: dict) -> None:
        row.show_errors(row_errors)
        if context_errors or not row_errors:
            self.context_errors.emit(context_errors)
        if row_errors:
            first = next(iter(row_errors.values()))
            row.result.show_error(first if len(row_errors) == 1 else
                                  self.tr("{0} (+{1} more)").format(first, len(row_errors) - 1))
            self.message.emit(self.tr("Row {0}: {1}").format(row.number.text().rstrip('.'),
                                                             first))
        elif context_errors and not row.is_blank():
            row.result.show_error(self.tr("No result: {0}").format(
                next(iter(context_errors.values()))))
        elif not all(filled.values()) and not row.is_blank() and \
                row.result.state != row.result.STALE:
            missing = [sheet_label(k) for k, ok in filled.items() if not ok]
            row.result.show_note(self.tr("waiting for {0}").format(", ".join(missing)))

    # --- results from the workers -----------------------------------------------------
    def _on_finished(self, key, outcome: RowOutcome) -> None:
        row = self.table.row(key)
        inputs, _ = self._validate(row, show=False)
        if inputs != outcome.inputs or outcome.settings != self.settings:
            return  # the row changed meanwhile; its own computation follows
        self._outcomes[key] = outcome
        self._show_current(row, outcome)
        text = localized(outcome.result.sheet_text(key))
        self.message.emit(self.tr("{0}  (from cache)").format(text) if outcome.result.from_cache
                          else text)
        self.result_ready.emit(key, outcome)

    def _on_estimate(self, key, estimate: RowEstimate | None) -> None:
        """The papers' figure, marked "≈", while the converged one is computed; nothing else
        (%, comparison, figure) takes it, they wait for the converged result. None: the
        converged result was at hand."""
        if estimate is None or key in self._current:
            return  # the converged result came first
        if key == NORMAL_KEY:
            self._normal_estimate(estimate)
            return
        row = self.table.row(key)
        inputs, _ = self._validate(row, show=False)
        if inputs != estimate.inputs or estimate.settings != self.settings \
                or row.result.state == row.result.ERROR:  # refused: the reason stays
            return
        res = estimate.result
        row.result.show_estimate("≈ " + localized(res.sheet_text(key)), self.tr(
            "Estimate by the papers' procedure (5° steps, ν = 10 %), shown while the "
            "converged volume is computed; it replaces this figure when it comes"))
        self.message.emit(self.tr("{0}: estimate, computing the converged volume …").format(
            key))

    def _normal_estimate(self, estimate: RowEstimate) -> None:
        if estimate.inputs == self.normal_inputs() and estimate.settings == self.settings:
            self.normal_text.emit("≈ " + localized(estimate.result.sheet_text(NORMAL_KEY)))

    def _normal_finished(self, outcome: RowOutcome) -> None:
        if outcome.inputs != self.normal_inputs() or outcome.settings != self.settings:
            return  # height, side or settings changed meanwhile; its own computation follows
        self._outcomes[NORMAL_KEY] = outcome
        self._current.add(NORMAL_KEY)
        self.normal_text.emit(localized(outcome.result.sheet_text(NORMAL_KEY)))
        self._update_percents()
        self.changed.emit(NORMAL_KEY)

    def _normal_refused(self, message: str) -> None:
        self.normal_text.emit(self.tr("Vn: not computed"))
        self.message.emit(self.tr("Normal arm: {0}").format(message))

    def _normal_failed(self, message: str) -> None:
        self.normal_text.emit(self.tr("Vn: computation failed"))
        self.message.emit(self.tr("Normal arm: computation failed: {0}").format(message))

    def _show_current(self, row: RomRow, outcome: RowOutcome) -> None:
        res = outcome.result
        row.result.show_current(localized(res.sheet_text(row.key)), self.result_tip(res))
        self._current.add(row.key)
        self._update_percents()
        self.changed.emit(row.key)

    def result_tip(self, res) -> str:
        """What computed a result, so that any figure can be reproduced: method, model and
        the model's conventions (rotation order, girdle reading, counting), and the time."""
        st = res.settings
        tip = (self.tr("{method} method, {model} model, converged; computed in {seconds} s")
               if res.converged else
               self.tr("{method} method, {model} model, not converged; computed in {seconds} s")
               ).format(method=self.tr(METHOD_TEXT.get(res.method, res.method)),
                        model=self.tr(MODEL_TEXT.get(st.model, st.model)),
                        seconds=number(res.elapsed_s, ".2f"))
        conventions = self.tr("rotation R = {order}").format(order=st.rotation_order.replace(
            "*", " "))
        if has_girdle(st):
            conventions += "; " + self.tr("girdle {girdle}; counting {counting}").format(
                girdle=st.girdle, counting=st.counting)
        return f"{tip}\n{conventions}"

    def _on_failed(self, key, message: str) -> None:
        row = self.table.row(key)
        row.result.show_error(self.tr("Computation failed: {0}").format(message))
        self.message.emit(self.tr("Row {0}: computation failed: {1}").format(
            row.number.text().rstrip('.'), message))

    def _on_refused(self, key, message: str) -> None:
        """The engine will not compute the row as set (over the memory budget): the reason
        stands at the row, as it is."""
        row = self.table.row(key)
        row.result.show_error(message)
        self.message.emit(self.tr("Row {0}: {1}").format(row.number.text().rstrip('.'),
                                                         message))

    def cancel_all(self) -> None:
        """The therapist pressed Cancel: stop every worker and every pending start."""
        for timer in self._timers.values():
            timer.stop()
        if self.normal_runner.is_running(NORMAL_KEY):
            self.normal_runner.cancel(NORMAL_KEY)
            self.normal_text.emit(self.tr("Vn: cancelled (F5 computes again)"))
        self.estimator.cancel_all()
        for key in self.runner.running_keys():
            self.runner.cancel(key)
            row = self.table.row(key)
            if row.result.state == row.result.NOTE:
                row.result.show_note(self.tr("cancelled (F5 computes again)"))
        self.message.emit(self.tr("Computation cancelled"))

    def compute_all(self) -> None:
        """F5: compute every valid row that has no current result."""
        for row in self.table.rows():
            self.compute_now(row)
        self.refresh_normal()

    def _update_percents(self) -> None:
        """Each row's % of the reference row; with the normal arm as reference the healthy
        row gets one too."""
        ref_key = self.reference_key()
        ref = self.outcome(ref_key)
        whose = (self.tr("the healthy arm") if ref_key == "Vh" else self.tr("the normal arm"))
        rows = list(self.table.visits)
        if ref_key == NORMAL_KEY:
            rows.append(self.table.healthy)
        else:
            self.table.healthy.percent.clear_result()
        for row in rows:
            mine = self.outcome(row.key)
            against = None if mine is None or ref is None else \
                relative(mine.result.volume_dm3, ref.result.volume_dm3)
            if against is not None:
                row.percent.show_current(
                    f"{number(against.percent, '.0f')} %",
                    self.tr("{row} / {ref} = {pct} %; deficit {deficit} % of {whose}").format(
                        row=row.key, ref=ref_key, pct=number(against.percent, ".1f"),
                        deficit=number(against.deficit_pct, ".1f"), whose=whose))
            elif row.is_blank():  # a row cleared has no % (not an old one struck through)
                row.percent.clear_result()
            elif row.percent.value_text:
                row.percent.mark_stale(self.tr("Out of date: this row or {ref} changed")
                                       .format(ref=ref_key))
