# Results by the rules of docs/numerics/math.md: negative bases with non-integer
# exponents are taken as 0; sqrt/inversesqrt/log outside the domain take its edge, 0;
# asin/acos clamp; atan(y, x) is C's atan2; 0/0 and inf/inf quotients of log(x, b) are 0.
import math
inf = math.inf
px = [-8, -8, -2, 0, 0, 0, 2, 1e30, 2]
py = [1/3, -0.5, 2, 0, -1, 2, 0.5, 2, -3]
x = [-4, -0.0, 0, -1, 1e-40, 4, 1, 2, 0.25]
b = [2, 1, 1, 0, 0, -2, 10, 0.5, 4]
a = [1.0000001, -1.0000001, -2, 2, 0.5, -0.5, 1, -1, 0]
ax = [0, -0.0, -1, 0, 1, -1, 1e-30, 0, 1]
ay = [0, 0, 0, 1, 1, 1e-30, 1e30, -1, -0.0]
import numpy as np
x = [float(np.float32(v)) for v in x]   # the shader holds floats: 1e-40 is the denormal 9.9999461e-41
def pw(x, y):
    if x < 0 and y != math.floor(y): x = 0.0
    if x == 0 and y < 0: return inf
    r = x ** y
    return inf if r > 3.4028235e38 else r
def sq(x): return math.sqrt(max(x, 0.0))
def isq(x): return inf if x <= 0 else 1 / math.sqrt(x)
def lg(x): return -inf if x <= 0 else math.log(x)
def lb(x, b):
    n, d = lg(x), lg(b)
    if d == 0: return 0.0 if n == 0 else math.copysign(inf, n)
    if math.isinf(n) and math.isinf(d): return 0.0
    return n / d
cl = lambda a: min(max(a, -1.0), 1.0)
cols = [[pw(px[i], py[i]) for i in range(9)], [sq(v) for v in x], [isq(v) for v in x],
        [lg(v) for v in x], [lb(float(v) + 1, bb) for v, bb in zip(x, b)],
        [math.asin(cl(v)) for v in a], [math.acos(cl(v)) for v in a],
        [math.atan2(y, xx) for y, xx in zip(ay, ax)]]
for c in cols:
    for v in c: print("%.9g" % v)
