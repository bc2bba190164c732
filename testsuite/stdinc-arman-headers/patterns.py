# The pattern functions of Advanced RenderMan's patterns.h from their
# definitions: each filtered form is the mean of the unfiltered one over
# [x - dx/2, x + dx/2], taken here numerically (midpoint rule), not from the
# integrals the header uses.
import numpy as np

NU, NV = 21, 2
xs = [np.interp(iu / (NU - 1), [0, 1], [-1.3, 2.7]) + 0.05 * (iv / (NV - 1)) + 0.0123 for iv in range(NV) for iu in range(NU)]

def step(e, x): return np.where(x < e, 0.0, 1.0)
def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0, 1)
    return t * t * (3 - 2 * t)
def pulse(e0, e1, x): return step(e0, x) - step(e1, x)
def pulsetrain(e, period, x): return pulse(e, period, np.mod(x, period))
def smoothpulse(e0, e1, e2, e3, x): return smoothstep(e0, e1, x) - smoothstep(e2, e3, x)
def box(f, x, dx, n=400000):
    t = x - dx / 2 + (np.arange(n) + 0.5) * (dx / n)
    return float(np.mean(f(t)))

rows = [
    [x * x for x in xs],
    [box(np.abs, x, 0.3) for x in xs],
    [box(lambda t: smoothstep(0.2, 1.1, t), x, 0.4) for x in xs],
    [float(pulse(0.1, 0.9, x)) for x in xs],
    [box(lambda t: pulse(0.1, 0.9, t), x, 0.35) for x in xs],
    [float(pulsetrain(0.4, 1.0, x)) for x in xs],
    [box(lambda t: pulsetrain(0.25, 0.7, t), x, 0.45) for x in xs],
    [box(lambda t: pulsetrain(0.25, 0.7, t), x, 2.3) for x in xs],
    [float(smoothpulse(0.1, 0.4, 0.8, 1.5, x)) for x in xs],
    [box(lambda t: smoothpulse(0.1, 0.4, 0.8, 1.5, t), x, 0.5) for x in xs],
    [float(smoothpulse(0.1, 0.3, 0.5, 0.9, np.mod(x, 1.2))) for x in xs],
]
print("\n".join("%.9g" % value for row in rows for value in row))
