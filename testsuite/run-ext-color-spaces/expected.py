nu = 3
U = [i / (nu - 1) for i in range(nu)]
out = [(0, 0, u) for u in U] + [(0, 0, 0)] * nu + [(0, 0, u) for u in U] + [(0, 0, 0)] * nu
out += [(0.3127, 0.3290, 0)] * nu + [(0, 0, 0)] * nu + [(u, 2, 3) for u in U]
for r in out: print(" ".join("%.9g" % x for x in r))
