"""The small tables of figures per row (the RSA and Measured tabs): one line per sheet row,
numbers right-aligned, and what they show read back as text (for tests)."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QTableWidget, QTableWidgetItem


def set_figures(table: QTableWidget, row: int, texts: list[str]) -> None:
    """Put one row's figures, already formatted, into the table's row `row`."""
    for column, text in enumerate(texts):
        item = QTableWidgetItem(text)
        item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        table.setItem(row, column, item)


def shown_figures(table: QTableWidget) -> dict[str, list[str]]:
    """Row key (the vertical header) -> its cells as text."""
    return {table.verticalHeaderItem(r).text():
            [table.item(r, c).text() for c in range(table.columnCount())]
            for r in range(table.rowCount())}
