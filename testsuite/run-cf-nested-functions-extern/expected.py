nu, nv = 4, 3
gain = 3
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
R, O, C = [], [], []
for u, v in pts:
    x = u + v
    acc = 2 + (10 if x > 0.5 else 0)
    tmp = x * gain
    R.append(tmp + 1); O.append(tmp * gain); C.append(acc)
for x in R + O + C:
    print("%.9g" % x)
