import math
import numpy as np
def rot(q, ang, p0, p1, is_point=True):
    k = np.array(p1, float) - np.array(p0, float)
    k /= np.linalg.norm(k)
    x = np.array(q, float) - (np.array(p0, float) if is_point else 0)
    r = x * math.cos(ang) + np.cross(k, x) * math.sin(ang) + k * (k @ x) * (1 - math.cos(ang))
    return r + (np.array(p0, float) if is_point else 0)
nu, nv = 5, 3
P = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
f32pi = float(np.float32(math.pi))
out = []
for u, v in P: out.append(rot((u, v, 1), u * f32pi, (0, 0, 0), (0, 0, 1)))
for u, v in P: out.append(rot((u, v, 1), u * f32pi * 0.5 + v, (1, 1, 0), (2, 3, 1)))
for u, v in P: out.append(rot((1, v, 0), u * f32pi, (5, 5, 5), (5, 6, 5), False))
for r in out: print(" ".join("%.9g" % z for z in r))
