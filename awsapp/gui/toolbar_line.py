"""A line beside the toolbar's buttons: tinted, a text, one button at its end (the demo
patient's hint, a conflict copy's warning). In the toolbar it takes no room from the sheet;
where the toolbar is too narrow for the whole text (Slovenian, at the default size) the
text ends in "…" and is whole in its tooltip, rather than the line going out of sight into
the toolbar's overflow menu."""

from __future__ import annotations

from PySide6.QtWidgets import QFrame, QHBoxLayout, QPushButton

from .fields import ElidedLabel

SHORTEST_TEXT = 120
"""The narrowest the text gets (px) before the toolbar moves the line into its overflow."""


def toolbar_line(name: str, background: str, border: str, text: str,
                 button: QPushButton) -> QFrame:
    line = QFrame(objectName=name)
    line.setStyleSheet(f"#{name} {{ background: {background}; border: 1px solid {border}; "
                       "border-radius: 3px; }")
    row = QHBoxLayout(line)
    row.setContentsMargins(8, 2, 2, 2)
    label = ElidedLabel(objectName=f"{name}_text", minimumWidth=SHORTEST_TEXT)
    row.addWidget(label, 1)
    row.addWidget(button)
    set_line_text(line, text)
    return line


def set_line_text(line: QFrame, text: str) -> None:
    label = line.findChild(ElidedLabel, f"{line.objectName()}_text")
    label.setText(text)
    label.setToolTip(text)
