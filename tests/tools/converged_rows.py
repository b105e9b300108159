"""The converged volume of each of the papers' rows and the CPU it took, at the default
ν = 10 % and at ν = 1 % (docs/fidelity.md, "Tolerances the tests hold"; docs/model.md,
"Reproducing the 2004 paper"): the 2004 sheet's three visits and healthy arm (simplified
model, 180 cm) and the 2007 table's three rows (shoulder complex, 158 cm), nothing cached.

    PYTHONPATH=. python tests/tools/converged_rows.py
"""

from __future__ import annotations

import time

from awsapp.engine.settings import Settings
from awsapp.engine.workspace import compute
from awsapp.records.demo import demo_patient
from tests.test_engine_shoulder_complex import TABLE_1_2007, patient_2007


def main() -> None:
    patient = demo_patient()
    rows_2004 = [(f"W_L{i + 1}", patient.visit_inputs(v)) for i, v in enumerate(patient.visits)]
    rows_2004.append(("W_R0", patient.visit_inputs(patient.healthy)))
    rows_2007 = [(date, patient_2007(limits)) for date, (limits, _) in TABLE_1_2007.items()]
    for nu in (0.1, 0.01):
        for paper, model, rows in (("2004", "simplified", rows_2004),
                                   ("2007", "shoulder-complex", rows_2007)):
            settings = Settings(model=model, rel_error=nu)
            for name, inputs in rows:
                start = time.process_time()
                result = compute(inputs, settings, cache=None)
                cpu = time.process_time() - start  # clock: not asserted (printed only)
                print(f"{paper} {name:9s} {model} ν = {nu:g}: {result.volume_dm3:7.2f} ± "
                      f"{result.error_dm3:.2f} dm³, {cpu:.2f} s of CPU", flush=True)


if __name__ == "__main__":
    main()
