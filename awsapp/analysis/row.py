"""A sheet row's results, each computed one way for every caller: the window's workers
(gui.jobs, gui.training, gui.measured) and `awsapp compute` call these, so a figure in the
window is the figure the CLI prints for the same row and settings.

The volume comes with its bound (WorkspaceResult.error_dm3, the paper's ±), the relative
surface area per quadrant (Kurillo et al., engine.rsa), which daily-living targets the
wrist reaches (engine.targets), the training gains (engine.training: the workspace 10°
more of each limit adds) and the agreement of a measured reach with the workspace
(measured.compare). % of the reference and the deficit: `analysis.relative`.
"""

from __future__ import annotations

from awsapp.engine.cache import DEFAULT_CACHE
from awsapp.engine.inputs import ArmInputs
from awsapp.engine.settings import Settings
from awsapp.engine.training import estimate_settings
from awsapp.engine.workspace import WorkspaceResult, compute, workspace_key


def first_estimate(inputs: ArmInputs, settings: Settings, cancel=None,
                   cache=DEFAULT_CACHE) -> WorkspaceResult | None:
    """The row's volume by the papers' own procedure (`training.estimate_settings`: the
    cube method at 5° and ν = 10 %, the same model and conventions), tens of times quicker
    than the converged one, for the window to show marked "≈" while that one is computed
    (issue 30: a shoulder-complex row took 4-6 s). None when it would tell nothing new:
    the settings are the papers' already, or the converged result is in the cache."""
    rough = estimate_settings(settings)
    if rough == settings or (cache is not None and cache.get(
            workspace_key(inputs, settings)) is not None):
        return None
    # on the calling thread (threads=1): in the engine's shared pool its chunks would queue
    # behind those of the converged computations already running (a model switch: 20 s)
    return compute(inputs, rough, cancel=cancel, cache=cache, threads=1)


def workspace(inputs: ArmInputs, settings: Settings, progress=None, cancel=None,
              cache=DEFAULT_CACHE) -> WorkspaceResult:
    """The row's workspace and its volume with its bound (the cache answers a row seen
    before); raises MemoryBudgetError for settings over the memory budget."""
    return compute(inputs, settings, progress=progress, cancel=cancel, cache=cache)


def surface(inputs: ArmInputs, settings: Settings) -> dict:
    """Total and per-quadrant relative surface area."""
    from awsapp.engine.rsa import relative_surface_area

    return relative_surface_area(inputs, settings)


def targets(inputs: ArmInputs, settings: Settings,
            result: WorkspaceResult | None = None) -> dict[str, bool]:
    """Which targets the wrist reaches; with the row's result, the girdle's workspace is
    not computed again."""
    from awsapp.engine.targets import reachable_targets

    if result is None:
        return reachable_targets(inputs, settings)
    return reachable_targets(inputs, settings, compute_fn=lambda _i, _s: result)


def training(inputs: ArmInputs, settings: Settings, base: WorkspaceResult | None = None,
             progress=None, cancel=None, on_partial=None, limits=None) -> list:
    """The measured limits ranked by the workspace 10° more of each would add (limits:
    those measured, `training.measured_limits`; None: all)."""
    from awsapp.engine.training import training_gains

    return training_gains(inputs, settings, progress=progress, cancel=cancel, base=base,
                          on_partial=on_partial, limits=limits)


def measured_agreement(record: dict, result: WorkspaceResult) -> dict:
    """How a row's measured reach (records.measured_data) agrees with its workspace."""
    from awsapp.measured.compare import compare_measured
    from awsapp.measured.record import reach_of

    return compare_measured(reach_of(record), result)
