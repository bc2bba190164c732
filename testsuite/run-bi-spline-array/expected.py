import math
import numpy as np
BASES = {
    "catmull-rom": (np.array([[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]]) / 2.0, 1),
    "bspline": (np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]) / 6.0, 1),
}
def spline(basis, x, knots):
    M, step = BASES[basis]
    knots = np.array(knots, float)
    nseg = (len(knots) - 4) // step + 1
    x = min(max(x, 0.0), 1.0)
    s = x * nseg
    seg = min(int(math.floor(s)), nseg - 1)
    t = s - seg
    return np.array([t ** 3, t * t, t, 1.0]) @ M @ knots[seg * step: seg * step + 4]
X = [iu / 8 for iu in range(9)]
K = [0, 1, 4, 2, 8, 3]
C = np.array([(0, 1, 2), (1, 0, 0), (0, 1, 0), (3, 2, 1)], float)
for c in ([spline("catmull-rom", x, K) for x in X], [spline("bspline", x, K) for x in X],
          [spline("catmull-rom", 2 - x * 3, K) for x in X]):
    for val in c:
        print("%.9g" % val)
for x in X:
    print(" ".join("%.9g" % spline("catmull-rom", x, C[:, i]) for i in range(3)))
