nu, nv = 5, 5
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
for u, v in pts:
    r = 0
    if u > 0.4:
        if v > 0.4:
            r = 1 if u + v > 1.6 else 2
        else:
            r = 3
            if u > 0.9:
                r += 10
    else:
        if v < 0.1:
            r = 4
        else:
            if u == 0:
                r = 5
            r += 100
    print("%.9g" % r)
