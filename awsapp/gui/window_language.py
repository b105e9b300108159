"""Language ▸ English / Slovenščina switches the window at once: the form's state is
taken widget by widget, every widget but the 3-D view is built again in the new language
and given it back (the document is not touched), and the rows are validated and
computed again, so their messages come in the new language too.

A part of `MainWindow` (gui.main_window), which inherits it; it uses the window's
widgets and workers, built there."""

from __future__ import annotations

from PySide6.QtWidgets import QApplication, QWidget

from . import form_state, i18n


class LanguageSwitch:
    def set_language(self, lang: str) -> None:
        """Show the whole window in `lang` now and keep the choice for the next start.

        Nothing typed is lost: the patient is saved as usual, the form's state is taken
        widget by widget (texts exactly as typed, also wrong ones), every widget but the
        3-D view is built again in the new language and given that state back, and the
        rows are validated and computed again (from the cache), so their messages are in
        the new language.
        """
        if lang not in i18n.LANGUAGES:
            return
        problem = ""
        try:
            i18n.save_language(lang)
        except OSError as exc:
            problem = exc.strerror or str(exc)
        if lang == i18n.current():
            return
        self.autosave()
        state, rows = form_state.take(self.centralWidget()), len(self.table.visits)
        focused = QApplication.focusWidget()
        focus_name = focused.objectName() if focused and self.isAncestorOf(focused) else ""
        view = self.view
        view.setParent(self)  # out of the old form, which the rebuild deletes
        self._teardown()
        i18n.install(lang)
        self._build(view)
        self._show_demo_hint()
        self.table.set_row_count(rows)
        self._restore_form(state)
        if self.editor.read_only is not None:  # its line in the new language
            self.editor.read_only = self._read_only_reason(self.patient)
        self._show_read_only()
        for row in self.table.rows():  # no widget holds it: the document does
            row.measured = self.editor.document.row(row.key).measured
        self.results.settings = self._sheet_settings()
        self.results.reference = self.arm.reference_value()
        self.table.set_reference(self.results.reference_key())
        self._start_rows()
        self._show_save_state()
        target = self.centralWidget().findChild(QWidget, focus_name) if focus_name else None
        if target is not None:
            target.setFocus()
        self.statusBar().showMessage(
            self.tr("Language: {0}").format(i18n.LANGUAGES[lang]) if not problem else
            self.tr("Language: {0} (not kept for the next start: {1})").format(
                i18n.LANGUAGES[lang], problem), 5000)

    def _restore_form(self, state: dict) -> None:
        """The rebuilt form gets the old one's inputs back, and its dates their messages in
        the new language."""
        form_state.give(self.centralWidget(), state)
        self.header.birth_date.check()
        self._birth_date_done()

    def _teardown(self) -> None:
        """Stop the workers and drop the widgets and actions before a rebuild. The 3-D view
        stays: a new one would create its OpenGL context and compile its shaders again, the
        longest wait of a language switch; its texts are made at every drawing anyway."""
        self.results.reset()
        self.tasks.shutdown()
        self.tasks.deleteLater()
        self.results.deleteLater()
        for action in self._actions:
            action.deleteLater()
        self.removeToolBar(self._toolbar)
        self._toolbar.deleteLater()

    def _stop_work(self) -> None:
        """Every lane's tasks cancelled and their threads ended, the 3-D view closed: what
        closing the window needs (a language switch keeps the view: `_teardown`)."""
        self.results.reset()  # its timers would start rows again
        self.tasks.shutdown()
        self.view.close_plotter()
