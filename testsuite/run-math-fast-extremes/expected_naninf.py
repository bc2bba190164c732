import math
inf, nan = math.inf, math.nan
cols = [[inf] * 3, [nan] * 3, [0, nan, inf], [-math.pi / 2] * 3, [inf] * 3, [0] * 3, [inf] * 3,
        [inf] * 3, [nan] * 3, [inf] * 3, [1] * 3, [nan] * 3, [1] * 3, [nan] * 3, [nan] * 3,
        [nan] * 3, [nan] * 3, [0] * 3]
for c in cols:
    for v in c: print("%.9g" % v)
