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
nu = 17
X = [iu / (nu - 1) for iu in range(nu)]
F7 = [1, 3, 2, 5, 4, 0, 2]
K = [0, 1, 4, 2, 8, 3]
CC = np.array([(0, 1, 2), (1, 0, 0), (0, 1, 0), (0, 0, 1), (3, 2, 1)], float)
CB = np.array([(0, 0, 0), (1, 2, 3), (2, 0, 1), (4, 4, 4)], float)
cols = [
    [spline("catmull-rom", x, F7) for x in X],
    [spline("bspline", x, F7) for x in X],
    [spline("bezier", x, F7) for x in X],
    [spline("hermite", x, [1, 3, 2, -1, 4, 0.5]) for x in X],
    [spline("linear", x, F7) for x in X],
    [spline("catmull-rom", x * 3 - 1, F7) for x in X],
]
for c in cols:
    for val in c:
        print("%.9g" % val)
for knots, basis in ((CC, "catmull-rom"), (CB, "bezier")):
    for x in X:
        print(" ".join("%.9g" % spline(basis, x, knots[:, i]) for i in range(3)))
