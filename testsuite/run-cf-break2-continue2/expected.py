import numpy as np
f = np.float32
nu, nv = 5, 4
pts = [(f(iu) / f(nu - 1), f(iv) / f(nv - 1)) for iv in range(nv) for iu in range(nu)]
A, B, C = [], [], []
for u, v in pts:
    a = 0
    done = False
    for i in range(5):
        for j in range(5):
            if i * 5 + j >= u * f(20):
                done = True; break
            a += 1
        if done: break
    b = c = 0
    for i in range(4):
        skipped = False
        for j in range(4):
            if j > v * f(3):
                skipped = True; break
            b += 1
        if not skipped:
            c += 1
    A.append(a); B.append(b); C.append(c)
for x in A + B + C:
    print("%.9g" % x)
