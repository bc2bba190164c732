# Noise at and off the lattice, from the reference in noise_reference.py.
import os, sys
sys.path.insert(0, os.environ["TESTSUITE"])
from noise_reference import noise

nu, nv = 9, 3
P = [(iu * 1.0 - 4, iv * 1.0 - 1) for iv in range(nv) for iu in range(nu)]
out = []
out += ["0.5"] * (4 * len(P)) + ["0.5 0.5 0.5"] * len(P)
for x, y in P:
    out.append("%.9g" % noise([x + 0.25]))
for x, y in P:
    out.append("%.9g" % noise([x + 0.25, y + 0.375]))
for x, y in P:
    out.append("%.9g" % noise([x + 0.25, y + 0.375, 0.625]))
for x, y in P:
    out.append("%.9g" % noise([y + 0.375, x + 0.25, 1.5, -0.75]))
for x, y in P:
    out.append(" ".join("%.9g" % noise([x + 0.25, 0.125, y + 0.375], c) for c in range(3)))
print("\n".join(out))
