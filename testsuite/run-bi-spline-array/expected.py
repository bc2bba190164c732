# spline from the reference in spline_reference.py.
import os, sys
sys.path.insert(0, os.environ["TESTSUITE"])
from spline_reference import spline
import numpy as np
X = [iu / 8 for iu in range(9)]
K = [0, 1, 4, 2, 8, 3]
C = np.array([(0, 1, 2), (1, 0, 0), (0, 1, 0), (3, 2, 1)], float)
for c in ([spline("catmull-rom", x, K) for x in X], [spline("bspline", x, K) for x in X],
          [spline("catmull-rom", 2 - x * 3, K) for x in X]):
    for val in c:
        print("%.9g" % val)
for x in X:
    print(" ".join("%.9g" % spline("catmull-rom", x, C[:, i]) for i in range(3)))
