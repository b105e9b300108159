"""The engine's public entry point: `compute(inputs, settings, progress, cancel)`.

Made for worker threads: progress is a plain callable given fractions 0..1 (monotone,
ending at 1), cancel is a callable or a threading.Event polled between chunks of work
(well under 100 ms apart); the kernels release the GIL. The result holds plain arrays,
never widgets, and is cached by (inputs, settings, engine version).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .cache import DEFAULT_CACHE, ENGINE_VERSION, ResultCache, result_key
from .indices import compute_indices, cross_sections
from .inputs import ArmInputs
from .settings import Settings
from .volume import Cancelled, Occupancy, compute_volume

__all__ = ["compute", "WorkspaceResult", "Cancelled", "ENGINE_VERSION"]


@dataclass
class WorkspaceResult:
    """One arm's workspace: the volume with its error, the grid, points and indices.

    Geometry is in cm in the sternum frame (x medial-lateral, +x towards the body's left...
    right shoulder at +x, left at -x; y anterior; z up), already on the patient's side.
    """

    inputs: ArmInputs
    settings: Settings
    volume_dm3: float
    error_dm3: float
    method: str
    converged: bool
    levels: list[dict]
    occupancy: Occupancy
    points: np.ndarray
    shoulder_cm: np.ndarray
    elapsed_s: float
    notes: list[str] = field(default_factory=list)
    from_cache: bool = False

    @cached_property
    def indices(self) -> dict:
        """`compute_indices` of this workspace, on first use: a cohort's normal arm is
        scaled and mirrored for its volume alone, and the window reads no index, while
        the indices of the field of one row cost 1-2 ms (issue 28)."""
        return compute_indices(self.occupancy, self.shoulder_cm, self.inputs.side)

    @property
    def rel_error(self) -> float:
        return self.error_dm3 / self.volume_dm3 if self.volume_dm3 > 0 else 0.0

    def sheet_text(self, label: str = "V") -> str:
        """The result as the sheet writes it: V1 = 190.4 dm³ ± 21.04 dm³ (11 %)."""
        pct = self.rel_error * 100
        return (f"{label} = {self.volume_dm3:.1f} dm³ ± {self.error_dm3:.2f} dm³ "
                f"({pct:.1f} %)" if pct < 1 else
                f"{label} = {self.volume_dm3:.1f} dm³ ± {self.error_dm3:.2f} dm³ ({pct:.0f} %)")

    def sections(self) -> dict:
        return cross_sections(self.occupancy, self.shoulder_cm)

    def mirrored(self) -> WorkspaceResult:
        """The same workspace on the other side (the healthy arm shown on the involved side)."""
        occ = _mirror_occupancy(self.occupancy)
        pts = self.points * np.array([-1.0, 1.0, 1.0])
        shoulder = self.shoulder_cm * np.array([-1.0, 1.0, 1.0])
        side = "right" if self.inputs.side == "left" else "left"
        return WorkspaceResult(
            inputs=ArmInputs(self.inputs.height_cm, side, self.inputs.rom, self.inputs.mode,
                             self.inputs.segments_cm),
            settings=self.settings, volume_dm3=self.volume_dm3, error_dm3=self.error_dm3,
            method=self.method, converged=self.converged, levels=self.levels, occupancy=occ,
            points=pts, shoulder_cm=shoulder, elapsed_s=self.elapsed_s, notes=self.notes,
            from_cache=self.from_cache)

    def scaled(self, inputs: ArmInputs) -> WorkspaceResult:
        """This workspace for the same ranges of motion at another height and side.

        Every length of the model is a fraction of the body height H (the segments from
        Winter's fractions, the body from `BodySettings`, the grid from the reach; every
        limit is an angle), so the reachable set at H is the set at H0 scaled by s = H/H0:
        points and the grid scale by s, volumes and their errors by s³, an unbiased estimate
        stays unbiased and its bound (three standard errors) scales with it. Only for
        segments from the height (measured lengths are not proportional to H).
        """
        if self.inputs.segments_cm is not None or inputs.segments_cm is not None:
            raise ValueError("only a workspace with segments from the height scales")
        if (inputs.rom, inputs.mode) != (self.inputs.rom, self.inputs.mode):
            raise ValueError("a workspace scales only to the same ranges of motion")
        own = self if self.inputs.side == "left" else self.mirrored()
        s = inputs.height_cm / own.inputs.height_cm
        occ = Occupancy(own.occupancy.fraction, own.occupancy.origin * s,
                        own.occupancy.cell_cm * s)
        points, shoulder = own.points * s, own.shoulder_cm * s
        cube = s ** 3
        levels = [{**lv, "cell_cm": lv["cell_cm"] * s,
                   **{k: lv[k] * cube for k in ("inner_dm3", "surface_dm3", "volume_dm3")}}
                  for lv in own.levels]
        left = WorkspaceResult(
            inputs=ArmInputs(inputs.height_cm, "left", inputs.rom, inputs.mode, None),
            settings=self.settings, volume_dm3=own.volume_dm3 * cube,
            error_dm3=own.error_dm3 * cube, method=own.method, converged=own.converged,
            levels=levels, occupancy=occ, points=points, shoulder_cm=shoulder,
            elapsed_s=own.elapsed_s, notes=own.notes, from_cache=own.from_cache)
        return left if inputs.side == "left" else left.mirrored()

    def to_json(self) -> dict:
        """Everything but the arrays, for `compute --json`, reports and files."""
        return {
            "volume_dm3": self.volume_dm3,
            "error_dm3": self.error_dm3,
            "rel_error": self.rel_error,
            "model": self.settings.model,
            "method": self.method,
            "converged": self.converged,
            "side": self.inputs.side,
            "height_cm": self.inputs.height_cm,
            "inputs": self.inputs.to_dict(),
            "limits_deg": vars(self.inputs.limits),
            "segments_cm": vars(self.inputs.segments),
            "settings": self.settings.to_dict(),
            "levels": self.levels,
            "indices": self.indices,
            "notes": self.notes,
            "engine_version": ENGINE_VERSION,
            "elapsed_s": self.elapsed_s,
        }


def _mirror_occupancy(occ: Occupancy) -> Occupancy:
    width = occ.fraction.shape[0] * occ.cell_cm
    origin = occ.origin.copy()
    origin[0] = -(occ.origin[0] + width)
    return Occupancy(np.ascontiguousarray(occ.fraction[::-1]), origin, occ.cell_cm)


def _as_cancel(cancel):
    if cancel is None:
        return None
    if hasattr(cancel, "is_set"):
        return cancel.is_set
    return cancel


def workspace_key(inputs: ArmInputs, settings: Settings) -> str:
    """The result cache's key of a workspace. The engine computes every arm as a left arm
    and mirrors a right one when it hands the result back (compute), so the two sides of one
    row share an entry: a cohort's or a clinic's identical rows on opposite sides compute
    once."""
    return result_key({**inputs.to_dict(), "side": "left"}, settings.to_dict())


def compute(inputs: ArmInputs, settings: Settings | None = None, progress=None, cancel=None,
            cache: ResultCache | None = DEFAULT_CACHE, threads: int | None = None
            ) -> WorkspaceResult:
    """Compute (or fetch from the cache) the workspace of one arm.

    Raises Cancelled if cancel() became true; never returns a partial result.
    """
    settings = settings or Settings()
    key = workspace_key(inputs, settings)
    start = time.perf_counter()
    entry = cache.get(key) if cache is not None else None
    from_cache = entry is not None
    if entry is None:
        vol = compute_volume(inputs, settings, progress, _as_cancel(cancel), threads)
        entry = {
            "fraction": vol.occupancy.fraction, "origin": vol.occupancy.origin,
            "points": vol.points.astype(np.float32),
            "meta": {"volume_cm3": float(vol.volume_cm3), "error_cm3": float(vol.error_cm3),
                     "cell_cm": vol.occupancy.cell_cm, "method": vol.method,
                     "converged": bool(vol.converged), "notes": vol.notes,
                     "levels": [{"n": lv.n, "cell_cm": lv.cell_cm,
                                 "inner_dm3": lv.inner_cm3 / 1000,
                                 "surface_dm3": lv.surface_cm3 / 1000,
                                 "volume_dm3": lv.volume_cm3 / 1000, "work": int(lv.work)}
                                for lv in vol.levels],
                     "compute_s": time.perf_counter() - start},
        }
        if cache is not None:
            cache.put(key, entry)
    elif progress:
        progress(1.0)
    meta = entry["meta"]
    occ = Occupancy(np.asarray(entry["fraction"], dtype=np.float32),
                    np.asarray(entry["origin"], dtype=np.float64), float(meta["cell_cm"]))
    points = np.asarray(entry["points"], dtype=np.float64)
    shoulder = np.array([-inputs.segments.shoulder_girdle, 0.0, 0.0])
    if inputs.side == "right":
        occ = _mirror_occupancy(occ)
        points = points * np.array([-1.0, 1.0, 1.0])
        shoulder = -shoulder
    return WorkspaceResult(
        inputs=inputs, settings=settings, volume_dm3=meta["volume_cm3"] / 1000,
        error_dm3=meta["error_cm3"] / 1000, method=meta["method"],
        converged=meta["converged"], levels=meta["levels"], occupancy=occ, points=points,
        shoulder_cm=shoulder, elapsed_s=time.perf_counter() - start, notes=list(meta["notes"]),
        from_cache=from_cache)
