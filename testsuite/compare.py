#!/usr/bin/env python3
"""compare.py GOT WANT [--rel R] [--abs A] [--ulp N]
Compares two files line by line, token by token. Numeric tokens match when
|got - want| <= max(abs, rel*|want|, N ulp of the float32 nearest want);
nan matches nan, inf matches the same inf; other tokens must be equal.
Prints "ok" or the first mismatches."""
import math, sys
import numpy as np
args = sys.argv[1:]
got_f, want_f = args[0], args[1]
rel, ab, ulp = 1e-6, 1e-6, 0.0
i = 2
while i < len(args):
    if args[i] == "--rel": rel = float(args[i + 1])
    elif args[i] == "--abs": ab = float(args[i + 1])
    elif args[i] == "--ulp": ulp = float(args[i + 1])
    i += 2
def num(s):
    try:
        return float(s)
    except ValueError:
        return None
def close(a, b):
    x, y = num(a), num(b)
    if x is None or y is None:
        return a == b
    if math.isnan(y):
        return math.isnan(x)
    if math.isinf(y) or math.isinf(x):
        return x == y
    tol = max(ab, rel * abs(y))
    if ulp:
        x = float(np.float32(x))   # the printed value stands for a float: take that float
        tol = max(tol, ulp * float(np.spacing(np.float32(abs(y)))))
    return abs(x - y) <= tol
got = open(got_f).read().splitlines()
want = open(want_f).read().splitlines()
bad = 0
if len(got) != len(want):
    print(f"line count differs: got {len(got)}, want {len(want)}")
    bad += 1
for n, (g, w) in enumerate(zip(got, want), 1):
    gt, wt = g.split(), w.split()
    if len(gt) != len(wt) or not all(close(a, b) for a, b in zip(gt, wt)):
        bad += 1
        if bad <= 8:
            print(f"line {n}: got '{g}' want '{w}'")
print("ok" if bad == 0 else f"MISMATCH in {bad} lines")
