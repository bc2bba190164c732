surface b() { Ci = 0; }
