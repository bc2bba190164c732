# Written from the rule of docs/dialect.md: the surplus arguments of a macro
# call join its last parameter, so signedmix(0, 1, u) is 2 mix(0, 1, u) - 1
# and lerp(2, 4, max(v, 0.25)) is mix(2, 4, max(v, 0.25)).
nu, nv = 3, 2
pts = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
out = ["%.9g" % (2 * u - 1) for u, v in pts]
out += ["%.9g" % (2 + 2 * max(v, 0.25)) for u, v in pts]
print("\n".join(out))
