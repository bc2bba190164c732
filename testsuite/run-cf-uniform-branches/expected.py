def shade(mode, nu):
    k = 7 if mode > 1 else -1
    if mode > 1:
        k = 70 if mode > 5 else k + 1
    tot = 0
    i = 0
    while i < mode * 3:
        tot += i; i += 1
    tot += 200   # j = 1 and j = 3
    print("%.9g" % k); print("%.9g" % tot)
    for iu in range(nu):
        u = iu / (nu - 1)
        print("%.9g" % (k + tot if u > 0.5 else -k))
shade(2, 3)
shade(9, 3)
shade(0.5, 3)
