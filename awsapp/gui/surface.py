"""The box "Surface area (RSA)": every current row's relative surface area, total and per
quadrant, so the sheet can be set beside camera-based studies (Kurillo et al.).

The window computes each row's RSA in a worker once the row's result is current
(`jobs.surface_of_row`); this box only lays them out, and a row without a current result
has no line.
"""

from __future__ import annotations

from PySide6.QtWidgets import (
    QHeaderView,
    QLabel,
    QTableWidget,
    QVBoxLayout,
    QWidget,
)

from awsapp.engine.rsa import QUADRANTS

from .figure_table import set_figures, shown_figures
from .i18n import number


class SurfaceBox(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        self.table = QTableWidget(0, 1 + len(QUADRANTS), objectName="rsa_table")
        quadrant_names = {"Q1": self.tr("upper medial"), "Q2": self.tr("lower medial"),
                          "Q3": self.tr("upper lateral"), "Q4": self.tr("lower lateral")}
        self.table.setHorizontalHeaderLabels([self.tr("Total"), *QUADRANTS])
        self.table.horizontalHeaderItem(0).setToolTip(self.tr(
            "Share of the frontal hemisphere (radius = arm length) the wrist reaches; 1 is all"))
        for i, q in enumerate(QUADRANTS, start=1):
            self.table.horizontalHeaderItem(i).setToolTip(
                self.tr("{q}: {name} (at most 0.25)").format(q=q, name=quadrant_names[q]))
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.table.setSelectionMode(QTableWidget.SelectionMode.NoSelection)
        self.table.verticalHeader().setDefaultSectionSize(20)
        note = QLabel(self.tr(
            "Relative surface area as Kurillo et al. (PLoS ONE 2012) define it: Q1 upper "
            "medial, Q2 lower medial, Q3 upper lateral, Q4 lower lateral. From the model, not "
            "a camera."), objectName="rsa_note")
        note.setWordWrap(True)
        lay.addWidget(self.table, 1)
        lay.addWidget(note)

    def show_rows(self, rows: list[tuple[str, dict]]) -> None:
        """One line per (row key, relative_surface_area answer), in the order given."""
        self.table.setRowCount(len(rows))
        self.table.setVerticalHeaderLabels([key for key, _ in rows])
        for r, (_key, rsa) in enumerate(rows):
            values = [rsa["total"]] + [rsa["quadrants"][q] for q in QUADRANTS]
            set_figures(self.table, r, [number(value, ".2f") for value in values])

    def values(self) -> dict[str, list[str]]:
        """What the table shows: row key -> [total, Q1..Q4] as text (for tests)."""
        return shown_figures(self.table)
