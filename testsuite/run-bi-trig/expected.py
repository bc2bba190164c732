import math
import numpy as np
f = np.float32
nu, nv = 9, 5
for name in ["s1", "c1", "t1", "as1", "ac1", "at1", "at2", "rd", "dg"]:
    for iv in range(nv):
        for iu in range(nu):
            u, v = f(iu) / f(nu - 1), f(iv) / f(nv - 1)
            x = f(8) * u - f(4)          # exact in float for these u, v
            y = f(2) * v - f(1)
            val = {
                "s1": lambda: math.sin(x), "c1": lambda: math.cos(x),
                "t1": lambda: math.tan(float(x * f(0.35))),
                "as1": lambda: math.asin(y), "ac1": lambda: math.acos(y),
                "at1": lambda: math.atan(x), "at2": lambda: math.atan2(y, x),
                "rd": lambda: float(x * f(45)) * math.pi / 180,
                "dg": lambda: float(y * f(math.pi)) * 180 / math.pi,
            }[name]()
            print("%.9g" % val)
