import math
nu, nv = 7, 5
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
fs = [math.factorial(int(math.floor(u * 6 + 1e-9))) for u, v in pts]
tris = []
for u, v in pts:
    n = math.ceil(v * 4 - 1e-9)   # i = 0 .. n-1 with i < 4v
    tris.append(n * (n + 1) // 2)
for x in fs + tris:
    print("%.9g" % x)
