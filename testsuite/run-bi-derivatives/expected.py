nu, nv = 5, 4
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
out = []
for fn in (lambda u, v: 1, lambda u, v: 0, lambda u, v: 0, lambda u, v: 1,
           lambda u, v: 2 * u, lambda u, v: u + 2 * v, lambda u, v: 2 * u, lambda u, v: 0):
    out += ["%.9g" % fn(u, v) for u, v in pts]
out += ["1 %.9g -3" % (2 * u) for u, v in pts]
out += ["1 0 0" for u, v in pts]
out += ["0 1 0" for u, v in pts]
print("\n".join(out))
