import math
import numpy as np
f = np.float32
nu, nv = 5, 3
cols = [[] for _ in range(8)]
for iv in range(nv):
    for iu in range(nu):
        u, v = f(iu) / f(nu - 1), f(iv) / f(nv - 1)
        h = [0, 0, 0]; i = 0
        while i < f(1) + u * f(8):
            k = float(f(i) * (v * f(2) + f(1)))
            h[int(k - 3 * math.floor(k / 3))] += 1; i += 1
        a = [float(u * 4), 1, 2, float(v * 3)]; sw = 0
        for i in range(3):
            for j in range(3 - i):
                if a[j] > a[j + 1]:
                    a[j], a[j + 1] = a[j + 1], a[j]; sw += 1
        for c, x in zip(cols, h + a + [sw]): c.append(x)
for c in cols:
    for x in c: print("%.9g" % x)
