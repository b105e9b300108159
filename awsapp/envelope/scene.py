"""What a 3-D view shows, and how to put it into any pyvista plotter.

A `Scene` is a plain description (no VTK objects needed): layers of workspaces or ready
meshes with label, colour and opacity, plus the body, the points, the raw cubes, the
shoulder complex and the daily-living targets (envelope.targets) on request.
`build(scene)` makes all meshes (pure, safe in a worker thread); `populate(plotter, scene,
built)` adds the actors to a QtInteractor or an off-screen Plotter in the GUI thread.
Transparent envelopes are drawn with depth peeling (exact, for pictures and reports) or, in an
interactive view, with blended order-independent translucency (one pass; see Scene.peels) so
the inner ones stay visible; colours are Okabe-Ito (distinguishable with the common
colour-vision deficiencies).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pyvista as pv
from PIL import Image

from awsapp.engine.settings import Settings
from awsapp.paths import resource

from .body import body_meshes, shoulder_complex_mesh
from .mesh import cube_mesh, result_mesh
from .targets import MISSED_COLOUR, REACHED_COLOUR, Marker, Targets, legend_face, target_markers

OKABE_ITO = ("#0072B2", "#E69F00", "#009E73", "#CC79A7", "#56B4E9", "#D55E00", "#F0E442",
             "#000000")
"""Blue, orange, bluish green, reddish purple, sky blue, vermillion, yellow, black; the
order puts the most distinct pairs first."""
BODY_COLOUR = "#BDBDBD"
SHOULDER_COLOUR = "#4D4D4D"
PART_COLOURS = {"involved": "#0072B2", "overlap": "#009E73", "deficit": "#D55E00",
                "excess": "#CC79A7"}
"""Comparison colours: blue involved arm against the vermillion deficit (orange and
vermillion are too alike to be shown together)."""
VIEWS = ("anterior", "posterior", "lateral", "top", "reset")


MEASURED_COLOUR = "#000000"
"""Measured reach is black over every envelope, as on the report's measured page."""


@dataclass
class Layer:
    """One envelope: a WorkspaceResult (meshed on build) or a ready mesh."""

    label: str
    result: object | None = None
    mesh: pv.PolyData | None = None
    colour: str | None = None  # None: the next Okabe-Ito colour
    opacity: float = 0.35
    measured: np.ndarray | None = None  # measured wrist points (cm), drawn over the envelope


@dataclass
class Scene:
    layers: list[Layer] = field(default_factory=list)
    show_body: bool = True
    show_points: bool = False
    show_cubes: bool = False  # the raw cubes instead of the smoothed envelope
    show_shoulder_complex: bool = False
    pose: dict | None = None  # model angles for the shoulder complex (body.pose_u)
    smooth: bool = True
    height_cm: float | None = None  # None: from the first layer with a result
    settings: Settings | None = None  # body and model; None: from that layer
    background: str = "white"
    legend: bool = True
    targets: Targets | None = None  # daily-living target markers for one row
    peels: int = 10
    """Depth-peeling passes: nested translucent shells drawn in their true order. 0: VTK's
    weighted blended order-independent translucency instead, one pass and an approximate
    order, with the envelopes' back faces culled (each shell drawn once, its near side): the
    window's view, where a render holds the GUI thread (with Mesa's software renderer a
    10-peel render of the demo took 290 ms, a blended one 43 ms on a loaded machine; unloaded
    32 ms, 22 ms culled; docs/speed.md, "Typing without hitches")."""

    def first_result(self):
        return next((lay.result for lay in self.layers if lay.result is not None), None)

    @property
    def side(self) -> str:
        r = self.first_result()
        return r.inputs.side if r is not None else "left"


@dataclass
class Built:
    """The meshes of a scene, made in a worker thread and handed to populate()."""

    layers: list[tuple[Layer, str, pv.PolyData, np.ndarray | None]]  # layer, colour, mesh, pts
    body: dict[str, pv.PolyData]
    shoulder: pv.PolyData | None
    markers: list[Marker] = field(default_factory=list)


def comparison_layers(comparison: dict, involved, label: str = "involved") -> list[Layer]:
    """Layers showing a visit with its deficit (and what it reaches beyond the healthy arm),
    from overlap_and_deficit(); labels carry the volumes."""
    layers = [Layer(f"{label} {comparison['involved_dm3']:.0f} dm³", involved,
                    colour=PART_COLOURS["involved"], opacity=0.7),
              Layer(f"deficit {comparison['deficit_dm3']:.0f} dm³",
                    mesh=comparison["deficit_mesh"], colour=PART_COLOURS["deficit"],
                    opacity=0.4)]
    if comparison["excess_mesh"].n_points:
        layers.append(Layer(f"beyond healthy {comparison['excess_dm3']:.0f} dm³",
                            mesh=comparison["excess_mesh"], colour=PART_COLOURS["excess"],
                            opacity=0.9))
    return layers


def layer_colours(scene: Scene) -> list[str]:
    """Each layer's colour: its own, else the next Okabe-Ito colour not taken."""
    taken = {lay.colour.upper() for lay in scene.layers if lay.colour}
    free = iter([c for c in OKABE_ITO if c.upper() not in taken] + list(OKABE_ITO))
    return [lay.colour or next(free) for lay in scene.layers]


def shaded(mesh: pv.PolyData, split_sharp_edges: bool = False) -> pv.PolyData:
    """The mesh with the point normals smooth shading needs, computed here (a worker) so
    that the GUI thread's add_mesh only interpolates them (`_add_surface`); what pyvista's
    smooth_shading would compute in add_mesh, on the GUI thread, for every drawing."""
    if mesh.n_points == 0 or mesh.n_verts + mesh.n_lines == mesh.n_cells:
        return mesh  # nothing to shade (compute_normals needs polygons)
    return mesh.compute_normals(cell_normals=False, split_vertices=split_sharp_edges)


def build(scene: Scene) -> Built:
    """All meshes of the scene, with their normals for smooth shading; no render window is
    touched."""
    layers = []
    for lay, colour in zip(scene.layers, layer_colours(scene), strict=True):
        if lay.mesh is not None:
            mesh = lay.mesh
        elif scene.show_cubes:
            mesh = cube_mesh(lay.result.occupancy)
        else:
            mesh = result_mesh(lay.result, smooth=scene.smooth)
        if not scene.show_cubes:
            mesh = shaded(mesh)
        pts = lay.result.points if scene.show_points and lay.result is not None else None
        layers.append((lay, colour, mesh, pts))
    first = scene.first_result()
    settings = scene.settings or (first.settings if first is not None else Settings())
    height = scene.height_cm or (first.inputs.height_cm if first is not None else None)
    body = {name: shaded(mesh, split_sharp_edges=True) for name, mesh in
            (body_meshes(height, settings.body) if scene.show_body and height else {}).items()}
    shoulder = None
    if scene.show_shoulder_complex and first is not None:
        shoulder = shaded(shoulder_complex_mesh(first.inputs, settings, scene.pose))
    markers = [replace(m, mesh=shaded(m.mesh)) if m.reached else m
               for m in target_markers(scene.targets)]
    return Built(layers, body, shoulder, markers)


def populate(plotter, scene: Scene, built: Built | None = None) -> None:
    """Clear the plotter and add the scene's actors (call in the thread owning the window).

    Nothing is rendered here: pyvista renders after every actor it adds, which for a scene
    with its target markers and labels meant some twenty renders with depth peeling, seconds
    of the GUI thread on a loaded laptop. The caller renders once.
    """
    built = built or build(scene)
    suppressed = plotter.suppress_rendering
    plotter.suppress_rendering = True
    try:
        _populate(plotter, scene, built)
    finally:
        plotter.suppress_rendering = suppressed


def _add_surface(plotter, mesh, smooth: bool, **kwargs):
    """add_mesh with smooth shading from the normals `build` computed (Phong interpolation),
    or flat."""
    if smooth and "Normals" in mesh.point_data:
        return plotter.add_mesh(mesh, smooth_shading=False, interpolation="phong", **kwargs)
    return plotter.add_mesh(mesh, smooth_shading=smooth, **kwargs)


def _populate(plotter, scene: Scene, built: Built) -> None:
    plotter.clear()  # also removes the lights
    plotter.enable_lightkit()
    plotter.set_background(scene.background)
    # Depth peeling does not work with a multisampled window (Mesa then draws no translucent
    # surface at all), nor with VTK's SSAA pass (translucent layers come out unsorted);
    # render_png smooths edges by rendering at twice the size and scaling down.
    plotter.ren_win.SetMultiSamples(0)
    if scene.peels > 0:
        plotter.enable_depth_peeling(number_of_peels=scene.peels, occlusion_ratio=0.0)
    else:
        plotter.disable_depth_peeling()
        plotter.renderer.SetUseOIT(True)
    for name, mesh in built.body.items():
        _add_surface(plotter, mesh, True, color=BODY_COLOUR, specular=0.2, name=f"body-{name}")
    if built.shoulder is not None:
        _add_surface(plotter, built.shoulder, True, color=SHOULDER_COLOUR, specular=0.3,
                     name="shoulder-complex")
    for i, (lay, colour, mesh, pts) in enumerate(built.layers):
        if mesh.n_points:
            _add_surface(plotter, mesh, not scene.show_cubes, color=colour,
                         opacity=lay.opacity, specular=0.3, show_edges=False,
                         name=f"layer-{i}", culling="back" if scene.peels == 0 else None)
        if pts is not None and len(pts):
            plotter.add_points(np.asarray(pts, dtype=np.float32), color=colour, point_size=2,
                               name=f"points-{i}")
        if lay.measured is not None and len(lay.measured):
            plotter.add_points(np.asarray(lay.measured, dtype=np.float32), color=MEASURED_COLOUR,
                               point_size=4, name=f"measured-{i}")
    _add_markers(plotter, built.markers)
    legend = legend_entries(scene, built)
    if scene.legend and legend:
        faces = {"layer": "rectangle", "reached": legend_face(True),
                 "missed": legend_face(False)}
        entries = [[label, colour, faces[kind]] for label, colour, kind in legend]
        width = min(0.4, 0.05 + 0.012 * max(len(entry[0]) for entry in legend))
        plotter.add_legend(entries, bcolor="white", background_opacity=0.7, border=False,
                           size=(width, min(0.4, 0.045 * len(legend))), loc="upper left")


def legend_entries(scene: Scene, built: Built) -> list[tuple[str, str, str]]:
    """(label, colour, kind) of what the scene shows: each layer ("layer"), and the target
    markers reached ("reached") and not reached ("missed"). An embedding window can show
    them beside the view (Scene.legend False), where they never cover an envelope."""
    entries = [(lay.label, colour, "layer") for lay, colour, _mesh, _pts in built.layers]
    kinds = {m.reached for m in built.markers}
    if scene.targets is not None:
        reached, missed = scene.targets.legend
        entries += [(reached, REACHED_COLOUR, "reached")] if True in kinds else []
        entries += [(missed, MISSED_COLOUR, "missed")] if False in kinds else []
    return entries


LABEL_FONT = "DejaVuSans.ttf"  # has ✓ ✗ and the Slovenian letters VTK's own fonts lack


def _add_markers(plotter, markers: list[Marker]) -> None:
    """Opaque markers (seen through the translucent envelopes thanks to depth peeling), each
    with its label."""
    renderer = plotter.renderer
    old = getattr(renderer, "_aws_label_layout", None)
    if old is not None:  # clear() keeps observers: the last scene's layout must go
        renderer.RemoveObserver(old)
        renderer._aws_label_layout = None
    if not markers:
        return
    labels = []
    for marker in markers:
        _add_surface(plotter, marker.mesh, marker.reached, color=marker.colour, ambient=0.45,
                     diffuse=0.75, specular=0.4, name=f"target-{marker.name}")
        actor = _label_actor(marker)
        plotter.add_actor(actor, name=f"target-label-{marker.name}", reset_camera=False,
                          pickable=False)
        labels.append((marker, actor))
    renderer._aws_label_layout = renderer.AddObserver("StartEvent",
                                                      _LabelLayout(renderer, labels))


LABEL_GAP_PX = (11, 9)
"""A label's near edge this far right (or left) of its marker's centre, its middle this far
above (or below) it."""
MARKER_PX = 7  # half the room a marker takes on screen, kept free of labels


@functools.cache
def _label_font() -> str:
    return str(resource("fonts", LABEL_FONT))  # resolving the path took ms of the GUI thread


def _label_actor(marker: Marker):
    """A 2-D text drawn over the scene beside the marker: its position is a display offset
    from a world point, so the label follows the marker and is never hidden by a surface."""
    from vtkmodules.vtkRenderingCore import vtkCoordinate, vtkTextActor

    anchor = vtkCoordinate()
    anchor.SetCoordinateSystemToWorld()
    anchor.SetValue(*(float(v) for v in marker.point))
    actor = vtkTextActor()
    actor.SetInput(marker.label)
    position = actor.GetPositionCoordinate()
    position.SetCoordinateSystemToDisplay()
    position.SetReferenceCoordinate(anchor)
    position.SetValue(*LABEL_GAP_PX)
    prop = actor.GetTextProperty()
    prop.SetFontFamily(4)  # VTK_FONT_FILE
    prop.SetFontFile(_label_font())
    prop.SetFontSize(13)
    prop.SetColor(0.13, 0.13, 0.13)
    prop.SetBackgroundColor(1.0, 1.0, 1.0)
    prop.SetBackgroundOpacity(0.7)
    prop.SetFrame(True)  # in the marker's colour: still there where the marker is hidden
    prop.SetFrameColor(*(int(marker.colour[i:i + 2], 16) / 255 for i in (1, 3, 5)))
    prop.SetFrameWidth(2)
    prop.SetJustificationToLeft()
    prop.SetVerticalJustificationToCentered()
    return actor


class _LabelLayout:
    """Before every render: each label goes beside its marker (right above, right below,
    left above, left below, the first free place), top to bottom on screen, so that no label
    covers another label or a marker in whatever view the user turned to."""

    def __init__(self, renderer, labels):
        self.renderer, self.labels = renderer, labels

    def _display(self, point) -> tuple[float, float]:
        self.renderer.SetWorldPoint(*(float(v) for v in point), 1.0)
        self.renderer.WorldToDisplay()
        x, y, _ = self.renderer.GetDisplayPoint()
        return x, y

    def __call__(self, *_):
        spots = [(self._display(m.point), actor) for m, actor in self.labels]
        taken = [(x - MARKER_PX, y - MARKER_PX, x + MARKER_PX, y + MARKER_PX)
                 for (x, y), _ in spots]
        gx, gy = LABEL_GAP_PX
        for (x, y), actor in sorted(spots, key=lambda s: -s[0][1]):
            size = [0.0, 0.0]
            actor.GetSize(self.renderer, size)
            w, h = size
            choices = [(right, dy) for right in (True, False) for dy in (gy, -gy)]
            boxes = [(x + gx if right else x - gx - w, y + dy - h / 2,
                      x + gx + w if right else x - gx, y + dy + h / 2)
                     for right, dy in choices]
            pick = next((i for i, b in enumerate(boxes)
                         if not any(_overlap(b, t) for t in taken)), 0)
            right, dy = choices[pick]
            prop = actor.GetTextProperty()
            if right:
                prop.SetJustificationToLeft()
            else:
                prop.SetJustificationToRight()
            actor.GetPositionCoordinate().SetValue(gx if right else -gx, dy)
            taken.append(boxes[pick])


def _overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _view_direction(name: str, side: str) -> tuple[np.ndarray, np.ndarray]:
    """Unit vector from the focus to the camera, and the view-up vector."""
    lateral = -1.0 if side == "left" else 1.0
    dirs = {
        "anterior": ((0, 1, 0), (0, 0, 1)),  # the viewer faces the patient
        "posterior": ((0, -1, 0), (0, 0, 1)),
        "lateral": ((lateral, 0, 0), (0, 0, 1)),  # from the involved side
        "top": ((0, 0, 1), (0, 1, 0)),  # from above, anterior up on the screen
        "reset": ((0.6 * lateral, 1.0, 0.45), (0, 0, 1)),  # front, involved side, above
    }
    if name not in dirs:
        raise ValueError(f"unknown view {name!r}: choose one of {', '.join(VIEWS)}")
    d, up = (np.asarray(v, dtype=float) for v in dirs[name])
    return d / np.linalg.norm(d), up


def set_view(plotter, name: str, side: str = "left", zoom: float = 1.0) -> None:
    """Point the camera for a standard view ("anterior", "posterior", "lateral" from the
    involved `side`, "top", or "reset") and fit everything shown.

    reset_camera fits the bounding box's sphere, which for these round shapes leaves a wide
    margin (the box's diagonal is about 1.7 times the workspace's width); an interactive
    view may zoom in (the user can zoom out again), a report image keeps everything.
    Nothing is rendered here (pyvista would render after the camera moves and again after
    the fit): the caller renders once.
    """
    direction, up = _view_direction(name, side)
    bounds = np.array(plotter.bounds).reshape(3, 2)
    focus = bounds.mean(axis=1)
    distance = max(float(np.linalg.norm(bounds[:, 1] - bounds[:, 0])), 1.0) * 2
    suppressed = plotter.suppress_rendering
    plotter.suppress_rendering = True
    try:
        plotter.camera_position = [tuple(focus + distance * direction), tuple(focus),
                                   tuple(up)]
        plotter.reset_camera()
        if zoom != 1.0:
            plotter.camera.zoom(zoom)
    finally:
        plotter.suppress_rendering = suppressed


def render_png(scene: Scene, path, size: tuple[int, int] = (800, 600),
               view: str = "anterior", built: Built | None = None,
               supersample: int = 2) -> Path:
    """Render the scene off screen on its solid background and write a PNG; returns the path.

    supersample: render this many times larger and scale down, for smooth edges (the work
    grows with its square; a caller that scales down itself may pass 1).
    """
    return render_pngs(scene, {view: path}, size, built, supersample)[view]


def render_pixels(plotter) -> np.ndarray:
    """Render once and read the pixels (rows top to bottom, RGB). pyvista's screenshot
    renders twice the first time (its first render, then its image filter's): with depth
    peeling on a software renderer each render of a report picture costs about a second."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    plotter.ren_win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(plotter.ren_win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    image = grab.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)
    return np.ascontiguousarray(pixels[::-1, :, :3])


def render_pngs(scene: Scene, paths: dict, size: tuple[int, int] = (800, 600),
                built: Built | None = None, supersample: int = 2) -> dict[str, Path]:
    """One PNG per view ({view: path}) from one off-screen window: the scene is populated
    and the shaders compiled once for all views."""
    width, height = int(size[0]), int(size[1])
    plotter = pv.Plotter(off_screen=True,
                         window_size=[supersample * width, supersample * height])
    out = {}
    try:
        populate(plotter, scene, built)
        for view, path in paths.items():
            set_view(plotter, view, scene.side)
            image = Image.fromarray(render_pixels(plotter))
            if supersample != 1:
                image = image.resize((width, height), Image.Resampling.LANCZOS)
            out[view] = Path(path)
            image.save(out[view], format="PNG")
    finally:
        plotter.close()
    return out
