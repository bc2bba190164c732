import math
nu, nv = 4, 4
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
cols = {k: [] for k in "c0 ci cs mc ms".split()}
for u, v in pts:
    c = [u, 10 + v, 20 + u * v]
    idx = math.floor(u * 2.99)
    cols["c0"].append([c[0]]); cols["ci"].append([c[idx]])
    cs = list(c); cs[idx] = -1; cols["cs"].append(cs)
    row, col = math.floor(v * 3.99), math.floor(u * 3.99)
    cols["mc"].append([row * 4 + col])
    ms = [1.0 if i % 5 == 0 else 0.0 for i in range(16)]
    ms[col * 4 + row] = u + v
    cols["ms"].append(ms)
for k in "c0 ci mc cs ms".split():
    for r in cols[k]: print(" ".join("%.9g" % z for z in r))
