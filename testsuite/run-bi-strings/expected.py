# the text each printf should give, written out from C's printf rules
lines = []
lines.append("uniform: grid-ab 2.500000 -2 3.14   1.2|7   |%")
lines.append("c=1.000000 0.500000 0.250000 p=1.000000 2.000000 3.000000")
lines.append("m=" + " ".join("%f" % k for k in range(1, 17)))
lines.append("0.000 -1.000 0.500 1.234500e+03 0.0001")
nu, nv = 3, 2
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
for u, v in pts:
    lines.append("%d %s %.3f" % (int(u * 4), "right" if u > 0.5 else "left", v))
for u, v in pts: lines.append("1")
for u, v in pts: lines.append("1" if u > 0.5 else "0")
for u, v in pts: lines.append("0" if u > 0.5 else "1")
print("\n".join(lines))
