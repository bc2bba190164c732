# Advanced RenderMan's materials from their definitions, on slrun's grid
# (P = (u, v, 1), N = (0, 0, -1), the eye at the origin) lit by an ambient
# light of 0.1 and a distant light of 1 from FROM towards the origin:
# diffuse = cos(theta_i), specular = pow(max(0, N.H), 1/roughness) (RI 3.2),
# Oren and Nayar's qualitative model (SIGGRAPH 1994) for the clay, the
# specular lobe cut by smoothstep(0.72 - w, 0.72 + w, .), w = 0.18 (1 - 0.5),
# for the glossy highlight (the ambient light has no direction: no highlight).
import numpy as np

NU, NV = 4, 3
FROM = np.array([0.6, -0.3, -1.0])
AMBIENT = 0.1
base = np.array([0.8, 0.5, 0.25])
N = np.array([0.0, 0.0, -1.0])
l = FROM / np.linalg.norm(FROM)          # towards the light
cos_i = l @ N

def oren_nayar(V, sigma):
    s = sigma * sigma
    A = 1 - 0.5 * s / (s + 0.33)
    B = 0.45 * s / (s + 0.09)
    theta_i, theta_r = np.arccos(cos_i), np.arccos(V @ N)
    va, la = V - N * (V @ N), l - N * cos_i
    across = np.linalg.norm(va) * np.linalg.norm(la)
    cos_phi = (va @ la) / across if across > 0 else 0.0
    alpha, beta = max(theta_i, theta_r), min(theta_i, theta_r)
    return cos_i * (A + B * max(0.0, cos_phi) * np.sin(alpha) * np.tan(beta))

rows = {k: [] for k in ("plastic", "matte", "metal", "clay", "clay0", "glossy")}
for iv in range(NV):
    for iu in range(NU):
        P = np.array([iu / (NU - 1), iv / (NV - 1), 1.0])
        V = -P / np.linalg.norm(P)
        H = (l + V) / np.linalg.norm(l + V)
        spec = max(0.0, N @ H) ** (1 / 0.2)
        rows["plastic"].append(base * (AMBIENT + 0.7 * cos_i) + 0.4 * spec)
        rows["matte"].append(base * (AMBIENT + 0.7 * cos_i))
        rows["metal"].append(base * (AMBIENT + 0.7 * cos_i + 0.4 * spec))
        rows["clay"].append(base * (AMBIENT + 0.7 * oren_nayar(V, 0.6)))
        rows["clay0"].append(base * (AMBIENT + 0.7 * cos_i))
        w = 0.18 * (1 - 0.5)
        t = np.clip((spec - (0.72 - w)) / (2 * w), 0, 1)
        rows["glossy"].append(np.full(3, t * t * (3 - 2 * t)))
for name in rows:
    for c in rows[name]:
        print("%.9g %.9g %.9g" % tuple(c))
