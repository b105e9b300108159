"""Issue 30, a first look at the window. At the default window size every label, button
and tab of the window shows its whole text, in English and in Slovenian (the Measured tab
was scrolled out of its bar, the elbow's heading was cut), and nothing lies beyond the
window's edge. Each tab below Graphics is opened in turn, so its labels are visible when
they are measured. A new patient's view shows the body and says what to do instead of an
empty scene."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QPoint, QRect, Qt
from PySide6.QtWidgets import (
    QAbstractButton,
    QLabel,
    QPushButton,
    QStyle,
    QTabBar,
    QWidget,
)

from awsapp.gui import i18n
from tests.gui_support import WAIT_MS, close_window, make_window


def _needs(widget: QWidget) -> tuple[int, int] | None:
    """(width its text needs, width it has) of a one-line label or a button with text."""
    metrics = widget.fontMetrics()
    if isinstance(widget, QLabel):
        text = widget.text()
        if widget.wordWrap() or not text or Qt.mightBeRichText(text):
            return None
        return metrics.horizontalAdvance(text), widget.contentsRect().width()
    if isinstance(widget, QAbstractButton) and widget.text():
        style = widget.style()
        if isinstance(widget, QPushButton):
            extra = 2 * style.pixelMetric(QStyle.PixelMetric.PM_ButtonMargin)
        else:  # a check box or radio button: its indicator and the gap beside it
            extra = style.pixelMetric(QStyle.PixelMetric.PM_IndicatorWidth) + \
                style.pixelMetric(QStyle.PixelMetric.PM_CheckBoxLabelSpacing)
        return metrics.horizontalAdvance(widget.text()) + extra, widget.width()
    return None


def _cut(window) -> list[str]:
    """Every visible text that is not whole, for each tab below Graphics opened in turn."""
    cut, inside = [], window.rect()
    tabs = window.compare_tabs
    for index in range(tabs.count()):
        tabs.setCurrentIndex(index)
        for widget in window.findChildren(QWidget):
            if not widget.isVisible():
                continue
            need = _needs(widget)
            if need is not None:
                if need[0] > need[1]:
                    cut.append(f"{widget.text()!r} needs {need[0]} px, has {need[1]}")
                where = QRect(widget.mapTo(window, QPoint(0, 0)), widget.size())
                if not inside.contains(where):
                    cut.append(f"{widget.text()!r} lies beyond the window's edge")
        for bar in window.findChildren(QTabBar):
            if bar.isVisible():
                cut += [f"tab {bar.tabText(i)!r} is out of its bar" for i in range(bar.count())
                        if not bar.rect().contains(bar.tabRect(i))]
    return sorted(set(cut))


@pytest.mark.parametrize("lang", ["en", "sl"])
def test_no_text_of_the_window_is_cut_at_its_default_size(qtbot, lang):
    i18n.install(lang)
    try:
        window = make_window(qtbot)  # a new patient: only the normal arm is computed
        qtbot.waitUntil(lambda: window.arm.normal.text().startswith("Vn = "), timeout=WAIT_MS)
        qtbot.wait(100)  # the layout's turn, posted when the text came
        assert window.compare_tabs.tabText(3) == ("Measured" if lang == "en" else "Izmerjeno")
        assert _cut(window) == []
        window.new_patient()  # File ▸ New: no height, no visit yet
        qtbot.waitUntil(lambda: window.view.is_idle() and any(
            name.startswith("body-") for name in window.view.plotter.actors), timeout=WAIT_MS)
        assert window.arm.height.text() == "" and window.view.drawn_labels == []
        assert window.view.legend.text() == {
            "en": "Type a visit to see its workspace",
            "sl": "Vpišite obisk, da vidite njegov delovni prostor"}[lang]
        close_window(window)
    finally:
        i18n.install("en")
