import numpy as np
f = np.float32
nu, nv = 3, 3
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
out = []
for u, v in pts:
    z = np.array([(u - 0.5) * (v - 0.5), 0.0, 0.0])
    n = np.linalg.norm(z)
    out.append(z / n if n > 0 else np.zeros(3))
out += [np.array([0.6, -0.8, 0.0])] * len(pts)
out += [np.array([0.6, 0.0, 0.8])] * len(pts)
out += [[5e30 * (u + 1)] for u, v in pts]
out += [[5e-30] for u, v in pts]
out += [[abs((u - 0.5) * (v - 0.5))] for u, v in pts]
for r in out: print(" ".join("%.9g" % x for x in r))
