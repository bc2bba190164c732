surface g() { Ci = color(u, v, 0); }
