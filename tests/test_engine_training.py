"""Which motion to train: gains of 10° more of each limit, against the engine."""

import threading
from functools import partial

import pytest

from awsapp.engine.inputs import ANGLE_FIELDS
from awsapp.engine.settings import Settings
from awsapp.engine.training import LABELS, estimate_settings, training_gains
from awsapp.engine.volume import Cancelled
from awsapp.engine.workspace import compute
from tests.helpers import TABLE_1, arm, sheet

UNCACHED = partial(compute, cache=None)  # module-scoped work must not touch any cache folder


@pytest.fixture(scope="module")
def visit1():
    """The demo's first visit (Table 1 row 1, left, H 180) and its progress reports, with
    the computations two at a time, and the threads the reports came from."""
    reports, threads = [], set()

    def progress(fraction):
        reports.append(fraction)
        threads.add(threading.get_ident())

    gains = training_gains(arm("W_L1"), progress=progress, compute_fn=UNCACHED, workers=2)
    return gains, reports, threads


@pytest.mark.slow(cpu_s=27)
def test_one_gain_per_limit_ranked_largest_first(visit1):
    gains = visit1[0]
    assert sorted(g.field for g in gains) == sorted(LABELS)
    values = [g.gain_dm3 for g in gains]
    assert values == sorted(values, reverse=True)
    assert all(g.gain_dm3 >= 0 and g.error_dm3 > 0 for g in gains)
    assert all(g.to_deg - g.from_deg == 10 for g in gains)


def test_flexion_or_abduction_clearly_helps_the_first_visit(visit1):
    gains = {g.field: g for g in visit1[0]}
    assert max(gains["flexion"].gain_dm3, gains["abduction"].gain_dm3) > 5
    top = visit1[0][0]
    assert top.text == f"+{top.gain_dm3:.0f} dm³ for 10° more {top.label}"


def test_gain_within_the_error_is_no_measurable_gain(visit1):
    for g in visit1[0]:
        if g.gain_dm3 == 0:
            assert g.text.startswith("no measurable gain for 10° more")
        else:
            assert g.gain_dm3 > g.error_dm3


def test_progress_is_monotone_and_ends_at_one(visit1):
    reports = visit1[1]
    assert reports == sorted(reports) and reports[-1] == 1.0 and 0 < reports[0] < 1
    assert len(reports) > 9  # within the computations too, not only after each one


def test_progress_comes_from_the_calling_thread_only(visit1):
    assert visit1[2] == {threading.get_ident()}


@pytest.mark.slow(cpu_s=27)
def test_two_at_a_time_gives_exactly_the_serial_answer(visit1):
    serial = training_gains(arm("W_L1"), compute_fn=UNCACHED, workers=1)
    assert serial == visit1[0]


def test_cancel_from_another_thread_stops_every_computation_promptly():
    """Promptly in work, not in seconds (CI shares its machine): once cancel is asked, no
    computation begun after it returns a result, and of those running at that moment only
    the ones already in their last chunk may (at most one per worker); the rest end in
    Cancelled within their next chunk, and no training thread is left."""
    stop = threading.Event()
    started = threading.Event()
    outcome = {}
    returned = []  # (cancel asked when it began, cancel asked when it returned)

    def progress(fraction):
        if fraction > 0.05:
            started.set()

    def counted(*args, **kwargs):
        begun = stop.is_set()
        result = UNCACHED(*args, **kwargs)
        returned.append((begun, stop.is_set()))
        return result

    def work():
        try:
            training_gains(arm((110, 50, 95, 10, 40, 60)), progress=progress, cancel=stop,
                           compute_fn=counted, workers=2)
        except Cancelled:
            outcome["cancelled"] = True

    worker = threading.Thread(target=work)
    worker.start()
    assert started.wait(600)
    stop.set()
    worker.join(600)
    assert not worker.is_alive() and "cancelled" in outcome
    assert not any(begun for begun, _ in returned)
    assert sum(1 for _, after in returned if after) <= 2
    assert not [t for t in threading.enumerate() if t.name.startswith("aws-training")]


def test_limit_at_the_joint_maximum_gains_nothing_is_not_computed_and_steps_are_clamped():
    calls = []

    def counting(inputs, settings, progress=None, cancel=None):
        calls.append(inputs.rom)
        return UNCACHED(inputs, settings, progress=progress, cancel=cancel)

    rom = dict(zip(("flexion", "retroflexion", "abduction", "adduction", "external_rotation",
                    "internal_rotation"), (180, 90, 180, 90, 135, 130), strict=True))
    gains = {g.field: g for g in training_gains(arm(tuple(rom.values())), compute_fn=counting)}
    flexion = gains["flexion"]
    assert (flexion.from_deg, flexion.to_deg, flexion.gain_dm3) == (180, 180, 0.0)
    assert flexion.text == "flexion is already at its maximum"
    at_max = [g for g in gains.values() if g.to_deg == g.from_deg]
    assert len(at_max) == 5 and all(g.gain_dm3 == 0 and g.error_dm3 == 0 for g in at_max)
    assert len(calls) == 1 + 3  # the visit, internal rotation and the two elbow limits
    assert all(g.gain_dm3 >= 0 for g in gains.values())
    internal = gains["internal_rotation"]
    assert (internal.from_deg, internal.to_deg) == (130, ANGLE_FIELDS["internal_rotation"][1])


def test_cancel_from_progress_raises_cancelled():
    stop = threading.Event()

    def progress(_fraction):
        stop.set()

    with pytest.raises(Cancelled):
        training_gains(arm("W_L2"), progress=progress, cancel=stop, compute_fn=UNCACHED)


@pytest.mark.slow(cpu_s=29)
def test_first_estimates_come_before_the_converged_gains_and_change_nothing_final(visit1):
    """The papers' procedure first (every line marked, the same top limit as the converged
    ranking for the demo's first visit), then one ranking per converged variant, the top
    estimates refined first; the final answer is the one computed without partial answers,
    and the visit's own result can be given instead of computed again."""
    rankings, calls = [], []

    def counting(inputs, settings, progress=None, cancel=None):
        calls.append(settings.method)
        return UNCACHED(inputs, settings, progress=progress, cancel=cancel)

    base = UNCACHED(arm("W_L1"), Settings())
    final = training_gains(arm("W_L1"), compute_fn=counting, base=base,
                           on_partial=rankings.append)
    assert final == visit1[0]
    assert calls == ["paper"] * 9 + ["adaptive"] * 8  # the visit itself was given
    first = rankings[0]
    assert all(g.estimate for g in first)
    assert first[0].field == final[0].field == "retroflexion"
    assert all(g.text.startswith("≈ ") for g in first)
    assert abs(first[0].gain_dm3 - final[0].gain_dm3) < 5
    # one ranking per converged variant but the last (the final answer is the return value)
    assert len(rankings) == 1 + 7
    refined_first = next(g.field for g in rankings[1] if not g.estimate and
                         g.to_deg > g.from_deg)
    assert refined_first in {first[0].field, first[1].field}  # two computed at a time
    converged = [sum(not g.estimate for g in r if g.to_deg > g.from_deg) for r in rankings]
    assert converged == list(range(8))
    assert not any(g.estimate for g in final)


def test_estimate_settings_are_the_papers_procedure_with_the_model_kept():
    settings = Settings(model="shoulder-complex", rel_error=0.01, resolution_deg=2.0)
    rough = estimate_settings(settings)
    assert (rough.method, rough.resolution_deg, rough.rel_error) == ("paper", 5.0, 0.10)
    assert (rough.model, rough.rotation_order, rough.girdle) == \
        ("shoulder-complex", settings.rotation_order, settings.girdle)


def _fake_compute(inputs, settings, progress=None, cancel=None):
    """A workspace whose volume is the sum of the arm's limits (dm³), ± 0.5: instant, and
    every limit's gain is exactly its step."""
    from types import SimpleNamespace

    return SimpleNamespace(volume_dm3=sum(vars(inputs.rom).values()), error_dm3=0.5)


def test_only_the_given_limits_are_computed_and_ranked():
    from awsapp.engine.training import measured_limits

    calls = []

    def counting(inputs, settings, **kwargs):
        calls.append(inputs)
        return _fake_compute(inputs, settings)

    row = {**sheet(TABLE_1["W_L1"]), "elbow_flexion": None, "elbow_extension": " "}
    limits = measured_limits(row)
    assert limits == tuple(LABELS)[:6]  # an empty elbow was not measured
    gains = training_gains(arm("W_L1"), compute_fn=counting, workers=1, limits=limits)
    assert [g.field for g in gains] == list(limits)  # equal gains keep the sheet's order
    assert all(g.gain_dm3 == 10 for g in gains)
    assert len(calls) == 1 + 6  # the visit and one variant per measured limit
    both = measured_limits({**row, "elbow_flexion": 120, "elbow_extension": "0"})
    assert both == tuple(LABELS)
    with pytest.raises(ValueError, match="no such limit: wrist"):
        training_gains(arm("W_L1"), compute_fn=counting, limits=("wrist",))
