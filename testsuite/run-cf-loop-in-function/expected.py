import numpy as np
f = np.float32
def steps(x, tr):
    n = 0
    while x > 1:
        if x % 2 == 1 and x > 50:
            tr[0] += 1000
            return -n
        x = x / 2 if x % 2 == 0 else 3 * x + 1
        n += 1
        if n >= 12: break
    tr[0] += 1
    return n
nu, nv = 11, 3
R, T, TOT = [], [], []
for iv in range(nv):
    for iu in range(nu):
        u, v = f(iu) / f(nu - 1), f(iv) / f(nv - 1)
        start = int(np.floor(u * f(30))) + 1
        tr = [0]; r = -5
        if v > 0.4: r = steps(start, tr)
        tot = 0; k = 0
        while k < f(2) + v * f(2):
            tot += steps(start + k, tr); k += 1
        R.append(r); T.append(tr[0]); TOT.append(tot)
for x in R + T + TOT: print("%.9g" % x)
