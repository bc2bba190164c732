nu, nv = 9, 3
P = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
def clamp(a, lo, hi): return min(max(a, lo), hi)
def smooth(e0, e1, x):
    if x < e0: return 0.0
    if x >= e1: return 1.0
    t = (x - e0) / (e1 - e0)
    return t * t * (3 - 2 * t)
cols = {k: [] for k in "mn mx mn3 cl mi st ss cmn cmx ccl cmi".split()}
for u, v in P:
    x, y = 4 * u - 2, 2 * v - 1
    cols["mn"].append([min(x, y)]); cols["mx"].append([max(x, y)])
    cols["mn3"].append([min(x, y, 0.5 - u)]); cols["cl"].append([clamp(x, -0.5, 1.25)])
    cols["mi"].append([x * (1 - u) + y * u]); cols["st"].append([0 if x < y else 1])
    cols["ss"].append([smooth(-1, 1.5, x)])
    a, b = (x, y, u), (y, 0.25, -x)
    cols["cmn"].append([min(p, q) for p, q in zip(a, b)])
    cols["cmx"].append([max(p, q) for p, q in zip(a, b)])
    cols["ccl"].append([clamp(p, lo, hi) for p, lo, hi in zip(a, (-1, 0, 0.25), (1, 0.5, 0.75))])
    cols["cmi"].append([p * (1 - v) + q * v for p, q in zip(a, b)])
for k in "mn mx mn3 cl mi st ss cmn cmx ccl cmi".split():
    for row in cols[k]:
        print(" ".join("%.9g" % z for z in row))
