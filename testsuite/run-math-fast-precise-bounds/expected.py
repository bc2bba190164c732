"""expected.py INPUTS FUNC: the exact (double) values of FUNC at the float inputs
in INPUTS (x, y, z, b, one after the other); expected.py --bound MODE FUNC: the ULP bound."""
import math, sys
import numpy as np
f32 = np.float32
FAST = {"fsin": 2.5, "fcos": 2.5, "ftan": 5, "fasin": 3, "facos": 1.5, "fatan": 2.5, "fatan2": 3,
        "fexp": 1.5, "flog": 1, "flogb": 1, "fpow": 1, "fsqrt": 0.5, "fisq": 4}
if sys.argv[1] == "--bound":
    print(FAST[sys.argv[3]] if sys.argv[2] == "fast" else 1)
    sys.exit()
# the printed inputs stand for floats: take those floats, not the decimals
vals = [float(f32(float(l))) for l in open(sys.argv[1])]
n = len(vals) // 4
X, Y, Z, B = (vals[i * n:(i + 1) * n] for i in range(4))
def fm(a, b): return float(f32(a) * f32(b))       # one float multiply, as the shader does it
F = {
    "fsin": lambda x, y, z, b: math.sin(x),
    "fcos": lambda x, y, z, b: math.cos(x),
    "ftan": lambda x, y, z, b: math.tan(fm(x, 0.15)),
    "fasin": lambda x, y, z, b: math.asin(y),
    "facos": lambda x, y, z, b: math.acos(y),
    "fatan": lambda x, y, z, b: math.atan(fm(x, 100)),
    "fatan2": lambda x, y, z, b: math.atan2(y, x),
    "fexp": lambda x, y, z, b: math.exp(fm(x, 8)),
    "flog": lambda x, y, z, b: math.log(z),
    "flogb": lambda x, y, z, b: math.log(z) / math.log(b),
    "fpow": lambda x, y, z, b: math.pow(fm(z, 0.0001), fm(y, 5)),
    "fsqrt": lambda x, y, z, b: math.sqrt(z),
    "fisq": lambda x, y, z, b: 1 / math.sqrt(z),
}[sys.argv[2]]
for x, y, z, b in zip(X, Y, Z, B):
    print(repr(F(x, y, z, b)))
