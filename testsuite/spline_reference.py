"""The RI 3.2 spline bases in double precision, an independent reference
for the testsuite's spline cases: spline(basis, x, knots) for one
component, knots a list of floats."""
import math
import numpy as np

BASES = {  # basis matrix, step
    "catmull-rom": (np.array([[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]]) / 2.0, 1),
    "bspline": (np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]) / 6.0, 1),
    "bezier": (np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]], float), 3),
    "hermite": (np.array([[2, 1, -2, 1], [-3, -2, 3, -1], [0, 1, 0, 0], [1, 0, 0, 0]], float), 2),
    "linear": (np.array([[0, 0, 0, 0], [0, 0, 0, 0], [0, -1, 1, 0], [0, 1, 0, 0]], float), 1),
}
def spline(basis, x, knots):
    M, step = BASES[basis]
    knots = np.array(knots, float)
    nseg = (len(knots) - 4) // step + 1
    x = min(max(x, 0.0), 1.0)
    s = x * nseg
    seg = min(int(math.floor(s)), nseg - 1)
    t = s - seg
    ctl = knots[seg * step: seg * step + 4]
    return np.array([t ** 3, t * t, t, 1.0]) @ M @ ctl
