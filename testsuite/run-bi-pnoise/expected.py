# pnoise from the reference in noise_reference.py.
import os, sys
sys.path.insert(0, os.environ["TESTSUITE"])
from noise_reference import noise
import numpy as np
f32 = np.float32
nu, nv = 7, 3
P = []
for iv in range(nv):
    for iu in range(nu):
        u, v = f32(iu) / f32(nu - 1), f32(iv) / f32(nv - 1)
        P.append((float(u * f32(6) - f32(3) + f32(0.3)), float(v * f32(2) + f32(0.45))))
out = [noise([x], periods=[4]) for x, y in P] + [0] * len(P)
out += [noise([x, y], periods=[3, 5]) for x, y in P] + [0] * len(P)
out += [noise([x, y, float(f32(0.7))], periods=[2, 3, 4]) for x, y in P] + [0] * len(P)
out += [0] * len(P)
for z in out: print("%.9g" % z)
