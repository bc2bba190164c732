nu, nv = 5, 2
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
arr = [10, 20, 30]
R = [arr[int(u * 4)] if int(u * 4) < 3 else 0 for u, v in pts]
Q = [6 + u + [10, u, 30][int(v * 2.5)] for u, v in pts]
for x in R + Q:
    print("%.9g" % x)
