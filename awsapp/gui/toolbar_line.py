"""A line beside the toolbar's buttons: tinted, a text, one button at its end (the demo
patient's hint, a conflict copy's warning). In the toolbar it takes no room from the sheet."""

from __future__ import annotations

from PySide6.QtWidgets import QFrame, QHBoxLayout, QLabel, QPushButton


def toolbar_line(name: str, background: str, border: str, text: str,
                 button: QPushButton) -> QFrame:
    line = QFrame(objectName=name)
    line.setStyleSheet(f"#{name} {{ background: {background}; border: 1px solid {border}; "
                       "border-radius: 3px; }")
    row = QHBoxLayout(line)
    row.setContentsMargins(8, 2, 2, 2)
    row.addWidget(QLabel(text, objectName=f"{name}_text"), 1)
    row.addWidget(button)
    return line
