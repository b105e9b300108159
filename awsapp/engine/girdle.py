"""Where the model puts the shoulder: the glenohumeral centre the girdle carries.

For drawing the shoulder complex in the 3-D view exactly where the computation has it
(2007 eq. 2.1 with eqs. A.4-A.7), in plain Python over the compiled definitions.
"""

from __future__ import annotations

import numpy as np

from .forward import pose_elevation
from .inputs import ArmInputs
from .limits import girdle_shoulder
from .settings import Settings
from .volume import parameter_vector


def glenohumeral_centre(inputs: ArmInputs, settings: Settings, a: float, f: float,
                        r: float = 0.0) -> np.ndarray:
    """The glenohumeral centre (cm, engine frame, on the patient's side) for abduction a,
    flexion f and rotation r (degrees).

    The girdle follows the humeral elevation φ of that humerus (eq. A.4) and sits in the
    middle of its ranges (eqs. A.6-A.7), shortened by eq. A.5: the position the shoulder
    complex takes under girdle "middle" (under "sweep"/"extremes" it is the middle of the
    positions swept). The rotation matters only in the 2004 order RR RA RF, where it turns
    the humerus. Models without a girdle return the fixed shoulder (∓dSG, 0, 0).
    """
    P = parameter_vector(inputs, settings)
    centre = np.array(girdle_shoulder(P, pose_elevation(P, a, f, r), 0.5, 0.5))
    if inputs.side == "right":
        centre[0] = -centre[0]
    return centre
