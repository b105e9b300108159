"""What the window shows of the rows' results beside the sheet: the RSA, measured reach,
comparison and training tabs, the 3-D view's layers and the progress of the workers; each
asks its lane of work (gui.tasks) and shows an answer only while it is current.

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets and workers, built there."""

from __future__ import annotations

import numpy as np

from awsapp.engine.training import measured_limits

from . import i18n
from .jobs import RowOutcome, compare_rows, surface_of_row
from .measured import ImportDialog, import_measured, measured_of_row
from .results import NORMAL_KEY
from .training import train_row

PROGRESS_MS = 250  # shortest interval between two updates of the progress text
IMPORT_PREFIX = "import "
"""The measured lane's key of a row's import (the row's own key computes its figures)."""
AFTER_DRAWING = ("compare", "train", "rsa")
"""Lanes held while the 3-D view is being drawn: with Mesa's software renderer a render
needs both cores, and with these workers beside it a render of the demo took 53-126 ms
instead of 32 (docs/speed.md, "Typing without hitches"). Their answers come a render later."""
EMPTY_VIEW_HEIGHT_CM = 170.0
"""The body a view without a workspace shows until H is typed (a new patient), so the view
never looks broken: an illustration only, no figure is computed at it."""


class RowPanels:
    def _row_changed(self, key: str) -> None:
        """A row's result came, went or went stale: redo only what shows that row."""
        self._update_surface(key)
        self._update_measured(key)
        if key in self.controls.selected() or key in self.comparison.keys():
            self._results_changed()

    def _update_surface(self, key: str) -> None:
        """The RSA tab: lines for current rows only; a row's new result gets its RSA from a
        worker (the line comes when it is ready)."""
        outcome = self.results.outcome(key)
        known = self._surfaces.get(key)
        if outcome is None:
            self.tasks.lane("rsa").cancel(key)
        elif known is None or known[0] is not outcome:
            self.tasks.lane("rsa").start(key, surface_of_row, outcome)
        self._show_surfaces()

    def _on_surface(self, key, answer: tuple) -> None:
        if answer[0] is self.results.outcome(key):
            self._surfaces[key] = answer
            self._show_surfaces()

    def _show_surfaces(self) -> None:
        self.surface.show_rows([(k, self._surfaces[k][1]) for k in self._row_keys()
                                if k in self._surfaces
                                and self._surfaces[k][0] is self.results.outcome(k)])

    def import_measured_reach(self) -> None:
        """File ▸ Import measured reach…: a recording for a row that has a current result
        (its arm places the points); read, placed and compared in a worker."""
        keys = [row.key for row in self.table.rows() if self.results.outcome(row.key)]
        if not keys:
            self.statusBar().showMessage(self.tr("Compute a row first: measured reach is "
                                                 "compared with a row's workspace"), 8000)
            return
        dialog = ImportDialog(keys, self)
        if dialog.exec() != ImportDialog.DialogCode.Accepted:
            return
        key, path, wrist, shoulder, offset = dialog.choice()
        up, heading = dialog.frame_choice()
        if not path:
            return
        # its own key: an edit of the row meanwhile cancels the row's figures, not the import
        self.tasks.lane("measured").start(IMPORT_PREFIX + key, import_measured,
                                          self.results.outcome(key), path, wrist, shoulder,
                                          offset, up, heading)

    def _update_measured(self, key: str) -> None:
        outcome = self.results.outcome(key)
        record = None if key == NORMAL_KEY else self.table.row(key).measured
        known = self._measured.get(key)
        if outcome is None or record is None:
            self.tasks.lane("measured").cancel(key)
            self._measured.pop(key, None)
        elif known is None or known[0] is not outcome or known[1] is not record:
            self.tasks.lane("measured").start(key, measured_of_row, outcome, record)
        self._show_measured()

    def _on_measured(self, lane_key: str, answer: tuple) -> None:
        outcome, record, _figures = answer
        key = lane_key.removeprefix(IMPORT_PREFIX)
        if lane_key != key:  # a new import: the row keeps it, and it is saved
            if self.editor.read_only is not None:  # a conflict copy keeps none
                return
            self.editor.push(self.editor.document.measured(key, record))
            self.table.row(key).measured = record
            self.autosave()
            self.compare_tabs.setCurrentWidget(self.measured)
            if outcome is not self.results.outcome(key):  # the row changed meanwhile
                self._update_measured(key)  # its figures against what it holds now
                return
        if outcome is not self.results.outcome(key):
            return
        self._measured[key] = answer
        self._show_measured()
        self._redraw()

    def _measured_failed(self, message: str) -> None:
        self.statusBar().showMessage(message, 15000)
        self.measured.note.setText(message)

    def _measured_points(self, key: str, outcome: RowOutcome):
        """The row's measured points where its envelope is drawn (the healthy arm's mirrored
        with it), one array per record so an unchanged figure is not built again."""
        record = None if key == NORMAL_KEY else self.table.row(key).measured
        if record is None:
            return None
        mirror = outcome.shown is not outcome.result
        known = self._measured_drawn.get(key)
        if known is None or known[0] is not record or known[1] != mirror:
            pts = np.asarray(record["points_cm"], dtype=np.float32)
            known = (record, mirror, pts * np.array([-1, 1, 1], np.float32) if mirror else pts)
            self._measured_drawn[key] = known
        return known[2]

    def _show_measured(self) -> None:
        self.measured.show_rows([(k, self._measured[k][2]) for k in self._row_keys()
                                 if k in self._measured
                                 and self._measured[k][0] is self.results.outcome(k)])

    def _results_changed(self) -> None:
        self._update_comparison()
        self._update_training()
        self._redraw()

    def _update_comparison(self) -> None:
        a, b = self.comparison.keys()
        row, ref = self.results.outcome(a), self.results.outcome(b)
        self.comparison.show_pair(row, ref)
        if row is not None and ref is not None and a != b:
            self.tasks.lane("compare").start("compare", compare_rows, row, ref)
        else:
            self.tasks.lane("compare").cancel("compare")

    def _on_shape_deficit(self, _key, parts: dict) -> None:
        a, b = self.comparison.keys()
        row, ref = self.results.outcome(a), self.results.outcome(b)
        if parts["row"] is row and parts["ref"] is ref:  # still the pair on show
            self.comparison.show_pair(row, ref, parts)

    def _update_training(self) -> None:
        """The compared row's training gains: computed in a worker whenever its result is
        new; what is shown meanwhile is "computing…", never another row's list."""
        key = self.comparison.keys()[0]
        outcome = self.results.outcome(key) if key else None
        if outcome is not None and outcome is self._training_for:
            return  # already shown or on its way (another row's result changed)
        self._training_for = outcome
        if outcome is None:
            self.tasks.lane("train").cancel("train")
            self.training.show_waiting(key)
            return
        self.training.show_computing(key)
        self.tasks.lane("train").start("train", train_row, outcome, self._measured_limits(key))

    def _measured_limits(self, key: str) -> tuple[str, ...] | None:
        """The limits the row holds (a number or typed text), the only ones its training
        ranks (an empty elbow was not measured); None (all) for a row the table does not
        hold (the normal arm)."""
        row = next((r for r in self.table.rows() if r.key == key), None)
        return measured_limits(row.typed()) if row is not None else None

    def _on_training(self, _key, answer: dict) -> None:
        if self._training_current(answer["outcome"]):
            self.training.show_answer(answer["outcome"].key, answer)

    def _on_training_partial(self, _key, answer: dict) -> None:
        if self._training_current(answer["outcome"]):
            self.training.show_partial(answer["outcome"].key, answer)

    def _training_current(self, outcome: RowOutcome) -> bool:
        return outcome is self._training_for and outcome is self.results.outcome(outcome.key)

    def _redraw(self) -> None:
        layers = []
        for key in self.controls.selected():
            outcome = self.results.last_outcome(key)
            if outcome is None:
                continue
            row = None if key == NORMAL_KEY else self.table.row(key)
            if row is None:
                label = self.tr("{key}  normal arm (AAOS)").format(key=key)
            elif not row.healthy:
                day = row.date.value()
                label = f"{key}  {day.day}.{day.month}.{day.year}" if day else key
            else:
                label = self.tr("{0}  healthy, mirrored").format(key)
            if not self.results.is_current(key):
                label = self.tr("{0} (out of date)").format(label)
            layers.append({"key": key, "label": label, "outcome": outcome,
                           "measured": self._measured_points(key, outcome)})
        height = self.arm.height_number()
        if height is None and not layers:
            height = EMPTY_VIEW_HEIGHT_CM
        self.view.show_layers(layers, self.controls.options(), height,
                              self.arm.side_value(), targets_key=self.comparison.keys()[0])

    def _hold_for_drawing(self, view_idle: bool) -> None:
        for name in AFTER_DRAWING:
            self.tasks.lane(name).hold(not view_idle)

    def _show_busy(self, busy: bool) -> None:
        self.progress.setVisible(busy)
        self.cancel_button.setVisible(busy)
        self.cancel_button.setEnabled(busy)
        if not busy:
            self._progress = {}
            self.progress.setText("")

    def _on_progress(self, key, fraction: float) -> None:
        self._progress = {k: v for k, v in self._progress.items()
                          if self.runner.is_running(k)}
        self._progress[key] = fraction
        if self._progress_clock.isValid() and self._progress_clock.elapsed() < PROGRESS_MS:
            return  # every repaint recomposes the window (with its OpenGL view): a few a second
        self._progress_clock.start()
        keys = self.runner.running_keys()
        total = sum(self._progress.get(k, 0.0) for k in keys) / max(1, len(keys))
        self.progress.setText(self.tr("Computing: {percent} % (rows: {rows})").format(
            percent=i18n.number(100 * total, ".0f"), rows=len(keys)))
