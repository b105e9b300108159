"""The sheet's header (name and surname, birth date, register number, diagnosis) and the
line that opens the RoM block on the sheet: side of the involved shoulder, height H, and what
% and deficit are relative to (the healthy arm, or a normal arm when no side is healthy)."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QWidget,
)

from awsapp.engine.inputs import HEIGHT_RANGE_CM
from awsapp.engine.numbers import NotANumber, parse_number
from awsapp.records.aws_file import MAX_NOTES
from awsapp.records.dates import BIRTH
from awsapp.records.patient import Patient

from .fields import DateEdit, ElidedLabel, FieldEdit
from .i18n import number

SIDE_TEXT = {"left": QT_TRANSLATE_NOOP("ArmLine", "Left shoulder"),
             "right": QT_TRANSLATE_NOOP("ArmLine", "Right shoulder")}


def side_text(side: str) -> str:
    """'Left shoulder' or 'Right shoulder' in the interface language."""
    return QCoreApplication.translate("ArmLine", SIDE_TEXT[side])


class HeaderForm(QWidget):
    """Patient identity and notes; `cell_edited({cell: text})` on any change of a field's
    text (a command on the document), `edited` with it, `field_done` when a field is
    left."""

    edited = Signal()
    field_done = Signal()
    cell_edited = Signal(object)

    def __init__(self, parent=None):
        super().__init__(parent)
        grid = QGridLayout(self)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.setHorizontalSpacing(8)
        grid.setVerticalSpacing(4)
        self.name = QLineEdit(objectName="name", placeholderText=self.tr("Name and surname"))
        self.birth_date = DateEdit("birth_date", 110, BIRTH, self)
        self.birth_date.set_hint(self.tr("Birth date, e.g. 12.3.1968"))
        self.register_number = QLineEdit(objectName="register_number")
        self.register_number.setFixedWidth(160)
        self.register_number.setToolTip(self.tr(
            "The patient's number in the clinic's register, as on the sheet; two patients "
            "with the same name are told apart by it"))
        self.diagnosis = QLineEdit(objectName="diagnosis", placeholderText=self.tr("Diagnosis"))
        grid.addWidget(QLabel(self.tr("Name and surname:")), 0, 0)
        grid.addWidget(self.name, 0, 1)
        grid.addWidget(QLabel(self.tr("Birth date:")), 0, 2)
        grid.addWidget(self.birth_date, 0, 3)
        grid.addWidget(QLabel(self.tr("Register number:")), 0, 4)
        grid.addWidget(self.register_number, 0, 5)
        self.notes = QLineEdit(objectName="patient_notes",
                               placeholderText=self.tr("Notes about the patient"))
        self.notes.setMaxLength(MAX_NOTES)
        grid.addWidget(QLabel(self.tr("Diagnosis:")), 1, 0)
        grid.addWidget(self.diagnosis, 1, 1)
        grid.addWidget(QLabel(self.tr("Notes:")), 1, 2)
        grid.addWidget(self.notes, 1, 3, 1, 3)
        grid.setColumnStretch(1, 1)
        for cell, edit in self.cells().items():
            edit.textChanged.connect(lambda text, cell=cell: self._typed(cell, text))
            edit.editingFinished.connect(self.field_done)
        self.birth_date.picked.connect(self.field_done)

    def cells(self) -> dict[str, QLineEdit]:
        """The document's header cells (records.document.HEADER_CELLS but the height)."""
        return {"name": self.name, "birth_date": self.birth_date,
                "register_number": self.register_number, "diagnosis": self.diagnosis,
                "notes": self.notes}

    def _typed(self, cell: str, text: str) -> None:
        if cell == "notes":
            self.notes.setToolTip(text)
        self.cell_edited.emit({cell: text})
        self.edited.emit()

    def focus_chain(self) -> list[QWidget]:
        """The header's fields in the sheet's reading order, for the tab order."""
        return [self.name, self.birth_date, self.register_number, self.diagnosis, self.notes]

    def load(self, patient: Patient) -> None:
        self.blockSignals(True)
        try:
            self.name.setText(patient.name)
            self.birth_date.show_stored(patient.birth_date, patient.typed.get("birth_date"))
            self.register_number.setText(patient.register_number)
            self.diagnosis.setText(patient.diagnosis)
            self.notes.setText(patient.notes)
            self.notes.setCursorPosition(0)
            self.notes.setToolTip(patient.notes)
        finally:
            self.blockSignals(False)


class ArmLine(QWidget):
    """'LEFT SHOULDER  H = 180 cm' from the sheet, the reference for %, and the precise
    (ν = 1 %) option."""

    changed = Signal()
    field_done = Signal()
    reference_changed = Signal(str)  # one of awsapp.records.patient.REFERENCES
    cell_edited = Signal(object)  # {"height_cm": text}: a command on the document
    choice_edited = Signal(str, object)  # side, model or reference, and its value

    def __init__(self, parent=None):
        super().__init__(parent)
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.side = QComboBox(objectName="side")
        for side in SIDE_TEXT:
            self.side.addItem(side_text(side), side)
        self.side.setToolTip(self.tr("The involved shoulder; the healthy row is the other arm"))
        self.height = FieldEdit("height_cm", 60, "cm")
        self.height.set_hint(self.tr(
            "Body height H: the patient's standing height, in cm, {lo} to {hi}; the lengths "
            "of the upper arm and forearm follow from it (Winter's proportions)").format(
                lo=number(HEIGHT_RANGE_CM[0], "g"), hi=number(HEIGHT_RANGE_CM[1], "g")))
        self.height_error = ElidedLabel(objectName="height_error")
        self.height_error.setMinimumWidth(80)
        self.height_error.setStyleSheet("QLabel { color: #c62828; }")
        self.reference = QComboBox(objectName="reference")
        self.reference.addItem(self.tr("healthy arm (Vh)"), "healthy")
        self.reference.addItem(self.tr("normal arm, AAOS (Vn)"), "normal")
        self.reference.setToolTip(self.tr(
            "What % and deficit are relative to: the measured healthy arm, or a normal arm "
            "(AAOS average ranges of motion at this height, on the involved side) when "
            "neither arm is healthy"))
        self.normal = QLabel(objectName="normal_volume")
        self.normal.setToolTip(self.tr(
            "The normal arm: flexion 180°, extension 60°, abduction 180°, adduction 10°, "
            "external rotation 90°, internal rotation 70°, elbow 150°/0° (American Academy "
            "of Orthopaedic Surgeons, after Norkin & White; adduction as in the papers' "
            "healthy rows)"))
        self.model = QComboBox(objectName="model")
        self.model.addItem(self.tr("Simplified, 2004"), "simplified")
        self.model.addItem(self.tr("Shoulder complex, 2007"), "shoulder-complex")
        self.model.setToolTip(self.tr(
            "The model every row and the reference arm are computed with: the simplified "
            "model (one spherical shoulder joint; Informatica 2004) or the shoulder complex "
            "(the shoulder girdle follows the arm's elevation; J. Biomech. 2007). The user "
            "guide (F1) names the papers."))
        self.precise = QCheckBox(self.tr("Precise (ν = 1 %)"), objectName="precise")
        self.precise.setToolTip(self.tr(
            "Compute every volume to within 1 % instead of the papers' 10 %: for comparing "
            "visits whose volumes lie close; takes several times longer"))
        lay.addWidget(self.side)
        lay.addSpacing(16)
        lay.addWidget(QLabel("H ="))
        lay.addWidget(self.height)
        lay.addWidget(QLabel("cm"))
        lay.addWidget(self.height_error)
        lay.addSpacing(12)
        lay.addWidget(QLabel(self.tr("Model:")))
        lay.addWidget(self.model)
        lay.addStretch(1)
        lay.addWidget(QLabel(self.tr("% of:")))
        lay.addWidget(self.reference)
        lay.addWidget(self.normal)
        lay.addSpacing(16)
        lay.addWidget(self.precise)
        for name in ("side", "model"):
            combo = getattr(self, name)
            combo.currentIndexChanged.connect(
                lambda *_, name=name, combo=combo: self._chosen(name, combo.currentData()))
            combo.activated.connect(lambda *_: self.field_done.emit())
        self.height.textChanged.connect(self._height_typed)
        self.height.editingFinished.connect(self.field_done)
        self.precise.toggled.connect(lambda *_: self.changed.emit())
        self.reference.currentIndexChanged.connect(self._reference_chosen)
        self.reference.activated.connect(lambda *_: self.field_done.emit())

    def _chosen(self, name: str, value) -> None:
        self.choice_edited.emit(name, value)
        self.changed.emit()

    def _height_typed(self, text: str) -> None:
        self.cell_edited.emit({"height_cm": text})
        self.changed.emit()

    def _reference_chosen(self, *_args) -> None:
        self.choice_edited.emit("reference", self.reference_value())
        self.reference_changed.emit(self.reference_value())

    def focus_chain(self) -> list[QWidget]:
        """side, H and the model (the sheet's line), then what % is of and Precise."""
        return [self.side, self.height, self.model, self.reference, self.precise]

    def side_value(self) -> str:
        return self.side.currentData()

    def model_value(self) -> str:
        return self.model.currentData()

    def reference_value(self) -> str:
        return self.reference.currentData()

    def show_normal(self, text: str) -> None:
        """The normal arm's volume beside the choice ("Vn = 599.1 dm³"), or why there is none."""
        self.normal.setText(text)

    def context(self) -> dict:
        return {"height_cm": self.height.text(), "side": self.side_value()}

    def show_errors(self, errors: dict[str, str]) -> None:
        message = errors.get("height_cm")
        self.height.set_error(message)
        self.height_error.setText(message or "")
        self.height_error.setToolTip(message or "")

    def load(self, patient: Patient) -> None:
        self.blockSignals(True)
        try:
            self.side.setCurrentIndex(max(0, self.side.findData(patient.side)))
            self.reference.setCurrentIndex(max(0, self.reference.findData(patient.reference)))
            self.model.setCurrentIndex(max(0, self.model.findData(patient.model)))
            self.height.show_stored(patient.height_cm, patient.typed.get("height_cm"))
            self.height.set_error(None)
            self.height_error.setText("")
        finally:
            self.blockSignals(False)

    def height_number(self) -> float | None:
        """The typed height while it is valid (the one number reader, engine.numbers)."""
        if self.height.error:
            return None
        try:
            return parse_number(self.height.text())
        except NotANumber:
            return None
