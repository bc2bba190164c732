# fraction of each filter's weight above the edge, by numerical integration of
# the weights (the filter shapes of docs/derivatives.md), clamped to [0, 1]
import math
import numpy as np
def cr_w(x):
    a = abs(x)
    return np.where(a < 1, 1.5 * a**3 - 2.5 * a**2 + 1, np.where(a < 2, -0.5 * a**3 + 2.5 * a**2 - 4 * a + 2, 0))
W = {"box": lambda t: np.ones_like(t), "triangle": lambda t: 1 - np.abs(2 * t),
     "catmull-rom": lambda t: cr_w(4 * t), "gaussian": lambda t: np.exp(-2 * (2 * t) ** 2)}
N = 400000
T = (np.arange(N) + 0.5) / N - 0.5          # footprint in units of its width, [-1/2, 1/2]
def fstep(edge, lo, hi, filt):
    if hi == lo: return 1.0 if lo >= edge else 0.0
    x = lo + (T + 0.5) * (hi - lo)
    w = W[filt](T)
    return min(max(float(np.sum(w * (x >= edge)) / np.sum(w)), 0.0), 1.0)
nu = 9
du = 1 / (nu - 1)
U = [i * du for i in range(nu)]
out = []
for filt in ("box", "triangle", "catmull-rom", "gaussian"):
    out += [fstep(0.53, u - du / 2, u + du / 2, filt) for u in U]      # width |Du(u) du| = du
out += [fstep(0.3, u, u + 0.5, "box") for u in U]
out += [fstep(0.53, u - 1.5 * du, u + 1.5 * du, "triangle") for u in U]
for z in out: print("%.9g" % z)
