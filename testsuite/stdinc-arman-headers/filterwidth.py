# filterwidth.h's definitions (Advanced RenderMan, chapter 11) on slrun's
# unit-square grid of NU x NV points: du = 1/(NU-1), dv = 1/(NV-1).
import numpy as np

NU, NV = 3, 2
du, dv = 1 / (NU - 1), 1 / (NV - 1)
pts = [(iu / (NU - 1), iv / (NV - 1)) for iv in range(NV) for iu in range(NU)]

def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0, 1)
    return t * t * (3 - 2 * t)

out = ["%.9g" % (3 * du + 5 * dv) for _ in pts]      # |d(3u+5v)/du| du + |d/dv| dv
out += ["1e-06" for _ in pts]                          # a constant changes by nothing
out += ["%.9g" % np.sqrt(15 * du * dv) for _ in pts]  # |dP/du x dP/dv| du dv = 3 * 5 du dv
out += ["%.9g" % (2 + (0.5 - 2) * smoothstep(0.2, 0.6, u / 1.5)) for u, v in pts]
out += ["0.25" for _ in pts]                           # minwidth.sl's own MINFILTWIDTH
print("\n".join(out))
