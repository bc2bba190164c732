import math
nu, nv = 3, 2
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
cols = [[] for _ in range(13)]
for u, v in pts:
    eta = 1.5 + u
    vals = [(0, 0, 1), (0, 0, 0), (0, 0, -math.sqrt(1 - 0.25)), (0, 0, 0), (u, v, 1),
            (u, v, 1),                                   # singular: n unchanged
            (((eta - 1) / (eta + 1)) ** 2,), (1 - ((eta - 1) / (eta + 1)) ** 2,), (1,), (0,),
            (math.dist((u, v, 1), (1, 1, 1)),),
            (math.hypot(max(u - 0.5, 0), v),), (0,)]
    for c, x in zip(cols, vals): c.append(x)
for c in cols:
    for r in c: print(" ".join("%.9g" % x for x in r))
