# What noises.h's functions must give, from their definitions in Advanced
# RenderMan (chapter 10) and the language's noise at the points they combine
# (parts.txt, printed by parts.sl): snoise = 2 noise - 1; filteredsnoise fades
# it by 1 - smoothstep(0.2, 0.75, width); fBm sums gain^i of that at
# p lacunarity^i, width lacunarity^i; turbulence sums the box-filtered abs of
# it; the voronoi features without jitter are the unit cells' centres, found
# here by brute force.
import sys
import numpy as np

NU = NV = 9
pts = [(iu / (NU - 1), iv / (NV - 1)) for iv in range(NV) for iu in range(NU)]
N = len(pts)
lines = open(sys.argv[1]).read().splitlines()
def block(k, width=1):
    rows = [list(map(float, l.split())) for l in lines[k * N:(k + 1) * N]]
    assert all(len(r) == width for r in rows)
    return np.array(rows) if width > 1 else np.array([r[0] for r in rows])
n = [block(k) for k in range(4)]
nxy, nvl = block(4), block(5)
vn = [block(6 + k, 3) for k in range(4)]

def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0, 1)
    return t * t * (3 - 2 * t)
def fade(width): return 1 - smoothstep(0.2, 0.75, width)
def filteredabs(x, dx, samples=20001):
    t = x[:, None] - dx / 2 + (np.arange(samples) + 0.5) * (dx / samples)
    return np.mean(np.abs(t), axis=1)

widths = [0.1 * 2 ** i for i in range(4)]
fbm = sum(0.5 ** i * (2 * n[i] - 1) * fade(widths[i]) for i in range(4))
vfbm = sum(0.5 ** i * (2 * vn[i] - 1) * fade(widths[i]) for i in range(4))
turb = sum(0.5 ** i * filteredabs((2 * n[i] - 1) * fade(widths[i]), widths[i]) for i in range(4))
# fBm_default: filterwidthp(p) = sqrt(|dp/du x dp/dv| du dv) = sqrt(0.9 * 0.7 du dv)
w0 = np.sqrt(0.9 * 0.7 / ((NU - 1) * (NV - 1)))
fbmd = sum(0.5 ** i * (2 * n[i] - 1) * fade(w0 * 2 ** i) for i in range(4))

P = np.array([[0.9 * u + 0.3, 0.7 * v + 0.1, 0.77] for u, v in pts]) * 5
offsets = np.array([[i, j, k] for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)])
f1, f2, c1, c2 = [], [], [], []
for p in P:
    centres = np.floor(p) + 0.5 + offsets
    d = np.linalg.norm(centres - p, axis=1)
    order = np.argsort(d)
    f1.append(d[order[0]]); f2.append(d[order[1]])
    c1.append(centres[order[0]]); c2.append(centres[order[1]])

def scalar(a): return ["%.9g" % x for x in a]
def vec(a): return ["%.9g %.9g %.9g" % tuple(x) for x in a]
out = []
out += scalar(2 * n[0] - 1)             # sn
out += scalar(2 * nxy - 1)              # snxy
out += scalar((2 * n[0] - 1) * fade(0.5))  # fsn
out += scalar(fbm)                      # fb
out += scalar(fbmd)                     # fbd
out += scalar(turb)                     # tb
out += scalar(2 * n[0] - 1)             # vl0: VLNoise(p, 0) is snoise(p)
out += scalar(2 * nvl - 1)              # vl
out += scalar(fbm)                      # vlfb: VLfBm with scale 0 is fBm
out += scalar(f1) + scalar(f2) + scalar(f1)  # vf1, vf2, vf3
out += scalar([0] * N) * 2 + scalar([1] * N)  # jf1, jf2, jf12
out += vec(2 * vn[0] - 1)               # vsn
out += vec(vfbm)                        # vfb
out += vec(c1) + vec(c1)                # pos1; pos2 as voronoi_f1_3d last set it
print("\n".join(out))
