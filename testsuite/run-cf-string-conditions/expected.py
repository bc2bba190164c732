def run(mode, nu=5):
    R, Q = [], []
    for iu in range(nu):
        u = iu / (nu - 1)
        s = "c" if u > 0.7 else ("b" if u > 0.3 else "a")
        R.append(1 if s == mode else (2 if s != "a" else 3))
        Q.append((10 if s == "c" else 20) if mode == "b" else -1)
    for x in R + Q: print(x)
run("b"); run("a")
