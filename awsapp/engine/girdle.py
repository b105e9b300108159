"""Where the model puts the shoulder: the glenohumeral centre the girdle carries.

For drawing the shoulder complex in the 3-D view exactly where the computation has it
(2007 eq. 2.1 with eqs. A.4-A.7), in plain Python over the compiled definitions.
"""

from __future__ import annotations

import numpy as np

from .inputs import ArmInputs
from .limits import girdle_shoulder, humeral_elevation
from .settings import Settings
from .volume import parameter_vector


def glenohumeral_centre(inputs: ArmInputs, settings: Settings, a: float,
                        f: float) -> np.ndarray:
    """The glenohumeral centre (cm, engine frame, on the patient's side) for abduction a
    and flexion f (degrees).

    The girdle follows the humeral elevation φ of eq. A.4, a function of A and F alone
    (negative through retroflexion), and sits in the middle of its ranges (eqs. A.6-A.7),
    shortened by eq. A.5: the position the shoulder complex takes under girdle "middle"
    (under "sweep"/"extremes" it is the middle of the positions swept). The rotation never
    moves it. Models without a girdle return the fixed shoulder (∓dSG, 0, 0).
    """
    P = parameter_vector(inputs, settings)
    centre = np.array(girdle_shoulder(P, humeral_elevation(a, f), 0.5, 0.5))
    if inputs.side == "right":
        centre[0] = -centre[0]
    return centre
