import math
U = [i / 4 for i in range(5)]
A, B, C, D = [], [], [], []
for u in U:
    i = 1; a = 0
    while i < u * 5:
        a += 1; i += 1
    A.append(a); B.append(i)
    c = 0
    if u > 0.5:
        c = sum(range(math.ceil(u * 4)))     # j = 0 .. while j < 4u
    C.append(c)
    D.append(3 * math.floor(u * 4))          # k = 1 .. floor(4u) count, then continue 2
for x in A + B + C + D: print(x)
