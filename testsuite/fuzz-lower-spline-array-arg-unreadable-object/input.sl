surface t() { float k[4] = {0, 1, 2, 3}; Ci = spline(u, k); }
