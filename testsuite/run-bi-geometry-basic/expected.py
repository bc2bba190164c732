import numpy as np
nu, nv = 5, 5
rows = {k: [] for k in "len nv dist pl dt cr sc".split()}
def ptlined(p0, p1, q):
    d = p1 - p0
    t = np.dot(q - p0, d) / np.dot(d, d)
    t = min(max(t, 0.0), 1.0)
    return np.linalg.norm(q - (p0 + t * d))
for iv in range(nv):
    for iu in range(nu):
        u, v = iu / (nu - 1), iv / (nv - 1)
        a = np.array([u * 4 - 2, v * 3 - 1, u * v + 0.5])
        q = np.array([u * 4 - 1, v * 4 - 2, 0.5])
        P = np.array([u, v, 1.0])
        rows["len"].append([np.linalg.norm(a)])
        rows["nv"].append(a / np.linalg.norm(a))
        rows["dist"].append([np.linalg.norm(P - q)])
        rows["pl"].append([ptlined(np.array([0, 0, 1.0]), np.array([1, 0.5, 1.0]), q)])
        rows["dt"].append([a @ np.array([1, 2, 3.0])])
        rows["cr"].append(np.cross(a, [0.5, -1, 2]))
        rows["sc"].append([q[0] * 2, q[1], q[1] + q[2]])
for k in "len nv dist pl dt cr sc".split():
    for r in rows[k]:
        print(" ".join("%.9g" % z for z in r))
