surface one() { Ci = 1; }
surface two() { Ci = 0; }
