import math
def grid(nu, nv):
    du = 1 / (nu - 1) if nu > 1 else 1
    return [(iu * du if nu > 1 else 0.0, iv / (nv - 1) if nv > 1 else 0.0)
            for iv in range(nv) for iu in range(nu)], nu, nv
def run(nu, nv):
    pts, nu, nv = grid(nu, nv)
    out = []
    # d1 = Du(u*u)
    for u, v in pts:
        if nu == 1: out.append(0)
        elif nu == 2: out.append(1.0)            # (1 - 0) / 1
        else: out.append(2 * u)
    # d2 = Dv(u*v) = u
    for u, v in pts: out.append(0 if nv == 1 else u)
    # dh: h jumps from -3e38 to 3e38 between u = 0.5 and 0.75 on 5 points
    return out, pts
o, pts = run(1, 1)
o2, _ = run(2, 2)
o5, pts5 = run(5, 1)
print("\n".join("%.9g" % x for x in o + o2 + o5))
# Du(h) on the 5-point row, h = -3e38 (u <= 0.5) and 3e38, spacing 0.25, in double then float:
import numpy as np
H = float(np.float32(3e38))      # the float the shader holds
h = [-H if u <= 0.5 else H for u, v in pts5]
d = 0.25
vals = [(-3 * h[0] + 4 * h[1] - h[2]) / (2 * d)] + [(h[k + 1] - h[k - 1]) / (2 * d) for k in range(1, 4)] \
       + [(3 * h[4] - 4 * h[3] + h[2]) / (2 * d)]
F = 3.4028234663852886e38
print("\n".join("%.9g" % (x if abs(x) <= F else math.copysign(math.inf, x)) for x in vals))
print("\n".join("%.9g" % (2 * u if u > 0.3 else 0) for u, v in pts5))
