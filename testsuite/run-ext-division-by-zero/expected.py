import math
def div(a, b): return 0.0 if b == 0 else a / b
def fmod(a, b):
    if b == 0: return 0.0
    return math.fmod(a, b) + (b if math.fmod(a, b) * b < 0 else 0)
nu = 4
U = [i / 3 for i in range(nu)]
D = [math.floor(u * 2 + 1e-12) - 1 for u in U]
out = [[div(u + 1, d)] for u, d in zip(U, D)]
out += [[0.0] for u in U]
out += [[fmod(u * 3 + 1, d)] for u, d in zip(U, D)]
out += [[0.0 if d == 0 else 5 / d] for d in D]
out += [[div(1, d), -2, div(u, d)] for u, d in zip(U, D)]
out += [[div(u, d), div(1, d), div(2, d)] for u, d in zip(U, D)]
for r in out: print(" ".join("%.9g" % x for x in r))
