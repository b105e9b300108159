"""The sheet's block "Graphics": which rows appear in the figure and how, and the 3-D view.

The view is a pyvistaqt QtInteractor embedded in the window. The envelopes are meshed in
the row workers (jobs.compute_row), the rest of a scene (body, shoulder complex, the
daily-living target markers with their reachability test) by
`awsapp.envelope.scene.build` in the view's own worker; only `scene.populate`, the camera
and the one render run on the GUI thread, the only thread that touches VTK, each in its own
turn of the event loop, so a key pressed meanwhile waits for one of them, never for all.
A newer wish replaces an older one, so a burst of changes gives one drawing.
"""

from __future__ import annotations

import functools
import html

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QButtonGroup,
    QCheckBox,
    QComboBox,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QRadioButton,
    QVBoxLayout,
    QWidget,
)

from .results import REFERENCE_KEYS
from .tasks import Lane

VIEWS = {"anterior": QT_TRANSLATE_NOOP("GraphicsControls", "Anterior"),
         "posterior": QT_TRANSLATE_NOOP("GraphicsControls", "Posterior"),
         "lateral": QT_TRANSLATE_NOOP("GraphicsControls", "Lateral"),
         "top": QT_TRANSLATE_NOOP("GraphicsControls", "Top"),
         "reset": QT_TRANSLATE_NOOP("GraphicsControls", "Reset")}
"""The standard views (ids of awsapp.envelope.scene.set_view) and their buttons' texts."""
POSES = {
    "arm down": {},
    "forward 90°": {"F": 90.0},
    "sideways 90°": {"A": 90.0},
    "highest forward": {"F": 180.0},
}
"""Poses for the drawn shoulder complex (model angles; clamped to the patient's ranges)."""
POSE_TEXT = {"arm down": QT_TRANSLATE_NOOP("GraphicsControls", "arm down"),
             "forward 90°": QT_TRANSLATE_NOOP("GraphicsControls", "forward 90°"),
             "sideways 90°": QT_TRANSLATE_NOOP("GraphicsControls", "sideways 90°"),
             "highest forward": QT_TRANSLATE_NOOP("GraphicsControls", "highest forward")}

VIEW_ZOOM = 1.3
"""The interactive view starts closer than a fit of the bounding box (see set_view)."""
EMPTY_VIEW_ZOOM = 0.8
"""A view with only the body (a new patient) shows all of it, head to hips."""
VIEW_PEELS = 0
"""The window's envelopes use blended order-independent translucency with their back faces
culled (Scene.peels = 0): one pass instead of depth peeling's ten, which held the GUI thread
for a frame's worth of time several times over with a software renderer. Reports and PNGs
keep exact depth peeling."""


class GraphicsControls(QWidget):
    """Rows in the figure, smoothed or raw, what to add, the standard views."""

    changed = Signal()
    view_requested = Signal(str)
    rows_picked = Signal()  # the therapist ticked or unticked a row
    follow_toggled = Signal(bool)  # the therapist ticked or unticked "Follow the sheet"

    def __init__(self, parent=None):
        super().__init__(parent)
        form = QFormLayout(self)
        form.setContentsMargins(2, 2, 2, 2)
        form.setVerticalSpacing(4)
        self._rows_grid = QGridLayout()
        self._rows_grid.setHorizontalSpacing(6)
        self._rows_grid.setVerticalSpacing(2)
        form.addRow(self.tr("Rows:"), self._rows_grid)
        self.row_boxes: dict[str, QCheckBox] = {}
        self.follow = QCheckBox(self.tr("Follow the sheet"), objectName="follow_sheet")
        self.follow.setChecked(True)
        self.follow.setToolTip(self.tr(
            "Draw the first and the newest complete visit with the reference, and compare "
            "the newest with the reference, as visits are typed. Ticking a row or picking a "
            "comparison yourself turns this off; your choice is kept with the patient."))
        self.follow.clicked.connect(self.follow_toggled)
        form.addRow("", self.follow)

        self.smoothed = QRadioButton(self.tr("Smoothed"), objectName="smoothed")
        self.smoothed.setToolTip(self.tr("The interpolated (smoothed) envelope"))
        self.raw = QRadioButton(self.tr("Raw cubes"), objectName="raw")
        self.smoothed.setChecked(True)
        group = QButtonGroup(self)
        group.addButton(self.smoothed)
        group.addButton(self.raw)
        pres = QHBoxLayout()
        pres.addWidget(self.smoothed)
        pres.addWidget(self.raw)
        pres.addStretch(1)
        form.addRow(self.tr("Surface:"), pres)

        self.body = QCheckBox(self.tr("Body"), objectName="show_body")
        self.body.setChecked(True)
        self.shoulder = QCheckBox(self.tr("Shoulder complex"), objectName="show_shoulder")
        self.points = QCheckBox(self.tr("Points"), objectName="show_points")
        self.targets = QCheckBox(self.tr("Targets"), objectName="show_targets")
        self.targets.setChecked(True)
        self.targets.setToolTip(self.tr(
            "Daily-living targets: a marker where the wrist must be for each task: a green "
            "sphere (✓) where the row reaches it, a red-orange diamond (✗) where it does not. "
            "The row is the one compared under Comparison if it is drawn, else the first one "
            "drawn."))
        self.pose = QComboBox(objectName="pose")
        for pose in POSES:
            self.pose.addItem(self.tr(POSE_TEXT[pose]), pose)
        self.pose.setEnabled(False)
        self.pose.setToolTip(self.tr("Pose of the drawn shoulder complex (within the patient's "
                                     "ranges)"))
        # the pose beside its check box: at 1400 x 900 the block has no height to spare
        add = QGridLayout()
        add.setVerticalSpacing(2)
        add.addWidget(self.body, 0, 0)
        add.addWidget(self.points, 0, 1)
        add.addWidget(self.targets, 0, 2)
        add.addWidget(self.shoulder, 1, 0, 1, 2)
        add.addWidget(self.pose, 1, 2)
        form.addRow(self.tr("Add:"), add)
        self.shoulder.toggled.connect(self.pose.setEnabled)
        self.pose.currentIndexChanged.connect(lambda *_: self.changed.emit())

        views = QGridLayout()
        views.setSpacing(4)
        self.view_buttons: list[QPushButton] = []
        for i, (name, text) in enumerate(VIEWS.items()):
            button = QPushButton(self.tr(text), objectName=f"view_{name}")
            self.view_buttons.append(button)
            button.clicked.connect(lambda _=False, n=name: self.view_requested.emit(n))
            views.addWidget(button, i // 3, i % 3)
        form.addRow(self.tr("View:"), views)
        for widget in (self.smoothed, self.body, self.shoulder, self.points, self.targets):
            widget.toggled.connect(lambda *_: self.changed.emit())

    def set_keys(self, keys: list[str], checked: set[str]) -> None:
        """One checkbox per sheet row; `checked` are ticked when they first appear."""
        for i, key in enumerate(keys):
            box = self.row_boxes.get(key)
            if box is None:
                box = QCheckBox(key, objectName=f"figure_{key}")
                box.setChecked(key in checked)
                box.toggled.connect(lambda *_: self.changed.emit())
                box.clicked.connect(lambda *_: self.rows_picked.emit())
                self.row_boxes[key] = box
            self._rows_grid.addWidget(box, i // 4, i % 4)

    def focus_chain(self) -> list[QWidget]:
        """The block as it is read: the rows, Follow the sheet, the surface, what to add,
        the views (issue 30: the rows' boxes came after the 3-D view)."""
        return [*self.row_boxes.values(), self.follow, self.smoothed, self.raw, self.body,
                self.points, self.targets, self.shoulder, self.pose, *self.view_buttons]

    def check_only(self, keys: set[str]) -> None:
        """Tick exactly these rows (one change signal for all)."""
        for key, box in self.row_boxes.items():
            box.blockSignals(True)
            box.setChecked(key in keys)
            box.blockSignals(False)
        self.changed.emit()

    def set_following(self, following: bool) -> None:
        """Show whether the sheet leads the figure (no signal: the window set it)."""
        self.follow.blockSignals(True)
        self.follow.setChecked(following)
        self.follow.blockSignals(False)

    def selected(self) -> list[str]:
        return [k for k, box in self.row_boxes.items() if box.isChecked()]

    def options(self) -> dict:
        return {"smoothed": self.smoothed.isChecked(), "body": self.body.isChecked(),
                "shoulder_complex": self.shoulder.isChecked(),
                "pose": POSES[self.pose.currentData()], "points": self.points.isChecked(),
                "targets": self.targets.isChecked()}


ROW_COLOURS = {"V1": 0, "V2": 1, "V3": 2, "V4": 3, "V5": 5, "V6": 6, "Vh": 4, "Vn": 7}
"""Okabe-Ito index per row, so a row keeps its colour whatever else is shown; the healthy
arm is sky blue and the normal arm black, both drawn fainter because they are usually the
outermost envelopes."""
HEALTHY_OPACITY = 0.22


def _build_scene(state, scene):
    """Task: all meshes of the scene (body, shoulder complex) in a worker thread."""
    from awsapp.envelope.scene import build

    return scene, build(scene)


LEGEND_SYMBOLS = {"layer": "■", "reached": "●", "missed": "◆"}
"""The legend's symbol of each entry kind (awsapp.envelope.scene.legend_entries): a
swatch of the envelope's colour, the target markers' sphere and diamond."""


def legend_html(entries: list[tuple[str, str, str]]) -> str:
    """One line (wrapping when long) of coloured symbols and labels."""
    return " &nbsp;&nbsp; ".join(
        f'<span style="color:{colour}; font-size:large">{LEGEND_SYMBOLS[kind]}</span>&nbsp;'
        f"{html.escape(label)}" for label, colour, kind in entries)


def _geometry(scene) -> tuple:
    """What a scene draws in 3-D (its meshes, options and targets), without the labels."""
    targets = scene.targets
    return (tuple((id(lay.result), id(lay.mesh), lay.colour, lay.opacity, id(lay.measured))
                  for lay in scene.layers),
            scene.show_body, scene.show_points, scene.show_cubes, scene.show_shoulder_complex,
            repr(scene.pose), scene.height_cm,
            None if targets is None else (targets.height_cm, targets.side, targets.inputs,
                                          targets.settings, tuple(targets.names.items())))


def _notes_idle(method):
    """The method may change whether the view is idle: say so (`ViewPanel.idle_changed`)."""
    @functools.wraps(method)
    def noted(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        finally:
            idle = self.is_idle()
            if idle != self._was_idle:
                self._was_idle = idle
                self.idle_changed.emit(idle)
    return noted


class ViewPanel(QWidget):
    """The embedded 3-D view. Scenes are built in a worker, drawn on the GUI thread.

    While rows are still computing the redraw waits (`hold`), so opening a patient gives one
    drawing instead of one per row, and drawing never competes with the row workers; a
    scene built before they began is dropped, so typing a visit draws the figure once, when
    its result has come (or, if no row computes, once the keys have paused).
    """

    drawn = Signal()
    idle_changed = Signal(bool)  # False while a drawing is wished, built or not yet rendered

    def __init__(self, parent=None):
        super().__init__(parent)
        self._was_idle = True
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.drawn_labels: list[str] = []
        self._wanted = None
        self._held = False
        self._view = "reset"
        self._side = "left"
        self._runner = Lane(self, max_threads=1)
        self._shown = None  # (scene, built) on the screen now
        self._ready = None  # a built scene waiting for the keys to pause
        self._unrendered = False  # populated, its render comes in the next turn
        self._quiet = QTimer(self, singleShot=True)
        self._quiet.timeout.connect(self._draw_ready)
        self._runner.finished.connect(self._on_built)
        self._runner.failed.connect(self._on_failed)
        from pyvistaqt import QtInteractor

        # auto_update off: a timed re-render (5 per second by default) would take the GUI
        # thread for tens of ms each time; this view renders when its scene changes.
        self.plotter = QtInteractor(self, auto_update=False)
        self.plotter.set_background("white")
        # the legend is a line of the window above the view, never a box over the envelopes
        self.legend = QLabel(objectName="view_legend")
        self.legend.setWordWrap(True)
        self.legend.setTextFormat(Qt.TextFormat.RichText)
        self.legend.setStyleSheet("QLabel { background: white; padding: 2px 6px; }")
        lay.addWidget(self.legend)
        lay.addWidget(self.plotter.interactor, 1)

    @_notes_idle
    def show_layers(self, layers: list[dict], options: dict, height_cm: float | None,
                    side: str, targets_key: str | None = None) -> None:
        """Draw these layers ({key, label, outcome}, and "measured" points over one) with the
        chosen options (coalesced).

        The target markers show the reach of the layer `targets_key` (the compared row) if it
        is drawn, else of the first layer; none without a valid height.
        """
        if self.plotter is None:
            return
        from awsapp.envelope.scene import OKABE_ITO, Layer, Scene

        raw = not options["smoothed"]
        scene_layers = []
        for i, layer in enumerate(layers):
            outcome = layer["outcome"]
            colour = OKABE_ITO[ROW_COLOURS.get(layer["key"], i) % len(OKABE_ITO)]
            scene_layers.append(Layer(
                label=layer["label"], result=outcome.shown,
                mesh=outcome.cubes if raw else outcome.mesh, colour=colour,
                opacity=HEALTHY_OPACITY if layer["key"] in REFERENCE_KEYS.values() else 0.4,
                measured=layer.get("measured")))
        self._side = side
        wanted = Scene(
            layers=scene_layers, legend=False, show_body=options["body"],
            show_points=options["points"],
            show_cubes=raw, show_shoulder_complex=options["shoulder_complex"],
            pose=options.get("pose"), height_cm=height_cm, peels=VIEW_PEELS,
            targets=self._targets(layers, height_cm, side, targets_key)
            if options.get("targets") else None)
        if self._shown is not None and self._wanted is None and \
                _geometry(wanted) == _geometry(self._shown[0]):
            # only the labels changed (a row went out of date): the legend is a Qt label,
            # so nothing is built or rendered
            self._show_legend(wanted, self._shown[1])
            return
        self._wanted = wanted
        if not self._held:
            self._runner.start("scene", _build_scene, self._wanted)

    def postpone(self, ms: int) -> None:
        """Keep the GUI thread for the therapist: no drawing for the next `ms` (typing)."""
        self._quiet.start(ms)

    def _targets(self, layers: list[dict], height_cm, side: str, key: str | None):
        from awsapp.envelope.targets import Targets

        layer = next((lay for lay in layers if lay["key"] == key), layers[0] if layers else None)
        if layer is None:
            return None
        outcome, row = layer["outcome"], layer["key"]
        return Targets(height_cm, side, outcome.inputs, outcome.settings,
                       names=self.target_names(),
                       legend=(self.tr("{row} reaches").format(row=row),
                               self.tr("{row} cannot reach").format(row=row)))

    def target_names(self) -> dict[str, str]:
        """The labels beside the markers: each target's one name (awsapp.engine.
        target_names, the report's and the training box's too) in the interface language."""
        from awsapp.engine.target_names import TARGET_NAMES

        from .i18n import current

        return dict(TARGET_NAMES.get(current(), TARGET_NAMES["en"]))

    @_notes_idle
    def hold(self, held: bool) -> None:
        """Rows are computing (True) or done (False): draw the latest wish once released."""
        self._held = held
        if not held and self._wanted is not None and self.plotter is not None:
            self._runner.start("scene", _build_scene, self._wanted)

    @_notes_idle
    def _on_built(self, _key, payload) -> None:
        scene, built = payload
        if self.plotter is None or scene is not self._wanted:
            return
        if self._held:  # rows began computing meanwhile: their results make the drawing
            return  # (the wish stays; the release builds it, or the newer one, again)
        if self._quiet.isActive():  # the therapist is typing: draw when the keys pause
            self._ready = payload
            return
        from awsapp.envelope import scene as envelope_scene

        envelope_scene.populate(self.plotter, scene, built)
        envelope_scene.set_view(self.plotter, self._view, self._side,
                                zoom=VIEW_ZOOM if scene.layers else EMPTY_VIEW_ZOOM)
        self._shown = (scene, built)
        self._show_legend(scene, built)
        self._wanted = None
        self._unrendered = True
        QTimer.singleShot(0, self._render)  # keys typed meanwhile are handled first

    @_notes_idle
    def _render(self) -> None:
        if self.plotter is None or not self._unrendered:
            return
        self._unrendered = False
        self.plotter.render()
        self.drawn.emit()

    @_notes_idle
    def _draw_ready(self) -> None:
        payload, self._ready = self._ready, None
        if payload is not None:
            self._on_built("scene", payload)

    def _show_legend(self, scene, built) -> None:
        from awsapp.envelope.scene import legend_entries

        self.drawn_labels = [lay.label for lay in scene.layers]
        self.legend.setText(legend_html(legend_entries(scene, built)) if scene.layers else
                            html.escape(self.tr("Type a visit to see its workspace")))

    @_notes_idle
    def _on_failed(self, _key, message: str) -> None:
        self._wanted = None  # it cannot be drawn; the next change makes a new wish
        self.window().statusBar().showMessage(QCoreApplication.translate(
            "ViewPanel", "The figure could not be drawn: {0}").format(message))

    def is_idle(self) -> bool:
        """True when the figure shows the latest wish (nothing pending or being built)."""
        return self._wanted is None and not self._runner.is_busy() and self._ready is None \
            and not self._unrendered

    def set_view(self, name: str) -> None:
        self._view = name
        if self.plotter is None:
            return
        from awsapp.envelope import scene as envelope_scene

        envelope_scene.set_view(self.plotter, name, self._side, zoom=VIEW_ZOOM)
        self.plotter.render()

    def close_plotter(self) -> None:
        self._runner.shutdown()
        if self.plotter is not None:
            self.plotter.close()
            self.plotter = None
