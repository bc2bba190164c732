# cell() is copied from the reference in docs/numerics/noise.md
import math
M = 0xffffffff
AXIS = [0x9e3779b1, 0x85ebca77, 0xc2b2ae3d, 0x27d4eb2f]
SHIFT = [[0,0,0,0],[7919,-4057,2203,-9323],[-6173,3581,-8429,5167]]
def mix(h):
    h ^= h >> 16; h = (h * 0x21f0aaad) & M
    h ^= h >> 15; h = (h * 0x735a2d97) & M
    h ^= h >> 15; return h
def key(i, comp, a): return ((i + SHIFT[comp][a]) * AXIS[a]) & M
def cell(x, comp=0):
    k = 0x68e31da4
    for a, v in enumerate(x): k ^= key(math.floor(v), comp, a)
    return (mix(mix(k)) >> 8) * 2.0**-24
nu, nv = 17, 3
P = [(iu / (nu - 1) * 3 - 1.5, iv / (nv - 1) * 2) for iv in range(nv) for iu in range(nu)]
out = [cell([x]) for x, y in P] + [cell([x, y]) for x, y in P] + [cell([x, y, -0.5]) for x, y in P]
for z in out: print("%.9g" % z)
for x, y in P: print(1)
for x, y in P: print(1)
for x, y in P: print(" ".join("%.9g" % cell([y, x, 2.25], c) for c in range(3)))
