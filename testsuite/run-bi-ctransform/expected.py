import colorsys
import numpy as np
cols = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1), (0.2, 0.4, 0.6), (0.9, 0.7, 0.1),
        (0.3, 0.1, 0.25), (0.5, 0.5, 0.5)]
# XYZ from linear Rec.709 primaries and the D65 white point (chromaticities)
prim = {"r": (0.64, 0.33), "g": (0.30, 0.60), "b": (0.15, 0.06)}
wx, wy = 0.3127, 0.3290
Pm = np.array([[x / y, 1.0, (1 - x - y) / y] for x, y in prim.values()]).T   # columns = primaries
W = np.array([wx / wy, 1.0, (1 - wx - wy) / wy])
S = np.linalg.solve(Pm, W)
RGB2XYZ = Pm * S            # XYZ = RGB2XYZ @ rgb
YIQ = np.array([[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]])
out = {k: [] for k in "src hsv hsl xyz yiq back ctor".split()}
for c in cols:
    out["src"].append(c)
    out["hsv"].append(colorsys.rgb_to_hsv(*c))
    h, l, s = colorsys.rgb_to_hls(*c)
    out["hsl"].append((h, s, l))
    out["xyz"].append(RGB2XYZ @ np.array(c))
    out["yiq"].append(YIQ @ np.array(c))
    out["back"].append(c); out["ctor"].append(c)
for k in "src hsv hsl xyz yiq back ctor".split():
    for r in out[k]: print(" ".join("%.9g" % z for z in r))
