import math
import numpy as np
m = np.array([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]], float)
def T(t): M = np.eye(4); M[3, :3] = t; return M
def S(s): return np.diag([s[0], s[1], s[2], 1.0])
def R(ang, axis):   # row-vector rotation matrix, right-hand rule
    k = np.array(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    Rc = np.eye(3) + math.sin(ang) * K + (1 - math.cos(ang)) * K @ K   # column convention
    M = np.eye(4); M[:3, :3] = Rc.T; return M
f32pi = float(np.float32(math.pi))
nu, nv = 3, 2
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
out = {k: [] for k in "det det2 mt mr ms inv pt pr".split()}
d2 = np.linalg.det(np.array([[1, 2, 3, 4], [5, 6, 7, 8], [2, 6, 4, 8], [3, 1, 1, 2]], float))
for u, v in pts:
    a = np.array([[1, u, 0, 0], [v, 2, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) @ m
    out["det"].append([np.linalg.det(a)]); out["det2"].append([d2])
    mt = T([u, v, 1]) @ m
    out["mt"].append(mt.flatten())
    out["mr"].append((R(u * f32pi / 2, [0, 0, 1]) @ m).flatten())
    out["ms"].append((S([1, 2, u + 1]) @ m).flatten())
    out["inv"].append(np.linalg.inv(a).flatten())
    out["pt"].append((np.array([u, v, 1, 1]) @ mt)[:3])
    out["pr"].append((np.array([u, v, 1, 1]) @ R(f32pi / 2, [1, 0, 0]))[:3])
for k in "det det2 mt mr ms inv pt pr".split():
    for r in out[k]: print(" ".join("%.9g" % z for z in r))
