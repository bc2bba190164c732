import math
import numpy as np
def fres(I, N, eta):
    ci = min(abs(np.dot(I, N)), 1.0)
    st2 = eta * eta * (1 - ci * ci)
    if st2 >= 1:
        return 1.0, 0.0
    ct = math.sqrt(1 - st2)
    rs = (eta * ci - ct) / (eta * ci + ct)
    rp = (ci - eta * ct) / (ci + eta * ct)
    kr = 0.5 * (rs * rs + rp * rp)
    return kr, 1 - kr
def refr(I, N, eta):
    c = np.dot(I, N); k = 1 - eta * eta * (1 - c * c)
    return np.zeros(3) if k < 0 else eta * I - (eta * c + math.sqrt(k)) * N
nu, nv = 5, 3
P = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
N = np.array([0, 0, 1.0])
cols = [[] for _ in range(8)]
for u, v in P:
    I = np.array([u * 3, v - 0.5, -1]); I /= np.linalg.norm(I)
    kr, kt = fres(I, N, 1 / 1.5)
    kr2, kt2 = fres(I, N, 1.5)
    for c, val in zip(cols, ([kr], [kt], [1.0], [1], [kr2], [kt2], I - 2 * np.dot(I, N) * N, refr(I, N, 1 / 1.5))):
        c.append(val)
for c in cols:
    for r in c: print(" ".join("%.9g" % z for z in r))
