import math
import numpy as np
f = np.float32
nu, nv = 9, 5
P = [(f(iu) / f(nu - 1), f(iv) / f(nv - 1)) for iv in range(nv) for iu in range(nu)]
X = [f(0.25) + f(4) * u for u, v in P]
Y = [f(4) * v - f(2) for u, v in P]
cols = [
    [math.pow(x, y) for x, y in zip(X, Y)],
    [math.exp(float(y * f(3))) for y in Y],
    [math.sqrt(x) for x in X],
    [1 / math.sqrt(x) for x in X],
    [math.log(x) for x in X],
    [math.log(x) / math.log(2) for x in X],
    [math.log(float(x * f(8))) / math.log(float(x + f(1))) for x in X],
]
for c in cols:
    for val in c:
        print("%.9g" % val)
