"""The work done off the GUI thread for one sheet row: the volume by the papers' own
procedure (`estimate_row`, shown marked "≈"), in a lane of its own so that every row's
estimate comes before any row's converged volume (a model switch recomputes them all);
the converged compute and its envelope; then, apart so the row's result is not held back
by it, its relative surface area (RSA).

`compute_row` is a plain task function for `tasks.TaskRunner`: it gets the task state and
returns a `RowOutcome` of arrays and meshes (no widgets, no rendering). The envelope mesh is
built here too, when `awsapp.envelope` is installed, so the GUI thread only draws.
"""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication

from awsapp.analysis.row import first_estimate, surface, workspace
from awsapp.engine.inputs import ArmInputs
from awsapp.engine.settings import Settings
from awsapp.engine.volume import MemoryBudgetError
from awsapp.engine.workspace import WorkspaceResult

from .i18n import number
from .tasks import Refused


@dataclass
class RowOutcome:
    """One row's computed workspace: as computed, as shown (healthy mirrored), its mesh."""

    key: str
    inputs: ArmInputs
    settings: Settings
    result: WorkspaceResult
    shown: WorkspaceResult  # on the involved side: the healthy arm mirrored onto it
    mesh: object | None = None  # pyvista.PolyData: smoothed envelope of `shown`
    cubes: object | None = None  # pyvista.PolyData: its raw cubes


@dataclass
class RowEstimate:
    """A row's first answer (`analysis.row.first_estimate`), for the settings it stands in
    for: shown until the converged `RowOutcome` of the same inputs and settings comes."""

    key: str
    inputs: ArmInputs
    settings: Settings  # the settings of the converged result that follows
    result: WorkspaceResult  # by the papers' procedure


def estimate_row(state, key: str, inputs: ArmInputs, settings: Settings
                 ) -> RowEstimate | None:
    """Task: the row's first estimate, None when its converged result is cached."""
    rough = first_estimate(inputs, settings, cancel=state.cancel_event)
    return None if rough is None else RowEstimate(key, inputs, settings, rough)


def compute_row(state, key: str, inputs: ArmInputs, settings: Settings, mirror: bool
                ) -> RowOutcome:
    """Compute one row's workspace; `mirror` puts the healthy arm onto the involved side.
    Settings over the memory budget are refused before anything large is allocated (the
    check loads the engine's kernels, so it runs here, never on the GUI thread)."""
    try:
        result = workspace(inputs, settings, progress=lambda f: state.set_progress(0.9 * f),
                           cancel=state.cancel_event)
    except MemoryBudgetError as exc:
        raise Refused(QCoreApplication.translate(
            "RowResults", "Not computed: these settings need about {0} GB of memory, more "
            "than the {1} GB allowed; choose a resolution of at least {2}°").format(
                number(exc.need_gb, ".1f"), number(exc.budget_gb, "g"),
                number(exc.resolution_deg, "g"))) from None
    shown = result.mirrored() if mirror else result
    mesh = cubes = None
    if not state.is_interruption_requested():
        from awsapp.envelope.mesh import cube_mesh, result_mesh

        mesh = result_mesh(shown)
        cubes = cube_mesh(shown.occupancy)
    state.set_progress(1.0)
    return RowOutcome(key, inputs, settings, result, shown, mesh, cubes)


def surface_of_row(state, outcome: RowOutcome) -> tuple[RowOutcome, dict]:
    """Task: the row's relative surface area (0.1-0.6 s: the exact test on 20 000 points)."""
    return outcome, surface(outcome.inputs, outcome.settings)


def compare_rows(state, row: RowOutcome, ref: RowOutcome) -> dict:
    """Task: overlap and deficit (dm³) of two rows' workspaces on the involved side."""
    from awsapp.envelope.compare import overlap_and_deficit

    parts = overlap_and_deficit(row.shown, ref.shown)
    return {"row": row, "ref": ref, "overlap_dm3": parts["overlap_dm3"],
            "deficit_dm3": parts["deficit_dm3"], "excess_dm3": parts["excess_dm3"]}
