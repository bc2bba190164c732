nu, nv = 5, 3
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
r = [1 if u > 0.5 else 2 for u, v in pts]
q = [u + v if (u < 0.3 or v > 0.6) else (-1 if u + v > 1 else 10) for u, v in pts]
w = [u * 100 if (v == 0.5 and u != 0.5) else 5 for u, v in pts]
for a in (r, q, w):
    for x in a:
        print("%.9g" % x)
