import math
nu = 25
X = [6 * (iu / (nu - 1)) - 3 for iu in range(nu)]   # steps of 0.25: exact in float
def fmod_floor(a, b):
    return a - b * math.floor(a / b)
def rnd(x):   # halves away from zero
    return math.copysign(math.floor(abs(x) + 0.5), x)
cols = [
    [fmod_floor(x, 1.25) for x in X],
    [fmod_floor(x * 7, 4) for x in X],
    [abs(x) for x in X],
    [(x > 0) - (x < 0) for x in X],
    [math.floor(x) for x in X],
    [math.ceil(x) for x in X],
    [rnd(x) for x in X],
]
for c in cols:
    for val in c:
        print("%.9g" % val)
