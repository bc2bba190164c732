import math
def cr(t, k):
    return 0.5 * ((-k[0] + 3 * k[1] - 3 * k[2] + k[3]) * t ** 3 + (2 * k[0] - 5 * k[1] + 4 * k[2] - k[3]) * t * t
                  + (-k[0] + k[2]) * t + 2 * k[1])
U = [i / 4 for i in range(5)]
out = [3] * 5 + [cr(u, [1, 3, 2, 5]) for u in U]
c = [1, 2, 3]
for u in U:
    i = math.floor(u * 4 - 1)
    out.append(c[i] if 0 <= i <= 2 else 0)
out += [0] * 5
print("\n".join("%.9g" % x for x in out))
print("\n".join("1 2 3" for u in U))
