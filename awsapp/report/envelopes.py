"""The visits as small multiples: one 3-D panel per visit, the reference arm's workspace as a
thin outline around it, the same camera and scale in every panel (as the 2007 paper's Fig. 3
shows its patient's visits side by side), and one panel of the newest visit against the
reference with the deficit coloured. Rendered offscreen by awsapp.envelope on white.

Four translucent envelopes in one picture blended into one grey shape; one opaque envelope
per panel reads at a glance, and the outline says how far the healthy arm reaches. The camera
is fitted once to everything any panel shows and the crop is one box for all panels, so a
larger workspace is larger on paper.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from PIL import Image

PRINT_DPI = 200
"""As the pictures were before: sharp enough for shapes 4-6 cm wide on paper."""
PEELS = 3
"""Only the deficit panel is translucent (one shell over an opaque one): three peels sort
its front and back faces; the visits' panels are opaque and need none."""
VIEW = "reset"
"""From the front, the involved side and above (envelope.scene.set_view): one view shows
the shape's three extents, as the paper's figure does."""
OUTLINE_WIDTH = 1.6  # px at PRINT_DPI: a thin line on paper
OVERSCAN = 1.6
MARGIN = 0.03  # white border kept around the drawing, as a share of the frame
DEFICIT_OPACITY = 0.45


@dataclass
class Panel:
    """One picture: envelopes (label, result or mesh, colour, opacity) and the outline."""

    caption: str
    colour: str  # the caption's colour
    shapes: list[tuple[object, str, float]] = field(default_factory=list)  # (mesh, colour, a)
    outline: object | None = None  # mesh drawn as its silhouette only
    outline_colour: str = "#7F7F7F"


def _mesh(result):
    from awsapp.envelope.mesh import result_mesh
    from awsapp.envelope.scene import shaded

    return shaded(result_mesh(result, smooth=True))


def visit_panels(rows: list[tuple[str, str, object]], reference,
                 reference_colour: str) -> list[Panel]:
    """One panel per (caption, colour, result), each with the reference's outline (None:
    no outline)."""
    outline = _mesh(reference) if reference is not None else None
    return [Panel(caption, colour, [(_mesh(result), colour, 1.0)], outline, reference_colour)
            for caption, colour, result in rows]


def deficit_panel(caption: str, involved_mesh, parts: dict) -> Panel:
    """The newest visit (opaque, `involved_mesh`) inside the deficit (translucent): what
    the reference reaches and the visit does not; what only the visit reaches on top.
    `parts`: envelope.compare.overlap_and_deficit of the two."""
    from awsapp.envelope.scene import PART_COLOURS, shaded

    shapes = [(involved_mesh, PART_COLOURS["involved"], 1.0)]
    if parts["deficit_mesh"].n_points:
        shapes.append((shaded(parts["deficit_mesh"]), PART_COLOURS["deficit"], DEFICIT_OPACITY))
    if parts["excess_mesh"].n_points:
        shapes.append((shaded(parts["excess_mesh"]), PART_COLOURS["excess"], 1.0))
    return Panel(caption, PART_COLOURS["involved"], shapes)


def render_panels(panels: list[Panel], body_result, folder: Path,
                  size_pt: tuple[float, float]) -> list[Path]:
    """One PNG per panel, exactly `size_pt` at PRINT_DPI, from one off-screen window: the
    body of `body_result`'s height, one camera for all, one crop box for all."""
    import pyvista as pv

    from awsapp.envelope.body import body_meshes
    from awsapp.envelope.scene import BODY_COLOUR, set_view, shaded

    size_px = tuple(int(round(v / 72 * PRINT_DPI)) for v in size_pt)
    big = tuple(int(round(v * OVERSCAN)) for v in size_px)
    body = {name: shaded(mesh, split_sharp_edges=True) for name, mesh in
            body_meshes(body_result.inputs.height_cm, body_result.settings.body).items()}
    plotter = pv.Plotter(off_screen=True, window_size=list(big))
    raw = []
    try:
        plotter.ren_win.SetMultiSamples(0)  # depth peeling needs it off (envelope.scene)
        plotter.set_background("white")
        plotter.enable_lightkit()
        # the camera: fitted once to everything any panel shows
        for panel in panels:
            for mesh in [m for m, _c, _a in panel.shapes] + [panel.outline]:
                if mesh is not None and mesh.n_points:
                    plotter.add_mesh(mesh, opacity=0.0, reset_camera=False)
        for mesh in body.values():
            plotter.add_mesh(mesh, opacity=0.0, reset_camera=False)
        set_view(plotter, VIEW, body_result.inputs.side)
        camera = plotter.camera_position
        for panel in panels:
            plotter.clear_actors()
            translucent = any(a < 1 for _m, _c, a in panel.shapes)
            if translucent:
                plotter.enable_depth_peeling(number_of_peels=PEELS, occlusion_ratio=0.0)
            else:
                plotter.disable_depth_peeling()
            for mesh in body.values():
                plotter.add_mesh(mesh, color=BODY_COLOUR, specular=0.2, smooth_shading=False,
                                 interpolation="phong", reset_camera=False)
            for mesh, colour, opacity in panel.shapes:
                if mesh.n_points:
                    plotter.add_mesh(mesh, color=colour, opacity=opacity, specular=0.3,
                                     smooth_shading=False, interpolation="phong",
                                     reset_camera=False)
            if panel.outline is not None and panel.outline.n_points:
                plotter.add_silhouette(panel.outline, color=panel.outline_colour,
                                       line_width=OUTLINE_WIDTH * OVERSCAN)
            plotter.camera_position = camera
            raw.append(_pixels(plotter))
    finally:
        plotter.close()
    crop = _common_crop([_drawn_box(p) for p in raw], size_px, big)
    out = []
    for i, pixels in enumerate(raw):
        path = folder / f"panel-{i}.png"
        Image.fromarray(pixels).crop(crop).resize(size_px, Image.LANCZOS).save(path)
        out.append(path)
    return out


def _pixels(plotter) -> np.ndarray:
    from awsapp.envelope.scene import render_pixels

    return render_pixels(plotter)


def _drawn_box(pixels: np.ndarray) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) of everything not white; the whole image if blank."""
    drawn = (pixels < 248).any(axis=2)
    if not drawn.any():
        return 0, 0, pixels.shape[1], pixels.shape[0]
    rows, cols = np.flatnonzero(drawn.any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    return int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1


def _common_crop(boxes, size_px, big) -> tuple[int, int, int, int]:
    """One frame-shaped crop around everything drawn in any panel, kept inside the image:
    the same box in every panel keeps one scale and one position."""
    l = min(b[0] for b in boxes)
    t = min(b[1] for b in boxes)
    r = max(b[2] for b in boxes)
    b = max(b[3] for b in boxes)
    w, h = size_px
    scale = max((r - l) / w, (b - t) / h) / (1 - 2 * MARGIN)
    scale = min(max(scale, 0.25), big[0] / w, big[1] / h)
    cw, ch = w * scale, h * scale
    cx, cy = (l + r) / 2, (t + b) / 2
    left = min(max(cx - cw / 2, 0), big[0] - cw)
    top = min(max(cy - ch / 2, 0), big[1] - ch)
    return int(round(left)), int(round(top)), int(round(left + cw)), int(round(top + ch))
