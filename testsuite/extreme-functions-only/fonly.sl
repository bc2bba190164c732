float sqr(float x) { return x * x; }
