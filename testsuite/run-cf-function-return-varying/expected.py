nu, nv = 5, 3
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
def f(x, c):
    c[0] += 1
    if x > 0.5:
        return 100 + x
    c[0] += 10
    y = x * 2
    if x < 0.2:
        return -1
    c[0] += 100
    return y
R, C = [], []
for u, v in pts:
    c = [0]
    r = f(u, c)
    r += f(1 - v, c)
    R.append(r); C.append(c[0])
for x in R + C:
    print("%.9g" % x)
