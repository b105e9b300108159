"""Which rows the 3-D view draws and the comparison shows: the sheet's lead (the
newest complete visit against the reference) until the therapist picks, then the
patient's own choice, kept in the document (a command, undone like any edit).

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets and workers, built there."""

from __future__ import annotations

import datetime as dt

from .results import NORMAL_KEY


class RowFollower:
    def _show_view_choice(self) -> None:
        """The patient's own pick of rows, or (none kept) the rows the sheet leads to."""
        choice = self.editor.document.view_choice_on_sheet()
        self.controls.set_following(choice is None)
        if choice is None:
            self._follow_sheet()
            return
        self.controls.check_only(set(choice["rows"]))
        self.comparison.pick(*choice["compare"])

    def _follow_sheet(self, *_args) -> None:
        """While the sheet leads: the newest complete visit is compared with the reference,
        and the first visit, the newest and the reference are drawn (by date; rows without a
        date in sheet order). A visit being corrected keeps its place while it has a result
        (shown out of date), so the figure does not jump with every key."""
        if self.editor.document.view_choice_on_sheet() is not None:
            return
        ref = self.results.reference_key()
        done = [(row.date.value() or dt.date.min, i, row.key)
                for i, row in enumerate(self.table.visits) if not row.is_blank() and (
                    self.results.last_outcome(row.key) is not None or row.is_complete()
                    and not any(edit.error for edit in row.edits.values()))]
        done.sort()
        newest = done[-1][2] if done else "V1"
        shown = {done[0][2], newest, ref} if done else {ref}
        if set(self.controls.selected()) != shown:
            self.controls.check_only(shown)
        self.comparison.pick(newest, ref)

    def _user_picked(self, *_args) -> None:
        """The therapist chose rows or a comparison: that choice is kept with the patient,
        and the sheet no longer leads until "Follow the sheet" is ticked again."""
        self._keep_view_choice()
        self.controls.set_following(False)
        self.autosave()

    def _keep_view_choice(self) -> None:
        """The rows drawn and compared now become the patient's own choice."""
        self.editor.push(self.editor.document.view_choice(
            {"rows": self.controls.selected(), "compare": list(self.comparison.keys())}),
            quiet=True)

    def _follow_toggled(self, following: bool) -> None:
        if following:
            self.editor.push(self.editor.document.view_choice(None), quiet=True)
            self._follow_sheet()
            self.autosave()
        else:
            self._user_picked()

    def _reference_changed(self, reference: str) -> None:
        """% and deficit against the other reference; the comparison follows if it showed
        the old one, and the new reference is drawn in place of the old."""
        old = self.results.reference_key()
        self.results.set_reference(reference)
        new = self.results.reference_key()
        self.table.set_reference(new)
        if self.editor.document.view_choice_on_sheet() is None:
            self._follow_sheet()
            return
        row, ref = self.comparison.keys()
        if ref == old:
            self.comparison.pick(row, new)
        shown = set(self.controls.selected())
        if old in shown:
            self.controls.check_only((shown - {old}) | {new})
        self._keep_view_choice()

    def _row_keys(self) -> list[str]:
        """Every row in sheet order, the normal arm last."""
        return [row.key for row in self.table.rows()] + [NORMAL_KEY]

    def _refresh_row_keys(self) -> None:
        keys = self._row_keys()
        self.controls.set_keys(keys, checked={"V1", "Vh"})
        self.comparison.set_keys(keys)
        # the Graphics rows never squeeze (they would overlap): the tabs give up height first
        self.graphics_box.setMinimumHeight(self.graphics_box.sizeHint().height())
