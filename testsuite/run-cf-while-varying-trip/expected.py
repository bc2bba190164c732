import numpy as np
nu, nv = 7, 2
pts = [(np.float32(iu) / np.float32(nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
ns, sums = [], []
for u, v in pts:
    lim = np.float32(u) * np.float32(10)   # float arithmetic, as the shader does it
    i = 0; s = 0
    while i <= lim:
        i += 1; s += i * i
    ns.append(i); sums.append(s)
for x in ns + sums:
    print("%.9g" % x)
