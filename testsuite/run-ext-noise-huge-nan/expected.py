# per docs/numerics/noise.md, Extremes
nu = 5
for col in ([0.5], [0], [0], [0.5], [0], [0]):
    for i in range(nu): print("%.9g" % col[0])
