"""The report's measured-reach page: for each chosen visit with measured reach, the measured
outline over the calculated section in the three planes, and the agreement figures
(awsapp.measured.compare), as the 2007 paper set its measured and calculated workspaces
side by side (Fig. 2)."""

from __future__ import annotations

import math
from xml.sax.saxutils import escape

import numpy as np
from reportlab.lib.units import mm
from reportlab.platypus import KeepTogether, Paragraph, Spacer, Table, TableStyle

from awsapp.measured.compare import compare_measured
from awsapp.measured.planes import SECTOR_DEG
from awsapp.measured.record import reach_of

from . import formatting as fmt
from .colours import NORMAL_COLOUR, visit_colour
from .sections import PLANES, anatomical_outlines, section_drawing, section_range
from .styles import grid_table_style
from .summary import Layer, Summary

MEASURED_COLOUR = NORMAL_COLOUR
"""Black: the measured outline stands out over the visit's coloured section."""


def measured_outline(radii: list[float], plane: str, side: str) -> list[np.ndarray]:
    """The measured sectors as one closed polyline (cm from the shoulder), u turned as
    sections.anatomical_outlines turns it (lateral to the right)."""
    if not radii:
        return []
    pts = []
    for k, r in enumerate(radii):
        for a in (k * SECTOR_DEG, (k + 1) * SECTOR_DEG):
            pts.append((r * math.cos(math.radians(a)), r * math.sin(math.radians(a))))
    poly = np.array(pts + pts[:1])
    if plane != "sagittal" and side == "left":
        poly = poly * np.array([-1.0, 1.0])
    return [poly]


def measured_visits(summary: Summary) -> list:
    """The chosen visits that have measured reach and a computed workspace."""
    return [row for row in summary.rows if row.result is not None
            and row.visit.measured is not None and row.index in summary.chosen]


def measured_blocks(summary: Summary, width: float, st: dict, s: dict) -> list:
    """One block per measured visit: heading, the three planes, the figures."""
    out = []
    for row in measured_visits(summary):
        record = row.visit.measured
        data = compare_measured(reach_of(record), row.result)
        out.append(KeepTogether(_block(row, record, data, width, st, s)))
    return out


def _block(row, record: dict, data: dict, width: float, st: dict, s: dict) -> list:
    side = row.result.inputs.side
    calc = Layer(s["measured_model"].format(visit=row.label), visit_colour(row.index),
                 row.result)
    meas = Layer(s["measured_label"], MEASURED_COLOUR, row.result)
    outlines = {plane: anatomical_outlines([calc], plane)
                + [measured_outline(data["planes"][plane]["measured_radii_cm"], plane, side)]
                for plane in PLANES}
    half = section_range(outlines)
    gap = 3 * mm
    size = (width - 2 * gap) / 3
    panels = [section_drawing([calc, meas], outlines[p], p, size, half, s) for p in PLANES]
    grid = Table([panels], colWidths=[size + gap] * 2 + [size])
    grid.setStyle(TableStyle([("LEFTPADDING", (0, 0), (-1, -1), 0),
                              ("RIGHTPADDING", (0, 0), (-1, -1), 0)]))
    pct = lambda v: fmt.number(100 * v, 0, s) + " %"  # noqa: E731
    figures = [
        [s["measured_points"], s["measured_points_value"].format(
            points=data["points"], frames=data["frames"])],
        [s["measured_inside"], pct(data["inside_share"])],
        [s["measured_coverage"].format(distance=fmt.number(data["coverage_distance_cm"], 1, s)),
         pct(data["coverage"])],
        [s["measured_rsa"], s["measured_rsa_value"].format(
            measured=fmt.number(data["rsa_measured"]["total"], 2, s),
            model=fmt.number(data["rsa_model"]["total"], 2, s))],
    ]
    for plane in PLANES:
        p = data["planes"][plane]
        if p["dice"] is None:
            figures.append([s[plane], s["measured_no_points"]])
            continue
        words = " ".join(s["direction_words"][w] for w in p["gap_direction"].split("-"))
        figures.append([s[plane], s["measured_plane_value"].format(
            dice=fmt.number(p["dice"], 2, s), gap=fmt.number(p["largest_gap_cm"], 1, s),
            direction=words, kind=s["gap_kinds"][p["gap_kind"]])])
    cells = [[s["measured_col_figure"], s["measured_col_value"]]]
    cells += [[Paragraph(escape(a), st["cell"]), Paragraph(escape(b), st["cell"])]
              for a, b in figures]  # the long labels wrap in their cells
    table = Table(cells, colWidths=[0.42 * width, 0.58 * width])
    table.setStyle(TableStyle(grid_table_style(1, len(figures))))
    source = s["measured_source"].format(file=record["file"], sha=record["sha256"][:12])
    return [Paragraph(s["measured_heading"].format(visit=row.label), st["h2"]),
            Paragraph(escape(source), st["small"]), Spacer(1, 1.5 * mm), grid,
            Spacer(1, 1.5 * mm), table, Spacer(1, 1 * mm),
            Paragraph(s["measured_note"], st["small"])]

