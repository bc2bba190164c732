import math
import numpy as np
def nrm(x): x = np.array(x, float); return x / np.linalg.norm(x)
def ffw(N, I, Nref): return -np.array(N, float) if np.dot(I, Nref) > 0 else np.array(N, float)
def refl(I, N): return I - 2 * np.dot(I, N) * N
def refr(I, N, eta):
    c = np.dot(I, N)
    k = 1 - eta * eta * (1 - c * c)
    if k < 0: return np.zeros(3)
    return eta * I - (eta * c + math.sqrt(k)) * N
nu, nv = 5, 3
P = [(iu / (nu - 1), iv / (nv - 1)) for iv in range(nv) for iu in range(nu)]
cols = [[], [], [], [], [], []]
for u, v in P:
    N = nrm([u - 0.5, v - 0.5, 1]); I = nrm([u * 2 - 1, 0.3, -1])
    cols[0].append(ffw(N, I, [0, 0, -1]))   # Ng of slrun's grid
    cols[5].append(ffw(N, I, N))
    cols[1].append(ffw([1, 2, 3], [u - 0.5, 0, 0], [1, 0, 0]))
    cols[2].append(refl(I, N))
    cols[3].append(refr(I, N, 1 / 1.5))
    cols[4].append(refr(nrm([u * 3, 0, -1]), np.array([0, 0, 1.0]), 1.5))
for c in [cols[0], cols[5]] + cols[1:5]:
    for r in c: print(" ".join("%.9g" % z for z in r))
