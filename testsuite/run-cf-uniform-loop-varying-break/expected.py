import numpy as np
f = np.float32
nu, nv = 5, 1
n = 8
pts = [(f(iu) / f(nu - 1), 0.0) for iu in range(nu)]
K, I = [], []
for u, v in pts:
    k = it = 0
    for i in range(n):
        it += 1
        if i >= u * f(6):
            break
        k += 2
    K.append(k); I.append(it)
for x in K + I:
    print("%.9g" % x)
