# slrun's 3 x 3 grid P = (u, v, 1) under a sphere of centre C = (0.5, 0.5,
# 0.6) and radius R = 0.2 whose shader is constant (0.9, 0.2, 0.1). Along
# t = C - P the ray meets the sphere at |t| - R, at P + (|t| - R) t/|t|,
# where the normal facing the ray's origin is -t/|t|; the ray along -t
# meets nothing: distance 1e30 (the miss), black, and the ray itself as
# Pmiss and Rmiss. "ft" prints fulltrace's outputs, "rs" the ray server's.
import sys
import numpy as np
C = np.array([0.5, 0.5, 0.6]); R = 0.2; colour = [0.9, 0.2, 0.1]
points = [np.array([iu / 2, iv / 2, 1.0]) for iv in range(3) for iu in range(3)]
fmt = lambda v: " ".join("%.9g" % x for x in v)
dist = lambda P: np.linalg.norm(C - P) - R
hitp = lambda P: P + dist(P) * (C - P) / np.linalg.norm(C - P)
normal = lambda P: -(C - P) / np.linalg.norm(C - P)
rows = {
    "hit": lambda P: "1", "dist": lambda P: "%.9g" % dist(P), "miss": lambda P: "0", "missdist": lambda P: "1e+30",
    "seen": lambda P: fmt(colour), "unseen": lambda P: "0 0 0", "ph": lambda P: fmt(hitp(P)),
    "pm": lambda P: fmt(P), "nh": lambda P: fmt(normal(P)), "rm": lambda P: fmt(P - C),
    "vis": lambda P: "0", "fulldist": lambda P: "%.9g" % dist(P),
}
for name in sys.argv[1:]:
    for P in points: print(rows[name](P))
