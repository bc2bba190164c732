import numpy as np
m = np.array([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]], float)
proj = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 0]], float)
def xp(M, p):
    h = np.append(p, 1.0) @ M
    return h[:3] / h[3]
def xv(M, v): return np.asarray(v) @ M[:3, :3]
def xn(M, n): return np.asarray(n) @ np.linalg.inv(M)[:3, :3].T
nu, nv = 3, 3
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
cols = {k: [] for k in "p1 p2 pm pw pf v1 vm n1 nm".split()}
for u, v in pts:
    P = np.array([u, v, 1.0]); V = np.array([u, -v, 2.0]); N = np.array([u + 1, v, -1.0])
    cols["p1"].append(P); cols["p2"].append(P); cols["v1"].append(V); cols["n1"].append(N)
    cols["pm"].append(xp(m, P)); cols["vm"].append(xv(m, V)); cols["nm"].append(xn(m, N))
    cols["pw"].append(xp(proj, P + [0, 0, u])); cols["pf"].append(xp(m, P))
for k in "p1 p2 pm pw pf v1 vm n1 nm".split():
    for r in cols[k]: print(" ".join("%.9g" % z for z in r))
