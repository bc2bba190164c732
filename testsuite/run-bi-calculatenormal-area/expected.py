import math
def case(nu, nv):
    du, dv = 1 / (nu - 1), 1 / (nv - 1)
    pts = [(iu * du, iv * dv) for iv in range(nv) for iu in range(nu)]
    out = []
    out += ["0 0 1" for p in pts]
    out += ["%.9g 0 1" % (-2 * u) for u, v in pts]
    out += ["%.9g" % (du * dv) for p in pts]
    out += ["%.9g" % (math.sqrt(4 * u * u + 1) * du * dv) for u, v in pts]
    out += ["1" for p in pts]
    return out
print("\n".join(case(5, 3) + case(3, 9)))
