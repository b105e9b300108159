"""The envelope pictures: the chosen visits' workspaces and the mirrored healthy arm around
the body, rendered offscreen by awsapp.envelope at print resolution on white.

The renderer fits the camera to the scene's bounding sphere, which leaves wide white
margins; each view is therefore rendered OVERSCAN times larger and cropped to the printed
frame's proportions around what was drawn, with the same crop size in every view so that
the views share one scale.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from .summary import Layer

PRINT_DPI = 200
"""Enough for soft translucent shapes 8 cm wide (640 px); at 300 dpi with twofold supersampling the
two renders took 70 % of a report's time (11 s each on a loaded laptop)."""
PEELS = 4
"""Depth peels of a printed view: the nearest four translucent surfaces are sorted exactly,
the rest blended; side by side with six or ten peels the demo's pictures looked the same,
at two thirds of the render time."""
VIEWS = ("anterior", "posterior")
HEALTHY_OPACITY = 0.15  # the healthy arm is the backdrop the visits are read against
VISITS_OPACITY = 0.55
"""Combined opacity of all visit shells together: each gets 1 - (1 - 0.55)^(1/n), so that
one visit is clearly visible and twelve nested ones do not turn into an opaque lump."""
OVERSCAN = 1.6
MARGIN = 0.04  # white border kept around the drawing, as a share of the frame


def render_views(layers: list[Layer], folder: Path, size_pt: tuple[float, float],
                 healthy_first: bool, views=VIEWS) -> dict[str, Path]:
    """One PNG per view, exactly the frame `size_pt` it is printed in, at PRINT_DPI. The
    legend is the report's own (shared with the cross-sections), so the scene has none."""
    from awsapp.envelope.scene import Layer as SceneLayer
    from awsapp.envelope.scene import Scene, build, render_pngs

    visits = len(layers) - (1 if healthy_first else 0)
    visit_opacity = 1 - (1 - VISITS_OPACITY) ** (1 / max(visits, 1))
    scene = Scene(layers=[SceneLayer(label=layer.label, result=layer.result, colour=layer.colour,
                                     opacity=HEALTHY_OPACITY if healthy_first and i == 0
                                     else visit_opacity)
                          for i, layer in enumerate(layers)],
                  show_body=True, background="white", legend=False, peels=PEELS)
    built = build(scene)  # mesh once, render every view from the same meshes
    size_px = tuple(int(round(v / 72 * PRINT_DPI)) for v in size_pt)
    big = tuple(int(round(v * OVERSCAN)) for v in size_px)
    # the crop below scales the overscanned render down: that smooths the edges already
    pngs = render_pngs(scene, {view: folder / f"raw-{view}.png" for view in views}, size=big,
                       built=built, supersample=1)
    raw = {view: np.asarray(Image.open(path).convert("RGB")) for view, path in pngs.items()}
    boxes = {view: _drawn_box(pixels) for view, pixels in raw.items()}
    scale = _crop_scale(boxes.values(), size_px, big)
    out = {}
    for view, pixels in raw.items():
        crop = _crop(boxes[view], scale, size_px, big)
        path = folder / f"envelope-{view}.png"
        Image.fromarray(pixels).crop(crop).resize(size_px, Image.LANCZOS).save(path)
        out[view] = path
    return out


def _drawn_box(pixels: np.ndarray) -> tuple[int, int, int, int]:
    """(left, top, right, bottom) of everything not white; the whole image if blank."""
    drawn = (pixels < 248).any(axis=2)
    if not drawn.any():
        return 0, 0, pixels.shape[1], pixels.shape[0]
    rows, cols = np.flatnonzero(drawn.any(axis=1)), np.flatnonzero(drawn.any(axis=0))
    return int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1


def _crop_scale(boxes, size_px, big) -> float:
    """Crop width over frame width: the largest drawing plus margins must fit, at most the
    whole rendered image."""
    w, h = size_px
    need = max(max((r - l) / w, (b - t) / h) for l, t, r, b in boxes) / (1 - 2 * MARGIN)
    return min(max(need, 0.25), big[0] / w, big[1] / h)


def _crop(box, scale, size_px, big) -> tuple[int, int, int, int]:
    """The frame-shaped crop of `scale` x the frame, centred on the drawing, kept inside."""
    cw, ch = size_px[0] * scale, size_px[1] * scale
    cx, cy = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2
    left = min(max(cx - cw / 2, 0), big[0] - cw)
    top = min(max(cy - ch / 2, 0), big[1] - ch)
    return int(round(left)), int(round(top)), int(round(left + cw)), int(round(top + ch))
