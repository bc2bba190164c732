surface a() { Ci = 1; }
