float g(float x) { return x; }
float f(float x) { return g(x); }
surface s() { Ci = f(1); }
