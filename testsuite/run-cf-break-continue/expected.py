import numpy as np
nu, nv = 4, 4
f = np.float32
pts = [(f(iu) / f(nu - 1), f(iv) / f(nv - 1)) for iv in range(nv) for iu in range(nu)]
S, L, W = [], [], []
for u, v in pts:
    s, last = 0, -1
    for i in range(20):
        if i % 3 == 1:
            continue
        if i > v * f(12):
            break
        s += i; last = i
    w = 0; i = 0
    while i < 10:
        i += 1
        if i < u * f(10):
            continue
        w += 1
    S.append(s); L.append(last); W.append(w)
for x in S + L + W:
    print("%.9g" % x)
