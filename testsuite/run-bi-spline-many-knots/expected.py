# spline with 40 knots from the reference in spline_reference.py.
import os, sys
sys.path.insert(0, os.environ["TESTSUITE"])
from spline_reference import spline
import numpy as np
nu = 41
# u as the shader sees it: the float nearest iu/40
X = [float(np.float32(iu / (nu - 1))) for iu in range(nu)]
K = [3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8, 9, 7, 9, 3, 2, 3, 8, 4,
     6, 2, 6, 4, 3, 3, 8, 3, 2, 7, 9, 5, 0, 2, 8, 8, 4, 1, 9, 7]
for basis in ("catmull-rom", "linear"):
    for x in X:
        print("%.9g" % spline(basis, x, K))
