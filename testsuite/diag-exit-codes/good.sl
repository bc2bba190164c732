surface good() { Ci = 1; }
