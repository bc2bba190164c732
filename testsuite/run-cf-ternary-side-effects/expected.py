nu, nv = 5, 2
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
R, A, B, N = [], [], [], []
for u, v in pts:
    a = b = 0
    if u > 0.5:
        a += 1; r = a
    else:
        b += 10; r = b
    if v < 0.5:
        a = a * 3 + 2; r += a
    else:
        b = b - 1; r += b
    n = 0
    if u < 0.25:
        n += 1; val = n
    elif u < 0.75:
        n += 1; x1 = n; n += 1; x2 = n; val = x1 + x2
    else:
        val = 0
    R.append(r); A.append(a); B.append(b); N.append(val)
for x in R + A + B + N:
    print("%.9g" % x)
