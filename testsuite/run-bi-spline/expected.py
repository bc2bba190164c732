# spline from the reference in spline_reference.py.
import os, sys
sys.path.insert(0, os.environ["TESTSUITE"])
from spline_reference import spline
import numpy as np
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
